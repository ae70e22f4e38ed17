#include "tirewear/io/scenario_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tirewear/io/errors.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::io {
namespace {

using ::testing::HasSubstr;

// A small complete flat-track scenario; tests edit one line of it at a time.
const std::string kMinimal = R"(
[scenario]
name = "mini"

[tire]
unloaded_radius_mm = 300.0
tread_width_mm = 200.0
tread_depth_mm = 8.0
tread_density_kg_m3 = 1150.0
vertical_stiffness_base_n_per_mm = 250.0
pressure_kpa = 250.0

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

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseScenario(text, "mini.toml", "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScenarioFile, ConvertsFileUnitsToSi) {
  const Scenario s = ParseScenario(kMinimal, "mini.toml", "");
  EXPECT_EQ(s.name, "mini");
  EXPECT_DOUBLE_EQ(s.corner.structure.unloaded_radius, 0.3);
  EXPECT_DOUBLE_EQ(s.corner.inflation_pressure, 250e3);
  EXPECT_DOUBLE_EQ(s.corner.structure.vertical_stiffness_base, 250e3);
  EXPECT_DOUBLE_EQ(s.rig.speed, 10.0);                                // 36 km/h
  EXPECT_NEAR(s.rig.slip_angle, 2.0 * M_PI / 180.0, 1e-15);           // 2 deg
  EXPECT_DOUBLE_EQ(s.corner.rubber.hardness_temperature[0], 293.15);  // 20 C
  EXPECT_DOUBLE_EQ(s.corner.wear_law.energy_coefficient, 0.01e-9);    // mm^3/J -> m^3/J
  EXPECT_EQ(s.output.directory, "results/mini");
}

TEST(ScenarioFile, DumpedScenarioParsesBackToTheSameScenario) {
  const Scenario a = ParseScenario(kMinimal, "mini.toml", "");
  const std::string dumped = WriteScenario(a);
  const Scenario b = ParseScenario(dumped, "dumped.toml", "");
  EXPECT_EQ(WriteScenario(b), dumped);
  // Defaults are filled in.
  EXPECT_THAT(dumped, HasSubstr("num_elements = 50"));
  EXPECT_THAT(dumped, HasSubstr("step_depth_mm = 0.001"));
}

TEST(ScenarioFile, ReferenceScenarioRoundTrips) {
  const Scenario a = ReadScenarioFile(TIREWEAR_SOURCE_DIR "/scenarios/r25b_drum.toml");
  const std::string dumped = WriteScenario(a);
  EXPECT_EQ(WriteScenario(ParseScenario(dumped, "d.toml", "")), dumped);
  ASSERT_EQ(a.phases.size(), 5u);
  EXPECT_EQ(a.phases[0].name, "WT1");
  EXPECT_TRUE(a.phases[1].rest);
  EXPECT_NEAR(a.rig.load, 978.6, 1e-12);
  EXPECT_NEAR(a.corner.inflation_pressure, 82740.0, 1e-9);
}

TEST(ScenarioFile, MalformedTomlNamesFileAndLine) {
  const std::string text = Replace(kMinimal, "load_n = 4000.0", "load_n = = 4000.0");
  const std::string msg = ErrorOf(text);
  EXPECT_THAT(msg, HasSubstr("mini.toml:31"));
  EXPECT_THAT(msg, HasSubstr("malformed TOML"));
}

TEST(ScenarioFile, UnknownKeyIsReportedWithLine) {
  const std::string text = Replace(kMinimal, "load_n = 4000.0", "load_n = 4000.0\nlod_n = 5.0");
  const std::string msg = ErrorOf(text);
  EXPECT_THAT(msg, HasSubstr("mini.toml:32"));
  EXPECT_THAT(msg, HasSubstr("key 'rig.lod_n'"));
  EXPECT_THAT(msg, HasSubstr("unknown key"));
}

TEST(ScenarioFile, KeyWithoutUnitIsUnknown) {
  // A load given without its unit suffix is refused, not guessed.
  const std::string text = Replace(kMinimal, "load_n = 4000.0", "load_n = 4000.0\nload = 4000.0");
  EXPECT_THAT(ErrorOf(text), HasSubstr("key 'rig.load': unknown key"));
}

TEST(ScenarioFile, MissingRequiredKeyNamesTheKey) {
  const std::string text = Replace(kMinimal, "pressure_kpa = 250.0\n", "");
  const std::string msg = ErrorOf(text);
  EXPECT_THAT(msg, HasSubstr("mini.toml:5"));  // the [tire] table
  EXPECT_THAT(msg, HasSubstr("key 'tire.pressure_kpa': missing required key"));
}

TEST(ScenarioFile, NegativeLoadIsRefused) {
  const std::string text = Replace(kMinimal, "load_n = 4000.0", "load_n = -4000.0");
  const std::string msg = ErrorOf(text);
  EXPECT_THAT(msg, HasSubstr("mini.toml:31"));
  EXPECT_THAT(msg, HasSubstr("key 'rig.load_n': expected a positive number, got -4000"));
}

TEST(ScenarioFile, WrongTypeIsRefused) {
  const std::string text = Replace(kMinimal, "load_n = 4000.0", "load_n = \"heavy\"");
  EXPECT_THAT(ErrorOf(text), HasSubstr("expected a positive number, got a string"));
}

TEST(ScenarioFile, NanIsRefused) {
  const std::string text = Replace(kMinimal, "load_n = 4000.0", "load_n = nan");
  EXPECT_THAT(ErrorOf(text), HasSubstr("key 'rig.load_n': expected a finite positive number, got nan"));
}

TEST(ScenarioFile, UnknownEnumListsTheChoices) {
  const std::string text = Replace(kMinimal, "law = \"energy\"", "law = \"fleischer\"");
  const std::string msg = ErrorOf(text);
  EXPECT_THAT(msg, HasSubstr("key 'wear.law'"));
  EXPECT_THAT(msg, HasSubstr("\"archard\", \"archard_hardness\", \"energy\", \"power_law\""));
}

TEST(ScenarioFile, UnknownSectionIsRefused) {
  const std::string msg = ErrorOf(kMinimal + "\n[tyre]\nx = 1\n");
  EXPECT_THAT(msg, HasSubstr("key 'tyre': unknown section"));
}

TEST(ScenarioFile, EmptyFileIsRefused) {
  EXPECT_THAT(ErrorOf("  \n"), HasSubstr("mini.toml: empty scenario file"));
}

TEST(ScenarioFile, MissingFileIsReported) {
  try {
    ReadScenarioFile("/nonexistent/x.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/x.toml: cannot open scenario file"));
  }
}

