// The car rig (sim/rigs/car_rig.h): the passenger car of vehicle/passenger_car.h with its
// driver on four brush-tire corners (PassengerTireEstimate), scenarios built in code. Expected
// values and their sources:
//  - WLTC class 3b (the regulation's cycle, UN GTR 15, read from the data directory's
//    cycles/wltc_class3b.csv; skipped when absent) followed within 2 km/h RMS: the issue's
//    requirement (issue 12, "What it must show");
//  - a self-contained stop-and-go trace (ramps to 50 km/h, cruise, brake to a stop, stand,
//    drive off) within the same 2 km/h, the car standing (u = 0) while the target is 0, every
//    channel finite;
//  - a constant-radius circle (R = 60 m at 54 km/h, a_y = 3.75 m/s^2) followed within 0.1 m of
//    lateral offset after a settling of 20 s (issue 12), the yaw rate at u/R (kinematics of
//    a circle);
//  - steady cornering at small lateral acceleration (1 m/s^2): the steer angle the bicycle model
//    needs, delta = l/R + K_us a_y (Gillespie, "Fundamentals of Vehicle Dynamics", ch. 6, eq.
//    6-15), K_us = (W_f/C_f - W_r/C_r)/g from the tires' small-slip stiffnesses at the static
//    loads; 3 % (the brush tire's cornering stiffness moves with the load transfer);
//  - coast-down on the brush tires: a reference integration (RK4, 1 ms) in the test of
//    (m + sum I_w/R_e^2) du/dt = -(sum RRC(u) F_z + 1/2 rho C_d A u^2 + m g sin(theta)), the
//    road-load equation with the wheels' rotational inertia (the wheels turn at u/R_e), RRC the
//    tire's polynomial rrc_0 + rrc_1 u and sum F_z = m g cos(theta) (vertical equilibrium);
//  - determinism: the same scenario twice gives byte-identical time series and figures;
//  - a car phase without a route is refused naming the phase (InputError).
#include "tirewear/sim/rigs/car_rig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "tirewear/common/data_dir.h"
#include "tirewear/common/errors.h"
#include "tirewear/common/units.h"
#include "tirewear/sim/runner.h"

namespace tirewear::sim {
namespace {

constexpr double kG = common::kGravity;
constexpr double kKmh = 1.0 / 3.6;

Scenario CarScenario(std::shared_ptr<const road::Route> route, double dt = 0.02) {
  Scenario s;
  s.name = "car_test";
  s.source = "car_rig_test";
  s.corner = PassengerTireEstimate();
  s.corner.wear_law.power_law_k1 = 3.72108e-12;  // the rear-axle study's k1: some wear to compare
  s.rig.type = RigType::kCar;
  s.simulation.time_step = dt;
  s.output.timeseries_rate = 10.0;
  s.output.progress = false;
  PhaseConfig p;
  p.name = "drive";
  p.route = std::move(route);
  s.phases.push_back(p);
  return s;
}

/// A speed trace (time, km/h) on a straight level road.
std::shared_ptr<road::Route> SpeedRoute(std::vector<double> t, std::vector<double> kmh) {
  auto r = std::make_shared<road::Route>();
  r->name = "trace";
  r->source = "car_rig_test";
  r->time = std::move(t);
  for (double v : kmh) r->speed.push_back(v * kKmh);
  return r;
}

/// Column of a time series by name.
std::vector<double> Column(const RunResult& r, const std::string& name) {
  const auto it = std::find(r.timeseries_columns.begin(), r.timeseries_columns.end(), name);
  EXPECT_NE(it, r.timeseries_columns.end()) << name;
  const std::size_t c = static_cast<std::size_t>(it - r.timeseries_columns.begin());
  const std::size_t w = r.timeseries_columns.size();
  std::vector<double> out;
  for (std::size_t i = c; i < r.timeseries.size(); i += w) out.push_back(r.timeseries[i]);
  return out;
}

bool AllFinite(const RunResult& r) {
  return std::all_of(r.timeseries.begin(), r.timeseries.end(),
                     [](double v) { return std::isfinite(v); });
}

TEST(CarRigUnit, FollowsAStopAndGoTraceAndStandsThroughTheStop) {
  // 0 -> 50 km/h in 10 s, 10 s cruise, brake to 0 in 8 s, stand 6 s, drive off to 30 km/h.
  auto route = SpeedRoute({0, 2, 12, 22, 30, 36, 44, 50}, {0, 0, 50, 50, 0, 0, 30, 30});
  const Scenario s = CarScenario(route);
  const RunResult r = RunScenario(s);
  ASSERT_TRUE(r.car.enabled);
  EXPECT_TRUE(AllFinite(r));
  EXPECT_LT(r.car.speed_rms_error, 2.0 * kKmh);
  const std::vector<double> t = Column(r, "time_s"), v = Column(r, "speed_kmh");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] > 31.0 && t[i] < 36.0) {
      EXPECT_EQ(v[i], 0.0) << "t = " << t[i];  // standing through the stop
    }
  }
  EXPECT_NEAR(v.back(), 30.0, 1.0);
  ASSERT_EQ(r.car.static_load.size(), 4u);
  double sum = 0.0;
  for (double f : r.car.static_load) sum += f;
  EXPECT_NEAR(sum, r.car.mass * kG, 1e-9 * sum);
  EXPECT_GT(r.total.distance, 0.0);
  // A car symmetric about its x-z plane on a straight route wears left and right alike
  // (mirror symmetry; the static camber is mirrored, ISO +c left, -c right).
  ASSERT_EQ(r.tires.size(), 4u);
  for (std::size_t axle : {0u, 2u}) {
    const double left = r.tires[axle].total.mass_loss, right = r.tires[axle + 1].total.mass_loss;
    EXPECT_GT(left, 0.0);
    EXPECT_NEAR(left, right, 1e-9 * left) << "axle " << axle / 2;
  }
}

