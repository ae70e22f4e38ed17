// [sweep] tables: the cases they build (grid product, list zip, file order of the keys, case
// names) read back through the scenario reader, and every input error with its file, line,
// key and expectation.
#include "tirewear/io/sweep_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "tirewear/io/errors.h"
#include "tirewear/io/scenario_file.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::io {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Pair;

// A small complete flat-track scenario; each test appends its own [sweep].
const std::string kBase = R"([scenario]
name = "mini"

[tire]
unloaded_radius_mm = 300.0
tread_width_mm = 200.0
tread_depth_mm = 8.0
tread_density_kg_m3 = 1150.0
vertical_stiffness_base_n_per_mm = 250.0
pressure_kpa = 250.0

[contact_patch]
micro_slip = false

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
energy_coefficient_mm3_per_j = 0.01

[rig]
type = "flat_track"
load_n = 4000.0
speed_kmh = 36.0
slip_angle_deg = 2.0

[[phase]]
name = "abrasion"
duration_s = 10.0

[[phase]]
name = "cool"
rest = true
duration_s = 60.0
report = false
)";

/// 1-based line of the first line of `text` that contains `what` (the oracle for line numbers).
int LineWith(const std::string& text, const std::string& what) {
  const auto pos = text.find(what);
  EXPECT_NE(pos, std::string::npos) << what;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseSweep(text, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

Scenario CaseScenario(const SweepSpec& spec, int i) {
  return ParseScenario(spec.cases.at(i).scenario_text, "case.toml", "");
}

TEST(SweepFile, GridIsTheProductWithTheFirstKeyVaryingSlowest) {
  // tire before rig in the file: the file order, not toml++'s sorted order, must be kept.
  const std::string text = kBase + R"(
[sweep]
mode = "grid"
[sweep.values]
"tire.pressure_kpa" = [200.0, 250.0]
"rig.load_n" = [1000.0, 2000.0, 3000.0]
)";
  const SweepSpec spec = ParseSweep(text, "s.toml");
  EXPECT_THAT(spec.keys, ElementsAre("tire.pressure_kpa", "rig.load_n"));
  ASSERT_EQ(spec.cases.size(), 6u);  // 2 x 3
  for (int i = 0; i < 6; ++i) {
    const double p = i < 3 ? 200e3 : 250e3;
    const double load = 1000.0 * (1 + i % 3);
    const Scenario s = CaseScenario(spec, i);
    EXPECT_EQ(spec.cases[i].index, i);
    EXPECT_DOUBLE_EQ(s.corner.inflation_pressure, p) << "case " << i;
    EXPECT_DOUBLE_EQ(s.rig.load, load) << "case " << i;
    // Everything not swept is the base scenario's.
    EXPECT_DOUBLE_EQ(s.rig.speed, 10.0);
    EXPECT_EQ(s.phases.size(), 2u);
  }
  EXPECT_THAT(spec.cases[4].values,
              ElementsAre(Pair("tire.pressure_kpa", "250"), Pair("rig.load_n", "2000")));
  // Defaults when mode, figure and goal are left out.
  EXPECT_EQ(spec.figure, "total.mass_loss_g");
  EXPECT_EQ(spec.goal, "min");
}

TEST(SweepFile, CasesHaveDistinctNamesAndNoSweepTable) {
  const std::string text = kBase + R"(
[sweep]
[sweep.values]
"rig.slip_angle_deg" = [1.0, 2.0, 3.0]
)";
  const SweepSpec spec = ParseSweep(text, "s.toml");
  EXPECT_EQ(spec.name, "mini");
  ASSERT_EQ(spec.cases.size(), 3u);
  EXPECT_EQ(CaseScenario(spec, 0).name, "mini_case000");
  EXPECT_EQ(CaseScenario(spec, 2).name, "mini_case002");
  EXPECT_EQ(CaseScenario(spec, 2).output.directory, "results/mini_case002");
  EXPECT_THAT(spec.cases[0].scenario_text, ::testing::Not(HasSubstr("[sweep")));
  EXPECT_NEAR(CaseScenario(spec, 2).rig.slip_angle, 3.0 * M_PI / 180.0, 1e-15);
}

