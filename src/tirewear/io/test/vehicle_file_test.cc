#include "tirewear/io/vehicle_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "tirewear/common/units.h"
#include "tirewear/io/errors.h"
#include "tirewear/vehicle/multi_axle.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::io {
namespace {

using common::kGravity;
using vehicle::AxleSpec;
using vehicle::MultiAxleParams;
using vehicle::SteerMode;
using vehicle::VehicleSpec;

std::string VehiclePath(const std::string& name) {
  return std::string(TIREWEAR_SOURCE_DIR) + "/scenarios/vehicles/" + name;
}

// |a - b| <= tol max(|a|, |b|): relative, and exact for two zeros.
void ExpectRelative(double actual, double expected, double tol, const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), tol * std::max(std::abs(actual), std::abs(expected)))
      << what << ": " << actual << " vs " << expected;
}

// ---- the crane file is CraneSixAxleEstimate() ---------------------------------------------

// Every field agrees to rounding: the file's decimals convert with the same operations as the
// C++ (mm / 1000 gives the double nearest the decimal in m, deg * pi/180 as ApplyPaperToeTable,
// km/h / 3.6 as the defaults, the CG at sum s_i/6 as CraneSixAxleEstimate(), 1/n as 1/6.0). The
// one computation that differs is the roll stiffness and damping: the reader sums each axle's
// hydro-pneumatic k_s at that axle's own static load, CraneSixAxleEstimate() takes axle 1's for
// all six, and the equal-spring loads may differ in the last bit (sum X_i is 0 only to
// rounding), which could move k_s in its last bits. With GCC on x86-64 every field
// comes out bit-identical (run with a tolerance of 0); 1e-12 leaves room for other compilers.
constexpr double kCraneTolerance = 1e-12;

TEST(VehicleFile, CraneFileGivesCraneSixAxleEstimateFieldByField) {
  const VehicleSpec spec = ReadVehicleFile(VehiclePath("crane_6axle.toml"));
  const MultiAxleParams& got = spec.params;
  const MultiAxleParams want = vehicle::CraneSixAxleEstimate();
  EXPECT_EQ(spec.name, "crane_6axle");
  EXPECT_EQ(spec.steering_ratio, 1.0);
  const double t = kCraneTolerance;
  ExpectRelative(got.mass, want.mass, t, "mass");
  ExpectRelative(got.sprung_mass, want.sprung_mass, t, "sprung_mass");
  ExpectRelative(got.yaw_inertia, want.yaw_inertia, t, "yaw_inertia");
  ExpectRelative(got.roll_inertia, want.roll_inertia, t, "roll_inertia");
  ExpectRelative(got.pitch_inertia, want.pitch_inertia, t, "pitch_inertia");
  ExpectRelative(got.inertia_xz, want.inertia_xz, t, "inertia_xz");
  ExpectRelative(got.sprung_cg_height, want.sprung_cg_height, t, "sprung_cg_height");
  ExpectRelative(got.roll_axis_height, want.roll_axis_height, t, "roll_axis_height");
  ExpectRelative(got.roll_stiffness, want.roll_stiffness, t, "roll_stiffness");
  ExpectRelative(got.roll_damping, want.roll_damping, t, "roll_damping");
  ExpectRelative(got.steering_centre, want.steering_centre, t, "steering_centre");
  ExpectRelative(got.low_speed_fade_start, want.low_speed_fade_start, t, "low_speed_fade_start");
  ExpectRelative(got.low_speed_fade_end, want.low_speed_fade_end, t, "low_speed_fade_end");
  ExpectRelative(got.mid_speed_fade_start, want.mid_speed_fade_start, t, "mid_speed_fade_start");
  ExpectRelative(got.mid_speed_fade_end, want.mid_speed_fade_end, t, "mid_speed_fade_end");
  ASSERT_EQ(got.axles.size(), want.axles.size());
  ASSERT_EQ(spec.axles.size(), want.axles.size());
  for (std::size_t i = 0; i < want.axles.size(); ++i) {
    const AxleSpec& g = got.axles[i];
    const AxleSpec& w = want.axles[i];
    const std::string at = "axles[" + std::to_string(i) + "].";
    ExpectRelative(g.x, w.x, t, at + "x");
    ExpectRelative(g.half_track, w.half_track, t, at + "half_track");
    ExpectRelative(g.roll_steer, w.roll_steer, t, at + "roll_steer");
    ExpectRelative(g.toe_slope_left, w.toe_slope_left, t, at + "toe_slope_left");
    ExpectRelative(g.toe_offset_left, w.toe_offset_left, t, at + "toe_offset_left");
    ExpectRelative(g.toe_slope_right, w.toe_slope_right, t, at + "toe_slope_right");
    ExpectRelative(g.toe_offset_right, w.toe_offset_right, t, at + "toe_offset_right");
    ExpectRelative(g.unsprung_mass, w.unsprung_mass, t, at + "unsprung_mass");
    ExpectRelative(g.unsprung_yaw_inertia, w.unsprung_yaw_inertia, t, at + "unsprung_yaw_inertia");
    ExpectRelative(g.unsprung_cg_height, w.unsprung_cg_height, t, at + "unsprung_cg_height");
    ExpectRelative(g.roll_center_height, w.roll_center_height, t, at + "roll_center_height");
    ExpectRelative(g.roll_share, w.roll_share, t, at + "roll_share");
    ExpectRelative(g.static_load, w.static_load, t, at + "static_load");
    EXPECT_EQ(g.steer_mode, w.steer_mode) << at << "steer_mode";
    // Nothing beyond the model's parameters is given for the crane.
    EXPECT_EQ(spec.axles[i].drive_share, 0.0);
    EXPECT_TRUE(spec.axles[i].spring_travel.empty());
    EXPECT_TRUE(spec.axles[i].kinematics_travel.empty());
  }
}

