// The six-axle crane of the multi-axle steering study (Xu Nan, Guo Konghui et al., "Tire Wear
// Estimation Based on Nonlinear Lateral Dynamic of Multi-Axle Steering Vehicle", Int. J.
// Automotive Technology; docs/model_reference.md, multi-axle steering vehicle) on the reference
// scenario: the paper's statements as tests with the paper's direction or band (issue 11),
// both wear paths, and bad input. A statement the model does not meet with defensible
// parameters stays here with the paper's band in a suite named *KnownGap* (ctest label
// known_gap, outside the passing set), with the reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "tirewear/common/units.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/trace.h"
#include "tirewear/sim/runner.h"
#include "tirewear/tire/unitire.h"
#include "tirewear/vehicle/multi_axle.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::sim {
namespace {

using namespace ::tirewear::io;  // NOLINT: readers and result writers

using ::testing::HasSubstr;

sim::Scenario Crane() {
  return io::ReadScenarioFile(TIREWEAR_SOURCE_DIR "/scenarios/crane_6axle.toml");
}

RunResult Simulate(const sim::Scenario& s) {
  RunOptions opt;
  opt.record_timeseries = false;
  return RunScenario(s, opt);
}

/// Axle wear height (mean of its two wheels, eq. 43) over the traces [m], axle 1..n.
std::vector<double> AxleHeights(const RunResult& r) {
  std::vector<double> h;
  for (std::size_t k = 0; k + 1 < r.multi_axle.wheels.size(); k += 2) {
    h.push_back(0.5 * (r.multi_axle.wheels[k].height + r.multi_axle.wheels[k + 1].height));
  }
  return h;
}

double TotalMass(const RunResult& r, bool linear = false) {
  double m = 0.0;
  for (const auto& w : r.multi_axle.wheels) m += linear ? w.mass_linear : w.mass;
  return m;
}

/// The reference run (full traces, compare_linear), once per test process.
const RunResult& Base() {
  static const RunResult base = Simulate(Crane());
  return base;
}

TEST(CraneScenario, ScalesTheSampleTracesToTheTargetDistance) {
  const RunResult& base = Base();
  const MultiAxleResult& m = base.multi_axle;
  ASSERT_TRUE(m.enabled);
  EXPECT_EQ(m.wheels.size(), 12u);
  EXPECT_NEAR(m.target_distance, 5000e3, 1e-6);
  EXPECT_NEAR(m.distance, base.total.distance, 1e-9);
  EXPECT_NEAR(m.scale * m.distance, m.target_distance, 1e-6);
  // The phases' masses are the formula's, wheel by wheel.
  EXPECT_NEAR(base.total.mass_loss, TotalMass(base), 1e-12);
}

/// Per wheel wear heights [m], wheels axle1_left, axle1_right, ...
std::vector<double> WheelHeights(const RunResult& r) {
  std::vector<double> h;
  for (const auto& w : r.multi_axle.wheels) h.push_back(w.height);
  return h;
}

// Section 5, Fig. 13 and its statement (2): "the wear amount at the front and rear axle is more
// than that at the middle axle". Both end axles (1 and 6) above EVERY middle axle (2-5).
// KnownGap: axle 2 wears as much as axle 1 (10.1 against 9.5 mm over 5000 km). On the synthetic
// traces the straight-line scrub of the table-2 static toe dominates the lateral wear (the
// zero-toe run wears 0.9 kg against 179 kg), so the axle ranking follows the table's static toe
// |g| (axle 6: 0.302, 2: 0.259, 4: 0.226, 5: 0.209, 1: 0.208, 3: 0.126 deg) and axle 2's
// negative slopes (its toe-out grows with the force it causes) rather than the turning.
TEST(CraneScenarioKnownGap, BothEndAxlesWearMoreThanEveryMiddleAxle) {
  const std::vector<double> h = AxleHeights(Base());
  ASSERT_EQ(h.size(), 6u);
  for (std::size_t middle = 1; middle <= 4; ++middle) {
    EXPECT_GT(h[0], h[middle]) << "axle 1 vs axle " << middle + 1;
    EXPECT_GT(h[5], h[middle]) << "axle 6 vs axle " << middle + 1;
  }
}

// Section 5, statement (3): "the wear amount calculated by nonlinear model is about 15 % larger
// than the linear model" (issue 11 band 1.05-1.30). The linear model is the paper's (section
// 2.6): linearised eq. 19 on linear tires F_y = -C alpha, C the same tire's K_y at the static
// load. KnownGap: 1.008. The straight-line toe scrub that dominates the synthetic traces runs at
// the static loads, where the linear tire's C is UniTire's K_y exactly, so the two models differ
// only in the turns (load transfer against a load-insensitive C), a small share of the wear.
TEST(CraneScenarioKnownGap, NonlinearModelWearsAbout15PercentMoreThanTheLinearOne) {
  ASSERT_TRUE(Base().multi_axle.linear_compared);
  const double ratio = TotalMass(Base()) / TotalMass(Base(), true);
  EXPECT_GE(ratio, 1.05);
  EXPECT_LE(ratio, 1.30);
}

// The linear comparison is selectable as the run's own model (model = "linear"): it is the same
// model as the compare_linear tally beside the nonlinear run, so it gives the same wear on the
// same inputs (identity; the corners' tread wear follows the formula with UniTire).
TEST(CraneScenario, LinearModelRunIsTheLinearComparison) {
  sim::Scenario s = Crane();
  s.rig.multi_axle.model = vehicle::MultiAxleModel::kLinear;
  s.rig.multi_axle.compare_linear = false;
  const RunResult r = Simulate(s);
  EXPECT_NEAR(TotalMass(r) / TotalMass(Base(), true), 1.0, 1e-9);
  EXPECT_NE(TotalMass(r), TotalMass(Base()));  // not the nonlinear model with UniTire kept
}

// Section 5 (Fig. 15) and conclusion 4: "the tire wear amount may be 3-10 times larger than that
// caused by normal wear when the toe angle increases to 1-1.5 deg"; issue 11 band: 2-15 against
// zero initial toe on the same traces (the table-2 force slopes kept), and the trend: rising
// with the toe. The full traces (the same as the base run).
/// Lateral-wear mass of all tires over the traces [kg] at an initial toe [deg] on every wheel.
double ToeMass(double toe_deg) {
  sim::Scenario s = Crane();
  s.rig.multi_axle.compare_linear = false;
  s.rig.multi_axle.initial_toe = toe_deg * common::kDegToRad;
  return TotalMass(Simulate(s));
}

TEST(CraneToe, OneDegreeOfToeMultipliesTheLateralWearWithinThePapersBandAndMoreToeMore) {
  const double zero = ToeMass(0.0), one = ToeMass(1.0), one_half = ToeMass(1.5);
  EXPECT_GE(one / zero, 2.0);
  EXPECT_LE(one / zero, 15.0);
  EXPECT_GT(one_half / zero, one / zero);  // the trend: rising from 1 to 1.5 deg
}

// KnownGap: at 1.5 deg the factor is about 22. The straight-line scrub grows as
// (F_y alpha)^b ~ alpha^(2b) = alpha^3.5 under the paper's power law (b = 1.74), so from 1 to
// 1.5 deg it grows by 1.5^3.5 = 4.1 whatever the vehicle: a factor of 7.5 at 1 deg cannot stay
// below 15 at 1.5 deg. The paper's 3-10x over 1-1.5 deg implies a weaker growth than its own
// wear law gives for straight running.
TEST(CraneToeKnownGap, OneAndAHalfDegreesOfToeStayWithinThePapersBand) {
  const double factor = ToeMass(1.5) / ToeMass(0.0);
  EXPECT_GE(factor, 2.0);
  EXPECT_LE(factor, 15.0);
}

// ---- item 5: the sign convention of table 2 ---------------------------------------------

// A straight road with the driver's small symmetric corrections: speed 40 km/h, axle-1 steer
// 1 deg sin(2 pi t / 10 s), 12 whole periods (as much turning left as right), zero static toe.
sim::Scenario StraightRoad(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "straight.csv");
    f << "time_s,speed_kmh,steer_deg\n";
    for (int i = 0; i <= 1200; ++i) {
      const double t = 0.1 * i;
      f << t << ",40," << std::sin(2.0 * std::numbers::pi * t / 10.0) << "\n";
    }
  }
  sim::Scenario s = Crane();
  s.rig.multi_axle.compare_linear = false;
  s.rig.multi_axle.initial_toe = 0.0;
  s.phases.resize(1);
  s.phases[0].name = "straight";
  s.phases[0].duration = 0.0;
  s.phases[0].trace_file = (dir / "straight.csv").string();
  s.phases[0].trace = io::ReadTraceCsv(s.phases[0].trace_file);
  return s;
}

