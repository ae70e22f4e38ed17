// The rear-axle wear study (Schuette and Sextro, "Tire Wear Reduction Based on an Extended
// Multibody Rear Axle Model", Vehicles 2021, 3(2), 233-256; docs/rear_axle.md) on the reference
// scenario: identities, symmetry, and the paper's own statements of its section 5 (the phase,
// toe-gradient, camber-gradient and road-class statements and figure 22) as tests whose
// direction or band is the paper's. A statement the model misses with defensible parameters
// sits in the RearAxlePaperKnownGap suite (ctest label known_gap, excluded) with its reason.
//
// The gradient values of the trend tests were chosen before any of them was run, within the
// range of the state-of-the-art axles of the paper's figure 17 (which is not in its text; the
// series kinematics of scenarios/rear_axle_series.toml gain +0.1 arcmin/mm of toe and -0.6
// arcmin/mm of camber): extra toe gradients -0.2, -0.1, 0, +0.1, +0.2 arcmin/mm (totals -0.1
// to +0.3 arcmin/mm) at the series camber gradient, and extra camber gradients +0.3, 0, -0.3,
// -0.6 arcmin/mm (totals -0.3 to -1.2 arcmin/mm) at the series toe gradient, which is positive
// (the paper's "in combination with a positive toe gradient"). All runs drive the full maneuver
// on the series road (class C, seed 1, 556 m) or on classes A-D of the same seed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tirewear/common/errors.h"
#include "tirewear/common/units.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/sim/runner.h"
#include "tirewear/sim/scenario.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::sim {
namespace {

using namespace ::tirewear::io;  // NOLINT: readers and result writers

// The series scenario with its converged multi-seed projection switched off: the statements
// below are about the maneuver's 10 s phases (and the single-phase projection of the inner
// shoulder test); the converged projection has its own tests (projection_converged_test.cc).
sim::Scenario Series() {
  sim::Scenario s = io::ReadScenarioFile(TIREWEAR_SOURCE_DIR "/scenarios/rear_axle_series.toml");
  s.projection.num_seeds = 0;
  s.projection.phase_length = 0.0;
  return s;
}

RunResult Simulate(const sim::Scenario& s, bool record = false) {
  RunOptions opt;
  opt.record_timeseries = record;
  return RunScenario(s, opt);
}

/// Friction work of the left tire per phase [J].
std::map<std::string, double> FrictionWork(const RunResult& r) {
  std::map<std::string, double> w;
  for (const auto& p : r.tires[0].phases) w[p.name] = p.friction_energy;
  return w;
}

/// Friction work of both tires per phase [J].
std::map<std::string, double> AxleFrictionWork(const RunResult& r) {
  std::map<std::string, double> w;
  for (const auto& t : r.tires) {
    for (const auto& p : t.phases) w[p.name] += p.friction_energy;
  }
  return w;
}

sim::Scenario Short(sim::Scenario s) {
  s.projection.target_distance = 0.0;  // the phases only
  return s;
}

constexpr double kToeGradients[] = {-0.2, -0.1, 0.0, 0.1, 0.2};  // extra [arcmin/mm]
constexpr double kCamberGradients[] = {0.3, 0.0, -0.3, -0.6};    // extra [arcmin/mm]

/// Both tires' friction work per phase at each extra toe (or camber) gradient [J].
std::vector<std::map<std::string, double>> GradientRuns(bool toe) {
  std::vector<std::map<std::string, double>> w;
  const auto run = [&](double g) {
    sim::Scenario s = Short(Series());
    auto& p = s.rig.axle.params;
    (toe ? p.toe_gradient : p.camber_gradient) += g * common::kArcminToRad * 1e3;  // per m
    w.push_back(AxleFrictionWork(Simulate(s)));
  };
  if (toe) {
    for (double g : kToeGradients) run(g);
  } else {
    for (double g : kCamberGradients) run(g);
  }
  return w;
}

/// (max - min) / max of a phase's friction work over the runs.
double RelativeRange(const std::vector<std::map<std::string, double>>& w, const char* phase) {
  double lo = 1e300, hi = 0.0;
  for (const auto& m : w) {
    lo = std::min(lo, m.at(phase));
    hi = std::max(hi, m.at(phase));
  }
  return (hi - lo) / hi;
}

std::size_t ArgMin(const std::vector<std::map<std::string, double>>& w, const char* phase) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (w[i].at(phase) < w[k].at(phase)) k = i;
  }
  return k;
}

