#include "tirewear/vehicle/multi_axle.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace tirewear::vehicle {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kG = 9.80665;  ///< standard gravity [m/s^2]
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kKmh = 1.0 / 3.6;
constexpr double kBicycleTol = 0.01;       ///< nonlinear model vs the bicycle formulas (relative)
constexpr double kBicycleExactTol = 1e-8;  ///< linear model with h = 0 is the bicycle model
constexpr double kModelTol = 1e-3;         ///< nonlinear vs linear at small angles (relative)
constexpr double kWeightTol = 1e-12;       ///< sum of loads vs weight (relative, rounding)
constexpr double kBalanceTol = 1e-6;       ///< overturning-moment identity (relative)
constexpr double kCraneCornering = 8.0e5;  ///< linear crane tire C [N/rad] (~UniTire estimate)

// Linear tire F_y = -C alpha (wheel frame, ISO 8855), C per axle.
TireForceFn LinearTire(std::vector<double> c) {
  return [c = std::move(c)](const WheelInputs& w, AxleForces* f) {
    const std::size_t n = w.alpha_left.size();
    f->fy_left.resize(n);
    f->fy_right.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      f->fy_left[i] = -c[i] * w.alpha_left[i];
      f->fy_right[i] = -c[i] * w.alpha_right[i];
    }
  };
}

TireForceFn CraneTire() { return LinearTire(std::vector<double>(6, kCraneCornering)); }

// Two-axle car: a = 1.2 m, b = 1.5 m, no roll coupling (h = 0, all roll centres at h_a0,
// so phi stays 0), no toe: the classic bicycle model.
constexpr double kA = 1.2, kB = 1.5, kL = kA + kB;
constexpr double kMass = 1500.0;
constexpr double kCfWheel = 5.0e4, kCrWheel = 6.0e4;  ///< per wheel [N/rad]

MultiAxleParams Bicycle() {
  MultiAxleParams p;
  p.axles.resize(2);
  p.axles[0].x = kA;
  p.axles[1].x = -kB;
  p.axles[0].steer_mode = SteerMode::kFront;
  p.axles[1].steer_mode = SteerMode::kFixed;
  const std::vector<double> x = {kA, -kB};
  const std::vector<double> loads = StaticAxleLoads(x, kMass * kG);
  for (std::size_t i = 0; i < 2; ++i) {
    AxleSpec& a = p.axles[i];
    a.half_track = 0.8;
    a.unsprung_mass = 40.0;
    a.unsprung_cg_height = 0.3;
    a.roll_center_height = 0.3;
    a.roll_share = 0.5;
    a.static_load = loads[i];
  }
  p.mass = kMass;
  p.sprung_mass = kMass - 80.0;
  p.yaw_inertia = 2500.0;
  p.roll_inertia = 400.0;
  p.pitch_inertia = 2000.0;
  p.sprung_cg_height = 0.0;
  p.roll_axis_height = 0.3;
  p.roll_stiffness = 6.0e4;
  p.roll_damping = 4.0e3;
  p.steering_centre = -kB;
  return p;
}

TireForceFn BicycleTire() { return LinearTire({kCfWheel, kCrWheel}); }

// Runs duration [s] at constant speed with delta_1(t) = min(t / ramp, 1) delta.
MultiAxleState RunSteer(const MultiAxleParams& p, const TireForceFn& tire, MultiAxleModel model,
                        double speed, double delta, double ramp, double duration, double dt,
                        MultiAxleWorkspace* ws, const std::function<void(double)>& each = {}) {
  MultiAxleOptions options;
  options.model = model;
  MultiAxleState s;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    MultiAxleInputs in;
    in.speed = speed;
    in.steer = t < ramp ? delta * t / ramp : delta;
    in.steer_rate = t < ramp ? delta / ramp : 0.0;
    Advance(p, in, tire, dt, options, &s, ws);
    if (each) each(t);
  }
  return s;
}

// ---------------------------------------------------------------- (1) bicycle model

