// The converged 40,000 km projection of the rear axle (docs/projection.md): Schuette and
// Sextro, "Tire Wear Reduction Based on an Extended Multibody Rear Axle Model", Vehicles 2021,
// 3(2), 233-256, section 5 and table 6 project the constant 100 km/h phase on an ISO 8608
// class C road to 40,000 km. Issue 11 (item 4): 278 m of road extrapolated 144,000 times gave
// 206-929 g per tire over five road seeds; the projection must use enough road that the
// coefficient of variation (sd / mean) of the projected mass over 5 road seeds is under 5 %,
// and report that spread in summary.json.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::projection_test {
namespace {

using cli_test::LineIn;
using cli_test::Outcome;
using cli_test::ReadFile;
using cli_test::Tirewear;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The issue's criterion: CV over 5 seeds below 5 %.
constexpr double kIssueCv = 0.05;
constexpr int kIssueSeeds = 5;
// Road length of the projected phase per seed for the convergence test: 10 km, the shipped
// scenario's phase_length_km (36 times the paper's 10 s phase).
constexpr double kConvergedKm = 10.0;

class ProjectionTest : public cli_test::TempDirTest {
  /// The series scenario with `projection` lines added to its [projection] section and no
  /// time series, written to dir_/name.
 public:
  fs::path Series(const std::string& name, const std::string& projection) {
    std::string text = ReadFile(TIREWEAR_SOURCE_DIR "/scenarios/rear_axle_series.toml");
    // The shipped scenario's own num_seeds / phase_length_km lines give way to the test's.
    for (const std::string key : {"num_seeds = ", "phase_length_km = "}) {
      const auto k = text.find("\n" + key);
      if (k != std::string::npos) text.erase(k + 1, text.find('\n', k + 1) - k);
    }
    const std::string anchor = "[projection]\n";
    const auto at = text.find(anchor);
    EXPECT_NE(at, std::string::npos);
    text.insert(at + anchor.size(), projection);
    const std::string rate = "timeseries_rate_hz = ";
    const auto r = text.find(rate);
    EXPECT_NE(r, std::string::npos);
    text.replace(r, text.find('\n', r) - r, rate + "0.0");
    return Write(name, text);
  }
};

/// Runs the series scenario with 5 seeds of `km` each and checks the spread that
/// summary.json reports against its per-seed masses; returns each tire's CV.
std::vector<double> RunFiveSeeds(ProjectionTest* t, const fs::path& dir, double km) {
  const fs::path s =
      t->Series("series.toml", "num_seeds = 5\nphase_length_km = " + std::to_string(km) + "\n");
  const Outcome o =
      Tirewear("run '" + s.string() + "' -o '" + (dir / "out").string() + "'", "", 800);
  EXPECT_EQ(o.status, 0) << o.output;
  std::vector<double> cv;
  if (o.status != 0) return cv;
  const auto j = nlohmann::json::parse(ReadFile(dir / "out" / "summary.json"));
  for (const auto& tire : j.at("tires")) {
    const auto& p = tire.at("projection");
    SCOPED_TRACE(tire.at("name").get<std::string>());
    EXPECT_EQ(p.at("seeds"), nlohmann::json({1, 2, 3, 4, 5}));  // road.seed = 1, then +1 each
    EXPECT_EQ(p.at("num_seeds").get<int>(), kIssueSeeds);
    // The projected phase rolled at least the asked length (whole 10 s repeats of 278 m).
    EXPECT_GE(p.at("phase_distance_km").get<double>(), km - 1e-9);
    const auto& m = p.at("seed_mass_loss_g");
    EXPECT_EQ(m.size(), static_cast<std::size_t>(kIssueSeeds));
    // Mean and sample standard deviation (n - 1) recomputed from the per-seed masses.
    double mean = 0.0;
    for (const auto& x : m) mean += x.get<double>() / kIssueSeeds;
    double ss = 0.0;
    for (const auto& x : m) ss += (x.get<double>() - mean) * (x.get<double>() - mean);
    const double sd = std::sqrt(ss / (kIssueSeeds - 1));
    EXPECT_NEAR(p.at("mass_loss_g").get<double>(), mean, 1e-9 * mean);
    EXPECT_NEAR(p.at("mass_loss_sd_g").get<double>(), sd, 1e-9 * mean);
    EXPECT_NEAR(p.at("mass_loss_cv").get<double>(), sd / mean, 1e-9);
    // The mean distance: 40,000 km unless a seed's run reached the tread-depth limit first
    // (the linear projection cuts that seed's run there; limited_by_tread_depth says so).
    if (p.at("limited_by_tread_depth").get<bool>()) {
      EXPECT_LT(p.at("distance_km").get<double>(), 40000.0);
    } else {
      EXPECT_NEAR(p.at("distance_km").get<double>(), 40000.0, 1e-6);
    }
    cv.push_back(sd / mean);
  }
  // The scenario's own 10 s phases stay as they are: the constant phase lasts 10 s at the
  // profile's 100 km/h (0.27778 km). With the half-shaft drive the axle's speed follows the
  // imposed wheel rotation, V = Omega R_e / (1 + kappa), so its distance differs from the
  // profile's by the tires' slip, well under 1 % at these forces (a slip of 1 % would need about
  // 0.3 F_z of drive force on a K_x of about 29 F_z).
  for (const auto& ph : j.at("tires")[0].at("phases")) {
    if (ph.at("name") == "constant") {
      EXPECT_DOUBLE_EQ(ph.at("duration_s").get<double>(), 10.0);
      EXPECT_NEAR(ph.at("distance_km").get<double>(), 0.27778, 0.01 * 0.27778);
    }
  }
  return cv;
}

TEST_F(ProjectionTest, SpreadOverFiveSeedsIsInSummaryJson) {
  // A short road (1 km per seed): this test checks what summary.json reports, not convergence.
  EXPECT_EQ(RunFiveSeeds(this, dir_, 1.0).size(), 2U);
}

// Issue 11 item 4: CV over 5 seeds under 5 %, on the shipped scenario's 10 km per seed. Before
// the half-shaft drive of issue 11 item 2 a lifted rear wheel spun up under the force demand
// and ground at touchdown; single events carried up to 75 % of a phase's wear and the CV did not
// fall with road length (0.45 / 0.26 at 20 km; docs/projection.md).
TEST_F(ProjectionTest, FiveSeedsConvergeWithinTheIssueCv) {
  for (double cv : RunFiveSeeds(this, dir_, kConvergedKm)) {
    EXPECT_LT(cv, kIssueCv) << "the issue's convergence criterion";
  }
}

TEST_F(ProjectionTest, SameSeedsGiveByteIdenticalSummaries) {
  // Determinism (common rules): two runs of the same scenario, byte-identical summary.json.
  const fs::path s = Series("series.toml", "num_seeds = 2\nphase_length_km = 0.5\n");
  std::string first;
  for (const char* out : {"a", "b"}) {
    const Outcome o = Tirewear("run '" + s.string() + "' -o '" + (dir_ / out).string() + "'");
    ASSERT_EQ(o.status, 0) << o.output;
  }
  EXPECT_EQ(ReadFile(dir_ / "a" / "summary.json"), ReadFile(dir_ / "b" / "summary.json"));
  const auto j = nlohmann::json::parse(ReadFile(dir_ / "a" / "summary.json"));
  EXPECT_EQ(j.at("tires")[0].at("projection").at("seeds"), nlohmann::json({1, 2}));
}

// Hostile inputs: exit 2 and a message naming the file, the line and the key.
TEST_F(ProjectionTest, RefusesANegativeSeedCount) {
  const fs::path s = Series("bad.toml", "num_seeds = -1\n");
  const Outcome o = Tirewear("run '" + s.string() + "' -o '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(o.status, 2) << o.output;
  const int line = LineIn(ReadFile(s), "num_seeds = -1");
  EXPECT_THAT(o.output, HasSubstr("bad.toml:" + std::to_string(line) +
                                  ": key 'projection.num_seeds': expected an integer in [0, "
                                  "1000], got -1"));
}

TEST_F(ProjectionTest, RefusesANegativePhaseLength) {
  const fs::path s = Series("bad.toml", "phase_length_km = -3.0\n");
  const Outcome o = Tirewear("run '" + s.string() + "' -o '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(o.status, 2) << o.output;
  const int line = LineIn(ReadFile(s), "phase_length_km = -3.0");
  EXPECT_THAT(o.output, HasSubstr("bad.toml:" + std::to_string(line) +
                                  ": key 'projection.phase_length_km': expected a number >= 0"));
}

TEST_F(ProjectionTest, RefusesSeedsWithoutALinearProjectionPhase) {
  // Without projection.phase the projection fast-forwards the whole cycle: no long phase to run.
  fs::path s = Series("bad.toml", "num_seeds = 3\n");
  std::string text = ReadFile(s);
  const std::string phase_line = "phase = \"constant\"";
  text.replace(text.find(phase_line),
               text.find('\n', text.find(phase_line)) - text.find(phase_line), "");
  std::ofstream(s) << text;
  const Outcome o = Tirewear("run '" + s.string() + "' -o '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(o.status, 2) << o.output;
  const int line = LineIn(text, "num_seeds = 3");
  EXPECT_THAT(o.output, HasSubstr("bad.toml:" + std::to_string(line) +
                                  ": key 'projection.num_seeds': not "
                                  "used without projection.phase"));
}

TEST_F(ProjectionTest, RefusesAPhaseLengthBeyondTheRoadGenerator) {
  // 3e6 km at road.step_mm = 50 would be 6e10 samples per track (the generator takes 5e7).
  const fs::path s = Series("bad.toml", "phase_length_km = 3000000.0\n");
  const Outcome o = Tirewear("run '" + s.string() + "' -o '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr("bad.toml: key 'projection.phase_length_km': "));
}

}  // namespace
}  // namespace tirewear::projection_test