std::size_t ArgMax(const std::vector<std::map<std::string, double>>& w, const char* phase) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (w[i].at(phase) > w[k].at(phase)) k = i;
  }
  return k;
}

/// Both tires' friction work per phase on ISO 8608 classes A-D (series seed).
std::vector<std::map<std::string, double>> RoadClassRuns() {
  std::vector<std::map<std::string, double>> w;
  for (int road_class = 0; road_class < 4; ++road_class) {
    sim::Scenario s = Short(Series());
    s.rig.road.road_class = road_class;
    w.push_back(AxleFrictionWork(Simulate(s)));
  }
  return w;
}

/// Projected wear of the inner half of the tread over the outer half, for tire i. The left
/// tire's inner side is y < 0 (towards the vehicle centre), the right tire's is y > 0.
double InnerOverOuter(const RunResult& r, int i) {
  const TireResult& t = r.tires[i];
  double inner = 0.0, outer = 0.0;
  for (int j = 0; j < t.num_strips; ++j) {
    const bool inner_side = i == 0 ? t.strip_y[j] < 0 : t.strip_y[j] > 0;
    (inner_side ? inner : outer) += t.projection.strip_mass[j];
  }
  return inner / outer;
}

// Schuette and Sextro 2021, section 5, figure 22: "Both plots show more wear at the side of the
// tire that is oriented to the center of the vehicle. This is probably caused by the initial
// positive toe and negative camber angles."
TEST(RearAxle, PositiveToeWithNegativeCamberWearsTheInnerShoulder) {
  const RunResult r = Simulate(Series());
  EXPECT_GT(InnerOverOuter(r, 0), 1.0);
  EXPECT_GT(InnerOverOuter(r, 1), 1.0);
  // And positive camber moves it outward.
  sim::Scenario s = Series();
  s.rig.axle.params.camber0 = +80.0 * common::kArcminToRad;
  const RunResult pos = Simulate(s);
  EXPECT_LT(InnerOverOuter(pos, 0), 1.0);
}

/// The left tire's friction work per phase at static camber 0', -80' (series), -160' [J].
std::vector<std::map<std::string, double>> CamberRuns() {
  std::vector<std::map<std::string, double>> w;
  for (double camber_arcmin : {0.0, -80.0, -160.0}) {
    sim::Scenario s = Short(Series());
    s.rig.axle.params.camber0 = camber_arcmin * common::kArcminToRad;
    w.push_back(FrictionWork(Simulate(s)));
  }
  return w;
}

// Schuette and Sextro 2021, section 5.1, figure 16: "A small absolute value of initial camber
// angle of the axle model leads to small friction work in all examined driving events."
TEST(RearAxle, SmallerCamberGivesLessFrictionWorkInAccelerationAndDeceleration) {
  auto w = CamberRuns();
  for (const char* phase : {"acceleration", "deceleration"}) {
    EXPECT_LT(w[0][phase], w[1][phase]) << phase;
    EXPECT_LT(w[1][phase], w[2][phase]) << phase;
  }
}

// The same statement at constant speed.
// KNOWN GAP: the left tire's constant-speed friction work falls slightly as the camber grows
// more negative, 339 / 337 / 334 J at 0' / -80' / -160' (-1.6 %); the paper finds a "big
// influence" of the initial camber, smallest at small |camber|. It rose before issue 11
// (with the whole car's inertia, drag and front-axle resistance on this axle the constant
// phase carried about twice the longitudinal force): in this brush model the sign of the
// camber's effect at constant speed depends on the longitudinal force level, and the effect
// is small either way. The drive mode does not matter (the force-demand mode gives 231 / 228
// / 217 J). No parameter was chosen to change it.
TEST(RearAxlePaperKnownGap, SmallerCamberGivesLessFrictionWorkAtConstantSpeed) {
  auto w = CamberRuns();
  EXPECT_LT(w[0]["constant"], w[1]["constant"]);
  EXPECT_LT(w[1]["constant"], w[2]["constant"]);
}

// Section 5 / figure 15: at constant speed the friction work is smallest near zero toe
// (setups 1-11: -20' to 40' in 6' steps).
TEST(RearAxle, ConstantSpeedFrictionWorkIsSmallestNearZeroToe) {
  double best_toe = 0.0, best = 1e300;
  for (double toe = -20.0; toe <= 40.0 + 1e-9; toe += 6.0) {
    sim::Scenario s = Series();
    s.projection.target_distance = 0.0;
    s.rig.axle.params.toe0 = toe * common::kArcminToRad;
    const double w = FrictionWork(Simulate(s))["constant"];
    if (w < best) {
      best = w;
      best_toe = toe;
    }
  }
  EXPECT_LE(std::abs(best_toe), 6.0);
}