TEST(MultiAxleBicycle, SteadyYawGainAndUndersteerGradientMatchTheBicycleModel) {
  const MultiAxleParams p = Bicycle();
  // Gillespie (1992) eq. 6-11 / Wong ch. 5: K = W_f/C_f - W_r/C_r = (m g/L)(b/C_f - a/C_r)
  // [rad/g], r/delta = (u/L)/(1 + K u^2/(g L)); C per axle = two wheels.
  const double cf = 2.0 * kCfWheel, cr = 2.0 * kCrWheel;
  const double k_us = kMass * kG / kL * (kB / cf - kA / cr);
  ASSERT_GT(k_us, 0.0);  // understeer
  const double delta = 0.02;
  for (double u : {15.0, 30.0}) {
    MultiAxleWorkspace ws;
    const MultiAxleState s =
        RunSteer(p, BicycleTire(), MultiAxleModel::kLinear, u, delta, 0.1, 5.0, 2e-3, &ws);
    const double expected_gain = (u / kL) / (1.0 + k_us * u * u / (kG * kL));
    EXPECT_NEAR(s.r / delta, expected_gain, kBicycleExactTol * expected_gain) << "u = " << u;
    EXPECT_NEAR(s.phi, 0.0, 1e-15);
    // Understeer gradient from the steady state: delta = L r/u + K a_y/g.
    const double a_y = u * s.r;
    const double k_measured = (delta - kL * s.r / u) * kG / a_y;
    EXPECT_NEAR(k_measured, k_us, kBicycleExactTol * k_us) << "u = " << u;
    // Steady: the rates have died out.
    EXPECT_NEAR(ws.start.rates.r_dot, 0.0, 1e-9);
  }
}

TEST(MultiAxleBicycle, NonlinearModelMatchesTheBicycleGainAtSmallSteer) {
  const MultiAxleParams p = Bicycle();
  const double cf = 2.0 * kCfWheel, cr = 2.0 * kCrWheel;
  const double k_us = kMass * kG / kL * (kB / cf - kA / cr);
  const double u = 20.0, delta = 0.01;
  MultiAxleWorkspace ws;
  const MultiAxleState s =
      RunSteer(p, BicycleTire(), MultiAxleModel::kNonlinear, u, delta, 0.1, 5.0, 2e-3, &ws);
  const double expected_gain = (u / kL) / (1.0 + k_us * u * u / (kG * kL));
  EXPECT_NEAR(s.r / delta, expected_gain, kBicycleTol * expected_gain);
}

// ---------------------------------------------------------------- (2) nonlinear vs linear

// Largest |nonlinear - linear| of v, r and phi over a steer step, relative to the linear
// response's largest value, crane at 5 m/s (18 km/h: axles 3-4 at 60 %, 5-6 fully steered).
struct ModelGap {
  double v = 0.0, r = 0.0, phi = 0.0;
};

ModelGap StepGap(const MultiAxleParams& p, double delta) {
  const double dt = 5e-3, duration = 3.0;
  MultiAxleWorkspace ws_lin, ws_nl;
  MultiAxleState s_lin, s_nl;
  MultiAxleOptions o_lin, o_nl;
  o_lin.model = MultiAxleModel::kLinear;
  o_nl.model = MultiAxleModel::kNonlinear;
  const TireForceFn tire = CraneTire();
  ModelGap max, gap;
  for (int k = 0; k < static_cast<int>(duration / dt); ++k) {
    MultiAxleInputs in;
    in.speed = 5.0;
    in.steer = delta;
    Advance(p, in, tire, dt, o_lin, &s_lin, &ws_lin);
    Advance(p, in, tire, dt, o_nl, &s_nl, &ws_nl);
    max.v = std::max(max.v, std::abs(s_lin.v));
    max.r = std::max(max.r, std::abs(s_lin.r));
    max.phi = std::max(max.phi, std::abs(s_lin.phi));
    gap.v = std::max(gap.v, std::abs(s_nl.v - s_lin.v));
    gap.r = std::max(gap.r, std::abs(s_nl.r - s_lin.r));
    gap.phi = std::max(gap.phi, std::abs(s_nl.phi - s_lin.phi));
  }
  return {gap.v / max.v, gap.r / max.r, gap.phi / max.phi};
}

