#include "tirewear/vehicle/rear_axle.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace tirewear::vehicle {
namespace {

using ::testing::HasSubstr;

constexpr double kG = 9.80665;  ///< standard gravity [m/s^2]
constexpr double kPi = std::numbers::pi;
constexpr double kFrequencyTol = 0.01;  ///< measured vs analytic natural frequency (relative)
constexpr double kEnergyTol = 0.005;    ///< undamped energy drift (relative)
const std::array<double, 2> kFlat{0.0, 0.0};

// Quarter-car defaults used throughout [SI].
constexpr double kSpringRate = 3.0e4;    ///< k_s [N/m]
constexpr double kTireRate = 2.5e5;      ///< k_t [N/m]
constexpr double kDamperRate = 1500.0;   ///< c [N s/m], linear damper table
constexpr double kDesignTravel = 0.01;   ///< static travel s0 the preload is chosen for [m]
constexpr double kFarStop = 10.0;        ///< stop travel no test reaches [m]
constexpr double kTableHalfRange = 0.2;  ///< the linear spring table spans [-0.2, 0.2] m

// Linear spring F(s) = F0 + k s as a two-node table (end slopes held, so linear everywhere),
// with F0 chosen so that the static travel is kDesignTravel; linear damper; stops far away.
RearAxleParams LinearAxle(double body_mass = 600.0, double roll_inertia = 250.0) {
  RearAxleParams p;
  p.body_mass = body_mass;
  p.roll_inertia = roll_inertia;
  p.unsprung_mass = 45.0;
  p.half_track = 0.78;
  const double f0 = 0.5 * body_mass * kG - kSpringRate * kDesignTravel;
  p.spring_travel = {-kTableHalfRange, kTableHalfRange};
  p.spring_force = {f0 - kSpringRate * kTableHalfRange, f0 + kSpringRate * kTableHalfRange};
  p.damper_velocity = {-1.0, 1.0};
  p.damper_force = {-kDamperRate, kDamperRate};
  p.bump_stop_travel = kFarStop;
  p.rebound_stop_travel = kFarStop;
  p.anti_roll_stiffness = 0.0;
  p.tire_stiffness = kTireRate;
  p.tire_damping = 100.0;
  return p;
}

RearAxleParams Undamped(RearAxleParams p) {
  p.damping = false;
  return p;
}

void RunOnFlatRoad(RearAxle& axle, double dt, double duration) {
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int n = 0; n < steps; ++n) axle.Advance(dt, kFlat, kFlat);
}

// Frequency [Hz] of signal(state) from its zero crossings (times interpolated linearly between
// steps), simulated on a flat road.
double MeasureFrequency(RearAxle& axle, double dt, double duration,
                        const std::function<double(const RearAxleState&)>& signal) {
  const int steps = static_cast<int>(std::lround(duration / dt));
  double prev = signal(axle.state());
  double first = 0.0, last = 0.0;
  int crossings = 0;
  for (int n = 1; n <= steps; ++n) {
    axle.Advance(dt, kFlat, kFlat);
    const double cur = signal(axle.state());
    if ((prev < 0.0) != (cur < 0.0)) {
      const double t = (n - 1 + prev / (prev - cur)) * dt;
      if (crossings == 0) first = t;
      last = t;
      ++crossings;
    }
    prev = cur;
  }
  EXPECT_GE(crossings, 6) << "too few half periods to measure a frequency";
  if (crossings < 2) return 0.0;
  return 0.5 * (crossings - 1) / (last - first);
}

// Two-mass chain: body mass m_body on spring k to a wheel mass m_wheel on tire k_t to ground,
// K = [[k, -k], [-k, k + k_t]], M = diag(m_body, m_wheel).
struct TwoMassMode {
  double omega;        ///< natural angular frequency [rad/s]
  double wheel_ratio;  ///< eigenvector x_wheel / x_body [-]
};

