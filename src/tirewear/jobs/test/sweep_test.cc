// Parameter sweeps run end to end on a small flat-track scenario swept over the slip angle:
// thread-count independence, each case equal to a single run of its scenario, the physics of
// the swept figure, failing cases, the ranking, and the reference load sweep of the R25B.
#include "tirewear/jobs/sweep.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tirewear/io/results.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/sweep_file.h"
#include "tirewear/sim/runner.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::sim {
namespace {

using namespace ::tirewear::io;    // NOLINT: readers and result writers
using namespace ::tirewear::jobs;  // NOLINT: calibration and sweeps

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// drum_scenario_test.cc's flat track, shortened to 200 m: constant mu = 1 and the energy law,
// so mass = rho e_f W_f exactly in every case.
const std::string kFlatTrack = R"([scenario]
name = "flat"
[tire]
unloaded_radius_mm = 300.0
tread_width_mm = 200.0
tread_depth_mm = 8.0
tread_density_kg_m3 = 1150.0
vertical_stiffness_base_n_per_mm = 250.0
crown_drop_mm = 4.0
num_strips = 10
pressure_kpa = 250.0
[contact_patch]
num_elements = 40
carcass_stiffness_mpa_per_m = 40.0
[friction]
model = "constant"
mu = 1.0
[rubber]
hardness_temperature_c = [20.0, 80.0]
hardness_shore_a = [65.0, 60.0]
[thermal]
surface_heat_capacity_j_per_k = 200.0
bulk_heat_capacity_j_per_k = 2000.0
gas_heat_capacity_j_per_k = 1000.0
air_conductance_w_per_k = 5.0
surface_bulk_conductance_w_per_k = 20.0
bulk_gas_conductance_w_per_k = 5.0
[wear]
law = "energy"
energy_coefficient_mm3_per_j = 0.05
[rig]
type = "flat_track"
load_n = 4000.0
speed_kmh = 36.0
slip_angle_deg = 3.0
[[phase]]
name = "abrasion"
distance_km = 0.2
)";

constexpr double kDensity = 1150.0;       // [kg/m^3]
constexpr double kEnergyCoeff = 0.05e-9;  // e_f [m^3/J]

const char* kSlipSweep = R"(
[sweep]
mode = "grid"
figure = "total.mass_loss_g"
goal = "max"
[sweep.values]
"rig.load_n" = [3000.0, 4000.0]
"rig.slip_angle_deg" = [-4.0, -2.0, 0.0, 2.0, 4.0, 6.0]
)";

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tirewear_sweep_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string ReadFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  SweepResult Run(const std::string& sweep, int threads, const std::string& out) {
    spec_ = io::ParseSweep(kFlatTrack + sweep, "flat.toml");
    return RunSweep(spec_, "", "flat.toml", threads, out);
  }

  fs::path dir_;
  io::SweepSpec spec_;
};

double Fig(const SweepCaseResult& c, const std::string& name) {
  const double* v = c.Figure(name);
  EXPECT_NE(v, nullptr) << name;
  return v ? *v : std::nan("");
}

// A case's scenario.toml runs from anywhere: every file key is made absolute against the
// sweep file's folder, a route's "data:" name (the data directory) and absolute paths kept.
TEST(CaseScenarioText, EveryFileKeyBecomesAbsolute) {
  const std::string text = R"(# case header
[car]
file = "vehicles/car.toml"
[tire]
tir_file = "tires/t.tir"
[thermal]
trace_file = "/abs/temp.csv"
[[phase]]
name = "a"
route = "route_csv"
route_file = "routes/r.csv"
trace_file = "traces/x.csv"
[[phase]]
name = "b"
route = "cycle"
route_file = "data:cycles/wltc_class3b.csv"
)";
  const std::string out = CaseScenarioText(text, "/base");
  EXPECT_EQ(out.rfind("# case header\n", 0), 0u);
  const toml::table t = toml::parse(out);
  EXPECT_EQ(t.at_path("car.file").value_or(std::string()), "/base/vehicles/car.toml");
  EXPECT_EQ(t.at_path("tire.tir_file").value_or(std::string()), "/base/tires/t.tir");
  EXPECT_EQ(t.at_path("thermal.trace_file").value_or(std::string()), "/abs/temp.csv");
  EXPECT_EQ(t.at_path("phase[0].route_file").value_or(std::string()), "/base/routes/r.csv");
  EXPECT_EQ(t.at_path("phase[0].trace_file").value_or(std::string()), "/base/traces/x.csv");
  EXPECT_EQ(t.at_path("phase[1].route_file").value_or(std::string()),
            "data:cycles/wltc_class3b.csv");
}