TEST(MultiAxleModels, NonlinearReducesToLinearForASmallSteerStep) {
  // The crane as it is (table 2 toe): within 1e-3 for a 1 mrad step. The static toe (0.1-0.3
  // deg) is not small next to delta, so the toe x delta products the linear model drops (the
  // toe-in forces rotated by the steer form a yaw couple) keep the gap near 5e-4 there. The
  // bounds below were set with the table-2 slopes read in vehicle axes (before issue 11); the
  // mirrored reading (the default since) is checked after them for the first-order property.
  MultiAxleParams crane = CraneSixAxleEstimate();
  crane.toe_convention = ToeForceConvention::kVehicleAxes;
  const ModelGap full = StepGap(crane, 1e-3);
  EXPECT_LT(full.v, kModelTol);
  EXPECT_LT(full.r, kModelTol);
  EXPECT_LT(full.phi, kModelTol);
  // Without the static toe offsets every nonlinear term is of second order: the relative gap
  // is far below 1e-3 and shrinks in proportion to the step.
  MultiAxleParams no_offsets = crane;
  for (AxleSpec& a : no_offsets.axles) a.toe_offset_left = a.toe_offset_right = 0.0;
  const ModelGap small = StepGap(no_offsets, 1e-3), smaller = StepGap(no_offsets, 1e-4);
  EXPECT_LT(small.v, 0.1 * kModelTol);
  EXPECT_LT(small.r, 0.1 * kModelTol);
  EXPECT_LT(small.phi, 0.1 * kModelTol);
  EXPECT_NEAR(small.r / smaller.r, 10.0, 1.0);  // the gap is first order in delta
  EXPECT_NEAR(small.v / smaller.v, 10.0, 1.0);
  // Mirrored: the same second-order nonlinearity, so the same first-order shrinking.
  for (AxleSpec& a : no_offsets.axles) a.toe_offset_left = a.toe_offset_right = 0.0;
  no_offsets.toe_convention = ToeForceConvention::kMirrored;
  const ModelGap m_small = StepGap(no_offsets, 1e-3), m_smaller = StepGap(no_offsets, 1e-4);
  EXPECT_NEAR(m_small.r / m_smaller.r, 10.0, 1.0);
  EXPECT_NEAR(m_small.v / m_smaller.v, 10.0, 1.0);
  EXPECT_NEAR(m_small.phi / m_smaller.phi, 10.0, 1.0);
}

// ---------------------------------------------------------------- slip angles and signs

TEST(MultiAxleKinematics, SlipAnglesFollowEq17AndTheForceOpposesTheSlip) {
  MultiAxleParams p = Bicycle();
  p.axles[0].roll_steer = 0.1;
  const MultiAxleState s{0.3, 0.1, 0.01, 0.0};
  MultiAxleInputs in;
  in.speed = 10.0;
  in.steer = 0.05;
  for (MultiAxleModel model : {MultiAxleModel::kNonlinear, MultiAxleModel::kLinear}) {
    MultiAxleOptions o;
    o.model = model;
    MultiAxleOutput out;
    MultiAxleDerivatives(p, s, in, BicycleTire(), o, &out);
    for (std::size_t i = 0; i < 2; ++i) {
      const AxleSpec& a = p.axles[i];
      const double vy = s.v + a.x * s.r;
      const double delta = i == 0 ? in.steer : 0.0;
      double left = vy / in.speed, right = vy / in.speed;
      if (model == MultiAxleModel::kNonlinear) {
        left = std::atan(vy / (in.speed - a.half_track * s.r));
        right = std::atan(vy / (in.speed + a.half_track * s.r));
      }
      EXPECT_DOUBLE_EQ(out.wheels.alpha_left[i], left - delta + a.roll_steer * s.phi);
      EXPECT_DOUBLE_EQ(out.wheels.alpha_right[i], right - delta + a.roll_steer * s.phi);
    }
    // The rear wheels slide to the left (v > 0, alpha > 0): their force points right.
    EXPECT_GT(out.wheels.alpha_left[1], 0.0);
    EXPECT_LT(out.vehicle.fy_left[1], 0.0);
    EXPECT_LT(out.vehicle.fy_right[1], 0.0);
  }
}

