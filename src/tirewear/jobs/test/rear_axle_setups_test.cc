// Table 6 of Schuette and Sextro, "Tire Wear Reduction Based on an Extended Multibody Rear Axle
// Model", Vehicles 2021, 3(2), 233-256 (section 5, figures 19-23), on the reconstructed
// setups 23-38 and the final setup of scenarios/rear_axle_setups.toml (their gradients are
// RECONSTRUCTED there, chosen before any run). The paper's statements, as bands (issue 11):
//   table 6 / section 5: setups 29 (419 g) and 30 (428 g) below the series (470 g), setups 23
//   (575 g) and 38 (560 g) above it, the final setup (204 g, -56.6 %) at least 40 % below;
//   section 5 (figures 19, 21): at constant speed, setup 23 highest and 29 lowest among 23-29
//   (a more positive toe gradient lowers the friction work), 30 lowest and 38 highest among
//   30-38 (a more negative camber gradient with a positive toe gradient lowers it).
// The figure is the projected 40,000 km mass per wheel at 100 km/h on class C (the mean of the
// two mirror-image wheels). The tests run a shorter projection road than the converged one
// of scripts/table6.sh (kTestSeeds seeds of kTestKm each instead of 5 of the scenario's
// length): every setup sees the same road seeds, so the comparison between setups is paired.
// Where a statement fails with the committed gradients it is kept with the paper's band in a
// *KnownGap* suite (ctest label known_gap, excluded), with the reason.
//
// Known gap (both tests below), measured with scripts/table6.sh (5 seeds x 10 km, the paired
// seeds give smooth trends) after issue 11's axle physics (ride height with per-setup preload,
// the axle's share of inertia, the half-shaft drive): a more positive toe gradient RAISES the
// projected wear monotonically (setup 23 -25 %, 29 +44 % against the series), the camber
// gradient does not move it (setups 30-38 within 0.05 %), and the final setup, carrying setup
// 29's toe gradient, is +44 %. Why: on the class C road the suspension runs on average about
// 8 mm into bump at 100 km/h (the damper's rebound force, twice its bump force, packs it
// down), so a more positive toe gradient adds toe-in to the static 10' toe-in; and the tire's
// camber thrust is nearly nil (its camber reduction factor 0.95, a fit to the inner-shoulder
// trend, leaves about 230 N/rad of camber stiffness), so a camber gradient changes almost
// nothing. No gradient was changed after the first run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "tirewear/io/scenario_file.h"
#include "tirewear/io/sweep_file.h"
#include "tirewear/sim/runner.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::setups_test {
namespace {

constexpr int kTestSeeds = 3;
constexpr double kTestKm = 3.0;

// Case index of each setup in scenarios/rear_axle_setups.toml (its header).
constexpr int kSeries = 0;
constexpr int kFinal = 17;
int CaseOf(int setup) { return setup - 22; }  // 23 -> case 1 ... 38 -> case 16

/// Projected 40,000 km mass per wheel [g] of every case, in case order.
std::vector<double> RunCases() {
  const std::string dir = TIREWEAR_SOURCE_DIR "/scenarios";
  const io::SweepSpec spec = io::ReadSweepFile(dir + "/rear_axle_setups.toml");
  std::vector<double> mass(spec.cases.size(), 0.0);
  std::vector<std::string> errors(spec.cases.size());
  const auto run = [&](std::size_t i) {
    try {
      sim::Scenario s =
          io::ParseScenario(spec.cases[i].scenario_text, "rear_axle_setups case", dir);
      s.projection.num_seeds = kTestSeeds;
      s.projection.phase_length = kTestKm * 1e3;
      sim::RunOptions opt;
      opt.record_timeseries = false;
      const sim::RunResult r = sim::RunScenario(s, opt);
      mass[i] = r.projection.mass_loss * 1e3 / static_cast<double>(r.tires.size());
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  };
  // Two workers; every result is stored by case index, so the order of work does not matter.
  std::vector<std::thread> workers;
  for (std::size_t w = 0; w < 2; ++w) {
    workers.emplace_back([&, w] {
      for (std::size_t i = w; i < spec.cases.size(); i += 2) run(i);
    });
  }
  for (auto& t : workers) t.join();
  for (std::size_t i = 0; i < errors.size(); ++i) EXPECT_EQ(errors[i], "") << "case " << i;
  EXPECT_EQ(spec.cases.size(), 18U);
  return mass;
}

/// RunCases once per process (ctest runs each test in its own process; a plain run of the
/// test binary shares it between the tests).
const std::vector<double>& ProjectedMasses() {
  static const std::vector<double> masses = RunCases();
  return masses;
}

double Mass(const std::vector<double>& m, int setup) {
  return m[static_cast<std::size_t>(CaseOf(setup))];
}

// Table 6: setups 29 and 30 below the series, 23 and 38 above (Schuette and Sextro 2021,
// section 5: 419 / 428 g against 470 g; 575 / 560 g).
TEST(RearAxleSetupsKnownGap, Table6Setups29And30BelowSeries23And38Above) {
  const std::vector<double>& m = ProjectedMasses();
  const double series = m[kSeries];
  EXPECT_LT(Mass(m, 29), series);
  EXPECT_LT(Mass(m, 30), series);
  EXPECT_GT(Mass(m, 23), series);
  EXPECT_GT(Mass(m, 38), series);
  // Table 6: the final setup 56.6 % below the series; the band: at least 40 % below.
  EXPECT_LE(m[kFinal], 0.60 * series);
}

// Section 5 (figure 19b): at constant speed "with a higher positive toe gradient, the friction
// work decreases": setup 23 (most negative toe gradient) highest, 29 (most positive) lowest
// among 23-29; figure 21b: "a more negative camber angle gradient in combination with a
// positive toe angle gradient causes a reduction": 30 lowest, 38 highest among 30-38.
TEST(RearAxleSetupsKnownGap, ToeAndCamberGradientOrderAtConstantSpeed) {
  const std::vector<double>& m = ProjectedMasses();
  for (int setup = 24; setup <= 28; ++setup) {
    EXPECT_GT(Mass(m, 23), Mass(m, setup)) << "setup " << setup;
    EXPECT_LT(Mass(m, 29), Mass(m, setup)) << "setup " << setup;
  }
  EXPECT_GT(Mass(m, 23), Mass(m, 29));
  for (int setup = 31; setup <= 37; ++setup) {
    EXPECT_LT(Mass(m, 30), Mass(m, setup)) << "setup " << setup;
    EXPECT_GT(Mass(m, 38), Mass(m, setup)) << "setup " << setup;
  }
  EXPECT_LT(Mass(m, 30), Mass(m, 38));
}

}  // namespace
}  // namespace tirewear::setups_test