TEST_F(Sweep, ParallelRunIsByteIdenticalToSerial) {
  const SweepResult serial = Run(kSlipSweep, 1, (dir_ / "serial").string());
  const SweepResult parallel = Run(kSlipSweep, 2, (dir_ / "parallel").string());
  ASSERT_EQ(serial.cases.size(), 12u);
  EXPECT_EQ(serial.failed, 0);
  EXPECT_EQ(SweepCsv(parallel), SweepCsv(serial));
  EXPECT_EQ(ReadFile(dir_ / "parallel" / "sweep.csv"), SweepCsv(serial));
  EXPECT_EQ(ReadFile(dir_ / "serial" / "sweep.csv"), SweepCsv(serial));
  for (const char* c : {"case_000", "case_005", "case_011"}) {
    for (const char* f : {"summary.json", "timeseries.csv", "wear_profile.csv"}) {
      const std::string a = ReadFile(dir_ / "serial" / c / f);
      EXPECT_FALSE(a.empty()) << c << "/" << f;
      EXPECT_EQ(a, ReadFile(dir_ / "parallel" / c / f)) << c << "/" << f;
    }
  }
  // The CSV: one header and one row per case, swept values as written.
  const std::string csv = SweepCsv(serial);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  EXPECT_THAT(csv, HasSubstr("case,rig.load_n,rig.slip_angle_deg,status,error,abrasion."));
  EXPECT_THAT(csv, HasSubstr("\n7,4000,-2,ok,\"\","));
}

TEST_F(Sweep, EachCaseEqualsASingleRunOfItsScenario) {
  const SweepResult r = Run(kSlipSweep, 2, dir_.string());
  for (int i : {1, 10}) {
    const io::SweepCase& c = spec_.cases[i];
    const sim::Scenario s = io::ParseScenario(c.scenario_text, "case.toml", "");
    EXPECT_EQ(s.name, fmt::format("flat_case{:03d}", i));
    const RunResult single = RunScenario(s);
    EXPECT_EQ(ReadFile(dir_ / fmt::format("case_{:03d}", i) / "summary.json"), SummaryJson(single));
    EXPECT_EQ(ReadFile(dir_ / fmt::format("case_{:03d}", i) / "scenario.toml"), c.scenario_text);
    EXPECT_DOUBLE_EQ(Fig(r.cases[i], "total.mass_loss_g"), single.total.mass_loss * 1e3);
    EXPECT_DOUBLE_EQ(Fig(r.cases[i], "abrasion.friction_energy_j"),
                     single.phases[0].friction_energy);
  }
}

