#include "tirewear/io/scenario_file.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "tirewear/common/data_dir.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/sweep_file.h"
#include "tirewear/sim/run_budget.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif
#ifndef TIREWEAR_DEFAULT_DATA_DIR
#define TIREWEAR_DEFAULT_DATA_DIR ""
#endif

namespace tirewear::io {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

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
  EXPECT_THAT(ErrorOf(text),
              HasSubstr("key 'rig.load_n': expected a finite positive number, got nan"));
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

// ---- issue 8: every value checked after its conversion to SI, physical ranges, unused keys,
// bounds before allocating, safe names. Each expected message is the one issue 8 asks for:
// file, line and key, and what was expected. Line numbers are found in the text itself.

/// 1-based line of the first occurrence of `needle` in `text`.
int LineIn(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

/// The exact message for `line_text` replacing `from` in kMinimal: "mini.toml:L: key 'K': W".
void ExpectError(const std::string& text, const std::string& at, const std::string& key,
                 const std::string& what) {
  EXPECT_EQ(ErrorOf(text), fmt::format("mini.toml:{}: key '{}': {}", LineIn(text, at), key, what));
}

TEST(ScenarioFileRanges, KilometresThatOverflowInSiAreNotFinite) {
  // 1e308 km = 1e311 m is inf in double (DBL_MAX = 1.8e308): refused after the conversion.
  const std::string text = kMinimal + "\n[projection]\ntarget_distance_km = 1e308\n";
  ExpectError(text, "target_distance_km", "projection.target_distance_km",
              "expected a finite number >= 0, got 1e+308 (not finite after conversion to SI)");
}

TEST(ScenarioFileRanges, InfinityIsRefused) {
  const std::string text = Replace(kMinimal, "load_n = 4000.0", "load_n = inf");
  ExpectError(text, "load_n", "rig.load_n", "expected a finite positive number, got inf");
}

TEST(ScenarioFileRanges, TemperatureBelowAbsoluteZeroIsRefused) {
  // -300 C = -26.85 K: below absolute zero (0 K = -273.15 C).
  const std::string text =
      Replace(kMinimal, "[thermal]\n", "[thermal]\nambient_temperature_c = -300.0\n");
  ExpectError(text, "ambient_temperature_c", "thermal.ambient_temperature_c",
              "expected a temperature above -273.15 C (absolute zero), got -300");
  const std::string table = Replace(kMinimal, "[20.0, 80.0]", "[-280.0, 80.0]");
  ExpectError(table, "hardness_temperature_c", "rubber.hardness_temperature_c[0]",
              "expected a temperature above -273.15 C (absolute zero), got -280");
  // -273 C is 0.15 K: a temperature.
  EXPECT_NO_THROW(
      ParseScenario(Replace(kMinimal, "[thermal]\n", "[thermal]\nambient_temperature_c = -273.0\n"),
                    "mini.toml", ""));
}

TEST(ScenarioFileRanges, SlipAngleBeyondTheSmallAngleKinematicsIsRefused) {
  // Issue 8: 89 deg gave a 29,563 C tread. The bound is 30 deg (io/value_check.h).
  const std::string text = Replace(kMinimal, "slip_angle_deg = 2.0", "slip_angle_deg = 89.0");
  ExpectError(text, "slip_angle_deg", "rig.slip_angle_deg",
              "expected an angle within +-30 deg (the brush patch uses small-angle slip "
              "kinematics), got 89");
  const std::string phase = kMinimal + "slip_angle_deg = -31.0\n";
  ExpectError(phase, "slip_angle_deg = -31", "phase[0].slip_angle_deg",
              "expected an angle within +-30 deg (the brush patch uses small-angle slip "
              "kinematics), got -31");
  // The bound itself is accepted.
  const Scenario s =
      ParseScenario(Replace(kMinimal, "slip_angle_deg = 2.0", "slip_angle_deg = -30.0"), "m", "");
  EXPECT_NEAR(s.rig.slip_angle, -30.0 * M_PI / 180.0, 1e-15);
}

TEST(ScenarioFileRanges, CamberBeyondFifteenDegreesIsRefused) {
  const std::string text =
      Replace(kMinimal, "slip_angle_deg = 2.0", "slip_angle_deg = 2.0\ncamber_deg = 16.0");
  ExpectError(text, "camber_deg", "rig.camber_deg",
              "expected a camber within +-15 deg (the range the brush model supports), got 16");
  const std::string phase = kMinimal + "camber_deg = -20.0\n";
  ExpectError(phase, "camber_deg", "phase[0].camber_deg",
              "expected a camber within +-15 deg (the range the brush model supports), got -20");
}

TEST(ScenarioFileRanges, SlipRatioAtOrBelowMinusOneIsRefused) {
  // kappa = -1: a locked wheel; the slip ratio must lie above it, and at most 1.
  const std::string what = "expected a slip ratio above -1 (a locked wheel) and at most 1, got ";
  ExpectError(kMinimal + "slip_ratio = -1.0\n", "slip_ratio", "phase[0].slip_ratio", what + "-1");
  ExpectError(Replace(kMinimal, "speed_kmh = 36.0", "speed_kmh = 36.0\nslip_ratio = 1.5"),
              "slip_ratio", "rig.slip_ratio", what + "1.5");
  EXPECT_NO_THROW(ParseScenario(kMinimal + "slip_ratio = -0.99\n", "mini.toml", ""));
}

TEST(ScenarioFileRanges, DepthsMustLieWithinTheTread) {
  // tread_depth_mm = 8 in kMinimal.
  const std::string min_depth =
      Replace(kMinimal, "energy_coefficient_mm3_per_j = 0.01",
              "energy_coefficient_mm3_per_j = 0.01\nmin_tread_depth_mm = 9.0");
  ExpectError(min_depth, "min_tread_depth_mm", "wear.min_tread_depth_mm",
              "expected a depth below tire.tread_depth_mm = 8 mm, got 9 mm");
  const std::string equal =
      Replace(kMinimal, "energy_coefficient_mm3_per_j = 0.01",
              "energy_coefficient_mm3_per_j = 0.01\nmin_tread_depth_mm = 8.0");
  ExpectError(equal, "min_tread_depth_mm", "wear.min_tread_depth_mm",
              "expected a depth below tire.tread_depth_mm = 8 mm, got 8 mm");
  const std::string step = Replace(kMinimal, "energy_coefficient_mm3_per_j = 0.01",
                                   "energy_coefficient_mm3_per_j = 0.01\nstep_depth_mm = 8.5");
  ExpectError(step, "step_depth_mm", "wear.step_depth_mm",
              "expected a depth at most tire.tread_depth_mm = 8 mm, got 8.5 mm");
}

TEST(ScenarioFileRanges, IntegersMustFitAndBeIntegers) {
  const std::string bound = "expected an integer in [2, 1000000000], got ";
  ExpectError(kMinimal + "\n[contact_patch]\nnum_elements = 2.5\n", "num_elements",
              "contact_patch.num_elements", bound + "2.5 (not an integer)");
  // 2^32 + 50 would truncate to 50 in a 32-bit int.
  ExpectError(kMinimal + "\n[contact_patch]\nnum_elements = 4294967346\n", "num_elements",
              "contact_patch.num_elements", bound + "4294967346");
  ExpectError(Replace(kMinimal, "pressure_kpa = 250.0", "pressure_kpa = 250.0\nnum_strips = 0"),
              "num_strips", "tire.num_strips", "expected an integer in [1, 1000000000], got 0");
  ExpectError(Replace(kMinimal, "law = \"energy\"", "law = \"energy\"\nnum_sectors = 1e3"),
              "num_sectors", "wear.num_sectors",
              "expected an integer in [1, 1000000000], got 1000 (not an integer)");
}

TEST(ScenarioFileRanges, ProfileChannelsKeepTheirPhysicalRange) {
  const std::string text = kMinimal + R"(
[profile.steer]
channel = "slip_angle_deg"
initial = 0.0
segments = [ { ramp_to = 45.0, duration_s = 5.0 } ]
)";
  ExpectError(text, "ramp_to", "profile.steer.segments[0].ramp_to",
              "expected an angle within +-30 deg (the brush patch uses small-angle slip "
              "kinematics), got 45");
}

TEST(ScenarioFileBudget, TinyTimeStepIsRefusedNamingTheKeyAndTheBound) {
  // Issue 8: 1e-12 s overflowed the int step count. 10 s / 1e-12 s = 1e13 steps > 1e10.
  const std::string text = kMinimal + "\n[simulation]\ntime_step_s = 1e-12\n";
  ExpectError(text, "time_step_s", "simulation.time_step_s",
              "the run needs about 1e+13 integration steps, above simulation.max_steps = 1e+10");
}

TEST(ScenarioFileBudget, HundredMillionElementsAreRefusedBeforeAllocating) {
  const std::string text = kMinimal + "\n[contact_patch]\nnum_elements = 100000000\n";
  const std::string msg = ErrorOf(text);
  EXPECT_THAT(msg, HasSubstr(fmt::format("mini.toml:{}: key 'contact_patch.num_elements': the "
                                         "run needs about ",
                                         LineIn(text, "num_elements"))));
  EXPECT_THAT(msg, HasSubstr("above simulation.max_memory_mb = 4096"));
}

TEST(ScenarioFileBudget, PatchMemoryGrowsLinearlyWithTheElements) {
  // The counted arrays (sim/run_budget.h): 4 doubles per element of the N_y x N_x grid, one
  // wheel on the flat track. Doubling N_x adds 4 * N_y * N_x * 8 bytes, N_y = 22 by default.
  const Scenario a = ParseScenario(kMinimal + "\n[contact_patch]\nnum_elements = 1000\n", "m", "");
  const Scenario b = ParseScenario(kMinimal + "\n[contact_patch]\nnum_elements = 2000\n", "m", "");
  const sim::RunBudget ba = sim::EstimateRunBudget(a), bb = sim::EstimateRunBudget(b);
  EXPECT_DOUBLE_EQ(bb.patch_bytes - ba.patch_bytes, 4.0 * 22 * 1000 * 8);
  EXPECT_DOUBLE_EQ(bb.timeseries_bytes, ba.timeseries_bytes);
  // 10 s at dt = 0.1 s: 100 steps.
  EXPECT_DOUBLE_EQ(ba.steps, 100.0);
}

TEST(ScenarioFileBudget, TheMemoryBoundIsSettable) {
  // 100000 elements x 22 strips x 4 doubles = 70.4 MB > 1 MiB, < 4096 MiB.
  const std::string big = kMinimal + "\n[contact_patch]\nnum_elements = 100000\n";
  EXPECT_NO_THROW(ParseScenario(big, "mini.toml", ""));
  const std::string text = big + "\n[simulation]\nmax_memory_mb = 1.0\n";
  EXPECT_THAT(ErrorOf(text), HasSubstr("key 'contact_patch.num_elements': the run needs about 0.1 "
                                       "GB (an estimate of its state and records), above "
                                       "simulation.max_memory_mb = 1"));
  ExpectError(kMinimal + "\n[simulation]\nmax_memory_mb = 0.0\n", "max_memory_mb",
              "simulation.max_memory_mb", "expected a positive number, got 0");
}

TEST(ScenarioFileBudget, TheTimeSeriesRateDrivesItsMemory) {
  // 10 s at 1e9 Hz: 1e10 rows of 16 doubles.
  const std::string text = kMinimal + "\n[output]\ntimeseries_rate_hz = 1e9\n";
  EXPECT_THAT(ErrorOf(text),
              HasSubstr(fmt::format("mini.toml:{}: key 'output.timeseries_rate_hz': the run needs",
                                    LineIn(text, "timeseries_rate_hz"))));
}

TEST(ScenarioFileBudget, AFortyThousandKilometreProjectionAndATwentyKilometreRoadAreNotRefused) {
  // scenarios/rear_axle_series.toml projects to 40,000 km (issue 8: such a run is legitimate);
  // its road made 20 km long at the shipped 50 mm step.
  const std::string path = TIREWEAR_SOURCE_DIR "/scenarios/rear_axle_series.toml";
  const Scenario s = ReadScenarioFile(path);
  EXPECT_DOUBLE_EQ(s.projection.target_distance, 40000e3);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string road = Replace(ss.str(), "length_m = 1000.0", "length_m = 20000.0");
  const Scenario r = ParseScenario(road, path, TIREWEAR_SOURCE_DIR "/scenarios");
  EXPECT_DOUBLE_EQ(r.rig.road.length, 20000.0);
  EXPECT_LT(sim::EstimateRunBudget(r).bytes, r.simulation.max_memory_mb * 1024 * 1024);
}

TEST(ScenarioFileUnusedKeys, SlipRatioOnTheDrumIsRefused) {
  const std::string path = TIREWEAR_SOURCE_DIR "/scenarios/r25b_drum.toml";
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text =
      Replace(ss.str(), "slip_angle_deg = 0.0", "slip_angle_deg = 0.0\nslip_ratio = 0.05");
  try {
    ParseScenario(text, "drum.toml", TIREWEAR_SOURCE_DIR "/scenarios");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              fmt::format("drum.toml:{}: key 'rig.slip_ratio': not used by rig.type = \"drum\" "
                          "(the drum rig takes its speed from the phase's profile or trace and "
                          "solves the slip ratio for the drum's force demand)",
                          LineIn(text, "slip_ratio")));
  }
}

