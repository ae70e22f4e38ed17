// tirewear export-tir (jobs/tir_export.h, io/tir_writer.h): a Magic Formula 6.1 .tir fitted to a
// scenario's brush tire. The oracle is the brush tire itself, evaluated here directly through
// its contact patch (tire/brush_tire.h) at the export's load, pressure, temperature and speed:
//   - the written file parses with the project's reader (io/tir_file.h) to the same values;
//   - the Magic Formula of the file (tire/magic_formula.h) gives the brush's K_x, K_y and peaks
//     D_x, D_y within 5 % at each fitted load (issue 9's criterion for a fitted tire, the
//     criterion fit-tire meets the other way round), and its pure-slip curves within an RMS of
//     5 % of the peak (M_z0 10 %);
//   - round trip: fit-tire (jobs/tire_fit.h) on the written file gives a brush tire whose K_x,
//     K_y and peaks are within 10 % of the original scenario's (two fits of 5 % each compose to
//     1.05^2 - 1 = 10.25 %);
//   - two exports are byte-identical (determinism);
//   - bad input exits 2 naming the file, line and key.
// The scenario is scenarios/rear_axle_series.toml (245/40ZR18 brush tire) at 4000 N, the load its
// carcass was fitted at (its [contact_patch] comment).
#include "tirewear/jobs/tir_export.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_support.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/tir_file.h"
#include "tirewear/jobs/tire_fit.h"
#include "tirewear/sim/wheel_corner.h"
#include "tirewear/tire/brush_tire.h"
#include "tirewear/tire/magic_formula.h"

