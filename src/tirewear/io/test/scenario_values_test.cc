// Keys set and read by name (the Python module's scenario["key"], io/sweep_file.h): values of
// every scalar type, sections created on the way, the resolved value of a default, [sweep]
// tables built from values, the runnable text of a sweep file, and every error with its
// source and key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "tirewear/io/errors.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/sweep_file.h"

namespace tirewear::io {
namespace {

using ::testing::HasSubstr;

// A small flat-track scenario (the sweep file tests' base), without [output] or [simulation].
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
)";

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
    EXPECT_THAT(e.detail(), HasSubstr("1 [[phase]] table"));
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

}  // namespace
}  // namespace tirewear::io