TEST(SweepFile, ListModeTakesTheIthValueOfEveryList) {
  const std::string text = kBase + R"(
[sweep]
mode = "list"
figure = "abrasion.friction_energy_j"
goal = "max"
[sweep.values]
"rig.load_n" = [1000.0, 2000.0, 3000.0]
"rig.slip_angle_deg" = [1, -2, 4.5]
)";
  const SweepSpec spec = ParseSweep(text, "s.toml");
  EXPECT_EQ(spec.mode, "list");
  EXPECT_EQ(spec.goal, "max");
  EXPECT_EQ(spec.figure, "abrasion.friction_energy_j");
  ASSERT_EQ(spec.cases.size(), 3u);
  const double alpha[] = {1.0, -2.0, 4.5};
  for (int i = 0; i < 3; ++i) {
    const Scenario s = CaseScenario(spec, i);
    EXPECT_DOUBLE_EQ(s.rig.load, 1000.0 * (i + 1));
    EXPECT_NEAR(s.rig.slip_angle, alpha[i] * M_PI / 180.0, 1e-15);
  }
  EXPECT_THAT(spec.cases[1].values,
              ElementsAre(Pair("rig.load_n", "2000"), Pair("rig.slip_angle_deg", "-2")));
}

TEST(SweepFile, DottedKeysPhaseIndicesStringsAndBooleans) {
  // A TOML dotted key (rig.load_n) means the same as the quoted one; phase[1] indexes the
  // [[phase]] list; strings and booleans are swept like numbers.
  const std::string text = kBase + R"(
[sweep]
[sweep.values]
rig.load_n = [3000.0]
"phase[1].duration_s" = [30.0, 90.0]
"rubber.interpolation" = ["pchip", "linear"]
"contact_patch.micro_slip" = [true]
)";
  const SweepSpec spec = ParseSweep(text, "s.toml");
  EXPECT_THAT(spec.keys, ElementsAre("rig.load_n", "phase[1].duration_s", "rubber.interpolation",
                                     "contact_patch.micro_slip"));
  ASSERT_EQ(spec.cases.size(), 4u);  // 1 x 2 x 2 x 1
  const Scenario s = CaseScenario(spec, 3);
  EXPECT_DOUBLE_EQ(s.rig.load, 3000.0);
  EXPECT_DOUBLE_EQ(s.phases[1].duration, 90.0);
  EXPECT_DOUBLE_EQ(s.phases[0].duration, 10.0);
  EXPECT_EQ(s.corner.rubber.interpolation, common::Interpolation::kLinear);
  EXPECT_TRUE(s.corner.patch.micro_slip);
  EXPECT_THAT(spec.cases[3].values,
              ElementsAre(Pair("rig.load_n", "3000"), Pair("phase[1].duration_s", "90"),
                          Pair("rubber.interpolation", "linear"),
                          Pair("contact_patch.micro_slip", "true")));
}

TEST(SweepFile, ARunIgnoresTheSweepTable) {
  const std::string text = kBase + R"(
[sweep]
[sweep.values]
"rig.load_n" = [1000.0, 2000.0]
)";
  const Scenario s = ParseScenario(text, "s.toml", "");
  EXPECT_DOUBLE_EQ(s.rig.load, 4000.0);
}

TEST(SweepFile, AnOutOfRangeValueIsLeftToItsCase) {
  // load_n = -1 is a valid sweep; only that case's scenario is refused, by the reader.
  const std::string text = kBase + R"(
[sweep]
mode = "list"
[sweep.values]
"rig.load_n" = [1000.0, -1.0]
)";
  const SweepSpec spec = ParseSweep(text, "s.toml");
  ASSERT_EQ(spec.cases.size(), 2u);
  EXPECT_DOUBLE_EQ(CaseScenario(spec, 0).rig.load, 1000.0);
  try {
    CaseScenario(spec, 1);
    FAIL() << "case 1 parsed";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'rig.load_n': expected a positive number, got -1"));
  }
}