TEST(ScenarioFileUnusedKeys, KeysOfAnotherRigOrModelAreRefused) {
  ExpectError(Replace(kMinimal, "load_n = 4000.0", "load_n = 4000.0\ndrum_diameter_mm = 500.0"),
              "drum_diameter_mm", "rig.drum_diameter_mm",
              "not used by rig.type = \"flat_track\" (only the drum rig has a drum and its "
              "road-load demand)");
  ExpectError(kMinimal + "\n[road]\ntype = \"flat\"\n", "[road]", "road",
              "not used by rig.type = \"flat_track\" (only the rear axle runs on a [road])");
  ExpectError(kMinimal + "\n[friction]\nmodel = \"constant\"\nmu_0 = 1.2\n", "mu_0",
              "friction.mu_0",
              "not used by friction.model = \"constant\" (mu and the pressure factor only)");
  ExpectError(Replace(kMinimal, "law = \"energy\"", "law = \"energy\"\narchard_k = 1e-3"),
              "archard_k", "wear.archard_k", "not used by wear.law = \"energy\"");
  ExpectError(kMinimal + "\n[projection]\nmax_update_depth_mm = 0.1\n", "max_update_depth_mm",
              "projection.max_update_depth_mm",
              "not used while projection.target_distance_km = 0 (the projection is off)");
  ExpectError(
      Replace(kMinimal, "[thermal]\n", "[thermal]\nmodel = \"trace\"\ntrace_file = \"t.csv\"\n"),
      // toml++ keeps a table's keys sorted: the first unused one is reported.
      "air_conductance_w_per_k", "thermal.air_conductance_w_per_k",
      "not used by thermal.model = \"trace\" (the measured temperature replaces the "
      "thermal model)");
}