namespace tirewear::jobs {
namespace {

using ::testing::HasSubstr;
using tirewear::cli_test::Outcome;
using tirewear::cli_test::ReadFile;
using tirewear::cli_test::TempDirTest;
using tirewear::cli_test::Tirewear;
namespace fs = std::filesystem;

constexpr double kFitTolerance = 0.05;        // issue 9: within 5 % at every load
constexpr double kRoundTripTolerance = 0.10;  // two 5 % fits composed (header)
constexpr double kCurveRms = 0.05;            // RMS of the curve error / peak (header)
constexpr double kLoad = 4000.0;              // N, the rear-axle tire's fitted load
constexpr double kPi = 3.14159265358979323846;

const std::string kScenario = TIREWEAR_SOURCE_DIR "/scenarios/rear_axle_series.toml";

sim::Scenario RearAxle() { return io::ReadScenarioFile(kScenario); }

TirExportOptions AtLoad() {
  TirExportOptions o;
  o.nominal_load = kLoad;
  return o;
}

// The brush evaluated directly: K_x = F_x / kappa at kappa = 1e-6, K_y = -F_y / tan(alpha) at
// 1e-6 rad, the peaks the largest |F| over kappa in [-0.3, 0.3], alpha in [-15, 15] deg and full
// sliding.
struct Brush {
  double kx = 0.0, ky = 0.0, dx = 0.0, dy = 0.0;
};
Brush EvaluateDirect(const sim::Scenario& s, double load, double pressure, double temperature,
                     double speed) {
  tire::BrushTire t(sim::BrushParamsOf(s.corner));
  tire::TireCondition c;
  c.load = load;
  c.pressure = pressure;
  c.surface_temperature = c.bulk_temperature = temperature;
  t.Prepare(c);
  auto at = [&](double kappa, double alpha) {
    tire::TireSlip slip;
    slip.speed = speed;
    slip.slip_ratio = kappa;
    slip.slip_angle = alpha;
    return t.Evaluate(slip);
  };
  Brush b;
  b.kx = at(1e-6, 0.0).fx / 1e-6;
  b.ky = -at(0.0, 1e-6).fy / std::tan(1e-6);
  for (int i = -300; i <= 300; ++i) b.dx = std::max(b.dx, std::abs(at(i * 1e-3, 0.0).fx));
  for (int i = -150; i <= 150; ++i) {
    b.dy = std::max(b.dy, std::abs(at(0.0, i * 0.1 * kPi / 180.0).fy));
  }
  b.dx = std::max({b.dx, std::abs(at(1.0, 0.0).fx), std::abs(at(-0.9, 0.0).fx)});
  b.dy = std::max(b.dy, std::abs(at(0.0, 0.6).fy));
  return b;
}

TEST(TirExport, WrittenFileParsesToTheFittedValues) {
  const TirExportResult r = ExportTir(RearAxle(), AtLoad());
  const std::string text = TirExportText(r, "scenarios/rear_axle_series.toml");
  const tire::TirParameters back = io::ParseTir(text, "exported.tir");
  EXPECT_EQ(back.fittyp, 61);
  EXPECT_EQ(back.version, tire::MfVersion::kMf61);
  for (const auto& [key, value] : r.tir.values) {
    ASSERT_TRUE(back.Has(key)) << key;
    EXPECT_EQ(back.Get(key), value) << key;  // shortest round-trip numbers: exact
  }
  for (const char* section :
       {"MDI_HEADER", "UNITS", "MODEL", "DIMENSION", "OPERATING_CONDITIONS", "VERTICAL",
        "CONTACT_PATCH", "SCALING_COEFFICIENTS", "LONGITUDINAL_COEFFICIENTS",
        "LATERAL_COEFFICIENTS", "ALIGNING_COEFFICIENTS"}) {
    EXPECT_NE(std::find(back.sections.begin(), back.sections.end(), section), back.sections.end())
        << section;
  }
  EXPECT_EQ(back.units.at("LENGTH"), "meter");
  EXPECT_THAT(text, HasSubstr("fitted by tirewear export-tir"));
  EXPECT_THAT(text, HasSubstr("scenarios/rear_axle_series.toml"));
  // The scenario's geometry: R0 326.6 mm, tread width 227 mm, k_z = 80 + 0.75 x 270 N/mm, the
  // Swift contact-length coefficients 0.60147, 0.81974, the size 245/40 R18 (rim 9 in).
  EXPECT_NEAR(back.Get("UNLOADED_RADIUS"), 0.3266, 1e-12);
  EXPECT_NEAR(back.Get("WIDTH"), 0.227, 1e-12);
  EXPECT_NEAR(back.Get("VERTICAL_STIFFNESS"), (80.0 + 0.75 * 270.0) * 1e3, 1e-6);
  EXPECT_NEAR(back.Get("VERTICAL_STIFFNESS") * (1.0 + back.Get("PFZ1") * 0.1),
              (80.0 + 0.75 * 297.0) * 1e3, 1e-6);  // k_z at 1.1 x NOMPRES, linear in p
  EXPECT_NEAR(back.Get("Q_RA1"), 0.60147, 1e-12);
  EXPECT_NEAR(back.Get("Q_RA2"), 0.81974, 1e-12);
  EXPECT_NEAR(back.Get("RIM_RADIUS"), 9.0 * 0.0254, 1e-12);
  EXPECT_NEAR(back.Get("ASPECT_RATIO"), 0.40, 1e-12);
  EXPECT_EQ(back.Get("FNOMIN"), kLoad);
  EXPECT_EQ(back.Get("NOMPRES"), 270e3);
}

TEST(TirExport, MagicFormulaOfTheFileReproducesTheBrush) {
  const sim::Scenario s = RearAxle();
  const TirExportResult r = ExportTir(s, AtLoad());
  const tire::MagicFormula mf(io::ParseTir(TirExportText(r, "s"), "exported.tir"));
  ASSERT_EQ(r.points.size(), 5u);
  for (const TirExportPoint& p : r.points) {
    SCOPED_TRACE("F_z " + std::to_string(p.load));
    const Brush b = EvaluateDirect(s, p.load, r.pressure, r.temperature, r.speed);
    tire::MfInput in;
    in.fz_n = p.load;
    in.vx_mps = r.speed;
    const tire::MfOutput m = mf.Evaluate(in);
    EXPECT_NEAR(m.kxk / b.kx, 1.0, kFitTolerance);
    EXPECT_NEAR(-m.kya / b.ky, 1.0, kFitTolerance);
    EXPECT_NEAR(m.dx / b.dx, 1.0, kFitTolerance);
    EXPECT_NEAR(m.dy / b.dy, 1.0, kFitTolerance);
    // The result's own table agrees with the direct evaluation.
    EXPECT_NEAR(p.kx_brush / b.kx, 1.0, 1e-9);
    EXPECT_NEAR(p.dy_brush / b.dy, 1.0, 2e-3);  // its alpha grid is 0.5 deg, this one 0.1 deg
    EXPECT_LT(p.fx_rms, kCurveRms);
    EXPECT_LT(p.fy_rms, kCurveRms);
    // M_z0 by the pneumatic trail alone (M_zr = 0): within an RMS of 10 % of the brush's peak
    // moment, twice the forces' bound (the MF trail shape 4.E33 is less flexible).
    EXPECT_LT(p.mz_rms, 2.0 * kCurveRms);
  }
}

TEST(TirExport, FitTireOnTheWrittenFileGivesTheOriginalBackWithinTenPercent) {
  const sim::Scenario s = RearAxle();
  const TirExportResult r = ExportTir(s, AtLoad());
  const TireFitResult back =
      FitBrushTire(io::ParseTir(TirExportText(r, "s"), "exported.tir"), TireFitOptions{});
  ASSERT_EQ(back.points.size(), r.points.size());
  for (const TireFitPoint& p : back.points) {
    SCOPED_TRACE("F_z " + std::to_string(p.load));
    const Brush b = EvaluateDirect(s, p.load, r.pressure, r.temperature, r.speed);
    EXPECT_NEAR(p.kx_brush / b.kx, 1.0, kRoundTripTolerance);
    EXPECT_NEAR(p.ky_brush / b.ky, 1.0, kRoundTripTolerance);
    EXPECT_NEAR(p.fx_peak_brush / b.dx, 1.0, kRoundTripTolerance);
    EXPECT_NEAR(p.fy_peak_brush / b.dy, 1.0, kRoundTripTolerance);
    // Printed for docs/tire_fit.md (measured, not asserted beyond the tolerance above).
    std::printf("round trip at %.0f N: K_x %+.2f %%, K_y %+.2f %%, D_x %+.2f %%, D_y %+.2f %%\n",
                p.load, 100.0 * (p.kx_brush / b.kx - 1.0), 100.0 * (p.ky_brush / b.ky - 1.0),
                100.0 * (p.fx_peak_brush / b.dx - 1.0), 100.0 * (p.fy_peak_brush / b.dy - 1.0));
  }
}

TEST(TirExport, TwoExportsAreByteIdentical) {
  const sim::Scenario s = RearAxle();
  EXPECT_EQ(TirExportText(ExportTir(s, AtLoad()), "s"), TirExportText(ExportTir(s, AtLoad()), "s"));
}

class TirExportCli : public TempDirTest {};

TEST_F(TirExportCli, WritesAFileFitTireReads) {
  const std::string a = (dir_ / "a.tir").string(), b = (dir_ / "b.tir").string();
  const Outcome o = Tirewear("export-tir " + kScenario + " --output " + a + " --load-n 4000");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("written: " + a));
  ASSERT_EQ(Tirewear("export-tir " + kScenario + " --output " + b + " --load-n 4000").status, 0);
  EXPECT_EQ(ReadFile(a), ReadFile(b));  // determinism through the command line
  const Outcome fit = Tirewear("fit-tire " + a + " --write " + (dir_ / "t.toml").string());
  EXPECT_EQ(fit.status, 0) << fit.output;
}

TEST_F(TirExportCli, NoLoadExitsTwoNamingTheOption) {
  // rear_axle_series has a rear-axle rig without [rig] load_n: FNOMIN must be given.
  const std::string out = (dir_ / "a.tir").string();
  const Outcome o = Tirewear("export-tir " + kScenario + " --output " + out);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr(kScenario + ": key '--load-n': the scenario's [rig] gives no "
                                              "wheel load"));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(TirExportCli, ATireThatIsNoBrushExitsTwoNamingTheKeyAndLine) {
  // The crane scenario's tire is UniTire (its [tire] model, line 18).
  const std::string crane = TIREWEAR_SOURCE_DIR "/scenarios/crane_6axle.toml";
  const std::string out = (dir_ / "a.tir").string();
  const Outcome o = Tirewear("export-tir " + crane + " --output " + out + " --load-n 40000");
  EXPECT_EQ(o.status, 2) << o.output;
  const int line = cli_test::LineIn(ReadFile(crane), "model = \"unitire\"");
  EXPECT_THAT(o.output, HasSubstr(crane + ":" + std::to_string(line) +
                                  ": key 'tire.model': export-tir fits the Magic Formula to a "
                                  "brush tire"));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(TirExportCli, AMissingScenarioOrOutputIsRefused) {
  const Outcome missing =
      Tirewear("export-tir " + (dir_ / "none.toml").string() + " --output x.tir --load-n 4000",
               dir_.string());
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("none.toml"));
  const Outcome no_output = Tirewear("export-tir " + kScenario + " --load-n 4000");
  EXPECT_EQ(no_output.status, 2) << no_output.output;
  EXPECT_THAT(no_output.output, HasSubstr("--output"));
  const Outcome bad_load =
      Tirewear("export-tir " + kScenario + " --output x.tir --load-n -5", dir_.string());
  EXPECT_EQ(bad_load.status, 2) << bad_load.output;
  EXPECT_THAT(bad_load.output, HasSubstr("--load-n"));
  // A folder as --output: exit 2 naming it and the option, before any fit.
  const Outcome folder =
      Tirewear("export-tir " + kScenario + " --output " + dir_.string() + " --load-n 4000");
  EXPECT_EQ(folder.status, 2) << folder.output;
  EXPECT_THAT(folder.output, HasSubstr(dir_.string() + ": key '--output': is a folder"));
}

}  // namespace
}  // namespace tirewear::jobs