TEST(SweepFile, ReferenceLoadSweepHasThreeLoadsOfWearTestOne) {
  const SweepSpec spec = ReadSweepFile(TIREWEAR_SOURCE_DIR "/scenarios/r25b_load_sweep.toml");
  ASSERT_EQ(spec.cases.size(), 3u);
  const Scenario s = CaseScenario(spec, 1);
  EXPECT_NEAR(s.rig.load, 978.6, 1e-12);
  ASSERT_EQ(s.phases.size(), 1u);
  EXPECT_EQ(s.phases[0].name, "WT1");
  // Apart from the name, the load and the phases, the case is the drum scenario.
  const Scenario drum = ReadScenarioFile(TIREWEAR_SOURCE_DIR "/scenarios/r25b_drum.toml");
  EXPECT_DOUBLE_EQ(s.corner.wear_law.archard_hardness_k, drum.corner.wear_law.archard_hardness_k);
  EXPECT_DOUBLE_EQ(s.corner.inflation_pressure, drum.corner.inflation_pressure);
}

// ---- errors ---------------------------------------------------------------------------------

/// "[1.0, 1.0, ...]" with n values.
std::string Ones(int n) {
  std::string s = "[1.0";
  for (int i = 1; i < n; ++i) s += ", 1.0";
  return s + "]";
}

struct ErrorCase {
  const char* name;
  std::string sweep;       // appended to kBase
  std::string line_of;     // the error is on the line containing this ("" = no line)
  std::string substrings;  // expected in the message
};

TEST(SweepFile, UnknownScenarioKeyGetsTheReadersMessageAtTheSweepLine) {
  const std::string text = kBase + R"(
[sweep]
[sweep.values]
"rig.load_n" = [1000.0]
"rig.lod_n" = [1000.0, 2000.0]
)";
  const std::string msg = ErrorOf(text);
  EXPECT_THAT(msg, HasSubstr("s.toml:" + std::to_string(LineWith(text, "\"rig.lod_n\""))));
  EXPECT_THAT(msg, HasSubstr("key 'rig.lod_n': unknown key"));
}