TEST(ScenarioFileNames, NamesThatFormPathsAreRefused) {
  const auto name = [&](const std::string& n) {
    return Replace(kMinimal, "name = \"mini\"", "name = " + n);
  };
  const std::string dots = "expected a name without '..' (it forms a path under results/)";
  ExpectError(name("\"../../x\""), "name =", "scenario.name", dots);
  ExpectError(name("\"a/b\""), "name =", "scenario.name",
              "expected a name without '/' or '\\' (it forms one folder under results/)");
  ExpectError(name("'a\\b'"), "name =", "scenario.name",
              "expected a name without '/' or '\\' (it forms one folder under results/)");
  ExpectError(name("\".hidden\""), "name =", "scenario.name",
              "expected a name that does not start with '.' (a hidden path)");
  ExpectError(name("\"\""), "name =", "scenario.name", "expected a non-empty name");
  ExpectError(name("\"a\\u0007b\""), "name =", "scenario.name",
              "expected a name without control characters");
  ExpectError(Replace(kMinimal, "name = \"abrasion\"", "name = \"../p\""), "name = \"../p\"",
              "phase[0].name", dots);
}

TEST(ScenarioFileOutput, TimeSeriesRateZeroMeansNone) {
  const Scenario s = ParseScenario(kMinimal + "\n[output]\ntimeseries_rate_hz = 0.0\n", "m", "");
  EXPECT_EQ(s.output.timeseries_rate, 0.0);
  EXPECT_EQ(sim::EstimateRunBudget(s).timeseries_bytes, 0.0);
}