// Pure side slip at constant mu: the sliding, and so friction energy and wear, grow with
// |alpha|, vanish at alpha = 0 (free rolling, no slip) and are even in alpha. The energy law
// gives mass = rho e_f W_f in every case.
TEST_F(Sweep, MassLossGrowsWithSlipAngleMagnitude) {
  const SweepResult r = Run(kSlipSweep, 2, "");
  ASSERT_EQ(r.failed, 0);
  for (int load = 0; load < 2; ++load) {
    auto mass = [&](int k) { return Fig(r.cases[load * 6 + k], "total.mass_loss_g"); };
    // k: 0..5 <-> alpha = -4, -2, 0, 2, 4, 6 deg.
    EXPECT_NEAR(mass(2), 0.0, 1e-9);
    EXPECT_GT(mass(3), mass(2));
    EXPECT_GT(mass(4), mass(3));
    EXPECT_GT(mass(5), mass(4));
    EXPECT_NEAR(mass(0), mass(4), 1e-9 * mass(4));
    EXPECT_NEAR(mass(1), mass(3), 1e-9 * mass(3));
    for (int k = 0; k < 6; ++k) {
      const SweepCaseResult& c = r.cases[load * 6 + k];
      EXPECT_NEAR(Fig(c, "total.mass_loss_g"),
                  kDensity * kEnergyCoeff * Fig(c, "total.friction_energy_j") * 1e3,
                  1e-12 * Fig(c, "total.mass_loss_g") + 1e-15);
      EXPECT_NEAR(Fig(c, "abrasion.distance_km"), 0.2, 1e-9);
    }
  }
}

TEST_F(Sweep, BestCaseHasTheExtremeFigure) {
  const SweepResult most = Run(kSlipSweep, 2, "");
  // The oracle: the extreme over the cases' own figures, computed here.
  int arg_max = 0, arg_min = 0;
  for (int i = 0; i < 12; ++i) {
    const double f = Fig(most.cases[i], "total.mass_loss_g");
    if (f > Fig(most.cases[arg_max], "total.mass_loss_g")) arg_max = i;
    if (f < Fig(most.cases[arg_min], "total.mass_loss_g")) arg_min = i;
  }
  EXPECT_EQ(most.best, arg_max);
  EXPECT_EQ(most.best, 11);  // the largest slip angle at the larger load
  EXPECT_DOUBLE_EQ(most.best_value, Fig(most.cases[11], "total.mass_loss_g"));
  std::string min_sweep = kSlipSweep;
  min_sweep.replace(min_sweep.find("goal = \"max\""), 12, "goal = \"min\"");
  const SweepResult least = Run(min_sweep, 2, "");
  EXPECT_EQ(least.best, arg_min);
  EXPECT_THAT(SweepTable(least),
              HasSubstr(fmt::format("best (min total.mass_loss_g): case {:03d}", arg_min)));
}

TEST_F(Sweep, FailingCaseIsReportedWhileTheOthersRun) {
  const char* sweep = R"(
[sweep]
mode = "list"
figure = "abrasion.friction_energy_j"
goal = "max"
[sweep.values]
"rig.load_n" = [4000.0, -1.0, 4000.0]
"rig.slip_angle_deg" = [2.0, 6.0, 4.0]
)";
  const SweepResult r = Run(sweep, 2, dir_.string());
  ASSERT_EQ(r.cases.size(), 3u);
  EXPECT_EQ(r.failed, 1);
  EXPECT_TRUE(r.cases[0].ok);
  EXPECT_TRUE(r.cases[2].ok);
  EXPECT_FALSE(r.cases[1].ok);
  EXPECT_THAT(r.cases[1].error, HasSubstr((dir_ / "case_001" / "scenario.toml").string() + ":"));
  EXPECT_THAT(r.cases[1].error, HasSubstr("key 'rig.load_n': expected a positive number, got -1"));
  EXPECT_TRUE(r.cases[1].figures.empty());
  // The failed case would have had the largest slip angle; the best is among the ok ones.
  EXPECT_EQ(r.best, 2);
  EXPECT_GT(Fig(r.cases[2], "abrasion.friction_energy_j"),
            Fig(r.cases[0], "abrasion.friction_energy_j"));
  // Its row: status, the quoted message, and a blank for every figure and for the four
  // normalised friction-work columns (abrasion and total, for all tires and for "tire").
  const std::string csv = SweepCsv(r);
  const std::string blanks(r.figure_names.size() + 4, ',');
  EXPECT_THAT(csv, HasSubstr(",abrasion.friction_energy_j_normalised,"));
  EXPECT_THAT(csv, HasSubstr("\n1,-1,6,error,\"" + (dir_ / "case_001").string()));
  EXPECT_THAT(csv, HasSubstr("got -1\"" + blanks + "\n2,4000,4,ok,"));
  EXPECT_FALSE(fs::exists(dir_ / "case_001" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir_ / "case_002" / "summary.json"));
  EXPECT_EQ(ReadFile(dir_ / "sweep.csv"), csv);
}