std::array<TwoMassMode, 2> TwoMassModes(double m_body, double m_wheel, double k, double kt) {
  // det(K - w^2 M) = 0:  M m w^4 - (k m + (k + k_t) M) w^2 + k k_t = 0.
  const double a = m_body * m_wheel;
  const double b = -(k * m_wheel + (k + kt) * m_body);
  const double c = k * kt;
  const double disc = std::sqrt(b * b - 4.0 * a * c);
  std::array<TwoMassMode, 2> modes{};
  const double w2[2] = {(-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a)};
  for (int i = 0; i < 2; ++i) {
    modes[i].omega = std::sqrt(w2[i]);
    modes[i].wheel_ratio = (k - w2[i] * m_body) / k;  // first row of (K - w^2 M) x = 0
  }
  return modes;
}

double Hz(double omega) { return omega / (2.0 * kPi); }

void ExpectInvalid(const std::function<void()>& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "expected std::invalid_argument containing \"" << message << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

// --- Static equilibrium -------------------------------------------------------------------

TEST(RearAxleStatic, SagOfALinearSpringCarriesHalfTheBodyWeight) {
  const RearAxleParams p = LinearAxle();
  const RearAxle axle(p);
  const double f0 = p.spring_force[0] + kSpringRate * kTableHalfRange;  // F(0)
  // F0 + k s0 = m_b g / 2.
  EXPECT_NEAR(axle.static_travel(), (0.5 * p.body_mass * kG - f0) / kSpringRate, 1e-10);
  // The tire carries the body share and the wheel.
  EXPECT_NEAR(axle.static_wheel_load(), (0.5 * p.body_mass + p.unsprung_mass) * kG, 1e-9);
  const RearAxleOutput o = axle.Evaluate(kFlat, kFlat);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(o.travel[i], axle.static_travel(), 1e-15);
    EXPECT_NEAR(o.suspension_force[i], 0.5 * p.body_mass * kG, 1e-8);
    EXPECT_NEAR(o.vertical_load[i], axle.static_wheel_load(), 1e-9);
  }
}

TEST(RearAxleStatic, StateAtRestOnAFlatRoadDoesNotDrift) {
  RearAxle axle(LinearAxle());  // damping on: the damper sees zero rate at rest
  RunOnFlatRoad(axle, 1e-3, 10.0);
  const RearAxleState& s = axle.state();
  EXPECT_NEAR(s.body_heave, 0.0, 1e-12);
  EXPECT_NEAR(s.body_heave_rate, 0.0, 1e-12);
  EXPECT_NEAR(s.roll, 0.0, 1e-12);
  EXPECT_NEAR(s.roll_rate, 0.0, 1e-12);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.wheel_heave[i], 0.0, 1e-12);
    EXPECT_NEAR(s.wheel_heave_rate[i], 0.0, 1e-12);
  }
  EXPECT_NEAR(axle.Energy(kFlat), 0.0, 1e-12);
}

TEST(RearAxleStatic, ProgressiveSpringTableIsInterpolatedAndItsEndSlopeHeld) {
  RearAxleParams p = LinearAxle();
  p.spring_travel = {-0.05, 0.0, 0.05};
  p.spring_force = {1000.0, 2000.0, 4000.0};  // 20 kN/m, then 40 kN/m
  // Half weight 3000 N: inside the second segment, s0 = 0.05 * (3000 - 2000) / 2000.
  p.body_mass = 6000.0 / kG;
  EXPECT_NEAR(RearAxle(p).static_travel(), 0.025, 1e-10);
  // Half weight 5000 N: past the last node, on the held 40 kN/m slope: 0.05 + 1000 / 40000.
  p.body_mass = 10000.0 / kG;
  EXPECT_NEAR(RearAxle(p).static_travel(), 0.075, 1e-10);
  // Half weight 500 N: before the first node, on the held 20 kN/m slope: -0.05 - 500 / 20000.
  p.body_mass = 1000.0 / kG;
  EXPECT_NEAR(RearAxle(p).static_travel(), -0.075, 1e-10);
}

