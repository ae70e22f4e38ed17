// Tests of the .tir reader (io/tir_file.h). Expected values come from the text each test
// writes (the value written, converted by the exact unit definitions: 1 in = 0.0254 m,
// 1 lbf = 4.4482216152605 N, 1 deg = pi/180 rad), from Pacejka 3rd ed. sec. 4.3.2 (scaling
// factors default to 1) and, for the reference files, from their SOURCES.md table.
#include "tirewear/io/tir_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tirewear/common/data_dir.h"
#include "tirewear/io/errors.h"

namespace tirewear::io {
namespace {

constexpr const char* kMinimal =
    "[MDI_HEADER]\n"
    "FILE_TYPE = 'tir'\n"
    "[UNITS]\n"
    "LENGTH = 'meter'\n"
    "FORCE = 'newton'\n"
    "ANGLE = 'radians'\n"
    "MASS = 'kg'\n"
    "TIME = 'second'\n"
    "[MODEL]\n"
    "FITTYP = 62  $ version\n"
    "TYRESIDE = 'LEFT'\n"
    "[DIMENSION]\n"
    "UNLOADED_RADIUS = 0.31 ! free radius\n"
    "WIDTH =\n"
    "[VERTICAL]\n"
    "FNOMIN = 4000\n"
    "[LONGITUDINAL_COEFFICIENTS]\n"
    "PKX1 = 2.2e1\n";

std::string ErrorOf(const std::string& text) {
  try {
    (void)ParseTir(text, "t.tir");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TirFile, ReadsKeysCommentsAndEmptyValues) {
  const tire::TirParameters p = ParseTir(kMinimal, "t.tir");
  EXPECT_EQ(p.fittyp, 62);
  EXPECT_EQ(p.version, tire::MfVersion::kMf62);
  EXPECT_DOUBLE_EQ(p.Get("UNLOADED_RADIUS"), 0.31);
  EXPECT_DOUBLE_EQ(p.Get("FNOMIN"), 4000.0);
  EXPECT_DOUBLE_EQ(p.Get("PKX1"), 22.0);
  EXPECT_EQ(p.strings.at("TYRESIDE"), "LEFT");
  EXPECT_FALSE(p.Has("WIDTH"));  // `WIDTH =`: absent
  EXPECT_EQ(p.section_of.at("WIDTH"), "DIMENSION");
  EXPECT_EQ(p.line_of.at("PKX1"), 18);
  EXPECT_EQ(p.sections.size(), 6u);
}

TEST(TirFile, DefaultsScalingOneCoefficientsZero) {
  const tire::TirParameters p = ParseTir(kMinimal, "t.tir");
  // Pacejka 3rd ed. sec. 4.3.2: lambda = 1 by default; absent coefficients are 0.
  EXPECT_EQ(p.Get("LMUX"), 1.0);
  EXPECT_EQ(p.Get("LKY"), 1.0);
  EXPECT_EQ(p.Get("LFZO"), 1.0);
  EXPECT_EQ(p.Get("PDX2"), 0.0);
  EXPECT_EQ(p.Get("QSY1"), 0.0);
}

TEST(TirFile, CrlfAndVersion52) {
  const tire::TirParameters p = ParseTir(
      "[MODEL]\r\nFITTYP = 6\r\n[DIMENSION]\r\nUNLOADED_RADIUS = 0.3\r\n[VERTICAL]\r\n"
      "FNOMIN = 4000\r\n",
      "t.tir");
  EXPECT_EQ(p.version, tire::MfVersion::kMf52);
  EXPECT_DOUBLE_EQ(p.Get("UNLOADED_RADIUS"), 0.3);
  EXPECT_EQ(ParseTir("[MODEL]\nFITTYP = 21\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n[VERTICAL]\n"
                     "FNOMIN = 4000\n",
                     "t.tir")
                .version,
            tire::MfVersion::kMf52);
}

TEST(TirFile, UnitsConvertedToSi) {
  const tire::TirParameters p = ParseTir(
      "[UNITS]\nLENGTH = 'inch'\nFORCE = 'lbf'\nANGLE = 'degrees'\nMASS = 'lbm'\n"
      "TIME = 'millisecond'\n"
      "[MODEL]\nFITTYP = 61\nLONGVL = 1000\n[DIMENSION]\nUNLOADED_RADIUS = 10\n"
      "[VERTICAL]\nFNOMIN = 1000\nVERTICAL_STIFFNESS = 2000\n[INERTIA]\nMASS = 20\n"
      "[SLIP_ANGLE_RANGE]\nALPMAX = 15\n[LATERAL_COEFFICIENTS]\nPKY1 = -20\n",
      "t.tir");
  EXPECT_DOUBLE_EQ(p.Get("UNLOADED_RADIUS"), 10 * 0.0254);
  EXPECT_DOUBLE_EQ(p.Get("FNOMIN"), 1000 * 4.4482216152605);
  EXPECT_DOUBLE_EQ(p.Get("VERTICAL_STIFFNESS"), 2000 * 4.4482216152605 / 0.0254);
  EXPECT_DOUBLE_EQ(p.Get("MASS"), 20 * 0.45359237);
  EXPECT_DOUBLE_EQ(p.Get("ALPMAX"), 15 * M_PI / 180);
  EXPECT_DOUBLE_EQ(p.Get("LONGVL"), 1000 * 0.0254 / 1e-3);  // inch per millisecond
  EXPECT_DOUBLE_EQ(p.Get("PKY1"), -20.0);  // a coefficient: dimensionless, not converted
}

TEST(TirFile, PressureUnitAndDerivedPressure) {
  const std::string base =
      "[MODEL]\nFITTYP = 62\n[DIMENSION]\nUNLOADED_RADIUS = 300\n[VERTICAL]\nFNOMIN = 4\n"
      "[OPERATING_CONDITIONS]\nNOMPRES = 2.5\n";
  // FORCE/LENGTH^2 = kN/mm^2 = 1e9 Pa where no PRESSURE is given.
  const tire::TirParameters a = ParseTir("[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\n" + base, "t.tir");
  EXPECT_DOUBLE_EQ(a.Get("UNLOADED_RADIUS"), 0.3);
  EXPECT_DOUBLE_EQ(a.Get("FNOMIN"), 4000.0);
  EXPECT_DOUBLE_EQ(a.Get("NOMPRES"), 2.5e9);
  const tire::TirParameters b =
      ParseTir("[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\nPRESSURE = 'bar'\n" + base, "t.tir");
  EXPECT_DOUBLE_EQ(b.Get("NOMPRES"), 2.5e5);
}

TEST(TirFile, TableSection) {
  const tire::TirParameters p =
      ParseTir(std::string(kMinimal) + "[SHAPE]\n{radial width}\n 1.0 0.0\n 0.9 0.4\n", "t.tir");
  const tire::TirTable& t = p.tables.at("SHAPE");
  ASSERT_EQ(t.header.size(), 2u);
  EXPECT_EQ(t.header[1], "width");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[1][1], 0.4);
}

TEST(TirFile, Errors) {
  EXPECT_EQ(ErrorOf("[MODEL]\nFITTYP = 62\n[DIMENSION]\nUNLOADED_RADIUS = abc\n"),
            "t.tir:4: key 'UNLOADED_RADIUS': expected a number, got 'abc'");
  EXPECT_EQ(ErrorOf("[MODEL]\nFITTYP = 62\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n"),
            "t.tir: key '[VERTICAL]': missing section (a .tir file needs [MODEL], "
            "[DIMENSION] and [VERTICAL])");
  EXPECT_EQ(ErrorOf("[MODEL]\nFITTYP = 62\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n[VERTICAL]\n"
                    "FNOMIN =\n"),
            "t.tir:6: key 'FNOMIN': missing value (required in [VERTICAL])");
  EXPECT_EQ(ErrorOf("[UNITS]\nLENGTH = 'furlong'\n[MODEL]\nFITTYP = 62\n"),
            "t.tir:2: key 'LENGTH': unknown unit 'furlong', expected one of meter, mm, cm, km, "
            "inch, foot");
  EXPECT_EQ(ErrorOf("[MODEL]\nFITTYP = 5\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n[VERTICAL]\n"
                    "FNOMIN = 1\n"),
            "t.tir:2: key 'FITTYP': expected 6 or 21 (MF 5.2), 61 (MF 6.1) or 62 (MF 6.2), "
            "got 5");
  EXPECT_EQ(ErrorOf("FITTYP = 62\n"), "t.tir:1: text before the first [SECTION]: 'FITTYP = 62'");
  EXPECT_EQ(ErrorOf("[MODEL]\nFITTYP = 62\nFITTYP = 61\n"),
            "t.tir:3: key 'FITTYP': given twice (first on line 2, in [MODEL])");
  EXPECT_EQ(ErrorOf("[MODEL]\nFITTYP = 'x\n"), "t.tir:2: unterminated quoted string");
  EXPECT_EQ(ErrorOf("[MODEL]\nFITTYP 62\n"),
            "t.tir:2: key '[MODEL]': expected KEY = value, got 'FITTYP 62'");
  EXPECT_EQ(ErrorOf("[MODEL]\nFITTYP = 62\n[DIMENSION]\nUNLOADED_RADIUS = -1\n[VERTICAL]\n"
                    "FNOMIN = 1\n"),
            "t.tir:4: key 'UNLOADED_RADIUS': expected a positive number, got -1");
  EXPECT_EQ(ErrorOf("[MODEL]\nFITTYP = 62\n[DIMENSION]\nUNLOADED_RADIUS = 1e999\n"),
            "t.tir:4: key 'UNLOADED_RADIUS': expected a number, got '1e999'");
}

TEST(TirFile, ReadTirFileMissingFile) {
  try {
    (void)ReadTirFile("no_such_file.tir");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "no_such_file.tir: file not found: expected a Magic Formula tyre property file "
              "(.tir)");
  }
}

// The reference files (data directory, tir/SOURCES.md gives the key values checked here).
TEST(TirFile, ReferenceFiles) {
  struct Case {
    const char* name;
    int fittyp;
    double r0, fnomin, nompres, pdx1, pky1;
  };
  const Case cases[] = {
      {"tir/mfeval_MagicFormula61_Parameters.tir", 61, 0.3943, 6752, 260000, 1.1632, -28.3155},
      {"tir/fsae_ttc_deidentified_MF61.tir", 61, 0.2025, 2750, 97000, 1.1004, -18.9867},
      {"tir/mfeval_MagicFormula62_Parameters.tir", 62, 0, 0, 0, 0, 0},
  };
  for (const Case& c : cases) {
    const std::string file = common::DataFile(c.name, TIREWEAR_DEFAULT_DATA_DIR);
    if (file.empty()) {
      GTEST_SKIP() << c.name << " not found in the data directory ("
                   << common::DataDir(TIREWEAR_DEFAULT_DATA_DIR)
                   << "); set TIREWEAR_DATA_DIR to run this test";
    }
    const tire::TirParameters p = ReadTirFile(file);
    EXPECT_EQ(p.fittyp, c.fittyp) << c.name;
    if (c.r0 == 0) continue;  // SOURCES.md gives no values for the MF 6.2 file
    EXPECT_DOUBLE_EQ(p.Get("UNLOADED_RADIUS"), c.r0) << c.name;
    EXPECT_DOUBLE_EQ(p.Get("FNOMIN"), c.fnomin) << c.name;
    EXPECT_DOUBLE_EQ(p.Get("NOMPRES"), c.nompres) << c.name;
    EXPECT_DOUBLE_EQ(p.Get("PDX1"), c.pdx1) << c.name;
    EXPECT_DOUBLE_EQ(p.Get("PKY1"), c.pky1) << c.name;
  }
}

}  // namespace
}  // namespace tirewear::io