// ---- the truck files ----------------------------------------------------------------------

TEST(VehicleFile, TruckFilesLoadWithTheirLoadsBalancedAboutTheCg) {
  for (const char* name : {"two_axle_truck.toml", "four_axle_truck.toml"}) {
    SCOPED_TRACE(name);
    const VehicleSpec spec = ReadVehicleFile(VehiclePath(name));
    const MultiAxleParams& p = spec.params;
    EXPECT_NO_THROW(p.Validate());
    // Statics (the oracle of StaticAxleLoads): sum F_z0,i = m g and sum F_z0,i X_i = 0. The
    // files' decimals balance exactly, so only rounding (1e-12 of m g, times the wheelbase for
    // the moment) separates them.
    double load = 0.0, moment = 0.0, unsprung = 0.0, drive = 0.0, brake = 0.0;
    for (std::size_t i = 0; i < p.axles.size(); ++i) {
      load += p.axles[i].static_load;
      moment += p.axles[i].static_load * p.axles[i].x;
      unsprung += p.axles[i].unsprung_mass;
      drive += spec.axles[i].drive_share;
      brake += spec.axles[i].brake_share;
    }
    const double weight = p.mass * kGravity;
    const double wheelbase = p.axles.front().x - p.axles.back().x;
    EXPECT_NEAR(load, weight, 1e-12 * weight);
    EXPECT_NEAR(moment, 0.0, 1e-12 * weight * wheelbase);
    EXPECT_NEAR(p.sprung_mass, p.mass - unsprung, 1e-12 * p.mass);  // the default
    EXPECT_EQ(p.axles.front().steer_mode, SteerMode::kFront);
    EXPECT_NEAR(drive, 1.0, 1e-15);
    EXPECT_NEAR(brake, 1.0, 1e-15);
  }
  // Units: 3.0 arcmin toe and 0.3 arcmin/kN compliance on the four-axle truck's front axle.
  const VehicleSpec four = ReadVehicleFile(VehiclePath("four_axle_truck.toml"));
  const AxleSpec& front = four.params.axles.front();
  EXPECT_DOUBLE_EQ(front.toe_offset_left, 3.0 * common::kArcminToRad);
  EXPECT_DOUBLE_EQ(front.toe_offset_right, 3.0 * common::kArcminToRad);
  EXPECT_DOUBLE_EQ(front.toe_slope_left, 0.3 * common::kArcminToRad / 1e3);
  EXPECT_DOUBLE_EQ(front.toe_slope_right, 0.3 * common::kArcminToRad / 1e3);
  EXPECT_DOUBLE_EQ(four.params.steering_centre, -2.085625);
  EXPECT_DOUBLE_EQ(four.steering_ratio, 22.0);
}

// Linear tire in the wheel frame, F_y = -C alpha (multi_axle.h: alpha > 0 when the wheel
// slides to its left, the force opposes it), C per wheel position [N/rad] by axle.
vehicle::TireForceFn LinearTire(std::vector<double> stiffness) {
  return [stiffness](const vehicle::WheelInputs& w, vehicle::AxleForces* f) {
    const std::size_t n = w.alpha_left.size();
    f->fy_left.resize(n);
    f->fy_right.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      f->fy_left[i] = -stiffness[i] * w.alpha_left[i];
      f->fy_right[i] = -stiffness[i] * w.alpha_right[i];
    }
  };
}