TEST(RearAxleStatic, BumpStopAddsItsStiffnessBeyondItsTravel) {
  RearAxleParams p = LinearAxle();
  p.spring_travel = {0.0, 0.1};
  p.spring_force = {2000.0, 3000.0};  // 10 kN/m: alone it would carry 3000 N at s = 0.1
  p.bump_stop_travel = 0.06;
  p.bump_stop_stiffness = 2e5;
  p.body_mass = 6000.0 / kG;
  // 2000 + 1e4 s + 2e5 (s - 0.06) = 3000  =>  s0 = 13000 / 2.1e5.
  EXPECT_NEAR(RearAxle(p).static_travel(), 13000.0 / 2.1e5, 1e-10);
  // The rebound stop pulls down below -s_reb: a light body settles where
  // 2000 + 1e4 s - 2e5 (-0.08 - s) = 500  =>  s0 = (500 - 2000 - 16000) / 2.1e5.
  p.rebound_stop_travel = 0.08;
  p.rebound_stop_stiffness = 2e5;
  p.body_mass = 1000.0 / kG;
  EXPECT_NEAR(RearAxle(p).static_travel(), -17500.0 / 2.1e5, 1e-10);
}

// --- Natural frequencies ------------------------------------------------------------------

TEST(RearAxleDynamics, WheelHopUnderAFixedBodyIsSqrtOfSpringPlusTireOverWheelMass) {
  RearAxle axle(Undamped(LinearAxle(1e7, 1e9)));  // body so heavy it stays put
  axle.mutable_state().wheel_heave[0] = 0.005;
  const double measured =
      MeasureFrequency(axle, 1e-4, 1.0, [](const RearAxleState& s) { return s.wheel_heave[0]; });
  const double expected = Hz(std::sqrt((kSpringRate + kTireRate) / axle.params().unsprung_mass));
  EXPECT_NEAR(measured, expected, kFrequencyTol * expected);
  // The other wheel is coupled only through the (immobile) body.
  EXPECT_NEAR(axle.state().wheel_heave[1], 0.0, 1e-6);
}

TEST(RearAxleDynamics, HeaveModesMatchTheTwoMassEigenfrequencies) {
  const RearAxleParams p = Undamped(LinearAxle());
  const auto modes = TwoMassModes(0.5 * p.body_mass, p.unsprung_mass, kSpringRate, kTireRate);
  // Body bounce (low mode): excite with body amplitude 0.02 m.
  {
    RearAxle axle(p);
    RearAxleState& s = axle.mutable_state();
    s.body_heave = 0.02;
    s.wheel_heave = {0.02 * modes[0].wheel_ratio, 0.02 * modes[0].wheel_ratio};
    const double measured =
        MeasureFrequency(axle, 1e-4, 4.0, [](const RearAxleState& st) { return st.body_heave; });
    EXPECT_NEAR(measured, Hz(modes[0].omega), kFrequencyTol * Hz(modes[0].omega));
    EXPECT_NEAR(axle.state().roll, 0.0, 1e-15);  // symmetric heave never rolls
  }
  // Wheel hop (high mode): wheel amplitude 0.005 m, the body moves against it.
  {
    RearAxle axle(p);
    RearAxleState& s = axle.mutable_state();
    s.body_heave = 0.005 / modes[1].wheel_ratio;
    s.wheel_heave = {0.005, 0.005};
    const double measured = MeasureFrequency(
        axle, 1e-4, 0.5, [](const RearAxleState& st) { return st.wheel_heave[0]; });
    EXPECT_NEAR(measured, Hz(modes[1].omega), kFrequencyTol * Hz(modes[1].omega));
  }
}

// --- Energy -------------------------------------------------------------------------------

RearAxleState DisplacedState() {
  RearAxleState s;
  s.body_heave = 0.02;
  s.roll = 0.01;
  s.wheel_heave = {0.003, -0.001};
  return s;
}