TEST(SweepFile, EveryBadSweepIsRefusedWithFileLineKeyAndExpectation) {
  const std::vector<ErrorCase> cases = {
      {"missing section", "[sweep]\n[sweep.values]\n\"rgi.load_n\" = [1.0]\n", "\"rgi.load_n\"",
       "key 'rgi.load_n': no section [rgi] in the scenario"},
      {"phase index past the end", "[sweep]\n[sweep.values]\n\"phase[2].duration_s\" = [1.0]\n",
       "\"phase[2]", "key 'phase[2].duration_s': no phase[2]: the scenario has 2 [[phase]] tables"},
      {"unknown phase key", "[sweep]\n[sweep.values]\n\"phase[0].durration_s\" = [1.0]\n",
       "durration", "key 'phase[0].durration_s': unknown key"},
      {"key without a section", "[sweep]\n[sweep.values]\n\"load_n\" = [1.0]\n", "\"load_n\"",
       "key 'load_n': expected a dotted scenario key"},
      {"empty list", "[sweep]\n[sweep.values]\n\"rig.load_n\" = []\n", "\"rig.load_n\"",
       "key 'rig.load_n': expected a non-empty list of values to sweep"},
      {"single value", "[sweep]\n[sweep.values]\n\"rig.load_n\" = 1000.0\n", "\"rig.load_n\"",
       "got a single value"},
      {"table in a list", "[sweep]\n[sweep.values]\n\"rig.load_n\" = [1.0, { a = 1 }]\n",
       "\"rig.load_n\"",
       "key 'rig.load_n[1]': expected a number, a string or a boolean, got a table"},
      {"lists of different lengths",
       "[sweep]\nmode = \"list\"\n[sweep.values]\n\"rig.load_n\" = [1.0, 2.0, 3.0]\n"
       "\"rig.speed_kmh\" = [10.0, 20.0]\n",
       "\"rig.speed_kmh\"",
       "key 'rig.speed_kmh': list mode needs lists of the same length: 'rig.load_n' has 3 values, "
       "this one 2"},
      {"bad mode", "[sweep]\nmode = \"zip\"\n[sweep.values]\n\"rig.load_n\" = [1.0]\n",
       "mode =", "key 'sweep.mode': expected one of \"grid\", \"list\", got \"zip\""},
      {"bad goal", "[sweep]\ngoal = 1\n[sweep.values]\n\"rig.load_n\" = [1.0]\n",
       "goal =", "key 'sweep.goal': expected one of \"min\", \"max\", got an integer"},
      {"unknown figure field",
       "[sweep]\nfigure = \"total.mass_g\"\n[sweep.values]\n\"rig.load_n\" = [1.0]\n", "figure =",
       "key 'sweep.figure': unknown figure \"total.mass_g\": expected OWNER.FIELD with OWNER one "
       "of total, abrasion and FIELD one of duration_s"},
      {"figure of an unreported phase",
       "[sweep]\nfigure = \"cool.mass_loss_g\"\n[sweep.values]\n\"rig.load_n\" = [1.0]\n",
       "figure =", "unknown figure \"cool.mass_loss_g\""},
      {"projection figure without [projection]",
       "[sweep]\nfigure = \"projection.mass_loss_g\"\n[sweep.values]\n\"rig.load_n\" = [1.0]\n",
       "figure =", "unknown figure \"projection.mass_loss_g\""},
      {"unknown sweep key", "[sweep]\nmdoe = \"grid\"\n[sweep.values]\n\"rig.load_n\" = [1.0]\n",
       "mdoe",
       "key 'sweep.mdoe': unknown key (known keys: base, mode, figure, goal, values, "
       "report_figures)"},
      {"no values", "[sweep]\nmode = \"grid\"\n", "[sweep]",
       "key 'sweep.values': missing [sweep.values] table"},
      {"empty values", "[sweep]\n[sweep.values]\n", "[sweep.values]",
       "key 'sweep.values': expected at least one swept key"},
      {"key swept twice", "[sweep]\n[sweep.values]\n\"rig.load_n\" = [1.0]\nrig.load_n = [2.0]\n",
       "rig.load_n = [2.0]", "key 'rig.load_n': swept twice"},
      {"too many cases",
       "[sweep]\n[sweep.values]\n\"rig.load_n\" = " + Ones(1000) +
           "\n\"rig.speed_kmh\" = " + Ones(200) + "\n",
       "[sweep.values]", "key 'sweep.values': the sweep has more than 100000 cases"},
  };
  for (const ErrorCase& c : cases) {
    const std::string text = kBase + "\n" + c.sweep;
    const std::string msg = ErrorOf(text);
    EXPECT_THAT(msg, HasSubstr(c.substrings)) << c.name;
    if (!c.line_of.empty()) {
      // Line numbers point into the sweep part of the file (after kBase).
      const std::string sweep_part = c.sweep;
      const int line = LineWith(text, "\n" + c.sweep) + LineWith(sweep_part, c.line_of);
      EXPECT_THAT(msg, HasSubstr("s.toml:" + std::to_string(line) + ":")) << c.name;
    }
  }
}

TEST(SweepFile, AScenarioBrokenInEveryCaseIsAnErrorOfTheFile) {
  std::string base = kBase;
  base.erase(base.find("pressure_kpa = 250.0\n"), 21);
  // Sweeping another key cannot help: the reader's own message, at the file's [tire] line.
  const std::string text = base + "\n[sweep]\n[sweep.values]\n\"rig.load_n\" = [1000.0, 2000.0]\n";
  EXPECT_THAT(ErrorOf(text), HasSubstr("s.toml:" + std::to_string(LineWith(text, "[tire]")) +
                                       ": key 'tire.pressure_kpa': missing required key"));
  // Sweeping the missing key itself repairs every case.
  const SweepSpec spec = ParseSweep(
      base + "\n[sweep]\n[sweep.values]\n\"tire.pressure_kpa\" = [200.0, 300.0]\n", "s.toml");
  EXPECT_DOUBLE_EQ(CaseScenario(spec, 1).corner.inflation_pressure, 300e3);
}

TEST(SweepFile, AFileWithoutASweepIsRefused) {
  EXPECT_THAT(ErrorOf(kBase), HasSubstr("s.toml: key 'sweep': missing [sweep] table"));
}