double Fade(double u, double start, double end) {
  return u <= start ? 1.0 : (u >= end ? 0.0 : 1.0 - (u - start) / (end - start));
}

struct SingleTrack {
  double v = 0.0;                 // lateral velocity of the CG [m/s]
  double r = 0.0;                 // yaw rate [rad/s]
  std::vector<double> stiffness;  // C_i, axle cornering stiffness with toe compliance [N/rad]
  std::vector<double> steer;      // d_i, effective axle steer angle [rad]
};

// Steady state of the linear n-axle single-track model (Wong, "Theory of Ground Vehicles",
// ch. 5; Gillespie, "Fundamentals of Vehicle Dynamics", ch. 6) in multi_axle.h's conventions:
// beta_i = (v + X_i r)/u, the left wheel's heading delta_i - toe_L and the right's
// delta_i + toe_R, so alpha_L = beta_i - delta_i + toe_L and alpha_R = beta_i - delta_i - toe_R,
// toe = t F + g (F the wheel's vehicle-y force, = the tire force in the linear model) and
// F = -C_alpha alpha. Solving each wheel for its force, F_L = -C_L (beta_i - delta_i + g_L) with
// C_L = C_alpha/(1 + C_alpha t_L), F_R = -C_R (beta_i - delta_i - g_R) with
// C_R = C_alpha/(1 - C_alpha t_R): the axle force is -C_i (beta_i - d_i) with C_i = C_L + C_R
// and d_i = delta_i - (C_L g_L - C_R g_R)/C_i. The steady lateral and yaw balances,
//   m u r = sum F_i = -sum C_i ((v + X_i r)/u - d_i),   0 = sum X_i F_i,
// are the 2x2 system
//   [sum C_i/u,      sum C_i X_i/u + m u] [v]   [sum C_i d_i    ]
//   [sum C_i X_i/u,  sum C_i X_i^2/u    ] [r] = [sum C_i X_i d_i].
// delta_i from the steering modes (eqs. 32-36, linear form), by hand. Roll steer must be 0
// (it would bring in the steady roll angle).
SingleTrack LinearSteadyState(const MultiAxleParams& p, const std::vector<double>& c_alpha,
                              double u, double delta_1) {
  SingleTrack s;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, b0 = 0.0, b1 = 0.0;
  const double x1 = p.axles[0].x - p.steering_centre;
  for (std::size_t i = 0; i < p.axles.size(); ++i) {
    const AxleSpec& a = p.axles[i];
    const double geometric = (a.x - p.steering_centre) / x1 * delta_1;
    double delta = 0.0;
    switch (a.steer_mode) {
      case SteerMode::kFront:
        delta = delta_1;
        break;
      case SteerMode::kFollow:
        delta = geometric;
        break;
      case SteerMode::kLowSpeed:
        delta = Fade(u, p.low_speed_fade_start, p.low_speed_fade_end) * geometric;
        break;
      case SteerMode::kMidSpeed:
        delta = Fade(u, p.mid_speed_fade_start, p.mid_speed_fade_end) * geometric;
        break;
      case SteerMode::kFixed:
        break;
    }
    // The right wheel's toe per vehicle-y force: -t_R when the slope reads the outward force
    // (mirrored), t_R in vehicle axes.
    const double tr = p.toe_convention == vehicle::ToeForceConvention::kMirrored
                          ? -a.toe_slope_right
                          : a.toe_slope_right;
    const double cl = c_alpha[i] / (1.0 + c_alpha[i] * a.toe_slope_left);
    const double cr = c_alpha[i] / (1.0 - c_alpha[i] * tr);
    const double c = cl + cr;
    const double d = delta - (cl * a.toe_offset_left - cr * a.toe_offset_right) / c;
    s.stiffness.push_back(c);
    s.steer.push_back(d);
    s0 += c;
    s1 += c * a.x;
    s2 += c * a.x * a.x;
    b0 += c * d;
    b1 += c * a.x * d;
  }
  const double m11 = s0 / u, m12 = s1 / u + p.mass * u, m21 = s1 / u, m22 = s2 / u;
  const double det = m11 * m22 - m12 * m21;
  s.v = (b0 * m22 - m12 * b1) / det;
  s.r = (m11 * b1 - m21 * b0) / det;
  return s;
}

struct RunResult {
  double r = 0.0;  // yaw rate at the end [rad/s]
  double r_one_second_before = 0.0;
  double worst_load_error = 0.0;  // max over the steps of |sum F_z - m g| / (m g)
};