TEST(RearAxleEnergy, IsConservedWithoutDamping) {
  RearAxleParams p = Undamped(LinearAxle());
  p.anti_roll_stiffness = 1e4;  // linear too: its energy 0.5 k (s_L - s_R)^2 is counted
  RearAxle axle(p);
  axle.mutable_state() = DisplacedState();
  const double e0 = axle.Energy(kFlat);
  ASSERT_GT(e0, 1.0);
  const double dt = 1e-4;
  double worst = 0.0, min_load = axle.static_wheel_load();
  for (int n = 1; n <= 200000; ++n) {  // 20 s
    axle.Advance(dt, kFlat, kFlat);
    if (n % 10 != 0) continue;
    worst = std::max(worst, std::abs(axle.Energy(kFlat) - e0) / e0);
    const RearAxleOutput o = axle.Evaluate(kFlat, kFlat);
    min_load = std::min({min_load, o.vertical_load[0], o.vertical_load[1]});
  }
  EXPECT_LT(worst, kEnergyTol);
  EXPECT_GT(min_load, 0.0);  // the tire never lifted: the system stayed linear
}

TEST(RearAxleEnergy, DecaysWithDamping) {
  RearAxle axle(LinearAxle());
  axle.mutable_state() = DisplacedState();
  const double e0 = axle.Energy(kFlat);
  const double dt = 1e-4;
  // Mean energy over consecutive 0.5 s windows: the dampers only take energy out.
  std::vector<double> window_mean;
  double sum = 0.0;
  for (int n = 1; n <= 50000; ++n) {  // 5 s
    axle.Advance(dt, kFlat, kFlat);
    sum += axle.Energy(kFlat);
    if (n % 5000 == 0) {
      window_mean.push_back(sum / 5000.0);
      sum = 0.0;
    }
  }
  ASSERT_EQ(window_mean.size(), 10u);
  EXPECT_LT(window_mean.front(), e0);
  for (std::size_t i = 1; i < window_mean.size(); ++i) {
    EXPECT_LT(window_mean[i], window_mean[i - 1]) << "window " << i;
  }
  EXPECT_LT(axle.Energy(kFlat), 0.1 * e0);
}

// --- Roll ---------------------------------------------------------------------------------

TEST(RearAxleRoll, AntisymmetricWheelDisplacementRollsWithoutHeave) {
  for (const double k_arb : {0.0, 2e4}) {
    RearAxleParams p = LinearAxle();
    p.anti_roll_stiffness = k_arb;
    RearAxle axle(p);
    axle.mutable_state().wheel_heave = {0.01, -0.01};  // left up, right down
    // The compressed left spring pushes the left side (y > 0) up: positive roll.
    axle.Advance(1e-4, kFlat, kFlat);
    EXPECT_GT(axle.state().roll_rate, 0.0) << "k_arb = " << k_arb;
    double max_heave = 0.0, max_roll = 0.0, max_asym = 0.0;
    for (int n = 0; n < 20000; ++n) {  // 2 s
      axle.Advance(1e-4, kFlat, kFlat);
      const RearAxleState& s = axle.state();
      max_heave = std::max(max_heave, std::abs(s.body_heave));
      max_roll = std::max(max_roll, std::abs(s.roll));
      max_asym = std::max(max_asym, std::abs(s.wheel_heave[0] + s.wheel_heave[1]));
    }
    EXPECT_LT(max_heave, 1e-12) << "k_arb = " << k_arb;
    EXPECT_LT(max_asym, 1e-12) << "k_arb = " << k_arb;  // z_L = -z_R throughout
    EXPECT_GT(max_roll, 1e-3) << "k_arb = " << k_arb;   // roll is excited
  }
}

// Antisymmetric motion (z_L = -z_R = z_a, theta = t phi) is a two-mass chain with body mass
// I_x / (2 t^2) and spring k_s + 2 k_arb (the bar acts on s_L - s_R = 2 s_L).
double MeasuredRollFrequency(double k_arb, double expected_omega, double wheel_ratio) {
  RearAxleParams p = Undamped(LinearAxle());
  p.anti_roll_stiffness = k_arb;
  RearAxle axle(p);
  RearAxleState& s = axle.mutable_state();
  s.roll = 0.01;
  const double z_a = 0.01 * p.half_track * wheel_ratio;
  s.wheel_heave = {z_a, -z_a};
  const double period = 2.0 * kPi / expected_omega;
  return MeasureFrequency(axle, 1e-4, 4.0 * period,
                          [](const RearAxleState& st) { return st.roll; });
}

