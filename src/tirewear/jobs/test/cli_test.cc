// The tirewear command line: bad input exits non-zero with a message naming the file, the
// line and the key; good input gives byte-identical result files run after run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#ifndef TIREWEAR_BINARY
#define TIREWEAR_BINARY "tirewear"
#endif
#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Outcome {
  int status = 0;
  std::string output;  // stdout and stderr together
};

Outcome Tirewear(const std::string& args, const std::string& cwd = "") {
  std::string cmd = std::string(TIREWEAR_BINARY) + " " + args + " 2>&1";
  if (!cwd.empty()) cmd = "cd '" + cwd + "' && " + cmd;
  Outcome o;
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) o.output.append(buf, n);
  const int st = pclose(pipe);
  o.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return o;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tirewear_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  /// A flat-track scenario whose phase reads trace.csv beside it.
  std::string Scenario(const std::string& rig_extra = "") {
    return R"([scenario]
name = "cli"
[tire]
unloaded_radius_mm = 300.0
tread_width_mm = 200.0
tread_depth_mm = 8.0
tread_density_kg_m3 = 1150.0
vertical_stiffness_base_n_per_mm = 250.0
num_strips = 8
pressure_kpa = 250.0
[contact_patch]
num_elements = 20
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
slip_angle_deg = 2.0
)" + rig_extra +
           R"(
[[phase]]
name = "p1"
trace_file = "trace.csv"
)";
  }
  fs::path dir_;
};

TEST_F(Cli, MalformedTomlLineExitsWithFileAndLine) {
  std::string text = Scenario();
  text.replace(text.find("load_n = 4000.0"), 15, "load_n 4000.0");
  const fs::path p = Write("s.toml", text);
  const Outcome o = Tirewear("run " + p.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr(p.string() + ":28"));
  EXPECT_THAT(o.output, HasSubstr("malformed TOML"));
}

TEST_F(Cli, UnknownKeyExitsNamingTheKey) {
  const fs::path p = Write("s.toml", Scenario("wheel_mass_kg = 10.0"));
  const Outcome o = Tirewear("run " + p.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr(p.string() + ":30: key 'rig.wheel_mass_kg': unknown key"));
}

TEST_F(Cli, MissingRequiredKeyExitsNamingTheKey) {
  std::string text = Scenario();
  text.erase(text.find("tread_depth_mm = 8.0\n"), 21);
  const fs::path p = Write("s.toml", text);
  const Outcome o = Tirewear("run " + p.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("key 'tire.tread_depth_mm': missing required key"));
}

TEST_F(Cli, NegativeLoadExits) {
  std::string text = Scenario();
  text.replace(text.find("load_n = 4000.0"), 15, "load_n = -1.0");
  const fs::path p = Write("s.toml", text);
  const Outcome o = Tirewear("run " + p.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output,
              HasSubstr(p.string() + ":28: key 'rig.load_n': expected a positive number"));
}

TEST_F(Cli, NanInTraceExitsWithLineAndChannel) {
  const fs::path p = Write("s.toml", Scenario());
  Write("trace.csv", "time_s,speed_kmh\n0,36\n1,nan\n2,36\n");
  const Outcome o = Tirewear("run " + p.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr((dir_ / "trace.csv").string() + ":3"));
  EXPECT_THAT(o.output, HasSubstr("speed_kmh"));
}

TEST_F(Cli, NonMonotonicTimeInTraceExits) {
  const fs::path p = Write("s.toml", Scenario());
  Write("trace.csv", "time_s,speed_kmh\n0,36\n2,36\n1,36\n");
  const Outcome o = Tirewear("run " + p.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr((dir_ / "trace.csv").string() + ":4"));
  EXPECT_THAT(o.output, HasSubstr("time must increase strictly"));
}

TEST_F(Cli, EmptyTraceFileExits) {
  const fs::path p = Write("s.toml", Scenario());
  Write("trace.csv", "");
  const Outcome o = Tirewear("run " + p.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr((dir_ / "trace.csv").string()));
  EXPECT_THAT(o.output, HasSubstr("empty file"));
}

TEST_F(Cli, BadRunLeavesNoResultFiles) {
  const fs::path p = Write("s.toml", Scenario());
  Write("trace.csv", "time_s,speed_kmh\n0,36\n1,-5\n");
  const Outcome o = Tirewear("run " + p.string() + " --output " + (dir_ / "out").string());
  EXPECT_NE(o.status, 0);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(Cli, TwoRunsGiveByteIdenticalFiles) {
  const fs::path p = Write("s.toml", Scenario());
  Write("trace.csv", "time_s,speed_kmh\n0,20\n5,60\n10,40\n");
  ASSERT_EQ(Tirewear("run " + p.string() + " -o " + (dir_ / "a").string()).status, 0);
  ASSERT_EQ(Tirewear("run " + p.string() + " -o " + (dir_ / "b").string()).status, 0);
  for (const char* f : {"summary.json", "timeseries.csv", "wear_profile.csv"}) {
    const std::string a = ReadFile(dir_ / "a" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, ReadFile(dir_ / "b" / f)) << f;
  }
  EXPECT_THAT(ReadFile(dir_ / "a" / "summary.json"), HasSubstr("\"mass_loss_g\""));
}

TEST_F(Cli, DefaultRunUsesTheEmbeddedDrumScenario) {
  const Outcome o = Tirewear("run", dir_.string());
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("WT3"));
  const std::string summary = ReadFile(dir_ / "results" / "r25b_drum" / "summary.json");
  EXPECT_THAT(summary, HasSubstr("\"name\": \"total\""));
  EXPECT_THAT(summary, HasSubstr("\"min_hardness_shore_a\""));
}