// Schuette and Sextro 2021, section 5 (text to figure 20): "At acceleration, the work done is
// almost ten times higher than at constant velocity" (issue 11's band: 5-20x).
TEST(RearAxlePaper, AccelerationIsFiveToTwentyTimesConstantSpeed) {
  auto w = AxleFrictionWork(Simulate(Short(Series())));
  const double ratio = w["acceleration"] / w["constant"];
  EXPECT_GE(ratio, 5.0);
  EXPECT_LE(ratio, 20.0);
}

// Schuette and Sextro 2021, section 5, figure 19b: at constant velocity, "with a higher
// positive toe gradient, the friction work decreases" (issue 11: the most negative gradient
// highest, the most positive lowest).
// KNOWN GAP: the model gives the opposite, 557 -> 804 J (both tires) from -0.2 to +0.2
// arcmin/mm extra. The toe is toe0 + g (s - s_st) with toe0 the static alignment (kept for every
// setup, as the paper does), and on the class C road the suspension runs on average 7.7 mm into
// bump at 100 km/h (sd 9 mm; the damper's rebound force, twice its bump force, packs it down:
// with a symmetric damper the mean is 0.3 mm), so a more positive gradient adds toe-in to the
// static 10' toe-in, and g^2 var(s) grows too. The mechanism that lowers it in the paper is
// not identified and not in this model; no parameter was chosen to change it.
TEST(RearAxlePaperKnownGap, ConstantSpeedFrictionWorkFallsWithAMorePositiveToeGradient) {
  const auto w = GradientRuns(true);
  EXPECT_EQ(ArgMax(w, "constant"), 0u);
  EXPECT_EQ(ArgMin(w, "constant"), w.size() - 1);
}

// Schuette and Sextro 2021, section 5, figure 19a/c: "for acceleration and deceleration, a
// negative toe gradient seems to be better regarding friction work".
TEST(RearAxlePaper, NegativeToeGradientIsBetterInAccelerationAndDeceleration) {
  const auto w = GradientRuns(true);
  for (const char* phase : {"acceleration", "deceleration"}) {
    EXPECT_LT(w.front().at(phase), w.back().at(phase)) << phase;
  }
}

// Schuette and Sextro 2021, section 5, figure 19: "The influence of the suspension setup is
// higher at a constant velocity than at the other maneuvers."
TEST(RearAxlePaper, ToeGradientMattersMostAtConstantSpeed) {
  const auto w = GradientRuns(true);
  EXPECT_GT(RelativeRange(w, "constant"), RelativeRange(w, "acceleration"));
  EXPECT_GT(RelativeRange(w, "constant"), RelativeRange(w, "deceleration"));
}

// Schuette and Sextro 2021, section 5, figure 21: "the camber gradient produces the biggest
// change in friction work at a constant velocity of 100 km/h".
// KNOWN GAP: over +0.3 to -0.6 arcmin/mm extra the constant-speed friction work changes by
// 0.1 %, acceleration and deceleration by 0.5-0.6 %. At 100 km/h on class C the travel is
// 7.7 mm on average (sd 9 mm), so the gradient moves the camber by a few arcmin against the
// static -80', and in this model so small a camber change barely moves the constant-speed
// friction work (a static camber of -77.7' instead of -80' changes it by under 0.1 %). The
// paper's larger constant-speed effect is not reproduced; no parameter was chosen to change it.
TEST(RearAxlePaperKnownGap, CamberGradientMattersMostAtConstantSpeed) {
  const auto w = GradientRuns(false);
  EXPECT_GT(RelativeRange(w, "constant"), RelativeRange(w, "acceleration"));
  EXPECT_GT(RelativeRange(w, "constant"), RelativeRange(w, "deceleration"));
}

// Schuette and Sextro 2021, section 5, figure 21: "a more negative camber angle gradient in
// combination with a positive toe angle gradient causes a reduction of friction work" (issue
// 11: at constant speed the most negative camber gradient lowest, the most positive highest).
TEST(RearAxlePaper, MoreNegativeCamberGradientWithPositiveToeGradientLowersFrictionWork) {
  const auto w = GradientRuns(false);
  EXPECT_EQ(ArgMin(w, "constant"), w.size() - 1);
  EXPECT_EQ(ArgMax(w, "constant"), 0u);
}