TEST(RearAxleRoll, AntiRollBarRaisesTheRollFrequency) {
  const RearAxleParams p = LinearAxle();
  const double m_roll = p.roll_inertia / (2.0 * p.half_track * p.half_track);
  const double k_arb = 2e4;
  const auto soft = TwoMassModes(m_roll, p.unsprung_mass, kSpringRate, kTireRate)[0];
  const auto stiff = TwoMassModes(m_roll, p.unsprung_mass, kSpringRate + 2.0 * k_arb, kTireRate)[0];
  const double f_soft = MeasuredRollFrequency(0.0, soft.omega, soft.wheel_ratio);
  const double f_stiff = MeasuredRollFrequency(k_arb, stiff.omega, stiff.wheel_ratio);
  EXPECT_NEAR(f_soft, Hz(soft.omega), kFrequencyTol * Hz(soft.omega));
  EXPECT_NEAR(f_stiff, Hz(stiff.omega), kFrequencyTol * Hz(stiff.omega));
  EXPECT_GT(f_stiff, 1.2 * f_soft);
}

// --- Elasto-kinematics --------------------------------------------------------------------

TEST(RearAxleKinematics, ToeAndCamberAreStaticPlusTablePlusCompliance) {
  RearAxleParams p = LinearAxle();
  p.toe0 = 0.001;
  p.camber0 = -0.02;
  p.kinematics_travel = {-0.05, 0.0, 0.05};
  p.toe_change = {-0.002, 0.0, 0.001};
  p.camber_change = {0.01, 0.0, -0.015};
  p.toe_per_fx = 1e-7;
  p.toe_per_fy = -2e-7;
  p.camber_per_fx = 3e-8;
  p.camber_per_fy = 4e-7;
  const RearAxle axle(p);
  struct Point {
    double s, toe_table, camber_table;
  };
  // Hand-interpolated table values: nodes, between nodes, and held beyond both ends.
  const Point points[] = {{-0.05, -0.002, 0.01},  {-0.025, -0.001, 0.005}, {0.0, 0.0, 0.0},
                          {0.02, 0.0004, -0.006}, {0.05, 0.001, -0.015},   {0.1, 0.001, -0.015},
                          {-0.3, -0.002, 0.01}};
  const double fx = 2000.0, fy = -1500.0;
  for (const Point& pt : points) {
    EXPECT_NEAR(axle.Toe(pt.s, fx, fy), 0.001 + pt.toe_table + 1e-7 * fx - 2e-7 * fy, 1e-15)
        << "s = " << pt.s;
    EXPECT_NEAR(axle.Camber(pt.s, fx, fy), -0.02 + pt.camber_table + 3e-8 * fx + 4e-7 * fy, 1e-15)
        << "s = " << pt.s;
  }
}

TEST(RearAxleKinematics, WithoutTablesOnlyStaticAndComplianceRemain) {
  RearAxleParams p = LinearAxle();
  p.toe0 = 0.002;
  p.camber0 = -0.01;
  p.toe_per_fy = 1e-6;
  p.camber_per_fx = -5e-7;
  const RearAxle axle(p);
  for (const double s : {-0.1, 0.0, 0.07}) {
    EXPECT_NEAR(axle.Toe(s, 100.0, 300.0), 0.002 + 3e-4, 1e-15);
    EXPECT_NEAR(axle.Camber(s, 100.0, 300.0), -0.01 - 5e-5, 1e-15);
  }
}

// --- Tire lift-off ------------------------------------------------------------------------