TEST(ScenarioFileDump, WritesOnlyUsedKeysWithCommentsAndNoOutputDirectory) {
  const Scenario s = ReadScenarioFile(TIREWEAR_SOURCE_DIR "/scenarios/r25b_drum.toml");
  const std::string dumped = WriteScenario(s);
  // The drum rig reads no slip ratio or speed, and has no [road].
  const std::string rig = dumped.substr(dumped.find("[rig]"));
  EXPECT_THAT(rig.substr(0, rig.find("\n[", 1)), Not(HasSubstr("slip_ratio")));
  EXPECT_THAT(rig.substr(0, rig.find("\n[", 1)), Not(HasSubstr("speed_kmh")));
  EXPECT_THAT(dumped, Not(HasSubstr("[road]")));
  // Each key after its description and unit, with the file's own note (its source or
  // ESTIMATE label) kept at the end of the line as the file had it.
  EXPECT_THAT(dumped, HasSubstr("# R0, unloaded radius [mm]\nunloaded_radius_mm = 228.6  # 18.0 in "
                                "overall diameter\n"));
  EXPECT_THAT(dumped,
              HasSubstr("tread_width_mm = 152.4  # ESTIMATE: 6.0 in nominal tread width\n"));
  EXPECT_THAT(dumped, HasSubstr("\n# directory = 'results/r25b_drum'"));
  EXPECT_THAT(dumped, Not(HasSubstr("\ndirectory =")));
}

