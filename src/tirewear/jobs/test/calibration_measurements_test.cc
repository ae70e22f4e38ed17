// tirewear calibrate SCENARIO --measurements FILE (jobs/calibration.h): weighted least squares
// over several parameters and measurements.
//   - Recovery: the power law's k1 and exponent k2 (wear/wear_law.h) are recovered from
//     synthetic measurements made by the model itself (tirewear run at the true values, its
//     summary.json figures of two phases of different slip angle, so of different friction
//     power density: their ratio fixes k2, their level k1), starting 3x off in k1 and 0.24 off
//     in k2. The data are exact, so chi^2 = 0 at the truth; the stopping rule (xtol_rel 1e-8 in
//     the scaled box, or chi^2 < 1e-20, i.e. residuals below 1e-10 sigma) leaves the
//     parameters within 1e-4 relative of it (0.1 % tolerance asserted, for the float noise of
//     the wear-step accumulation between neighbouring parameter values).
//   - Bad measurement files exit 2 naming the file, the line and the key.

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.h"

namespace tirewear::cli_test {
namespace {

using ::testing::HasSubstr;

constexpr double kK1 = 1.01e-10;  // the multi-axle study's eq. 37 values (wear/wear_law.h)
constexpr double kK2 = 1.74;

std::string Scenario() {
  std::string wear = kSmallTireRubber;
  const std::string from = "law = \"energy\"\nenergy_coefficient_mm3_per_j = 0.05";
  wear.replace(wear.find(from), from.size(),
               "law = \"power_law\"\npower_law_k1_kg_per_m2_s = 1.01e-10\npower_law_k2 = 1.74");
  return std::string("[scenario]\nname = \"fit\"\n") + kSmallTire + wear + kFlatTrackRig +
         "[output]\ntimeseries_rate_hz = 0.0\n[[phase]]\nname = \"a\"\nduration_s = 20.0\n"
         "[[phase]]\nname = \"b\"\nduration_s = 20.0\nslip_angle_deg = 5.0\n";
}

constexpr const char* kParameters = R"([[parameter]]
key = "wear.power_law_k1_kg_per_m2_s"
initial = 3e-10
min = 1e-12
max = 1e-8
log = true

[[parameter]]
key = "wear.power_law_k2"
initial = 1.5
min = 1.0
max = 2.5
)";

class CalibrateMeasurements : public TempDirTest {};

TEST_F(CalibrateMeasurements, RecoversTwoParametersFromTheModelsOwnFigures) {
  const fs::path s = Write("s.toml", Scenario());
  const Outcome truth = Tirewear("run " + s.string() + " -o " + (dir_ / "truth").string());
  ASSERT_EQ(truth.status, 0) << truth.output;
  const auto j = nlohmann::json::parse(ReadFile(dir_ / "truth" / "summary.json"));
  const double a = j["all_tires"]["phases"][0]["mass_loss_g"].get<double>();
  const double b = j["all_tires"]["phases"][1]["mass_loss_g"].get<double>();
  const double mg_km_t = j["abrasion_figures"]["vehicle"]["mg_per_km_per_t"].get<double>();
  ASSERT_GT(a, 0.0);
  ASSERT_GT(b, 2.0 * a);  // the phases differ in power density
  // Three measurements (one an abrasion figure), 1 % uncertainties.
  const std::string m =
      std::string(kParameters) +
      fmt::format(
          "[[measurement]]\nfigure = \"a.mass_loss_g\"\nvalue = {:.17g}\n"
          "uncertainty = {:.17g}\n"
          "[[measurement]]\nfigure = \"tire.b.mass_loss_g\"\nvalue = {:.17g}\n"
          "uncertainty = {:.17g}\n"
          "[[measurement]]\nfigure = \"abrasion_figures.mg_per_km_per_t\"\nvalue = {:.17g}\n"
          "uncertainty = {:.17g}\n",
          a, 0.01 * a, b, 0.01 * b, mg_km_t, 0.01 * mg_km_t);
  const fs::path mf = Write("m.toml", m);
  const Outcome o = Tirewear("calibrate " + s.string() + " --measurements " + mf.string() + " -o " +
                             (dir_ / "cal").string());
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("weighted least squares (NLopt BOBYQA)"));
  const auto c = nlohmann::json::parse(ReadFile(dir_ / "cal" / "calibration.json"));
  EXPECT_NEAR(c["parameters"][0]["value"].get<double>(), kK1, 1e-3 * kK1);
  EXPECT_NEAR(c["parameters"][1]["value"].get<double>(), kK2, 1e-3 * kK2);
  ASSERT_EQ(c["measurements"].size(), 3u);
  for (const auto& x : c["measurements"]) {
    EXPECT_LT(std::abs(x["normalised_residual"].get<double>()), 0.1);
    // More wear with a larger k1 or k2 (the friction power density exceeds 1 W/m^2).
    EXPECT_GT(x["sensitivity"]["wear.power_law_k1_kg_per_m2_s"].get<double>(), 0.0);
    EXPECT_GT(x["sensitivity"]["wear.power_law_k2"].get<double>(), 0.0);
  }
  EXPECT_GT(c["parameters"][0]["standard_error"].get<double>(), 0.0);
  EXPECT_GT(c["parameters"][1]["standard_error"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(dir_ / "cal" / "fit_calibrated.toml"));
}

TEST_F(CalibrateMeasurements, BadFilesNameFileLineAndKey) {
  const fs::path s = Write("s.toml", Scenario());
  struct Case {
    std::string text, at, key, what;
  };
  const std::string meas = "[[measurement]]\nfigure = \"a.mass_loss_g\"\nvalue = 1.0\n";
  const std::vector<Case> cases = {
      {std::string(kParameters) + meas + "uncertainty = 0.0\n", "uncertainty = 0.0",
       "measurement[0].uncertainty", "expected a positive number (one standard deviation), got 0"},
      {std::string(kParameters) + meas + "uncertainty = 0.1\nunits = \"g\"\n", "units",
       "measurement[0].units", "unknown key (known keys: scenario, figure, value, uncertainty)"},
      {"[[parameter]]\nkey = \"wear.power_law_k2\"\ninitial = 3.0\nmin = 1.0\nmax = 2.5\n" + meas +
           "uncertainty = 0.1\n",
       "initial = 3.0", "parameter[0].initial", "expected a value in [min, max] = [1, 2.5], got 3"},
      {"[[parameter]]\nkey = \"wear.power_law_k2\"\ninitial = 1.0\nmin = 0.0\nmax = 2.5\n"
       "log = true\n" +
           meas + "uncertainty = 0.1\n",
       "min = 0.0", "parameter[0].min", "log = true needs min > 0, got 0"},
      {std::string(kParameters) + meas + "uncertainty = 0.1\n", "[[measurement]]", "measurement",
       "1 measurement cannot determine 2 parameters"},
      {"[[parameter]]\nkey = \"wear.power_law_k2\"\ninitial = 1.5\nmin = 1.0\nmax = 2.5\n"
       "[[measurement]]\nfigure = \"c.mass_loss_g\"\nvalue = 1.0\nuncertainty = 0.1\n",
       "figure = \"c.", "measurement[0].figure", "no figure 'c.mass_loss_g' in the results of"},
      {"[[parameter]]\nkey = \"wear.power_k2\"\ninitial = 1.5\nmin = 1.0\nmax = 2.5\n" + meas +
           "uncertainty = 0.1\n",
       "key = \"wear.power_k2\"", "parameter.key",
       "'wear.power_k2' in " + s.string() + ": unknown key"},
  };
  for (const Case& c : cases) {
    const fs::path mf = Write("m.toml", c.text);
    const Outcome o = Tirewear("calibrate " + s.string() + " --measurements " + mf.string() +
                               " -o " + (dir_ / "cal").string());
    EXPECT_EQ(o.status, 2) << c.text << o.output;
    EXPECT_THAT(o.output, HasSubstr(mf.string() + ":" + std::to_string(LineIn(c.text, c.at)) +
                                    ": key '" + c.key + "': " + c.what))
        << c.text;
    EXPECT_FALSE(fs::exists(dir_ / "cal" / "calibration.json"));
  }
}

TEST_F(CalibrateMeasurements, ExcludesTheSingleMassModes) {
  const fs::path s = Write("s.toml", Scenario());
  const fs::path mf = Write("m.toml", kParameters);
  const Outcome o = Tirewear("calibrate " + s.string() + " --measurements " + mf.string() +
                             " --projected-mass-g 3");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr("excludes"));
}

}  // namespace
}  // namespace tirewear::cli_test