/// Largest |h_L/h_R - 1| over the axles.
double WorstLeftRight(const RunResult& r) {
  const std::vector<double> h = WheelHeights(r);
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < h.size(); k += 2) {
    worst = std::max(worst, std::abs(h[k] / h[k + 1] - 1.0));
  }
  return worst;
}

// Mirror symmetry (issue 11 item 5): a vehicle whose left and right wheels are each other's
// mirror image, on a road with as much turning left as right, wears left and right alike. With
// each axle's two table-2 slopes replaced by their mean the crane is such a vehicle when the
// slopes read each wheel's outward force (the default); read in vehicle axes, the same slopes
// are a negative feedback on one wheel and a positive one on the other, and the wear is not
// symmetric (the finding).
TEST(CraneToeConvention, MirroredSlopesKeepASymmetricVehicleSymmetric) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("tirewear_crane_mirror_" + std::to_string(::getpid()));
  sim::Scenario s = StraightRoad(dir);
  for (auto& a : s.rig.multi_axle.vehicle.axles) {
    a.toe_slope_left = a.toe_slope_right = 0.5 * (a.toe_slope_left + a.toe_slope_right);
  }
  ASSERT_EQ(s.rig.multi_axle.vehicle.toe_convention, vehicle::ToeForceConvention::kMirrored);
  EXPECT_LT(WorstLeftRight(Simulate(s)), 0.02);
  s.rig.multi_axle.vehicle.toe_convention = vehicle::ToeForceConvention::kVehicleAxes;
  EXPECT_GT(WorstLeftRight(Simulate(s)), 0.02);
  std::filesystem::remove_all(dir);
}