// Linear model at constant speed u and axle-1 steer delta_1 from rest, for duration [s].
RunResult Simulate(const MultiAxleParams& p, const vehicle::TireForceFn& tire, double u,
                   double delta_1, double duration, double dt) {
  vehicle::MultiAxleOptions options;
  options.model = vehicle::MultiAxleModel::kLinear;
  options.force_tolerance = 1e-6;  // [N], on forces of ~1e3 N
  const vehicle::MultiAxleInputs inputs{u, 0.0, delta_1, 0.0};
  vehicle::MultiAxleState state;
  vehicle::MultiAxleWorkspace workspace;
  const double weight = p.mass * kGravity;
  const int steps = static_cast<int>(std::lround(duration / dt));
  const int last_second = static_cast<int>(std::lround(1.0 / dt));
  RunResult run;
  for (int k = 0; k < steps; ++k) {
    if (k == steps - last_second) run.r_one_second_before = state.r;
    vehicle::Advance(p, inputs, tire, dt, options, &state, &workspace);
    const vehicle::WheelInputs& w = workspace.start.wheels;
    double sum = 0.0;
    for (std::size_t i = 0; i < p.axles.size(); ++i) sum += w.fz_left[i] + w.fz_right[i];
    run.worst_load_error = std::max(run.worst_load_error, std::abs(sum - weight) / weight);
  }
  run.r = state.r;
  return run;
}

// Tolerances of the dynamic checks:
// - wheel loads: each axle's pair is split as F_z0,i/2 -+ T_i/B_i (or held at 0 and F_z0,i),
//   so the loads sum to sum F_z0,i up to a few roundings, and the files' F_z0,i sum to m g
//   exactly in decimals: 1e-12 relative.
// - steady yaw rate: the slowest mode decays at ~1.6 1/s (2x2 eigenvalues at 20 m/s), so after
//   40 s the transient is ~1e-28; RK4's fixed point is the model's exact steady state; the toe
//   loop stops within 1e-6 N on forces of ~1e3 N and leaves the loop gain (~0.01) times that,
//   ~1e-11 relative. 1e-10 bounds these; the runs agree with the oracle to ~1e-14.
constexpr double kLoadSumTolerance = 1e-12;
constexpr double kSteadyTolerance = 1e-10;
constexpr double kSpeed = 20.0;     // u [m/s]
constexpr double kSteer = 0.01;     // delta_1 [rad]
constexpr double kDuration = 40.0;  // [s]
constexpr double kStep = 0.01;      // dt [s], |lambda| dt ~ 0.02-0.1, well inside RK4's 2.7
constexpr double kTire = 1.0e5;     // C_alpha of one tire [N/rad]

// Wheel-position stiffness: single tires on steered axles, twin tires on the others.
std::vector<double> WheelStiffness(const MultiAxleParams& p) {
  std::vector<double> c;
  for (const AxleSpec& a : p.axles)
    c.push_back(a.steer_mode == SteerMode::kFixed ? 2.0 * kTire : kTire);
  return c;
}

TEST(VehicleFileDynamics, TwoAxleTruckSteadyYawRateIsTheBicycleModels) {
  VehicleSpec spec = ReadVehicleFile(VehiclePath("two_axle_truck.toml"));
  MultiAxleParams& p = spec.params;
  for (AxleSpec& a : p.axles) a.roll_steer = 0.0;  // none in the file; the oracle needs none
  const std::vector<double> c = WheelStiffness(p);
  const RunResult run = Simulate(p, LinearTire(c), kSpeed, kSteer, kDuration, kStep);
  EXPECT_LE(run.worst_load_error, kLoadSumTolerance);

  const SingleTrack s = LinearSteadyState(p, c, kSpeed, kSteer);
  ExpectRelative(run.r, s.r, kSteadyTolerance, "r vs the 2x2 single-track steady state");
  ExpectRelative(run.r, run.r_one_second_before, kSteadyTolerance, "r settled");
  // Closed form (Gillespie ch. 6; Wong ch. 5): r/delta = u/(L + K u^2), K = m/L (b/C_f - a/C_r),
  // a = X_1, b = -X_2, with C_f, C_r the axles' stiffnesses. The file's front toe is
  // symmetric ([t, t] compliance per outward force, equal static toe), so its effective steer is
  // delta_1.
  ASSERT_NEAR(s.steer[0], kSteer, 1e-15);
  const double a = p.axles[0].x, b = -p.axles[1].x, wheelbase = a + b;
  const double gradient = p.mass / wheelbase * (b / s.stiffness[0] - a / s.stiffness[1]);
  const double gain = kSpeed / (wheelbase + gradient * kSpeed * kSpeed);
  EXPECT_GT(gradient, 0.0);  // understeer: the rear twins out-corner the front singles
  ExpectRelative(run.r, gain * kSteer, kSteadyTolerance, "r vs u/(L + K u^2) delta");
}