// Schuette and Sextro 2021, section 5 (text to figure 20): "The influence of the road models
// with different spectral unevenness is most pronounced at the constant velocity simulation at
// 100 km/h. The influence at acceleration and deceleration is low" (issue 11: the relative
// change across classes A-D larger at constant speed than in acceleration and deceleration).
TEST(RearAxlePaper, RoadClassMattersMostAtConstantSpeed) {
  const auto w = RoadClassRuns();
  auto change = [&](const char* phase) {
    return std::abs(w[3].at(phase) - w[0].at(phase)) / w[0].at(phase);
  };
  EXPECT_GT(change("constant"), change("acceleration"));
  EXPECT_GT(change("constant"), change("deceleration"));
}

// Schuette and Sextro 2021, section 5 (text to figure 20): "The lowest friction work is done
// at steady state straight-line driving at 100 km/h, and the most at deceleration phase."
TEST(RearAxlePaper, ConstantSpeedDoesTheLeastFrictionWork) {
  auto w = AxleFrictionWork(Simulate(Short(Series())));
  EXPECT_LT(w["constant"], w["acceleration"]);
  EXPECT_LT(w["constant"], w["deceleration"]);
}

// The same sentence's second half: the most friction work in the deceleration phase.
// KNOWN GAP: deceleration gives 0.89 of acceleration (both tires). The speed profile is the
// paper's, symmetric (10 s up to 100 km/h, 10 s down to rest), and the model has no pitch (nor
// has the paper's single-axle model: its rigid part excludes pitch, section 5), so the tires
// carry m a + drag while accelerating and m a - drag while decelerating: with the drag share of
// the series scenario (0.32 m^2) acceleration does more. Without drag (the paper lists no
// aerodynamic element among its model's parts, section 5) deceleration is 1.01 of
// acceleration; the issue asks for the axle's share of the drag, so the series keeps it.
TEST(RearAxlePaperKnownGap, DecelerationDoesTheMostFrictionWork) {
  auto w = AxleFrictionWork(Simulate(Short(Series())));
  EXPECT_GT(w["deceleration"], w["acceleration"]);
}

// A symmetric axle on a flat road: the right tire is the mirror image of the left.
TEST(RearAxle, SymmetricAxleOnFlatRoadGivesMirrorIdenticalWheels) {
  sim::Scenario s = Series();
  s.rig.road.type = sim::RoadType::kFlat;
  const RunResult r = Simulate(s);
  const TireResult& l = r.tires[0];
  const TireResult& rt = r.tires[1];
  for (std::size_t k = 0; k < l.phases.size(); ++k) {
    EXPECT_NEAR(l.phases[k].friction_energy, rt.phases[k].friction_energy,
                1e-9 * l.phases[k].friction_energy + 1e-12);
    EXPECT_NEAR(l.phases[k].mass_loss, rt.phases[k].mass_loss, 1e-9 * l.phases[k].mass_loss);
  }
  const int ny = l.num_strips;
  for (int j = 0; j < ny; ++j) {
    EXPECT_NEAR(l.projection.strip_mass[j], rt.projection.strip_mass[ny - 1 - j],
                1e-9 * l.projection.strip_mass[j] + 1e-15);
  }
}

// W_f of a phase is the time integral of the elements' friction power (recorded every step).
TEST(RearAxle, FrictionWorkIsTheIntegralOfFrictionPower) {
  sim::Scenario s = Series();
  s.output.timeseries_rate = 1.0 / s.simulation.time_step;  // one row per step
  const RunResult r = Simulate(s, true);
  const auto& cols = r.timeseries_columns;
  const auto c = static_cast<std::size_t>(
      std::find(cols.begin(), cols.end(), "left_friction_power_w") - cols.begin());
  ASSERT_LT(c, cols.size());
  std::map<std::string, double> integral;
  for (std::size_t row = 0; row < r.timeseries_phase.size(); ++row) {
    integral[r.timeseries_phase[row]] +=
        r.timeseries[row * cols.size() + c] * s.simulation.time_step;
  }
  for (const auto& p : r.tires[0].phases) {
    EXPECT_NEAR(integral[p.name], p.friction_energy, 1e-9 * p.friction_energy + 1e-9) << p.name;
  }
}

