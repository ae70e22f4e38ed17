#pragma once
// Shared by the command-line tests (cli_*_test.cc): run the built binary, read a file back, a
// fresh temporary folder per test, and the small tire the flat-track test scenarios use.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifndef TIREWEAR_BINARY
#define TIREWEAR_BINARY "tirewear"
#endif

namespace tirewear::cli_test {

namespace fs = std::filesystem;

struct Outcome {
  int status = 0;
  std::string output;  // stdout and stderr together
};

/// Runs `tirewear ARGS` (in `cwd` when given) under coreutils `timeout` (120 s unless given):
/// the guard turns a hang into exit 124, so an exit-code assertion fails; it asserts no speed.
inline Outcome Tirewear(const std::string& args, const std::string& cwd = "", int timeout_s = 120) {
  std::string cmd = "timeout " + std::to_string(timeout_s) + " " + std::string(TIREWEAR_BINARY) +
                    " " + args + " 2>&1";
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

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The 1-based line of the first occurrence of `needle` in `text` (the line an error names).
inline int LineIn(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

/// The [rig] of the small test scenarios: the flat track at 4000 N, 36 km/h, 2 deg slip angle.
inline constexpr const char* kFlatTrackRig = R"([rig]
type = "flat_track"
load_n = 4000.0
speed_kmh = 36.0
slip_angle_deg = 2.0
)";

/// A fixture with an empty folder dir_ (tirewear_<suite>_<test>_<pid> under the temp
/// directory), removed after the test.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id keeps two builds testing at once (two checkouts, CI beside a developer)
    // out of each other's directories.
    dir_ = fs::temp_directory_path() / ("tirewear_" + std::string(info->test_suite_name()) + "_" +
                                        info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  /// `tirewear run` on `text` exits 2 with "FILE:LINE: key 'KEY': WHAT", LINE that of `at`, and
  /// writes no results.
  void ExpectRefused(const std::string& text, const std::string& at, const std::string& key,
                     const std::string& what) {
    const fs::path p = Write("s.toml", text);
    const Outcome o = Tirewear("run " + p.string(), dir_.string());
    EXPECT_EQ(o.status, 2) << o.output;
    EXPECT_THAT(o.output, ::testing::HasSubstr(p.string() + ":" + std::to_string(LineIn(text, at)) +
                                               ": key '" + key + "': " + what));
    EXPECT_FALSE(fs::exists(dir_ / "results"));
  }
  fs::path dir_;
};

/// The [tire] section of the test scenarios: a 300 mm, 200 mm wide tire (no particular tire;
/// the tests check messages, files and exit codes, not wear figures).
inline constexpr const char* kSmallTire = R"([tire]
unloaded_radius_mm = 300.0
tread_width_mm = 200.0
tread_depth_mm = 8.0
tread_density_kg_m3 = 1150.0
vertical_stiffness_base_n_per_mm = 250.0
num_strips = 8
pressure_kpa = 250.0
)";

/// Their [thermal] and [wear] sections.
inline constexpr const char* kSmallTireThermalWear = R"([thermal]
surface_heat_capacity_j_per_k = 200.0
bulk_heat_capacity_j_per_k = 2000.0
gas_heat_capacity_j_per_k = 1000.0
air_conductance_w_per_k = 5.0
surface_bulk_conductance_w_per_k = 20.0
bulk_gas_conductance_w_per_k = 5.0
[wear]
law = "energy"
energy_coefficient_mm3_per_j = 0.05
)";

/// Their [rubber], [thermal] and [wear] sections.
inline const std::string kSmallTireRubber = std::string(R"([rubber]
hardness_temperature_c = [20.0, 80.0]
hardness_shore_a = [65.0, 60.0]
)") + kSmallTireThermalWear;

}  // namespace tirewear::cli_test