TEST(MultiAxleKinematics, ToeLoopSolvesTheStaticComplianceExactly) {
  // Straight running (v = r = 0), linear model, toe slopes read in vehicle axes: alpha_L =
  // toe_L = t F + g, F = -C alpha, so F_L = -C g/(1 + C t); right: alpha_R = -toe_R, F_R =
  // C g/(1 - C t). C t = 3 makes the left loop a strong negative feedback (plain iteration
  // would diverge) and C t = -3 the right.
  MultiAxleParams p = Bicycle();
  p.toe_convention = ToeForceConvention::kVehicleAxes;
  const double g = 0.2 * kDeg, t = 3.0 / kCfWheel;
  p.axles[0].toe_offset_left = g;
  p.axles[0].toe_slope_left = t;
  p.axles[0].toe_offset_right = g;
  p.axles[0].toe_slope_right = -t;
  MultiAxleOptions o;
  o.model = MultiAxleModel::kLinear;
  o.force_tolerance = 1e-9;
  MultiAxleInputs in;
  in.speed = 10.0;
  MultiAxleOutput out;
  MultiAxleDerivatives(p, MultiAxleState{}, in, BicycleTire(), o, &out);
  EXPECT_NEAR(out.tire.fy_left[0], -kCfWheel * g / 4.0, 1e-8);
  EXPECT_NEAR(out.tire.fy_right[0], kCfWheel * g / 4.0, 1e-8);
  EXPECT_LE(out.iterations, 4);
  // Mirrored (the outward force on each wheel): toe_R = t_R (-F_R) + g, so F_R = C (t_R (-F_R)
  // + g) and F_R = C g/(1 + C t_R): with t_R = t the right wheel is the left one mirrored.
  p.toe_convention = ToeForceConvention::kMirrored;
  p.axles[0].toe_slope_right = t;
  MultiAxleDerivatives(p, MultiAxleState{}, in, BicycleTire(), o, &out);
  EXPECT_NEAR(out.tire.fy_left[0], -kCfWheel * g / 4.0, 1e-8);
  EXPECT_NEAR(out.tire.fy_right[0], kCfWheel * g / 4.0, 1e-8);
  EXPECT_NEAR(out.toe_left[0], out.toe_right[0], 1e-15);
  // Positive feedback above 1 (C t = -2 on the left) is a static divergence: reported.
  p.axles[0].toe_slope_left = -2.0 / kCfWheel;
  EXPECT_THAT([&] { MultiAxleDerivatives(p, MultiAxleState{}, in, BicycleTire(), o, &out); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("toe / load-transfer loop did not converge")));
}

// ---------------------------------------------------------------- (3) steering modes

double Geometric(const MultiAxleParams& p, std::size_t i, double delta_1) {
  const double ratio = (p.axles[i].x - p.steering_centre) / (p.axles[0].x - p.steering_centre);
  return std::atan(ratio * std::tan(delta_1));
}

TEST(MultiAxleSteering, ModesMatchEqs32To36AtChosenSpeeds) {
  const MultiAxleParams p = CraneSixAxleEstimate();
  const double d1 = 0.3;
  struct Case {
    double kmh, fade34, fade56;
  };
  // eqs. 33-34: 1 below 10 km/h, 1 - (u - 10)/20 to 30 km/h, then 0; eqs. 35-36 (corrected):
  // 1 below 40 km/h, 1 - (u - 40)/20 to 60 km/h, then 0.
  for (const Case& c :
       {Case{5.0, 1.0, 1.0}, Case{20.0, 0.5, 1.0}, Case{25.0, 0.25, 1.0}, Case{35.0, 0.0, 1.0},
        Case{50.0, 0.0, 0.5}, Case{55.0, 0.0, 0.25}, Case{70.0, 0.0, 0.0}}) {
    const std::vector<double> d = SteeringAngles(p, d1, c.kmh * kKmh);
    ASSERT_EQ(d.size(), 6u);
    EXPECT_DOUBLE_EQ(d[0], d1);
    EXPECT_NEAR(d[1], Geometric(p, 1, d1), 1e-15) << c.kmh;  // eq. 32
    for (std::size_t i : {2u, 3u}) EXPECT_NEAR(d[i], c.fade34 * Geometric(p, i, d1), 1e-15);
    for (std::size_t i : {4u, 5u}) EXPECT_NEAR(d[i], c.fade56 * Geometric(p, i, d1), 1e-15);
  }
  // Axles behind the steering centre steer against axle 1 (the dropped absolute value).
  const std::vector<double> slow = SteeringAngles(p, d1, 1.0);
  EXPECT_GT(slow[2], 0.0);  // axle 3 is ahead of x_s = -0.2 m
  EXPECT_LT(slow[3], 0.0);
  EXPECT_LT(slow[5], slow[4]);
  // Linear variant: the geometric ratio times delta_1.
  const std::vector<double> lin = SteeringAngles(p, d1, 1.0, MultiAxleModel::kLinear);
  EXPECT_DOUBLE_EQ(lin[5],
                   (p.axles[5].x - p.steering_centre) / (p.axles[0].x - p.steering_centre) * d1);
}