TEST(RearAxleTire, RoadDropDeeperThanTheStaticDeflectionLiftsTheWheel) {
  RearAxle axle(LinearAxle());
  const RearAxleParams& p = axle.params();
  const double deflection = axle.static_wheel_load() / p.tire_stiffness;
  const double drop = 3.0 * deflection;
  const std::array<double, 2> road{-drop, -drop};
  const RearAxleOutput o = axle.Evaluate(road, kFlat);
  EXPECT_EQ(o.vertical_load[0], 0.0);
  EXPECT_EQ(o.vertical_load[1], 0.0);
  // In the air the wheel falls with its own weight plus the static spring push:
  // m_u z'' = -F_z0 = -(m_b / 2 + m_u) g.
  const double dt = 1e-4;
  axle.Advance(dt, road, kFlat);
  EXPECT_NEAR(axle.state().wheel_heave_rate[0], -dt * axle.static_wheel_load() / p.unsprung_mass,
              1e-12);
  double min_load = 0.0;
  int airborne_steps = 0;
  for (int n = 0; n < 50000; ++n) {  // 5 s: falls, lands, settles
    axle.Advance(dt, road, kFlat);
    const RearAxleOutput on = axle.Evaluate(road, kFlat);
    min_load = std::min({min_load, on.vertical_load[0], on.vertical_load[1]});
    if (on.vertical_load[0] == 0.0) ++airborne_steps;
  }
  EXPECT_GE(min_load, 0.0);  // never negative
  EXPECT_GT(airborne_steps, 10);
  // The equilibrium is translation invariant: everything settles one drop lower, at the
  // static load again.
  EXPECT_NEAR(axle.state().body_heave, -drop, 1e-4);
  EXPECT_NEAR(axle.state().wheel_heave[0], -drop, 1e-4);
  EXPECT_NEAR(axle.Evaluate(road, kFlat).vertical_load[0], axle.static_wheel_load(),
              1e-3 * axle.static_wheel_load());
}

// --- Validation ---------------------------------------------------------------------------

TEST(RearAxleValidation, RejectsANonMonotonicSpringTable) {
  RearAxleParams p = LinearAxle();
  p.spring_travel = {-0.1, 0.0, 0.1};
  p.spring_force = {1000.0, 3000.0, 2500.0};
  ExpectInvalid([&] { RearAxle axle(p); }, "spring_force_n must increase");
}

TEST(RearAxleValidation, RejectsMismatchedTableSizes) {
  RearAxleParams p = LinearAxle();
  p.spring_force.push_back(9000.0);
  ExpectInvalid([&] { p.Validate(); }, "spring table needs at least two (travel, force) points");
  ExpectInvalid([&] { RearAxle axle(p); }, "spring");
  p = LinearAxle();
  p.damper_force.pop_back();
  ExpectInvalid([&] { p.Validate(); }, "damper table needs at least two");
  p = LinearAxle();
  p.kinematics_travel = {-0.05, 0.05};
  p.toe_change = {0.0, 0.001};
  p.camber_change = {0.0};
  ExpectInvalid([&] { p.Validate(); }, "must have equal length");
  ExpectInvalid([&] { RearAxle axle(p); }, "camber");
}

TEST(RearAxleValidation, RejectsNonPositiveMasses) {
  RearAxleParams p = LinearAxle();
  p.body_mass = 0.0;
  ExpectInvalid([&] { RearAxle axle(p); }, "body_mass_kg must be > 0");
  p = LinearAxle();
  p.unsprung_mass = -45.0;
  ExpectInvalid([&] { RearAxle axle(p); }, "unsprung_mass_kg must be > 0");
  p = LinearAxle();
  p.roll_inertia = 0.0;
  ExpectInvalid([&] { RearAxle axle(p); }, "roll_inertia_kg_m2 must be > 0");
}

TEST(RearAxleValidation, RejectsASpringTooWeakToCarryTheBody) {
  RearAxleParams p = LinearAxle();
  p.spring_travel = {-0.1, 0.1};
  p.spring_force = {0.0, 10.0};  // 50 N/m: far short of 2942 N even 3 m beyond the table
  p.bump_stop_stiffness = 0.0;
  ExpectInvalid([&] { RearAxle axle(p); }, "cannot carry the static body weight");
}