// Issue 8: the dump dropped every ESTIMATE label. Every key line of the shipped file that
// carries one (an end-of-line comment naming ESTIMATE) still does in the dump, for every key
// the drum uses.
TEST(ScenarioFileDump, KeepsEveryEstimateLabelOfTheFilesKeyLines) {
  const std::string path = TIREWEAR_SOURCE_DIR "/scenarios/r25b_drum.toml";
  const std::string dumped = WriteScenario(ReadScenarioFile(path));
  std::ifstream in(path);
  std::string line;
  int labelled = 0;
  while (std::getline(in, line)) {
    const auto hash = line.find("# ESTIMATE");
    if (line.empty() || line[0] == '#' || hash == std::string::npos) continue;
    const std::string key = line.substr(0, line.find(" ="));
    const std::string note = line.substr(hash);
    EXPECT_THAT(dumped, HasSubstr(key + " = ")) << key;
    EXPECT_THAT(dumped, HasSubstr("  " + note + "\n")) << key;
    ++labelled;
  }
  EXPECT_GE(labelled, 10);  // the file labels more than ten of its values ESTIMATE
}

TEST(ScenarioFileDump, EveryShippedScenarioLoadsAndRoundTripsByteIdentically) {
  // dump -> parse -> dump is byte-identical (the dump holds resolved paths: base_dir "").
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(TIREWEAR_SOURCE_DIR "/scenarios")) {
    if (entry.path().extension() != ".toml") continue;
    // A scenario that names the external data directory ("data:cycles/...") needs its file.
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string::size_type at = text.str().find("\"data:");
    if (at != std::string::npos) {
      const std::string rel = text.str().substr(at + 6, text.str().find('"', at + 1) - at - 6);
      if (common::DataFile(rel, TIREWEAR_DEFAULT_DATA_DIR).empty()) {
        std::cout << "skipped " << entry.path() << ": " << rel << " not in the data directory\n";
        continue;
      }
    }
    const Scenario a = ReadRunnableScenario(entry.path().string());
    const std::string d1 = WriteScenario(a);
    const std::string d2 = WriteScenario(ParseScenario(d1, "dump.toml", ""));
    EXPECT_EQ(d1, d2) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 8);  // 3 scenarios and 5 sweeps shipped
}

}  // namespace
}  // namespace tirewear::io