TEST(SweepFile, MalformedTomlNamesTheLine) {
  const std::string text = kBase + "\n[sweep]\nmode = = \"grid\"\n";
  EXPECT_THAT(ErrorOf(text), HasSubstr("s.toml:" + std::to_string(LineWith(text, "mode = =")) +
                                       ": malformed TOML"));
}

// sweep.base names the scenario to sweep; the sweep file's own sections are laid over it.
TEST(SweepFile, BaseScenarioIsSweptWithTheFilesOwnSectionsLaidOver) {
  const std::string base = TIREWEAR_SOURCE_DIR "/scenarios/rear_axle_series.toml";
  const SweepSpec spec = ReadSweepFile(TIREWEAR_SOURCE_DIR "/scenarios/rear_axle_toe_sweep.toml");
  ASSERT_EQ(spec.cases.size(), 11u);
  EXPECT_EQ(spec.name, "rear_axle_toe_sweep");
  EXPECT_EQ(spec.cases[0].values[0].second, "-20");
  // Each case is the base scenario with the swept key set and the sweep's own name.
  const Scenario c0 =
      ParseScenario(spec.cases[0].scenario_text, "case0.toml", TIREWEAR_SOURCE_DIR "/scenarios");
  const Scenario series = ReadScenarioFile(base);
  EXPECT_NEAR(c0.rig.axle.params.toe0, -20.0 / 60.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(c0.rig.axle.params.camber0, series.rig.axle.params.camber0);
  EXPECT_EQ(c0.name, "rear_axle_toe_sweep_case000");
}

// ---- issue 8 ----

TEST(SweepFileInputs, ASweepOverAKeyTheRigDoesNotUseIsRefused) {
  // kBase is a flat track: it has no drum, so sweeping its diameter would give equal cases.
  const std::string text = kBase + R"(
[sweep]
[sweep.values]
"rig.drum_diameter_mm" = [400.0, 500.0]
)";
  EXPECT_EQ(ErrorOf(text),
            "s.toml:" + std::to_string(LineWith(text, "\"rig.drum_diameter_mm\"")) +
                ": key 'rig.drum_diameter_mm': not used by rig.type = \"flat_track\" (only the "
                "drum rig has a drum and its road-load demand); swept in [sweep.values]");
}

TEST(SweepFileInputs, ASweepOverAnUnusedSectionIsRefused) {
  const std::string text = kBase + R"(
[road]
type = "iso8608"

[sweep]
[sweep.values]
"road.length_m" = [100.0, 200.0]
)";
  EXPECT_EQ(ErrorOf(text), "s.toml:" + std::to_string(LineWith(text, "\"road.length_m\"")) +
                               ": key 'road.length_m': not used by rig.type = \"flat_track\" "
                               "(only the rear axle runs on a [road]); swept in [sweep.values]");
}

TEST(SweepFileInputs, ShippedSweepsStillBuildTheirCases) {
  for (const char* f :
       {"crane_toe_sweep.toml", "r25b_load_sweep.toml", "rear_axle_camber_sweep.toml",
        "rear_axle_gradient_sweep.toml", "rear_axle_toe_sweep.toml"}) {
    const std::string path = std::string(TIREWEAR_SOURCE_DIR "/scenarios/") + f;
    EXPECT_NO_THROW(ReadSweepFile(path)) << f;
  }
}

TEST(SweepFileInputs, RunnableScenarioOfASweepWithBaseIsTheBaseCase) {
  // r25b_load_sweep.toml: base = "r25b_drum.toml", its own name and a single phase WT1 laid
  // over the base (the file's comment); the load stays the base's 978.6 N.
  const Scenario s = ReadRunnableScenario(TIREWEAR_SOURCE_DIR "/scenarios/r25b_load_sweep.toml");
  EXPECT_EQ(s.name, "r25b_load_sweep");
  ASSERT_EQ(s.phases.size(), 1u);
  EXPECT_EQ(s.phases[0].name, "WT1");
  EXPECT_NEAR(s.rig.load, 978.6, 1e-12);
}