/// A drive cycle of the data directory (time_s,speed_kmh), or nullptr when absent.
std::shared_ptr<road::Route> Cycle(const std::string& file) {
  const std::string path = common::DataFile("cycles/" + file, TIREWEAR_DEFAULT_DATA_DIR);
  if (path.empty()) return nullptr;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // time_s,speed_kmh
  std::vector<double> t, v;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double a = 0, b = 0;
    char comma = 0;
    if (row >> a >> comma >> b) {
      t.push_back(a);
      v.push_back(b);
    }
  }
  return SpeedRoute(t, v);
}

TEST(CarRigUnit, FollowsTheWltcWithin2KmhRms) {
  const auto route = Cycle("wltc_class3b.csv");
  if (!route) GTEST_SKIP() << "cycles/wltc_class3b.csv not in the data directory";
  ASSERT_GT(route->time.size(), 1000u);
  const Scenario s = CarScenario(route);
  CarRig rig(s.rig.car, s.corner, s.simulation);
  const RunResult r = Simulate(s, rig);
  EXPECT_TRUE(AllFinite(r));
  EXPECT_LT(r.car.speed_rms_error, 2.0 * kKmh);
  // The default car reaches every WLTC acceleration: no step is cut by a power, torque or
  // brake limit.
  EXPECT_EQ(rig.limited_steps(), 0);
  RecordProperty("wltc_speed_rms_kmh", std::to_string(r.car.speed_rms_error * 3.6));
  RecordProperty("wltc_speed_max_kmh", std::to_string(r.car.max_speed_error * 3.6));
  // The WLTC's 23.27 km (UN GTR 15 class 3b): the car covers it.
  EXPECT_NEAR(r.total.distance, 23266.0, 0.01 * 23266.0);
}

TEST(CarRigUnit, RunsTheUs06ReportingWhereItsLimitsCut) {
  const auto route = Cycle("us06.csv");
  if (!route) GTEST_SKIP() << "cycles/us06.csv not in the data directory";
  const Scenario s = CarScenario(route);
  CarRig rig(s.rig.car, s.corner, s.simulation);
  const RunResult r = Simulate(s, rig);
  EXPECT_TRUE(AllFinite(r));
  // US06 (EPA, up to 3.8 m/s^2) may ask for more than 92 kW: reported, not asserted.
  RecordProperty("us06_speed_rms_kmh", std::to_string(r.car.speed_rms_error * 3.6));
  RecordProperty("us06_speed_max_kmh", std::to_string(r.car.max_speed_error * 3.6));
  RecordProperty("us06_limited_steps", std::to_string(rig.limited_steps()));
}

/// A circle of radius R entered from a straight through a curvature ramp, at constant speed.
std::shared_ptr<road::Route> CircleRoute(double radius, double kmh, double duration) {
  auto r = SpeedRoute({0.0, duration}, {kmh, kmh});
  r->distance = {0.0, 30.0, 60.0, kmh * kKmh * duration + 100.0};
  r->curvature = {0.0, 0.0, 1.0 / radius, 1.0 / radius};
  r->grade = {0.0, 0.0, 0.0, 0.0};
  return r;
}