TEST(MultiAxleSteering, AnglesAreContinuousInSpeed) {
  const MultiAxleParams p = CraneSixAxleEstimate();
  const double eps = 1e-9;  // [m/s]
  for (double kmh : {10.0, 30.0, 40.0, 60.0}) {
    const std::vector<double> below = SteeringAngles(p, 0.3, kmh * kKmh - eps);
    const std::vector<double> above = SteeringAngles(p, 0.3, kmh * kKmh + eps);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_NEAR(below[i], above[i], 1e-8) << kmh << " km/h, axle " << i + 1;
    }
  }
}

// ---------------------------------------------------------------- (4) toe table

TEST(MultiAxleToe, CraneCarriesTable2Exactly) {
  const MultiAxleParams p = CraneSixAxleEstimate();
  // Table 2 as printed [deg/N, deg].
  const double printed[6][4] = {
      {1.458e-5, 0.208, 1.933e-5, 0.208},     {-1.541e-5, -0.259, -1.041e-5, -0.259},
      {-1.129e-5, -0.126, -0.963e-5, -0.126}, {1.652e-5, -0.226, 2.443e-5, -0.226},
      {0.871e-5, 0.209, 1.382e-5, 0.209},     {-1.045e-5, 0.302, 0.687e-5, 0.302}};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(kPaperToeTable[i].slope_left, printed[i][0]);
    EXPECT_EQ(kPaperToeTable[i].offset_left, printed[i][1]);
    EXPECT_EQ(kPaperToeTable[i].slope_right, printed[i][2]);
    EXPECT_EQ(kPaperToeTable[i].offset_right, printed[i][3]);
    const AxleSpec& a = p.axles[i];
    EXPECT_DOUBLE_EQ(a.toe_slope_left, printed[i][0] * kDeg);
    EXPECT_DOUBLE_EQ(a.toe_offset_left, printed[i][1] * kDeg);
    EXPECT_DOUBLE_EQ(a.toe_slope_right, printed[i][2] * kDeg);
    EXPECT_DOUBLE_EQ(a.toe_offset_right, printed[i][3] * kDeg);
  }
  // Hand values: axle 1 left at 20 kN: 0.2916 + 0.208 = 0.4996 deg; axle 4 right at -10 kN:
  // -0.2443 - 0.226 = -0.4703 deg; axle 6 left at 10 kN: -0.1045 + 0.302 = 0.1975 deg.
  EXPECT_NEAR(ToeLeft(p.axles[0], 2.0e4), 0.4996 * kDeg, 1e-15);
  EXPECT_NEAR(ToeRight(p.axles[3], -1.0e4, ToeForceConvention::kVehicleAxes), -0.4703 * kDeg,
              1e-15);
  // Mirrored: the right wheel reads its outward force -F_Y, so +10 kN (inward) gives the same.
  EXPECT_NEAR(ToeRight(p.axles[3], 1.0e4, ToeForceConvention::kMirrored), -0.4703 * kDeg, 1e-15);
  EXPECT_EQ(p.toe_convention, ToeForceConvention::kMirrored);  // the default (issue 11)
  EXPECT_NEAR(ToeLeft(p.axles[5], 1.0e4), 0.1975 * kDeg, 1e-15);
}

// ---------------------------------------------------------------- (5) hydro-pneumatic spring

TEST(MultiAxleSpring, StiffnessIsTheDerivativeOfTheForce) {
  // eq. 20 by hand at x = 100 mm: -50.1307 + 49.12 - 43 + 32.484 = -11.5267 kN.
  EXPECT_NEAR(HydroPneumaticForce(0.1), -11526.7, 1e-8);
  // eq. 21 at 100 mm: 0.4912 - 0.86 + 0.97452 = 0.60572 kN/mm.
  EXPECT_NEAR(HydroPneumaticStiffness(0.1), 0.60572e6, 1e-6);
  const double h = 1e-6;  // [m]
  for (double x : {0.0, 0.05, 0.1, 0.161, 0.2, 0.25}) {
    const double fd = (HydroPneumaticForce(x + h) - HydroPneumaticForce(x - h)) / (2.0 * h);
    EXPECT_NEAR(HydroPneumaticStiffness(x), fd, 1e-6 * HydroPneumaticStiffness(x)) << x;
  }
  const double x0 = HydroPneumaticDisplacement(53.0e3);
  EXPECT_NEAR(HydroPneumaticForce(x0), 53.0e3, 1e-6);
}