TEST(VehicleFileDynamics, FourAxleTruckSteadyYawRateIsTheMultiAxleSingleTrackModels) {
  VehicleSpec spec = ReadVehicleFile(VehiclePath("four_axle_truck.toml"));
  MultiAxleParams& p = spec.params;
  for (AxleSpec& a : p.axles) a.roll_steer = 0.0;
  const std::vector<double> c = WheelStiffness(p);
  const RunResult run = Simulate(p, LinearTire(c), kSpeed, kSteer, kDuration, kStep);
  EXPECT_LE(run.worst_load_error, kLoadSumTolerance);
  const SingleTrack s = LinearSteadyState(p, c, kSpeed, kSteer);
  // The second axle follows: (X_2 - x_s)/(X_1 - x_s) = 3725/5675 of delta_1.
  EXPECT_NEAR(s.steer[1], 3725.0 / 5675.0 * kSteer, 1e-15);
  ExpectRelative(run.r, s.r, kSteadyTolerance, "r vs the 2x2 single-track steady state");
  ExpectRelative(run.r, run.r_one_second_before, kSteadyTolerance, "r settled");
}

// ---- bad input ----------------------------------------------------------------------------

// A small valid two-axle vehicle; the tests edit one line at a time. Line 1 is [vehicle], the
// [[axle]] tables start on lines 11 and 20.
const std::string kTiny = R"([vehicle]
mass_kg = 10000.0
yaw_inertia_kg_m2 = 5.0e4
pitch_inertia_kg_m2 = 4.0e4
roll_inertia_kg_m2 = 8.0e3
sprung_cg_height_mm = 800.0
roll_axis_height_mm = 600.0
roll_stiffness_n_m_per_rad = 5.0e5
roll_damping_n_m_s_per_rad = 4.0e4

[[axle]]
x_mm = 2000.0
track_mm = 2000.0
steer_mode = "front"
unsprung_mass_kg = 500.0
unsprung_yaw_inertia_kg_m2 = 200.0
unsprung_cg_height_mm = 450.0
roll_center_height_mm = 500.0

[[axle]]
x_mm = -2000.0
track_mm = 2000.0
steer_mode = "fixed"
unsprung_mass_kg = 500.0
unsprung_yaw_inertia_kg_m2 = 200.0
unsprung_cg_height_mm = 450.0
roll_center_height_mm = 500.0
)";

std::string Replace(std::string text, const std::string& from, const std::string& to,
                    std::size_t occurrence = 0) {
  std::size_t pos = text.find(from);
  for (std::size_t k = 0; k < occurrence && pos != std::string::npos; ++k) {
    pos = text.find(from, pos + 1);
  }
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos == std::string::npos) return text;
  return text.replace(pos, from.size(), to);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseVehicle(text, "tiny.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(VehicleFile, TinyFileTakesItsDefaults) {
  const VehicleSpec spec = ParseVehicle(kTiny, "dir/tiny.toml");
  const MultiAxleParams& p = spec.params;
  EXPECT_EQ(spec.name, "tiny");
  EXPECT_EQ(spec.source, "dir/tiny.toml");
  EXPECT_EQ(p.axles[0].x, 2.0);
  EXPECT_EQ(p.axles[0].half_track, 1.0);
  EXPECT_EQ(p.sprung_cg_height, 0.8);
  EXPECT_EQ(p.sprung_mass, 9000.0);
  // Symmetric axles: StaticAxleLoads gives half the weight to each.
  EXPECT_DOUBLE_EQ(p.axles[0].static_load, 0.5 * 10000.0 * kGravity);
  EXPECT_EQ(p.axles[1].roll_share, 0.5);
  EXPECT_EQ(p.steering_centre, 0.0);
  EXPECT_EQ(p.low_speed_fade_end, 30.0 / 3.6);
  EXPECT_EQ(spec.steering_ratio, 1.0);
  // Issue 11: table-2 toe slopes read each wheel's outward force unless the file says otherwise.
  EXPECT_EQ(p.toe_convention, vehicle::ToeForceConvention::kMirrored);
}

