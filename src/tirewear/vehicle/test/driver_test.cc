// vehicle/driver.h, on the car of vehicle/passenger_car.h with linear tires (F_y = -C alpha)
// and ideal wheels (F_x = T/R_e, no slip). Expected values and their sources:
//  - the feed-forward alone (no speed error, no integral) is the road-load equation times R_e:
//    T = (m_eq a + f_r m g cos(theta) + 1/2 rho C_d A u^2 + m g sin(theta)) R_e (its definition
//    in the header, Gillespie ch. 2 road load);
//  - the path frame (Rajamani, "Vehicle Dynamics and Control", section 2.6): a car moving
//    straight at heading error e_psi on a straight path drifts at de_y/dt = u sin(e_psi), and a
//    car on the path's circle (r = u/R, v = 0) keeps e_y = e_psi = 0 with ds/dt = u;
//  - tracking: a stop-and-go trace within the 2 km/h RMS; a constant-radius circle
//    within its 0.1 m after 20 s of settling, also with a K_us 50 % off (the offset integral);
//  - at a stop the driver holds the brake (hold_torque) and clears its integral;
//  - parameters out of range are refused naming the field.
#include "tirewear/vehicle/driver.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "tirewear/common/units.h"

namespace tirewear::vehicle {
namespace {

constexpr double kG = common::kGravity;
constexpr double kRadius = 0.3;           // R_e of the ideal wheels [m]
constexpr double kCf = 60e3, kCr = 55e3;  // C_alpha per wheel [N/rad]

DriverCarModel ModelOf(const CarParams& p, double k_us) {
  DriverCarModel m;
  m.mass = p.mass;
  m.equivalent_mass = p.mass;  // ideal wheels: no rotational inertia
  m.drag_area = p.drag_area;
  m.air_density = p.air_density;
  m.wheelbase = p.wheelbase;
  m.wheel_radius = kRadius;
  m.understeer_gradient = k_us;
  return m;
}

/// K_us of the linear-tire car [rad/(m/s^2)] (Gillespie 6-16 over g).
double Kus(const PassengerCar& car) {
  const auto w = car.StaticLoads();
  return ((w[0] + w[1]) / (2 * kCf) - (w[2] + w[3]) / (2 * kCr)) / kG;
}

struct DriveRun {
  double speed_rms = 0.0, speed_max = 0.0, lateral_max_after = 0.0;
  CarState end;
};

/// Drives the route for its duration at dt, the wheels ideal: F_x = T_wheel/R_e - f_r F_z.
DriveRun Drive(const PassengerCar& car, Driver& driver, const road::Route& route, double dt,
               double settle, double fr) {
  CarState s;
  s.u = route.SpeedAt(0.0);
  driver.Reset();
  DriveRun out;
  double sq = 0.0;
  int n = 0;
  const int steps = static_cast<int>(std::lround(route.Duration() / dt));
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const DriverCommand cmd = driver.Command(route, t, dt, s);
    const CarInputs in{cmd.steer, cmd.grade};
    const auto torque = car.SplitTorque(cmd.torque, s.u, kRadius, nullptr);
    std::array<WheelKinematics, kCarWheels> kin{};
    car.Kinematics(s, in, &kin);
    std::array<WheelForce, kCarWheels> f{};
    for (int i = 0; i < kCarWheels; ++i) {
      const auto q = static_cast<std::size_t>(i);
      const double c = i < 2 ? kCf : kCr;
      f[q].fy = -c * kin[q].slip_angle;
      f[q].cornering_stiffness = c;
      const double fx = (torque[q].drive - torque[q].brake) / kRadius;
      // The brake cannot push a standing car backwards; rolling resistance only when moving.
      f[q].fx = s.u > 0 ? fx - fr * kin[q].load : std::max(fx, 0.0);
    }
    const CarState start = s;
    car.Advance(dt, in, f, &s);
    driver.Advance(route, dt, start, s, cmd);
    const double ev = s.u - route.SpeedAt(t + dt);
    sq += ev * ev;
    ++n;
    out.speed_max = std::max(out.speed_max, std::abs(ev));
    if (t + dt >= settle) {
      out.lateral_max_after = std::max(out.lateral_max_after, std::abs(driver.path().e_y));
    }
  }
  out.speed_rms = std::sqrt(sq / n);
  out.end = s;
  return out;
}

road::Route Trace(std::vector<double> t, std::vector<double> kmh) {
  road::Route r;
  r.name = "trace";
  r.time = std::move(t);
  for (double v : kmh) r.speed.push_back(v / 3.6);
  return r;
}

TEST(DriverUnit, FeedForwardIsTheRoadLoadTimesTheWheelRadius) {
  const CarParams p;
  DriverParams dp;
  Driver driver(dp, ModelOf(p, 0.0));
  road::Route r = Trace({0.0, 100.0}, {72.0, 108.0});  // a = 10 m/s / 100 s = 0.1 m/s^2
  r.distance = {0.0, 1e4};
  r.curvature = {0.0, 0.0};
  r.grade = {0.03, 0.03};
  CarState s;
  s.u = 20.0;  // on target at t = 0: no speed error
  const DriverCommand c = driver.Command(r, 0.0, 0.01, s);
  const double th = std::atan(0.03);
  const double force = p.mass * 0.1 + dp.rolling_resistance * p.mass * kG * std::cos(th) +
                       0.5 * p.air_density * p.drag_area * 400.0 + p.mass * kG * std::sin(th);
  EXPECT_NEAR(c.torque, force * kRadius, 1e-9 * force);
  EXPECT_FALSE(c.hold);
  EXPECT_DOUBLE_EQ(c.grade, 0.03);
}

TEST(DriverUnit, PathFrameFollowsTheKinematicsOfAStraightAndACircle) {
  const CarParams p;
  Driver driver(DriverParams{}, ModelOf(p, 0.0));
  {
    road::Route r = Trace({0.0, 10.0}, {36.0, 36.0});  // straight path
    // A step of 1 s at yaw rate 0.05 rad/s turns the heading error to 0.05 rad exactly
    // (de_psi/dt = r on a straight path); its trapezoid gives e_y = (0 + u sin(0.05))/2 x 1 s.
    CarState a;
    a.u = 10.0;
    a.r = 0.05;
    const DriverCommand cmd = driver.Command(r, 0.0, 1.0, a);
    driver.Advance(r, 1.0, a, a, cmd);
    EXPECT_NEAR(driver.path().e_psi, 0.05, 1e-12);
    a.r = 0.0;
    for (int k = 0; k < 100; ++k) driver.Advance(r, 0.01, a, a, cmd);
    // One more second at e_psi = 0.05: e_y grows by u sin(e_psi) t = 10 sin(0.05) m.
    const double before = 5.0 * std::sin(0.05);
    EXPECT_NEAR(driver.path().e_y, before + 10.0 * std::sin(0.05), 1e-12);
    EXPECT_NEAR(driver.path().s, 5.0 * (1.0 + std::cos(0.05)) + 10.0 * std::cos(0.05), 1e-12);
  }
  {
    driver.Reset();
    road::Route r = Trace({0.0, 10.0}, {36.0, 36.0});
    r.distance = {0.0, 1e4};
    r.curvature = {1.0 / 50.0, 1.0 / 50.0};
    r.grade = {0.0, 0.0};
    CarState s;
    s.u = 10.0;
    s.r = 10.0 / 50.0;
    const DriverCommand cmd = driver.Command(r, 0.0, 0.01, s);
    for (int k = 0; k < 1000; ++k) driver.Advance(r, 0.01, s, s, cmd);
    EXPECT_NEAR(driver.path().s, 100.0, 1e-9);
    EXPECT_NEAR(driver.path().e_y, 0.0, 1e-12);
    EXPECT_NEAR(driver.path().e_psi, 0.0, 1e-12);
  }
}

TEST(DriverUnit, FollowsAStopAndGoTraceWithin2KmhRms) {
  const PassengerCar car{CarParams{}};
  Driver driver(DriverParams{}, ModelOf(car.params(), Kus(car)));
  const road::Route r =
      Trace({0, 5, 15, 40, 50, 60, 70, 90, 100, 105}, {0, 0, 50, 50, 0, 0, 100, 100, 0, 0});
  const DriveRun run = Drive(car, driver, r, 0.02, 0.0, 0.010);
  EXPECT_LT(run.speed_rms, 2.0 / 3.6);
  EXPECT_EQ(run.end.u, 0.0);
}

TEST(DriverUnit, FollowsAConstantRadiusCircleWithinATenthOfAMetre) {
  const PassengerCar car{CarParams{}};
  road::Route r = Trace({0.0, 80.0}, {54.0, 54.0});
  r.distance = {0.0, 30.0, 60.0, 2000.0};
  r.curvature = {0.0, 0.0, 1.0 / 60.0, 1.0 / 60.0};
  r.grade = {0.0, 0.0, 0.0, 0.0};
  for (double factor : {1.0, 0.5, 1.5}) {  // K_us as the car's and 50 % off
    DriverParams dp;
    dp.understeer_gradient = factor * Kus(car);
    Driver driver(dp, ModelOf(car.params(), Kus(car)));
    const DriveRun run = Drive(car, driver, r, 0.01, 20.0, 0.010);
    EXPECT_LT(run.lateral_max_after, 0.1) << "K_us x " << factor;
    EXPECT_NEAR(run.end.r, 15.0 / 60.0, 0.01 * 15.0 / 60.0);
  }
}

TEST(DriverUnit, HoldsTheBrakeAtAStop) {
  const CarParams p;
  DriverParams dp;
  Driver driver(dp, ModelOf(p, 0.0));
  const road::Route r = Trace({0.0, 10.0}, {0.0, 0.0});
  const DriverCommand c = driver.Command(r, 1.0, 0.02, CarState{});
  EXPECT_TRUE(c.hold);
  EXPECT_DOUBLE_EQ(c.torque, -dp.hold_torque);
}

TEST(DriverUnit, ParametersOutOfRangeAreRefusedNamingTheField) {
  auto refused = [](auto change, const char* field) {
    DriverParams p;
    change(p);
    try {
      Driver d(p, DriverCarModel{});
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused([](DriverParams& p) { p.speed_gain = -1.0; }, "speed_gain");
  refused([](DriverParams& p) { p.lateral_frequency = 0.0; }, "lateral_frequency");
  refused([](DriverParams& p) { p.lateral_damping = std::nan(""); }, "lateral_damping");
  refused([](DriverParams& p) { p.max_steer = 2.0; }, "max_steer");
  refused([](DriverParams& p) { p.understeer_gradient = INFINITY; }, "understeer_gradient");
}

}  // namespace
}  // namespace tirewear::vehicle
