// The command line's own contract (issue 8, item 8; README "Input limits and guarantees"):
// usage errors exit 2 and print the usage line, `--version` prints the project version, and
// every subcommand's --help lists its options with units and defaults.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "cli_support.h"

#ifndef TIREWEAR_VERSION
#define TIREWEAR_VERSION "unknown"
#endif

namespace {

using tirewear::cli_test::Outcome;
using tirewear::cli_test::Tirewear;

using ::testing::HasSubstr;
using ::testing::Not;

// The README promises exit 2 for every usage error (CLI11's own codes are 104-109); each case
// below is a different CLI11 error class.
TEST(CliUsage, UsageErrorsExitTwoWithTheUsageLine) {
  const char* cases[] = {
      "",                                                 // no subcommand
      "frobnicate",                                       // unknown subcommand
      "run --bogus",                                      // unknown option
      "sweep",                                            // missing required positional
      "sweep x.toml --threads 0",                         // check failed (threads >= 1)
      "sweep x.toml --threads many",                      // conversion error
      "calibrate x.toml --mass-g 3",                      // --mass-g needs --phase
      "calibrate x.toml --phase a --projected-mass-g 1",  // excluded pair
      "calibrate x.toml",                                 // neither target given
      "run a.toml b.toml",                                // extra positional
  };
  for (const char* args : cases) {
    const Outcome o = Tirewear(args);
    EXPECT_EQ(o.status, 2) << "args: " << args << "\n" << o.output;
    EXPECT_THAT(o.output, HasSubstr("tirewear: usage error: ")) << args;
    EXPECT_THAT(o.output, HasSubstr("usage: tirewear run [SCENARIO]")) << args;
  }
}

TEST(CliUsage, VersionPrintsTheProjectVersion) {
  const Outcome o = Tirewear("--version");
  EXPECT_EQ(o.status, 0);
  EXPECT_EQ(o.output, std::string("tirewear ") + TIREWEAR_VERSION + "\n");
}

TEST(CliUsage, EverySubcommandHelpListsItsOptionsWithUnitsAndDefaults) {
  struct Expect {
    const char* sub;
    std::vector<std::string> words;
  };
  const Expect expects[] = {
      {"run", {"--output", "--no-timeseries", "--dump-scenario", "default: [output] directory"}},
      {"calibrate",
       {"--phase", "--mass-g", "per tire [g]", "--projected-mass-g", "--write", "--output",
        "default: <output>/<scenario name>_calibrated.toml"}},
      {"sweep", {"--threads", "default: the cores", "--output", "default: results/"}},
  };
  for (const Expect& e : expects) {
    const Outcome o = Tirewear(std::string(e.sub) + " --help");
    EXPECT_EQ(o.status, 0) << e.sub;
    for (const std::string& w : e.words) EXPECT_THAT(o.output, HasSubstr(w)) << e.sub;
    EXPECT_THAT(o.output, HasSubstr("Exit codes")) << e.sub;
  }
  const Outcome top = Tirewear("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_THAT(top.output, HasSubstr("--version"));
  EXPECT_THAT(top.output, Not(HasSubstr("tirewear: usage error")));
}

}  // namespace