// Issue 11 item 5: the reading of the toe slopes is a setting; the old one stays selectable,
// anything else is refused with the file, line and key.
TEST(VehicleFile, ToeForceConventionIsASetting) {
  const std::string axes = Replace(kTiny, "mass_kg = 10000.0\n",
                                   "mass_kg = 10000.0\ntoe_force_convention = \"vehicle_axes\"\n");
  EXPECT_EQ(ParseVehicle(axes, "tiny.toml").params.toe_convention,
            vehicle::ToeForceConvention::kVehicleAxes);
  const std::string mirrored = Replace(kTiny, "mass_kg = 10000.0\n",
                                       "mass_kg = 10000.0\ntoe_force_convention = \"mirrored\"\n");
  EXPECT_EQ(ParseVehicle(mirrored, "tiny.toml").params.toe_convention,
            vehicle::ToeForceConvention::kMirrored);
  EXPECT_EQ(ErrorOf(Replace(kTiny, "mass_kg = 10000.0\n",
                            "mass_kg = 10000.0\ntoe_force_convention = \"wheel\"\n")),
            "tiny.toml:3: key 'vehicle.toe_force_convention': expected one of \"mirrored\", "
            "\"vehicle_axes\", got \"wheel\"");
}

TEST(VehicleFileErrors, OneAxleIsTooFew) {
  const std::string text = kTiny.substr(0, kTiny.find("[[axle]]\nx_mm = -2000.0"));
  EXPECT_EQ(ErrorOf(text), "tiny.toml:11: key 'axle': expected at least 2 [[axle]] tables, got 1");
}

TEST(VehicleFileErrors, ElevenAxlesAreTooMany) {
  std::string text = kTiny.substr(0, kTiny.find("[[axle]]"));
  int eleventh_line = 0;
  for (int i = 0; i < 11; ++i) {
    if (i == 10) eleventh_line = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    text += "[[axle]]\nx_mm = " + std::to_string(5000 - 1000 * i) +
            ".0\ntrack_mm = 2000.0\nsteer_mode = \"" + (i == 0 ? "front" : "fixed") +
            "\"\nunsprung_mass_kg = 500.0\nunsprung_yaw_inertia_kg_m2 = 200.0\n"
            "unsprung_cg_height_mm = 450.0\nroll_center_height_mm = 500.0\n\n";
  }
  EXPECT_EQ(eleventh_line, 101);
  EXPECT_EQ(ErrorOf(text),
            "tiny.toml:101: key 'axle': expected at most 10 [[axle]] tables, got 11");
}

TEST(VehicleFileErrors, MissingRequiredKeyNamesTheAxleTable) {
  EXPECT_EQ(ErrorOf(Replace(kTiny, "track_mm = 2000.0\n", "", 1)),
            "tiny.toml:20: key 'axle[1].track_mm': missing required key (expected a positive "
            "number)");
  // A misspelt key is pointed at.
  EXPECT_EQ(ErrorOf(Replace(kTiny, "track_mm = 2000.0", "trak_mm = 2000.0", 1)),
            "tiny.toml:20: key 'axle[1].track_mm': missing required key (expected a positive "
            "number; is 'trak_mm' on line 22 misspelt?)");
}

TEST(VehicleFileErrors, UnknownKeyNamesItsLine) {
  EXPECT_EQ(
      ErrorOf(Replace(kTiny, "mass_kg = 10000.0\n", "mass_kg = 10000.0\nwheelbase_mm = 4.0\n")),
      "tiny.toml:3: key 'vehicle.wheelbase_mm': unknown key (the keys are listed in "
      "docs/vehicle_file.md)");
  EXPECT_EQ(ErrorOf(Replace(kTiny, "x_mm = 2000.0\n", "x_mm = 2000.0\nroll_shar = 0.5\n")),
            "tiny.toml:13: key 'axle[0].roll_shar': unknown key (did you mean 'roll_share'?)");
}

TEST(VehicleFileErrors, UnknownSectionNamesTheKnownOnes) {
  EXPECT_EQ(ErrorOf(kTiny + "\n[tire]\nload_n = 1.0\n"),
            "tiny.toml:29: key 'tire': unknown section (known: [vehicle], [vehicle.roll], "
            "[[axle]])");
  EXPECT_EQ(
      ErrorOf(Replace(kTiny, "\n[[axle]]", "\n[vehicle.suspension]\ntype = \"leaf\"\n\n[[axle]]")),
      "tiny.toml:11: key 'vehicle.suspension': unknown section (known: [vehicle.roll])");
}

TEST(VehicleFileErrors, BadSteerModeListsTheModes) {
  EXPECT_EQ(ErrorOf(Replace(kTiny, "steer_mode = \"fixed\"", "steer_mode = \"rear\"")),
            "tiny.toml:23: key 'axle[1].steer_mode': expected one of \"front\", \"follow\", "
            "\"low_speed\", \"mid_speed\", \"fixed\", got \"rear\"");
  EXPECT_EQ(ErrorOf(Replace(kTiny, "steer_mode = \"front\"", "steer_mode = \"fixed\"")),
            "tiny.toml:11: key 'axle[0].steer_mode': expected \"front\" (the first [[axle]], and "
            "only it, takes the steering input), got \"fixed\"");
}