TEST_F(Cli, DumpScenarioPrintsEveryResolvedDefault) {
  const Outcome o = Tirewear("run --dump-scenario");
  ASSERT_EQ(o.status, 0);
  EXPECT_THAT(
      o.output,
      HasSubstr("[contact_patch]\n# N_x, elements along each strip [-]\nnum_elements = 50"));
  EXPECT_THAT(o.output, HasSubstr("slip_force_tolerance_n = "));
  // The dump is itself a valid scenario.
  const fs::path p = Write("dumped.toml", o.output);
  EXPECT_EQ(Tirewear("run --dump-scenario " + p.string()).output, o.output);
}

// `tirewear sweep`: relative trace paths resolve against the scenario file, not the working
// directory; the best case is the one with the least wear (the smaller slip angle).
TEST_F(Cli, SweepWritesTheTableTheCsvAndEveryCase) {
  const fs::path p = Write("s.toml", Scenario() + R"(
[sweep]
mode = "list"
[sweep.values]
"rig.slip_angle_deg" = [3.0, 1.0]
)");
  Write("trace.csv", "time_s,speed_kmh\n0,36\n5,36\n");
  fs::create_directories(dir_ / "elsewhere");
  const Outcome o = Tirewear("sweep " + p.string() + " --threads 2", (dir_ / "elsewhere").string());
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("cli: 2 cases (list), 2 threads"));
  EXPECT_THAT(o.output,
              HasSubstr("best (min total.mass_loss_g): case 001 (rig.slip_angle_deg = 1)"));
  const fs::path out = dir_ / "elsewhere" / "results" / "cli_sweep";
  EXPECT_THAT(ReadFile(out / "sweep.csv"), HasSubstr("\n1,1,ok,\"\","));
  for (const char* c : {"case_000", "case_001"}) {
    for (const char* f : {"scenario.toml", "summary.json", "timeseries.csv", "wear_profile.csv"}) {
      EXPECT_TRUE(fs::exists(out / c / f)) << c << "/" << f;
    }
  }
  EXPECT_THAT(ReadFile(out / "case_001" / "summary.json"),
              HasSubstr("\"scenario\": \"cli_case001\""));
}

TEST_F(Cli, SweepWithAFailingCaseExitsZeroAndCountsTheFailures) {
  const fs::path p = Write("s.toml", Scenario() + R"(
[sweep]
mode = "list"
[sweep.values]
"rig.load_n" = [4000.0, -1.0]
)");
  Write("trace.csv", "time_s,speed_kmh\n0,36\n5,36\n");
  const Outcome o = Tirewear("sweep " + p.string() + " --threads 1 -o " + (dir_ / "out").string());
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("case 001 failed: " + (dir_ / "out" / "case_001").string()));
  EXPECT_THAT(o.output, HasSubstr("key 'rig.load_n': expected a positive number, got -1"));
  EXPECT_THAT(o.output, HasSubstr("1 of 2 cases failed"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "case_000" / "summary.json"));
}

TEST_F(Cli, BadSweepExitsTwoNamingTheLineAndKey) {
  const std::string text = Scenario() + "\n[sweep]\n[sweep.values]\n\"rig.lod_n\" = [1.0]\n";
  const fs::path p = Write("s.toml", text);
  const Outcome o = Tirewear("sweep " + p.string() + " -o " + (dir_ / "out").string());
  EXPECT_EQ(o.status, 2);
  const int line =
      1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("\"rig.lod_n"), '\n'));
  EXPECT_THAT(o.output, HasSubstr(p.string() + ":" + std::to_string(line) +
                                  ": key 'rig.lod_n': unknown key"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace

namespace {

class CliCalibrate : public Cli {};

TEST_F(CliCalibrate, FitsThePhaseMassAndWritesTheCalibratedScenario) {
  const fs::path out = dir_ / "cal";
  const Outcome o = Tirewear("calibrate " TIREWEAR_SOURCE_DIR
                             "/scenarios/r25b_drum.toml --phase WT1 --mass-g 0.5 -o " +
                             out.string());
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("WT1 predicted per tire 0.5000 g"));
  // The written scenario reproduces the fitted mass when run.
  const fs::path written = out / "r25b_drum_calibrated.toml";
  ASSERT_TRUE(fs::exists(written));
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_NEAR(summary["tires"][0]["phases"][0]["mass_loss_g"].get<double>(), 0.5, 0.5e-6);
}

TEST_F(CliCalibrate, NeedsAPhaseAndMassOrAProjectedMass) {
  const Outcome o = Tirewear("calibrate " TIREWEAR_SOURCE_DIR "/scenarios/r25b_drum.toml");
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("--phase and --mass-g, or --projected-mass-g"));
}

}  // namespace