TEST(CarRigUnit, FollowsAConstantRadiusCircleWithinATenthOfAMetre) {
  const double radius = 60.0, kmh = 54.0;
  const RunResult r = RunScenario(CarScenario(CircleRoute(radius, kmh, 60.0)));
  EXPECT_TRUE(AllFinite(r));
  const std::vector<double> t = Column(r, "time_s"), ey = Column(r, "lateral_offset_m");
  const std::vector<double> yaw = Column(r, "yaw_rate_degs"), ay = Column(r, "ay_ms2");
  double worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= 20.0) {  // settling: 20 s (the circle begins at 4 s)
      worst = std::max(worst, std::abs(ey[i]));
      EXPECT_NEAR(yaw[i] * common::kDegToRad, kmh * kKmh / radius, 0.01 * kmh * kKmh / radius);
    }
  }
  EXPECT_LT(worst, 0.1);
  RecordProperty("circle_max_offset_m", std::to_string(worst));
  EXPECT_NEAR(ay.back(), std::pow(kmh * kKmh, 2) / radius, 0.03 * std::pow(kmh * kKmh, 2) / radius);
}

TEST(CarRigUnit, SteadyCorneringSteerMatchesTheBicycleModelOnBrushTires) {
  const double radius = 100.0, u = 10.0;  // a_y = 1 m/s^2
  const Scenario s = CarScenario(CircleRoute(radius, u * 3.6, 60.0));
  CarRig rig(s.rig.car, s.corner, s.simulation);
  const RunResult r = Simulate(s, rig);
  const double l = s.rig.car.vehicle.wheelbase;
  const double k = rig.understeer_gradient();
  EXPECT_GT(k, 0.0);
  const double expect = l / radius + k * u * u / radius;
  const std::vector<double> steer = Column(r, "road_wheel_angle_deg");
  EXPECT_NEAR(steer.back() * common::kDegToRad, expect, 0.03 * expect);
  RecordProperty("k_us_rad_per_ms2", std::to_string(k));
  RecordProperty("c_alpha_per_load_front", std::to_string(rig.cornering_stiffness_per_load()[0]));
  RecordProperty("c_kappa_per_load_front", std::to_string(rig.slip_stiffness_per_load()[0]));
  RecordProperty("steer_error_pct",
                 std::to_string(100.0 * (steer.back() * common::kDegToRad / expect - 1.0)));
}

/// Reference coast-down: (m + 4 I/R^2) du/dt = -(RRC(u) m g cos + k u^2 + m g sin), RK4 1 ms.
double CoastReference(const Scenario& s, double radius, double u0, double t_end, double grade) {
  const vehicle::CarParams& p = s.rig.car.vehicle;
  const double m = p.mass, meq = m + 4.0 * s.corner.wheel_inertia / (radius * radius);
  const double th = std::atan(grade), k = 0.5 * p.air_density * p.drag_area;
  auto f = [&](double u) {
    const double rrc = s.corner.rrc_0 + s.corner.rrc_1 * u + s.corner.rrc_2 * u * u;
    return -(rrc * m * kG * std::cos(th) + k * u * u + m * kG * std::sin(th)) / meq;
  };
  double u = u0;
  const double h = 1e-3;
  for (int n = 0; n < static_cast<int>(std::lround(t_end / h)); ++n) {
    const double k1 = f(u), k2 = f(u + 0.5 * h * k1), k3 = f(u + 0.5 * h * k2), k4 = f(u + h * k3);
    u += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
  }
  return u;
}

TEST(CarRigUnit, CoastDownMatchesTheRoadLoadEquation) {
  for (double grade : {0.0, 0.01}) {
    const double u0 = 30.0, t_end = 40.0;
    auto route = SpeedRoute({0.0, t_end}, {u0 * 3.6, u0 * 3.6});
    route->distance = {0.0, 5000.0};
    route->curvature = {0.0, 0.0};
    route->grade = {grade, grade};
    Scenario s = CarScenario(route, 0.01);
    s.rig.car.driver.speed_control = false;
    s.corner.wear_law.power_law_k1 = 0.0;
    CarRig rig(s.rig.car, s.corner, s.simulation);
    const RunResult r = Simulate(s, rig);
    const std::vector<double> v = Column(r, "speed_kmh");
    // R_e: the corners' effective radius at the static load (the rig's R_e,0).
    WheelCorner corner(s.corner);
    corner.Prepare(rig.car().StaticLoads(0.0)[0], 0.0, 0.0);
    const double expect = CoastReference(s, corner.effective_radius(), u0, t_end, grade);
    EXPECT_NEAR(v.back() / 3.6, expect, 5e-3 * expect) << "grade " << grade;
    RecordProperty(grade == 0 ? "coast_error_pct_level" : "coast_error_pct_grade",
                   std::to_string(100.0 * (v.back() / 3.6 / expect - 1.0)));
  }
}