TEST(VehicleFileErrors, NegativeMassIsRejected) {
  EXPECT_EQ(ErrorOf(Replace(kTiny, "mass_kg = 10000.0", "mass_kg = -10000.0")),
            "tiny.toml:2: key 'vehicle.mass_kg': expected a positive number, got -10000");
  EXPECT_EQ(ErrorOf(Replace(kTiny, "mass_kg = 10000.0", "mass_kg = nan")),
            "tiny.toml:2: key 'vehicle.mass_kg': expected a finite positive number, got nan");
}

TEST(VehicleFileErrors, InfinityIsRefusedAfterConversion) {
  // Issue 8: every value finite after its conversion to SI (io/value_check.h).
  EXPECT_EQ(ErrorOf(Replace(kTiny, "mass_kg = 10000.0", "mass_kg = inf")),
            "tiny.toml:2: key 'vehicle.mass_kg': expected a finite positive number, got inf");
}

TEST(VehicleFileErrors, ToeBeyondTheSlipAngleBoundIsRefused) {
  // The toe is a slip angle for the brush patch: within +-30 deg (io/value_check.h).
  EXPECT_EQ(ErrorOf(Replace(kTiny, "x_mm = 2000.0\n", "x_mm = 2000.0\ntoe_deg = 40.0\n")),
            "tiny.toml:13: key 'axle[0].toe_deg': expected an angle within +-30 deg (the brush "
            "patch uses small-angle slip kinematics), got 40");
}

TEST(VehicleFileErrors, ToeInDegreesAndArcminutesIsAmbiguous) {
  EXPECT_EQ(ErrorOf(Replace(kTiny, "x_mm = 2000.0\n",
                            "x_mm = 2000.0\ntoe_deg = 0.1\ntoe_arcmin = 6.0\n")),
            "tiny.toml:14: key 'axle[0].toe_arcmin': give either toe_deg or toe_arcmin, not both");
}

TEST(VehicleFileErrors, StaticLoadsThatDoNotBalanceAboutTheCg) {
  // Sum 98066.5 N = m g, but 60000 N at +2 m and 38066.5 N at -2 m leave 43867 N m.
  std::string text = Replace(kTiny, "x_mm = 2000.0\n", "x_mm = 2000.0\nstatic_load_n = 60000.0\n");
  text = Replace(text, "x_mm = -2000.0\n", "x_mm = -2000.0\nstatic_load_n = 38066.5\n");
  EXPECT_EQ(ErrorOf(text),
            "tiny.toml:11: key 'axle[].static_load_n': vehicle model check: "
            "multi_axle.axles[].static_load must balance about the CG (sum of F_z0,i X_i = 0 N m; "
            "see StaticAxleLoads), got 43867 (SI units)");
  // On one axle only: every axle or none.
  EXPECT_EQ(ErrorOf(Replace(kTiny, "x_mm = 2000.0\n", "x_mm = 2000.0\nstatic_load_n = 60000.0\n")),
            "tiny.toml:21: key 'axle[1].static_load_n': expected on every [[axle]] or on none: "
            "axle[0] gives it and axle[1] does not");
}

TEST(VehicleFileErrors, RollStiffnessIsGivenOrFromSpringsNeverBoth) {
  const std::string springs =
      "\n[vehicle.roll]\nspring = \"hydro_pneumatic\"\nspring_spacing_mm = 1700.0\n"
      "damper_spacing_mm = 1700.0\n";
  EXPECT_EQ(ErrorOf(kTiny + springs),
            "tiny.toml:8: key 'vehicle.roll_stiffness_n_m_per_rad': give either "
            "roll_stiffness_n_m_per_rad and roll_damping_n_m_s_per_rad or a [vehicle.roll] "
            "section, not both");
  EXPECT_EQ(ErrorOf(Replace(kTiny, "roll_damping_n_m_s_per_rad = 4.0e4\n", "")),
            "tiny.toml:1: key 'vehicle.roll_damping_n_m_s_per_rad': missing required key "
            "(expected a number >= 0, or a [vehicle.roll] section)");
  // From the springs alone it reads, with eq. 13 over both axles' hydro-pneumatic rates.
  std::string text = Replace(kTiny, "roll_stiffness_n_m_per_rad = 5.0e5\n", "");
  text = Replace(text, "roll_damping_n_m_s_per_rad = 4.0e4\n", "") + springs;
  const MultiAxleParams p = ParseVehicle(text, "tiny.toml").params;
  const double load = 0.5 * (0.5 * 10000.0 * kGravity - 500.0 * kGravity);  // per spring
  const double k = vehicle::HydroPneumaticStiffness(vehicle::HydroPneumaticDisplacement(load));
  EXPECT_NEAR(p.roll_stiffness, 0.25 * 1.7 * 1.7 * 4.0 * k, 1e-9 * p.roll_stiffness);
  EXPECT_NEAR(p.roll_damping, 0.25 * 1.7 * 1.7 * 4.0 * vehicle::kHydroPneumaticDamping,
              1e-12 * p.roll_damping);
}

