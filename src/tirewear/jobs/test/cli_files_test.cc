// The command line on hostile input files (issue 8, item 5): /dev/zero, a FIFO or a directory
// given as the scenario, a sweep, or a file that a scenario names exits 2 at once with a
// message naming the file and the key; a trace that points at another file (/etc/passwd) does
// not have that file's content echoed. Every command runs under coreutils `timeout 120`: the
// guard turns a hang into exit 124 (so the exit-code assertion fails) and asserts no speed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using tirewear::cli_test::Outcome;
using tirewear::cli_test::ReadFile;
using tirewear::cli_test::Tirewear;

class CliFiles : public tirewear::cli_test::TempDirTest {
 protected:
  fs::path Fifo(const std::string& name) {
    const fs::path p = dir_ / name;
    EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0);
    return p;
  }
  /// A flat-track scenario (as in cli_test.cc) whose one phase reads `trace`.
  static std::string Scenario(const std::string& trace) {
    return R"([scenario]
name = "cli_files"
)" + std::string(tirewear::cli_test::kSmallTire) +
           R"([contact_patch]
num_elements = 20
)" + std::string(tirewear::cli_test::kSmallTireRubber) +
           R"([rig]
type = "flat_track"
load_n = 4000.0
slip_angle_deg = 2.0
[[phase]]
name = "p1"
trace_file = ")" +
           trace + "\"\n";
  }
};

TEST_F(CliFiles, DevZeroAsScenarioExits2) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero here";
  const Outcome o = Tirewear("run /dev/zero");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr("/dev/zero: not a regular file (a character device): expected "
                                  "a scenario file (TOML)"));
}

TEST_F(CliFiles, FifoAsScenarioExits2) {
  const fs::path p = Fifo("s.toml");
  const Outcome o = Tirewear("run " + p.string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr(p.string() + ": not a regular file (a FIFO)"));
}

TEST_F(CliFiles, DirectoryAsScenarioExits2) {
  const Outcome o = Tirewear("run " + dir_.string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr(dir_.string() + ": not a regular file (a directory)"));
}

TEST_F(CliFiles, FifoAsSweepExits2) {
  const fs::path p = Fifo("sweep.toml");
  const Outcome o = Tirewear("sweep " + p.string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr(p.string() + ": not a regular file (a FIFO)"));
}

TEST_F(CliFiles, FifoAsPhaseTraceExits2NamingTheKey) {
  const fs::path fifo = Fifo("trace.csv");
  const fs::path p = Write("s.toml", Scenario("trace.csv"));
  const Outcome o = Tirewear("run " + p.string() + " --output " + (dir_ / "out").string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output,
              HasSubstr(fifo.string() + ": key 'phase[0].trace_file': not a regular file (a FIFO): "
                                        "expected a CSV trace (time_s,...)"));
}

TEST_F(CliFiles, DevZeroAsPhaseTraceExits2NamingTheKey) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero here";
  const fs::path p = Write("s.toml", Scenario("/dev/zero"));
  const Outcome o = Tirewear("run " + p.string() + " --output " + (dir_ / "out").string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr("/dev/zero: key 'phase[0].trace_file': not a regular file (a "
                                  "character device)"));
}

TEST_F(CliFiles, TraceNamingEtcPasswdDoesNotEchoIt) {
  if (!fs::is_regular_file("/etc/passwd")) GTEST_SKIP() << "no /etc/passwd here";
  std::string first;
  std::getline(std::ifstream("/etc/passwd"), first);
  const fs::path p = Write("s.toml", Scenario("/etc/passwd"));
  const Outcome o = Tirewear("run " + p.string() + " --output " + (dir_ / "out").string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr("/etc/passwd:1: column 1 of the header: expected time_s"));
  if (!first.empty()) {
    EXPECT_THAT(o.output, Not(HasSubstr(first)));
  }
}

}  // namespace