/// The sum of both tires' F_x [N] and the axle's speed [m/s] at the last recorded row of the
/// constant-speed phase, on a flat road.
std::pair<double, double> SteadyForceAndSpeed(sim::AxleDrive drive) {
  sim::Scenario s = Short(Series());
  s.rig.road.type = sim::RoadType::kFlat;
  s.rig.axle.drive = drive;
  const RunResult r = Simulate(s, true);
  const auto& cols = r.timeseries_columns;
  auto col = [&](const char* name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  std::size_t last = 0;
  for (std::size_t row = 0; row < r.timeseries_phase.size(); ++row) {
    if (r.timeseries_phase[row] == "constant") last = row;
  }
  const double* row = &r.timeseries[last * cols.size()];
  return {row[col("left_fx_n")] + row[col("right_fx_n")], row[col("speed_kmh")] / 3.6};
}

// Newton's second law for the axle's forward motion, m dV/dt = F_x,L + F_x,R - F_0 - rho/2
// C_d A V^2: at steady speed (after 10 s at 100 km/h on a flat road) the tires carry the drag
// and the resistance, in both drive modes; within the slip solver's force tolerance per tire
// (0.5 N, [simulation] slip_force_tolerance_n) for both.
TEST(RearAxle, AtSteadySpeedTheTiresCarryTheDragInBothDriveModes) {
  const sim::Scenario s = Series();
  const auto& a = s.rig.axle;
  for (const sim::AxleDrive drive : {sim::AxleDrive::kHalfShaft, sim::AxleDrive::kForceDemand}) {
    const auto [fx, v] = SteadyForceAndSpeed(drive);
    const double drag = a.resistance + 0.5 * a.air_density * a.drag_area * v * v;
    EXPECT_NEAR(fx, drag, 2.0 * s.simulation.slip_force_tolerance)
        << (drive == sim::AxleDrive::kHalfShaft ? "half_shaft" : "force_demand");
  }
}

TEST(RearAxle, RoadClassOutsideAToHIsRefused) {
  std::string text = io::WriteScenario(Series());
  text.replace(text.find("class = \"C\""), 11, "class = \"K\"");
  try {
    io::ParseScenario(text, "axle.toml", "");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("key 'road.class': expected one of \"A\""));
  }
}

TEST(RearAxle, NonMonotonicSpringTableIsRefused) {
  std::string text = io::WriteScenario(Series());
  const auto pos = text.find("spring_force_n = [");
  const auto end = text.find(']', pos);
  text.replace(pos, end - pos + 1, "spring_force_n = [1033.5, 3433.5, 3000.0, 6233.5]");
  try {
    io::ParseScenario(text, "axle.toml", "");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("spring_force_n must increase"));
  }
}

TEST(RearAxle, StaticTravelOnAStopIsRefused) {
  std::string text = io::WriteScenario(Series());
  const auto pos = text.find("static_travel_mm = ");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, text.find('\n', pos) - pos, "static_travel_mm = 70.0");
  try {
    io::ParseScenario(text, "axle.toml", "");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("axle.toml"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("static_travel_mm must lie between"));
  }
}

TEST(RearAxle, UnknownDriveIsRefused) {
  std::string text = io::WriteScenario(Series());
  const auto pos = text.find("drive = \"half_shaft\"");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 20, "drive = \"torque\"");
  try {
    io::ParseScenario(text, "axle.toml", "");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("key 'axle.drive': expected one of"));
  }
}

// The half-shaft drive integrates the axle's speed from its mass: a zero mass is refused with
// the file, the key's line and the key (it once reached the CLI without a line).
TEST(RearAxle, HalfShaftDriveWithoutAMassIsRefused) {
  std::string text = io::WriteScenario(Series());
  const auto pos = text.find("inertia_mass_kg = ");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, text.find('\n', pos) - pos, "inertia_mass_kg = 0.0");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
  try {
    io::ParseScenario(text, "axle.toml", "");
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("axle.toml:" + std::to_string(line) +
                                               ": key 'axle.inertia_mass_kg': expected a mass > 0 "
                                               "with drive = \"half_shaft\""));
  }
}

TEST(RearAxle, NonPositiveHalfShaftStiffnessIsRefused) {
  std::string text = io::WriteScenario(Series());
  const auto pos = text.find("half_shaft_stiffness_nm_per_rad = ");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, text.find('\n', pos) - pos, "half_shaft_stiffness_nm_per_rad = 0.0");
  try {
    io::ParseScenario(text, "axle.toml", "");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("key 'axle.half_shaft_stiffness_nm_per_rad'"));
  }
}

}  // namespace
}  // namespace tirewear::sim