TEST(MultiAxleSpring, RollStiffnessAndDampingFollowEq13) {
  const std::vector<double> kl = {1e5, 2e5}, kr = {3e5, 4e5}, cl = {1e3, 2e3}, cr = {3e3, 4e3};
  const RollStiffnessDamping roll = RollStiffnessFromSprings(kl, kr, cl, cr, 1.2, 1.0);
  EXPECT_DOUBLE_EQ(roll.stiffness, 1.44 / 4.0 * 1e6);  // B_K^2/4 * 10e5
  EXPECT_DOUBLE_EQ(roll.damping, 1.0 / 4.0 * 1e4);
  EXPECT_THAT([&] { RollStiffnessFromSprings(kl, std::vector<double>{3e5}, cl, cr, 1.2, 1.0); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "RollStiffnessFromSprings: k_right must be sized to the axle count (2), got 1")));
}

TEST(MultiAxleSpring, StaticLoadsBalanceTheWeight) {
  // Two axles: the statically determinate split W b/L, W a/L.
  const std::vector<double> two = StaticAxleLoads(std::vector<double>{kA, -kB}, 1000.0);
  EXPECT_NEAR(two[0], 1000.0 * kB / kL, 1e-12);
  EXPECT_NEAR(two[1], 1000.0 * kA / kL, 1e-12);
  // Four axles with given springs: force and moment balance, loads linear in x per spring.
  const std::vector<double> x = {3.0, 1.0, -1.5, -3.0}, k = {1.0, 2.0, 1.0, 3.0};
  const std::vector<double> f = StaticAxleLoads(x, 1000.0, k);
  double sum = 0.0, moment = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    sum += f[i];
    moment += f[i] * x[i];
  }
  EXPECT_NEAR(sum, 1000.0, 1e-9);
  EXPECT_NEAR(moment, 0.0, 1e-9);
  EXPECT_NEAR((f[1] / k[1] - f[0] / k[0]) / (x[1] - x[0]),
              (f[3] / k[3] - f[2] / k[2]) / (x[3] - x[2]), 1e-12);  // one deflection plane
}

// ---------------------------------------------------------------- (6) vertical loads

TEST(MultiAxleLoads, SumToTheWeightAtEveryStepAndOuterWheelsCarryMore) {
  const MultiAxleParams p = CraneSixAxleEstimate();
  const double weight = p.mass * kG;
  MultiAxleWorkspace ws;
  double worst = 0.0;
  const MultiAxleState s =
      RunSteer(p, CraneTire(), MultiAxleModel::kNonlinear, 15.0 * kKmh, 0.15, 1.0, 5.0, 5e-3, &ws,
               [&](double) {
                 double sum = 0.0;
                 for (std::size_t i = 0; i < 6; ++i) {
                   sum += ws.start.wheels.fz_left[i] + ws.start.wheels.fz_right[i];
                 }
                 worst = std::max(worst, std::abs(sum - weight) / weight);
               });
  EXPECT_LT(worst, kWeightTol);
  // A left turn (delta_1 > 0): r > 0, the body rolls to phi > 0, and the right (outer) wheel
  // of every axle carries more than the left.
  EXPECT_GT(s.r, 0.0);
  EXPECT_GT(s.phi, 0.0);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_GT(ws.start.wheels.fz_right[i], ws.start.wheels.fz_left[i]) << "axle " << i + 1;
  }
}

TEST(MultiAxleLoads, AxleTransfersAddUpToTheOverturningMomentInASteadyTurn) {
  // Whole vehicle about its ground line: sum_i (F_zR - F_zL) B_w,i/2 = m h_cg a_y + m_b g h phi
  // (linear model, steady state), for unequal roll-centre heights too.
  MultiAxleParams p = CraneSixAxleEstimate();
  const std::vector<double> centres = {0.60, 0.70, 0.75, 0.80, 0.85, 0.90};
  for (std::size_t i = 0; i < 6; ++i) p.axles[i].roll_center_height = centres[i];
  MultiAxleWorkspace ws;
  const MultiAxleState s =
      RunSteer(p, CraneTire(), MultiAxleModel::kLinear, 45.0 * kKmh, 0.03, 0.5, 6.0, 5e-3, &ws);
  ASSERT_NEAR(ws.start.rates.r_dot, 0.0, 1e-9);
  double transfer = 0.0;
  for (std::size_t i = 0; i < 6; ++i) {
    transfer += (ws.start.wheels.fz_right[i] - ws.start.wheels.fz_left[i]) * p.axles[i].half_track;
  }
  const double expected = p.mass * CgHeight(p) * ws.start.lateral_accel +
                          p.sprung_mass * kG * p.sprung_cg_height * s.phi;
  ASSERT_GT(expected, 0.0);
  EXPECT_NEAR(transfer, expected, kBalanceTol * expected);
}