// --- Ride height: preload compensation (Schuette and Sextro, "Tire Wear Reduction Based on an
// Extended Multibody Rear Axle Model", Vehicles 2021, section 5: the preload of the spring is
// adjusted "so that the relative position of wheel center and body is equal for all
// simulations") ---------------------------------------------------------------------------

TEST(RearAxleRideHeight, PreloadIsShiftedSoThatTheBodyWeightSitsAtTheStaticTravel) {
  for (const double s_st : {-0.03, 0.0, 0.02}) {
    RearAxleParams p = LinearAxle();
    p.static_travel = s_st;
    RearAxle axle(p);
    EXPECT_DOUBLE_EQ(axle.static_travel(), s_st);
    // Statics: at s_st the spring carries m_b g / 2; the table gave k (s_st - kDesignTravel)
    // more, so the shift is k (kDesignTravel - s_st) (linear table, stops far away).
    EXPECT_NEAR(axle.preload_shift(), kSpringRate * (kDesignTravel - s_st), 1e-9);
    const RearAxleOutput o = axle.Evaluate(kFlat, kFlat);
    EXPECT_NEAR(o.suspension_force[0], 0.5 * p.body_mass * kG, 1e-9);
    EXPECT_NEAR(o.travel[1], s_st, 1e-15);
    // And it is an equilibrium: nothing moves on a flat road.
    RunOnFlatRoad(axle, 1e-3, 2.0);
    EXPECT_NEAR(axle.state().body_heave, 0.0, 1e-12);
    EXPECT_NEAR(axle.state().wheel_heave[0], 0.0, 1e-12);
  }
}

TEST(RearAxleRideHeight, CompensationKeepsTheRideHeightForAnyBodyMass) {
  // The same spring under a heavier body: the preload grows by the added weight per wheel.
  RearAxleParams light = LinearAxle(600.0);
  RearAxleParams heavy = light;
  heavy.body_mass = 700.0;
  light.static_travel = heavy.static_travel = 0.015;
  const RearAxle a(light), b(heavy);
  EXPECT_DOUBLE_EQ(a.static_travel(), b.static_travel());
  EXPECT_NEAR(b.preload_shift() - a.preload_shift(), 0.5 * 100.0 * kG, 1e-9);
}

TEST(RearAxleRideHeight, AlignmentHoldsAtTheStaticTravelForAnyGradient) {
  // The production car's initial toe and camber are kept for every setup (paper section 5):
  // toe0 and camber0 are the angles at the static position; the tables and gradients count
  // from there.
  for (const double g : {-0.01, 0.0, 0.02}) {
    RearAxleParams p = LinearAxle();
    p.static_travel = 0.02;
    p.toe0 = 0.003;
    p.camber0 = -0.02;
    p.kinematics_travel = {-0.05, 0.0, 0.05};
    p.toe_change = {-0.002, 0.0, 0.002};
    p.camber_change = {0.01, 0.0, -0.01};
    p.toe_gradient = g;
    p.camber_gradient = -g;
    const RearAxle axle(p);
    EXPECT_NEAR(axle.Toe(0.02, 0.0, 0.0), 0.003, 1e-15);
    EXPECT_NEAR(axle.Camber(0.02, 0.0, 0.0), -0.02, 1e-15);
    // 10 mm further into bump: the table's 0.0004 rad of toe and -0.002 of camber, plus g.
    EXPECT_NEAR(axle.Toe(0.03, 0.0, 0.0), 0.003 + 0.0004 + g * 0.01, 1e-15);
    EXPECT_NEAR(axle.Camber(0.03, 0.0, 0.0), -0.02 - 0.002 - g * 0.01, 1e-15);
  }
}

TEST(RearAxleValidation, RejectsAStaticTravelOnAStop) {
  RearAxleParams p = LinearAxle();
  p.bump_stop_travel = 0.06;
  p.static_travel = 0.07;
  ExpectInvalid([&] { RearAxle axle(p); }, "static_travel_mm must lie between");
}

}  // namespace
}  // namespace tirewear::vehicle
