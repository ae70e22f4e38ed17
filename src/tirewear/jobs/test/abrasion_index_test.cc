// tirewear abrasion-index (jobs/abrasion_index.h): the UN R117 Annex 10 convoy index,
// candidate abrasion rate over the reference's on the same test.
//   - The same tire as candidate and reference gives exactly 1 (the runs are deterministic).
//   - A candidate whose wear coefficient is doubled gives 2: the energy law's wear rate is
//     proportional to e_f (wear/wear_law.h), so the only departure is the feedback of the
//     (twice deeper) worn profile on the footprint, tiny over 20 s: 1 % bounds it.
//   - Two scenarios whose phases differ are refused, exit 2, naming the candidate's file and
//     the key that differs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.h"

namespace tirewear::cli_test {
namespace {

using ::testing::HasSubstr;

std::string Scenario(const std::string& name, const std::string& coefficient,
                     const std::string& duration = "20.0") {
  std::string wear = kSmallTireRubber;
  const std::string from = "energy_coefficient_mm3_per_j = 0.05";
  wear.replace(wear.find(from), from.size(), "energy_coefficient_mm3_per_j = " + coefficient);
  return "[scenario]\nname = \"" + name + "\"\n" + kSmallTire + wear + kFlatTrackRig +
         "[output]\ntimeseries_rate_hz = 0.0\n[[phase]]\nname = \"a\"\nduration_s = " + duration +
         "\n[[phase]]\nname = \"b\"\nduration_s = 10.0\nslip_angle_deg = 3.0\n";
}

class AbrasionIndexCli : public TempDirTest {
 protected:
  nlohmann::json Index(const std::string& candidate, const std::string& reference) {
    const fs::path c = Write("cand.toml", candidate);
    const fs::path r = Write("ref.toml", reference);
    const Outcome o = Tirewear("abrasion-index " + c.string() + " --reference " + r.string() +
                                   " --output " + (dir_ / "out").string(),
                               dir_.string());
    EXPECT_EQ(o.status, 0) << o.output;
    EXPECT_THAT(o.output, HasSubstr("abrasion index (UN R117 Annex 10, rates in mg/km/t)"));
    EXPECT_TRUE(fs::exists(dir_ / "out" / "candidate" / "summary.json"));
    EXPECT_TRUE(fs::exists(dir_ / "out" / "reference" / "summary.json"));
    return nlohmann::json::parse(ReadFile(dir_ / "out" / "abrasion_index.json"));
  }
};

TEST_F(AbrasionIndexCli, SameTireGivesExactlyOne) {
  const nlohmann::json j = Index(Scenario("cand", "0.05"), Scenario("ref", "0.05"));
  EXPECT_EQ(j["rate_unit"], "mg/km/t");
  EXPECT_GT(j["vehicle"]["reference_rate"].get<double>(), 0.0);
  EXPECT_EQ(j["vehicle"]["index"].get<double>(), 1.0);
  ASSERT_EQ(j["tires"].size(), 1u);
  EXPECT_EQ(j["tires"][0]["index"].get<double>(), 1.0);
}

TEST_F(AbrasionIndexCli, DoubledWearCoefficientGivesTwo) {
  const nlohmann::json j = Index(Scenario("cand", "0.1"), Scenario("ref", "0.05"));
  EXPECT_NEAR(j["vehicle"]["index"].get<double>(), 2.0, 0.02);
  EXPECT_NEAR(j["tires"][0]["index"].get<double>(), 2.0, 0.02);
}

TEST_F(AbrasionIndexCli, DifferentPhasesAreRefused) {
  const fs::path c = Write("cand.toml", Scenario("cand", "0.05", "30.0"));
  const fs::path r = Write("ref.toml", Scenario("ref", "0.05"));
  const Outcome o = Tirewear("abrasion-index " + c.string() + " --reference " + r.string() +
                                 " --output " + (dir_ / "out").string(),
                             dir_.string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr(c.string() +
                                  ": key 'phase[0].duration_s': differs from the reference's "
                                  "(the reference " +
                                  r.string() + " differs"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(AbrasionIndexCli, MissingReferenceIsAUsageError) {
  const fs::path c = Write("cand.toml", Scenario("cand", "0.05"));
  const Outcome o = Tirewear("abrasion-index " + c.string(), dir_.string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr("--reference is required"));
}

}  // namespace
}  // namespace tirewear::cli_test