// Issue 11 item 5 with table 2 as printed: a straight road at zero static toe with the table-2
// dynamic toe mirrored wears left and right alike (2 %). KnownGap: table 2's own left and right
// slopes differ on every axle (axle 6: -1.045e-5 left, +0.687e-5 right deg/N, opposite signs),
// so no reading of the force makes the crane mirror-symmetric: worst axle L/R about 1.5.
TEST(CraneToeConventionKnownGap, StraightRoadWithTable2MirroredWearsLeftAndRightAlike) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("tirewear_crane_straight_" + std::to_string(::getpid()));
  const sim::Scenario s = StraightRoad(dir);
  EXPECT_LT(WorstLeftRight(Simulate(s)), 0.02);
  std::filesystem::remove_all(dir);
}

// Both wear paths: with the brush patch giving the forces, the element-wise wear is reported
// beside the formula's (one trace group, to keep the test short).
TEST(CraneBrush, ReportsFormulaAndElementWiseWear) {
  sim::Scenario s = Crane();
  s.corner.tire_model = sim::TireModelKind::kBrush;
  s.rig.multi_axle.compare_linear = false;
  s.phases.resize(1);
  s.phases[0].duration = 60.0;
  const RunResult r = Simulate(s);
  ASSERT_TRUE(r.multi_axle.brush);
  double formula = 0.0, elements = 0.0;
  for (const auto& w : r.multi_axle.wheels) {
    formula += w.mass;
    elements += w.element_mass;
  }
  EXPECT_GT(formula, 0.0);
  EXPECT_GT(elements, 0.0);
}

TEST(CraneInput, TraceShorterThanThePhaseIsRefused) {
  sim::Scenario s = Crane();
  s.phases[0].duration = 10000.0;
  try {
    Simulate(s);
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("crane_urban.csv"));
    EXPECT_THAT(e.what(), HasSubstr("the phase lasts 10000 s but its input ends at 600 s"));
  }
}

TEST(CraneInput, VehicleFileIsRequired) {
  std::string text = io::WriteScenario(Crane());
  const auto pos = text.find("file = ", text.find("[vehicle]"));
  ASSERT_NE(pos, std::string::npos);
  text.erase(pos, text.find('\n', pos) - pos + 1);
  try {
    io::ParseScenario(text, "crane.toml", TIREWEAR_SOURCE_DIR "/scenarios");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("crane.toml:"));
    EXPECT_THAT(e.what(), HasSubstr("key 'vehicle.file': missing required key"));
  }
}

TEST(CraneInput, StandingSpeedWhereTheModelDividesByItIsRefused) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("tirewear_crane_speed_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "stop.csv") << "time_s,speed_kmh,steer_deg\n0,0,0\n10,20,0\n";
  sim::Scenario s = Crane();
  s.phases.resize(1);
  s.phases[0].trace_file = (dir / "stop.csv").string();
  s.phases[0].trace = io::ReadTraceCsv(s.phases[0].trace_file);  // scenarios carry their data
  try {
    Simulate(s);
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("stop.csv"));
    EXPECT_THAT(e.what(), HasSubstr("speed u must be > 0"));
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tirewear::sim

namespace tirewear::sim {
namespace {

// The UniTire parameters come from the scenario file: a higher cornering stiffness (smaller
// s3) raises the lateral force at the same toe, and so the toe scrub.
TEST(CraneInput, UniTireParametersAreReadFromTheScenario) {
  std::string text = io::WriteScenario(Crane());
  const auto pos = text.find("\ns3 = ");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos + 1, text.find('\n', pos + 1) - pos - 1, "s3 = 0.15");
  const sim::Scenario s = io::ParseScenario(text, "crane.toml", TIREWEAR_SOURCE_DIR "/scenarios");
  EXPECT_DOUBLE_EQ(s.corner.unitire.s3, 0.15);
  EXPECT_GT(tire::UniTireCorneringStiffness(s.corner.unitire, 50e3),
            tire::UniTireCorneringStiffness(Crane().corner.unitire, 50e3));
}

}  // namespace
}  // namespace tirewear::sim