TEST(CarRigUnit, StaysStableAndOnTrackAtTheDefaultTenthOfASecondStep) {
  // The integration is stable at any step (passenger_car.h): at the scenarios' default 0.1 s
  // the stop-and-go trace and a circle entry are still followed (within 2 km/h; 0.1 m).
  auto route = SpeedRoute({0, 2, 12, 22, 30, 36, 44, 80}, {0, 0, 50, 50, 0, 0, 30, 30});
  route->distance = {0.0, 150.0, 180.0, 1000.0};
  route->curvature = {0.0, 0.0, 1.0 / 60.0, 1.0 / 60.0};
  route->grade = {0.0, 0.0, 0.0, 0.0};
  for (double dt : {0.05, 0.1}) {
    const RunResult r = RunScenario(CarScenario(route, dt));
    EXPECT_TRUE(AllFinite(r)) << "dt " << dt;
    EXPECT_LT(r.car.speed_rms_error, 2.0 * kKmh) << "dt " << dt;
    const std::vector<double> t = Column(r, "time_s"), ey = Column(r, "lateral_offset_m");
    EXPECT_LT(std::abs(ey.back()), 0.1) << "dt " << dt;
    RecordProperty(dt == 0.1 ? "dt100ms_rms_kmh" : "dt50ms_rms_kmh",
                   std::to_string(r.car.speed_rms_error * 3.6));
  }
}

TEST(CarRigUnit, APanicStopAndAFullThrottleStartStayFinite) {
  // 100 -> 0 km/h asked in 1 s (28 m/s^2, beyond mu g = 9.8 m/s^2 of the mu = 1 tires): the
  // brakes lock wheels (saturated steps) and the car stops; then 0 -> 100 km/h asked in 2 s:
  // the driven wheels spin up against the power limit. Nothing may go non-finite, and the car
  // cannot decelerate faster than friction allows (mu g, Coulomb).
  auto route = SpeedRoute({0, 5, 6, 12, 14, 30}, {100, 100, 0, 0, 100, 100});
  const Scenario s = CarScenario(route, 0.01);
  CarRig rig(s.rig.car, s.corner, s.simulation);
  const RunResult r = Simulate(s, rig);
  EXPECT_TRUE(AllFinite(r));
  EXPECT_GT(r.total.saturated_steps, 0);
  EXPECT_GT(rig.limited_steps(), 0);
  const std::vector<double> t = Column(r, "time_s"), v = Column(r, "speed_kmh"),
                            ax = Column(r, "ax_ms2");
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_GE(ax[i], -1.0 * kG * 1.02) << "t = " << t[i];  // 2 %: the tires' mu = 1 and pitch
    if (t[i] > 10.0 && t[i] < 12.0) {
      EXPECT_EQ(v[i], 0.0) << "t = " << t[i];
    }
  }
}

TEST(CarRigUnit, TwoRunsAreByteIdentical) {
  auto route = SpeedRoute({0, 2, 12, 22, 30, 36}, {0, 0, 50, 50, 0, 0});
  route->distance = {0.0, 50.0, 80.0, 400.0};
  route->curvature = {0.0, 0.0, 1.0 / 80.0, 1.0 / 80.0};
  route->grade = {0.0, 0.0, 0.02, 0.02};
  const Scenario s = CarScenario(route);
  const RunResult a = RunScenario(s), b = RunScenario(s);
  ASSERT_EQ(a.timeseries.size(), b.timeseries.size());
  EXPECT_EQ(
      std::memcmp(a.timeseries.data(), b.timeseries.data(), a.timeseries.size() * sizeof(double)),
      0);
  ASSERT_EQ(a.tires.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(std::memcmp(&a.tires[i].total.mass_loss, &b.tires[i].total.mass_loss, sizeof(double)),
              0);
    EXPECT_GT(a.tires[i].total.mass_loss, 0.0);
  }
  EXPECT_EQ(a.tires[0].name, "front_left");
  EXPECT_EQ(a.tires[3].name, "rear_right");
}

TEST(CarRigUnit, ACarPhaseWithoutARouteIsRefusedNamingThePhase) {
  Scenario s = CarScenario(nullptr);
  s.phases[0].duration = 10.0;
  try {
    RunScenario(s);
    ADD_FAILURE() << "accepted";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("phase 'drive'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("needs a route"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tirewear::sim