TEST_F(Sweep, FigureNamesAreThoseOfSummaryJson) {
  std::string text = kFlatTrack + "[projection]\ntarget_distance_km = 1.0\n";
  text += "[sweep]\nfigure = \"projection.mass_loss_g\"\n[sweep.values]\n";
  text += "\"rig.slip_angle_deg\" = [2.0]\n";
  const io::SweepSpec spec = io::ParseSweep(text, "flat.toml");
  const SweepResult r = RunSweep(spec, "", "flat.toml", 1, "");
  ASSERT_EQ(r.failed, 0) << r.cases[0].error;
  std::vector<std::string> expected;
  for (const char* owner : {"abrasion", "total"}) {
    for (const auto f : io::kSweepPhaseFigures) expected.push_back(owner + ("." + std::string(f)));
  }
  for (const auto f : io::kSweepProjectionFigures)
    expected.push_back("projection." + std::string(f));
  // The same again for the rig's one wheel, under its name (sim/figures.h).
  const std::size_t all_tires = expected.size();
  for (std::size_t k = 0; k < all_tires; ++k) expected.push_back("tire." + expected[k]);
  // Then the abrasion figures (sim/abrasion.h), the vehicle's and the wheel's, in the order of
  // kSweepAbrasionFigures: the rig's load gives the per-tonne ones (test_mass_t for the
  // vehicle, test_load_t for the tire), the wear the life; the EMEP factor is the vehicle's.
  for (const auto f : io::kSweepAbrasionFigures) {
    if (f != "test_load_t") expected.push_back("abrasion_figures." + std::string(f));
  }
  for (const auto f : io::kSweepAbrasionFigures) {
    if (f == "test_mass_t" || f == "mean_speed_kmh") continue;
    if (f.starts_with("emep_")) continue;
    expected.push_back("tire.abrasion_figures." + std::string(f));
  }
  EXPECT_EQ(r.figure_names, expected);
  // Projection to 1 km of a 0.2 km cycle: about five times the cycle's mass.
  EXPECT_NEAR(Fig(r.cases[0], "projection.mass_loss_g"), 5.0 * Fig(r.cases[0], "total.mass_loss_g"),
              0.05 * 5.0 * Fig(r.cases[0], "total.mass_loss_g"));
  EXPECT_EQ(r.best, 0);
}

// The reference sweep: WT1 of the R25B drum test at three loads. The 978.6 N case is the
// calibrated drum scenario's WT1 (0.943 g, Ly et al. 2025), so the sweep reproduces the run it
// was built from. How wear follows the load is held to its source in flat_track_load_test.cc
// (Schlaefle et al. 2024 and brush theory), not here.
TEST_F(Sweep, ReferenceLoadSweepReproducesTheCalibratedWearTestOne) {
  const std::string path = TIREWEAR_SOURCE_DIR "/scenarios/r25b_load_sweep.toml";
  const io::SweepSpec spec = io::ReadSweepFile(path);
  const SweepResult r = RunSweep(spec, TIREWEAR_SOURCE_DIR "/scenarios", path, 3, "");
  ASSERT_EQ(r.cases.size(), 3u);
  ASSERT_EQ(r.failed, 0);
  EXPECT_NEAR(Fig(r.cases[1], "WT1.mass_loss_g"), 0.943, 0.943e-4);
}

}  // namespace
}  // namespace tirewear::sim