TEST(SweepFileInputs, RunnableScenarioOfAFileWithOnlyASweepIsItsBase) {
  const std::string dir = ::testing::TempDir();
  const std::string base = dir + "/tw_runnable_base.toml";
  const std::string sweep = dir + "/tw_runnable_sweep.toml";
  {
    std::FILE* f = std::fopen(base.c_str(), "wb");
    std::fputs(kBase.c_str(), f);
    std::fclose(f);
    f = std::fopen(sweep.c_str(), "wb");
    std::fputs(
        "[sweep]\nbase = \"tw_runnable_base.toml\"\n[sweep.values]\n\"rig.load_n\" = [1.0, 2.0]\n",
        f);
    std::fclose(f);
  }
  const Scenario s = ReadRunnableScenario(sweep);
  EXPECT_EQ(s.name, "mini");
  EXPECT_DOUBLE_EQ(s.rig.load, 4000.0);
  EXPECT_EQ(WriteScenario(s), WriteScenario(ReadScenarioFile(base)));
  std::remove(base.c_str());
  std::remove(sweep.c_str());
}

TEST(SweepFileInputs, RunnableScenarioOfAScenarioWithASweepIsTheScenario) {
  const std::string path = ::testing::TempDir() + "/tw_runnable_self.toml";
  const std::string text = kBase + "\n[sweep]\n[sweep.values]\n\"rig.load_n\" = [1.0, 2.0]\n";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  const Scenario s = ReadRunnableScenario(path);
  EXPECT_DOUBLE_EQ(s.rig.load, 4000.0);
  std::remove(path.c_str());
}

TEST(SweepFileInputs, SweptScenarioNamesThatFormPathsAreRefused) {
  const std::string text = kBase + R"(
[sweep]
[sweep.values]
"scenario.name" = ["ok", "../../x"]
)";
  EXPECT_EQ(ErrorOf(text), "s.toml:" + std::to_string(LineWith(text, "\"scenario.name\" =")) +
                               ": key 'scenario.name[1]': expected a name without '..' (it "
                               "forms a path under results/)");
}

TEST(SweepFileInputs, ASweepNamedLikeAPathIsRefused) {
  std::string text = kBase + "\n[sweep]\n[sweep.values]\n\"rig.load_n\" = [1000.0]\n";
  text.replace(text.find("name = \"mini\""), 13, "name = \"a/b\"");
  EXPECT_EQ(ErrorOf(text),
            "s.toml:2: key 'scenario.name': expected a name without '/' or '\\' "
            "(it forms one folder under results/)");
}

// ---- Keys set and read by name (the Python module's scenario["key"]): values of every scalar
// type, sections created on the way, the resolved value of a default, [sweep] tables built
// from values, the runnable text of a sweep file, and every error with its source and key.

Scenario Parsed(const std::string& text) { return ParseScenario(text, "mini.toml", "."); }

TEST(ScenarioValues, EveryScalarTypeIsSetAndReadBack) {
  const std::string text = SetScenarioValues(kBase, "mini.toml",
                                             {{"rig.load_n", 4500.0, "py", 0},
                                              {"rig.slip_angle_deg", std::int64_t{3}, "py", 0},
                                              {"contact_patch.micro_slip", true, "py", 0},
                                              {"phase[0].name", std::string("wet"), "py", 0}});
  const Scenario s = Parsed(text);
  EXPECT_EQ(std::get<double>(ResolvedValue(s, "rig.load_n")), 4500.0);
  EXPECT_EQ(std::get<double>(ResolvedValue(s, "rig.slip_angle_deg")), 3.0);
  EXPECT_EQ(std::get<bool>(ResolvedValue(s, "contact_patch.micro_slip")), true);
  EXPECT_EQ(std::get<std::string>(ResolvedValue(s, "phase[0].name")), "wet");
  // SI inside, file units out: 36 km/h stays 36 in the key's unit.
  EXPECT_DOUBLE_EQ(std::get<double>(ResolvedValue(s, "rig.speed_kmh")), 36.0);
}

TEST(ScenarioValues, AMissingSectionIsCreatedAndADefaultIsResolved) {
  // [simulation] is absent from the text: its default time step is in the resolved scenario,
  // and setting it creates the section.
  const Scenario before = Parsed(kBase);
  const double dt = std::get<double>(ResolvedValue(before, "simulation.time_step_s"));
  EXPECT_GT(dt, 0.0);
  const Scenario after =
      Parsed(SetScenarioValues(kBase, "mini.toml", {{"simulation.time_step_s", dt / 2, "py", 0}}));
  EXPECT_EQ(std::get<double>(ResolvedValue(after, "simulation.time_step_s")), dt / 2);
}