// ---------------------------------------------------------------- (7) errors

TEST(MultiAxleErrors, NonPositiveSpeedIsRejectedWithAClearMessage) {
  const MultiAxleParams p = CraneSixAxleEstimate();
  MultiAxleInputs in;
  in.speed = 0.0;
  MultiAxleOutput out;
  EXPECT_THAT(
      [&] { MultiAxleDerivatives(p, MultiAxleState{}, in, CraneTire(), {}, &out); },
      ::testing::ThrowsMessage<std::invalid_argument>(AllOf(
          HasSubstr("MultiAxleDerivatives: speed u must be > 0 m/s (the slip angles of eq. 17 "
                    "divide by it)"),
          HasSubstr("got 0"))));
  in.speed = -3.0;
  MultiAxleState s;
  MultiAxleWorkspace ws;
  EXPECT_THAT([&] { Advance(p, in, CraneTire(), 0.01, {}, &s, &ws); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("Advance: inputs.speed u must be > 0 m/s")));
  // A yaw rate so high that the inner wheel would roll backwards.
  in.speed = 1.0;
  EXPECT_THAT(
      [&] {
        MultiAxleDerivatives(p, MultiAxleState{0.0, 1.0, 0.0, 0.0}, in, CraneTire(), {}, &out);
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          HasSubstr("wheel forward speed u - B_w |r|/2 of axle 1 must be > 0 m/s")));
  EXPECT_THAT([&] { SteeringAngles(p, 0.1, -1.0); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("SteeringAngles: speed u must be >= 0 m/s, got -1")));
}

TEST(MultiAxleErrors, AxleCountMismatchesAreNamed) {
  // The toe table has six rows.
  MultiAxleParams four = CraneSixAxleEstimate();
  four.axles.resize(4);
  EXPECT_THAT([&] { ApplyPaperToeTable(&four); },
              ::testing::ThrowsMessage<std::invalid_argument>(AllOf(
                  HasSubstr("ApplyPaperToeTable: axle count must be 6"), HasSubstr("got 4"))));
  // A tire function that answers for five axles of six.
  const MultiAxleParams p = CraneSixAxleEstimate();
  const TireForceFn short_tire = [](const WheelInputs&, AxleForces* f) {
    f->fy_left.assign(5, 0.0);
    f->fy_right.assign(6, 0.0);
  };
  MultiAxleInputs in;
  in.speed = 5.0;
  MultiAxleOutput out;
  EXPECT_THAT([&] { MultiAxleDerivatives(p, MultiAxleState{}, in, short_tire, {}, &out); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "the tire force function's fy_left must be sized to the axle count (6), got 5")));
  EXPECT_THAT(
      [&] {
        StaticAxleLoads(std::vector<double>{1.0, -1.0}, 10.0, std::vector<double>{1.0});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          HasSubstr("StaticAxleLoads: stiffness must be sized to the axle count (2), got 1")));
}

TEST(MultiAxleErrors, InconsistentParametersAreNamed) {
  MultiAxleParams p = CraneSixAxleEstimate();
  p.mass += 100.0;
  EXPECT_THAT([&] { p.Validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "multi_axle.mass must be sprung_mass + sum of axles[].unsprung_mass = 72000 kg, "
                  "got 72100")));
  p = CraneSixAxleEstimate();
  p.axles[2].static_load += 1000.0;
  EXPECT_THAT([&] { p.Validate(); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                         HasSubstr("axles[].static_load must sum to the weight")));
  p = CraneSixAxleEstimate();
  p.axles[3].half_track = -1.0;
  EXPECT_THAT([&] { p.Validate(); }, ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr(
                                         "multi_axle.axles[3].half_track must be > 0, got -1")));
  p = CraneSixAxleEstimate();
  p.axles[1].steer_mode = SteerMode::kFront;
  EXPECT_THAT([&] { p.Validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("multi_axle.axles[1].steer_mode must be other than kFront")));
}

}  // namespace
}  // namespace tirewear::vehicle