TEST(ScenarioFile, NonMonotonicHardnessTableIsRefused) {
  const std::string text = Replace(kMinimal, "hardness_temperature_c = [20.0, 80.0]",
                                   "hardness_temperature_c = [20.0, 20.0]");
  const std::string msg = ErrorOf(text);
  EXPECT_THAT(msg, HasSubstr("key 'rubber'"));
  EXPECT_THAT(msg, HasSubstr("strictly increasing"));
}

TEST(ScenarioFile, PhaseReferencingMissingProfileIsRefused) {
  const std::string text = Replace(kMinimal, "duration_s = 10.0", "profile = \"ghost\"");
  EXPECT_THAT(ErrorOf(text), HasSubstr("key 'phase[0].profile': no [profile.ghost]"));
}

TEST(ScenarioFile, ProfileSegmentsAreConvertedInTheChannelUnit) {
  const std::string text = kMinimal + R"(
[profile.cycle]
channel = "speed_kmh"
initial = 18.0
repeat = 2
segments = [ { ramp_to = 36.0, duration_s = 5.0 }, { hold_s = 1.0 } ]
)";
  const Scenario s = ParseScenario(text, "mini.toml", "");
  ASSERT_EQ(s.profiles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.profiles[0].initial, 5.0);
  EXPECT_DOUBLE_EQ(s.profiles[0].segments[0].target, 10.0);
  EXPECT_EQ(s.profiles[0].segments[1].kind, common::ProfileSegment::Kind::kHold);
}

}  // namespace
}  // namespace tirewear::io
