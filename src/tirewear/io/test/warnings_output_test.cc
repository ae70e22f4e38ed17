// The warnings of a run as written (io/results.h): summary.json's `warnings` array, always
// present, {code, where, message, count, worst} with worst omitted where it is NaN, and the
// stdout summary, one line per warning, in the form the issue asks for (issue 8 item 4; the
// example line of the brief: "warning: slip_saturated: phase 'run1', tire 'drum': 12 steps,
// force shortfall up to 35.2 N").
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "tirewear/io/results.h"

namespace tirewear::io {
namespace {

TEST(WarningsOutput, NoWarningsGiveAnEmptyArrayAndNoStdoutLines) {
  const RunResult r;
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(r));
  ASSERT_TRUE(j.contains("warnings"));
  EXPECT_EQ(j["warnings"], nlohmann::json::array());
  EXPECT_EQ(j["end_of_life"], nlohmann::json({{"reached", false}}));
  EXPECT_EQ(WarningSummary(r), "");
}

TEST(WarningsOutput, JsonAndStdoutCarryCodeWhereCountAndWorst) {
  RunResult r;
  for (int i = 0; i < 12; ++i) {
    r.warnings.Add("slip_saturated", "phase 'run1', tire 'drum'", "demand beyond the grip",
                   i == 5 ? 35.2 : 1.0);
  }
  r.warnings.Add("wheel_lift", "phase 'run1', tire 'drum'", "wheel off the drum",
                 std::numeric_limits<double>::quiet_NaN(), 3);
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(r));
  ASSERT_EQ(j["warnings"].size(), 2u);
  const auto& s = j["warnings"][0];
  EXPECT_EQ(s["code"], "slip_saturated");
  EXPECT_EQ(s["where"], "phase 'run1', tire 'drum'");
  EXPECT_EQ(s["message"], "demand beyond the grip");
  EXPECT_EQ(s["count"], 12);
  EXPECT_DOUBLE_EQ(s["worst"].get<double>(), 35.2);
  EXPECT_FALSE(j["warnings"][1].contains("worst"));
  EXPECT_EQ(j["warnings"][1]["count"], 3);
  EXPECT_EQ(WarningSummary(r),
            "warning: slip_saturated: phase 'run1', tire 'drum': 12 steps, force shortfall up to "
            "35.2 N\n"
            "warning: wheel_lift: phase 'run1', tire 'drum': 3 steps\n");
}

TEST(WarningsOutput, EndOfLifeIsWrittenWithItsPlace) {
  RunResult r;
  r.end_of_life.reached = true;
  r.end_of_life.tire = "tire";
  r.end_of_life.phase = "projection";
  r.end_of_life.distance = 12345.0;
  r.end_of_life.worn_depth = 2.5e-3;
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(r));
  EXPECT_EQ(j["end_of_life"]["reached"], true);
  EXPECT_EQ(j["end_of_life"]["phase"], "projection");
  EXPECT_DOUBLE_EQ(j["end_of_life"]["distance_km"].get<double>(), 12.345);
  EXPECT_DOUBLE_EQ(j["end_of_life"]["worn_depth_mm"].get<double>(), 2.5);
  EXPECT_FALSE(j["end_of_life"].contains("time_s"));  // NaN in a projection: omitted
}

}  // namespace
}  // namespace tirewear::io