TEST(ScenarioValues, ErrorsNameTheSourceAndTheKey) {
  try {
    SetScenarioValues(kBase, "mini.toml", {{"phase[3].duration_s", 1.0, "py", 0}});
    FAIL() << "a phase index past the end was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "py");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.key(), "phase[3].duration_s");
    EXPECT_THAT(e.detail(), HasSubstr("2 [[phase]] tables"));
    EXPECT_EQ(std::string(e.what()), "py: key 'phase[3].duration_s': " + e.detail());
  }
  const Scenario s = Parsed(kBase);
  try {
    ResolvedValue(s, "rig.no_such_key");
    FAIL() << "an unknown key was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "mini.toml");
    EXPECT_EQ(e.key(), "rig.no_such_key");
  }
  EXPECT_THROW(ResolvedValue(s, "rig"), InputError);  // a table, not a value
}

TEST(ScenarioValues, SweepTextBuildsTheCasesAFileWould) {
  const std::string text =
      SweepText(kBase, "mini.toml",
                {{"rig.load_n", {3000.0, 5000.0}}, {"rig.slip_angle_deg", {1.0, 2.0, 4.0}}}, "grid",
                "total.mass_loss_g", "max");
  const SweepSpec spec = ParseSweep(text, "mini.toml");
  EXPECT_EQ(spec.mode, "grid");
  EXPECT_EQ(spec.goal, "max");
  ASSERT_EQ(spec.cases.size(), 6u);  // 2 x 3, the first key slowest
  EXPECT_EQ(spec.cases[0].values[0].second, "3000");
  EXPECT_EQ(spec.cases[2].values[1].second, "4");
  EXPECT_EQ(spec.cases[3].values[0].second, "5000");
}

TEST(ScenarioValues, RunnableTextOfAPlainFileIsTheFileItself) {
  const auto dir = std::filesystem::temp_directory_path() / "tirewear_scenario_values_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "mini.toml").string();
  std::ofstream(path) << kBase;
  const RunnableText t = ReadRunnableText(path);
  EXPECT_EQ(t.text, kBase);  // the lines of messages are the file's
  EXPECT_EQ(t.source, path);
  EXPECT_EQ(t.base_dir, dir.string());
  // A sweep file with only [sweep] base = ...: the base file, named as itself.
  const std::string sweep = (dir / "sweep.toml").string();
  std::ofstream(sweep) << "[sweep]\nbase = \"mini.toml\"\n[sweep.values]\n\"rig.load_n\" = [1.0]\n";
  const RunnableText b = ReadRunnableText(sweep);
  EXPECT_EQ(b.text, kBase);
  EXPECT_EQ(b.source, (dir / "mini.toml").lexically_normal().string());
  std::filesystem::remove_all(dir);
}

TEST(SweepFile, ReportFiguresAreReadAndCheckedAsTheRankingFigure) {
  const std::string ok = kBase +
                         "[sweep]\nreport_figures = [\"total.friction_energy_j\", "
                         "\"abrasion.mass_loss_g\"]\n[sweep.values]\n\"rig.load_n\" = [1.0]\n";
  const SweepSpec spec = ParseSweep(ok, "s.toml");
  EXPECT_THAT(spec.report_figures,
              ::testing::ElementsAre("total.friction_energy_j", "abrasion.mass_loss_g"));
  const std::string bad = kBase +
                          "[sweep]\nreport_figures = [\"total.friction_energy_j\",\n"
                          "  \"nowhere.mass_loss_g\"]\n[sweep.values]\n\"rig.load_n\" = [1.0]\n";
  try {
    ParseSweep(bad, "s.toml");
    FAIL() << "an unknown report figure was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "sweep.report_figures");
    EXPECT_EQ(e.line(), LineWith(bad, "nowhere"));
    EXPECT_THAT(e.detail(), HasSubstr("unknown figure \"nowhere.mass_loss_g\""));
  }
}

}  // namespace
}  // namespace tirewear::io