namespace tirewear::io {
namespace {

// Issue 9's brush structure keys: the contact-length law, the carcass in series per direction,
// the friction ellipse.
TEST(ScenarioFileBrushStructure, ReadsTheKeysInSi) {
  std::string text = Replace(kMinimal, "pressure_kpa = 250.0\n",
                             "pressure_kpa = 250.0\ncontact_length = \"swift\"\n"
                             "contact_length_sqrt_coefficient = 0.6\n"
                             "contact_length_linear_coefficient = 0.8\n"
                             "[contact_patch]\ncarcass_stiffness_y_mpa_per_m = 40.0\n"
                             "carcass_slip_stiffness_x_kn = 300.0\n"
                             "carcass_slip_stiffness_y_kn_per_rad = 90.0\n"
                             "[friction]\nmu = 1.1\nlateral_ratio = 0.9\n");
  const Scenario s = ParseScenario(text, "mini.toml", "");
  EXPECT_EQ(s.corner.structure.contact_length, tire::ContactLengthModel::kSwift);
  EXPECT_DOUBLE_EQ(s.corner.structure.contact_length_sqrt, 0.6);
  EXPECT_DOUBLE_EQ(s.corner.structure.contact_length_linear, 0.8);
  EXPECT_DOUBLE_EQ(s.corner.carcass_stiffness_y, 40e6);        // MPa/m -> N/m^3
  EXPECT_DOUBLE_EQ(s.corner.carcass_slip_stiffness_x, 300e3);  // kN -> N
  EXPECT_DOUBLE_EQ(s.corner.carcass_slip_stiffness_y, 90e3);   // kN/rad -> N/rad
  EXPECT_DOUBLE_EQ(s.corner.friction.lateral_ratio, 0.9);
  const std::string dumped = WriteScenario(s);
  EXPECT_EQ(WriteScenario(ParseScenario(dumped, "d.toml", "")), dumped);
  EXPECT_THAT(dumped, HasSubstr("contact_length = \"swift\""));
}

TEST(ScenarioFileBrushStructure, SwiftCoefficientsWithTheChordAreRefused) {
  const std::string text = Replace(kMinimal, "pressure_kpa = 250.0\n",
                                   "pressure_kpa = 250.0\ncontact_length_sqrt_coefficient = 0.6\n");
  EXPECT_THAT(ErrorOf(text), HasSubstr("not used unless tire.contact_length = \"swift\""));
  const std::string none = Replace(kMinimal, "pressure_kpa = 250.0\n",
                                   "pressure_kpa = 250.0\ncontact_length = \"swift\"\n");
  EXPECT_THAT(ErrorOf(none), HasSubstr("contact_length_sqrt"));
  const std::string ratio =
      Replace(kMinimal, "[rig]", "[friction]\nmu = 1.0\nlateral_ratio = -0.5\n[rig]");
  EXPECT_THAT(ErrorOf(ratio), HasSubstr("key 'friction.lateral_ratio'"));
}

}  // namespace
}  // namespace tirewear::io