TEST(VehicleFileErrors, TablesPositionsAndSharesAreChecked) {
  const std::string x0 = "x_mm = 2000.0\n";
  EXPECT_EQ(ErrorOf(Replace(kTiny, x0, x0 + "spring_travel_mm = [0.0, 50.0]\n")),
            "tiny.toml:13: key 'axle[0].spring_travel_mm': expected spring_force_n as well (the "
            "table's values)");
  EXPECT_EQ(
      ErrorOf(Replace(kTiny, x0, x0 + "spring_travel_mm = [0.0, 50.0]\nspring_force_n = [1.0]\n")),
      "tiny.toml:14: key 'axle[0].spring_force_n': expected 2 values, one per "
      "spring_travel_mm point, got 1");
  EXPECT_EQ(ErrorOf(Replace(kTiny, x0,
                            x0 + "kinematics_travel_mm = [20.0, -20.0]\n"
                                 "toe_change_arcmin = [1.0, -1.0]\n")),
            "tiny.toml:13: key 'axle[0].kinematics_travel_mm': expected strictly increasing "
            "values, but [1] does not exceed [0]");
  EXPECT_EQ(ErrorOf(Replace(kTiny, x0, x0 + "drive_share = 0.7\n")),
            "tiny.toml:11: key 'axle[].drive_share': expected the axles' shares to sum to 1, got "
            "0.7");
  EXPECT_EQ(ErrorOf(Replace(kTiny, "x_mm = -2000.0", "x_mm = 3000.0")),
            "tiny.toml:20: key 'axle[1].x_mm': expected the axles front to rear, less than "
            "axle[0]'s 2000 mm, got 3000 mm");
  EXPECT_EQ(ErrorOf(Replace(kTiny, "x_mm = -2000.0", "distance_from_front_mm = 4000.0")),
            "tiny.toml:20: key 'axle[1].distance_from_front_mm': expected x_mm as on axle[0]: "
            "every [[axle]] gives its position the same way");
  EXPECT_EQ(ErrorOf(Replace(kTiny, "steer_mode = \"fixed\"", "steer_mode = \"follow\"")),
            "tiny.toml:1: key 'vehicle.steering_centre_mm': missing required key (axle[1] steers "
            "with steer_mode = \"follow\" about the steering centre; expected a finite number)");
  // Distances from the front put the CG at their mean by default: the tiny vehicle again.
  std::string text = Replace(kTiny, "x_mm = 2000.0", "distance_from_front_mm = 1000.0");
  text = Replace(text, "x_mm = -2000.0", "distance_from_front_mm = 5000.0");
  const MultiAxleParams p = ParseVehicle(text, "tiny.toml").params;
  EXPECT_EQ(p.axles[0].x, 2.0);
  EXPECT_EQ(p.axles[1].x, -2.0);
}

TEST(VehicleFileErrors, ModelCheckIsReportedAgainstTheFileKey) {
  EXPECT_EQ(ErrorOf(Replace(kTiny, "yaw_inertia_kg_m2 = 5.0e4", "yaw_inertia_kg_m2 = 100.0")),
            "tiny.toml:1: key 'vehicle.yaw_inertia_kg_m2': vehicle model check: "
            "multi_axle.yaw_inertia must be > sum of (m_i X_i^2 + I_zz,i) + m_b x_b^2 = 4400 kg "
            "m^2 (the body's own yaw inertia I_33 = I_z - that), got 100 (SI units)");
}

TEST(VehicleFileErrors, MissingFileIsNamed) {
  EXPECT_EQ(ErrorOf(""),
            "tiny.toml: empty vehicle file: expected a [vehicle] table and 2 to 10 "
            "[[axle]] tables");
  try {
    ReadVehicleFile("no/such/vehicle.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "no/such/vehicle.toml: cannot open vehicle file");
  }
}

}  // namespace
}  // namespace tirewear::io
