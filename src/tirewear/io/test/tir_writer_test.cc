// The .tir writer (io/tir_writer.h) against the project's reader (io/tir_file.h): what is
// written reads back to the same doubles (fmt's shortest round-trip form), the MF 6.1 sections
// and [UNITS] in SI are there, a key absent from the parameters reads back as the same default,
// and what the layout cannot hold or a non-finite value is refused rather than lost.
#include "tirewear/io/tir_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tirewear/io/tir_file.h"

namespace tirewear::io {
namespace {

using ::testing::HasSubstr;

tire::TirParameters Small() {
  tire::TirParameters p;
  p.fittyp = 61;
  p.values = {{"FITTYP", 61.0},
              {"UNLOADED_RADIUS", 0.3266},
              {"FNOMIN", 4000.0},
              {"NOMPRES", 2.7e5},
              {"PCX1", 1.0 / 3.0},
              {"PDX1", -0.0},
              {"PKY1", -21.123456789012345},
              {"QSY1", 1e-300},
              {"LMUX", 0.9},
              {"VERTICAL_STIFFNESS", 282500.0}};
  return p;
}

TEST(TirWriter, ReadsBackToTheSameValues) {
  const tire::TirParameters p = Small();
  const std::string text = WriteTir(p, {"written by a test", "second line"});
  const tire::TirParameters back = ParseTir(text, "w.tir");
  EXPECT_EQ(back.fittyp, 61);
  for (const auto& [key, value] : p.values) {
    ASSERT_TRUE(back.Has(key)) << key;
    EXPECT_EQ(back.Get(key), value) << key;
  }
  // Absent keys are left out and read back as the format's defaults (1 for a scaling factor,
  // written; 0 for a coefficient, not written).
  EXPECT_FALSE(back.Has("PEX1"));
  EXPECT_EQ(back.Get("LKX"), 1.0);
  EXPECT_TRUE(back.Has("LKX"));
  EXPECT_EQ(back.strings.at("TYRESIDE"), "LEFT");
  EXPECT_EQ(back.units.at("LENGTH"), "meter");
  EXPECT_EQ(back.units.at("FORCE"), "newton");
  EXPECT_EQ(back.units.at("ANGLE"), "radians");
  EXPECT_THAT(text, HasSubstr("$ written by a test\n$ second line\n"));
  EXPECT_THAT(text, HasSubstr("[MDI_HEADER]\nFILE_TYPE                = 'tir'\n"));
  EXPECT_EQ(text.find("-0\n"), std::string::npos);  // no negative zero written
  // Sections without a key are left out.
  EXPECT_EQ(text.find("[INERTIA]"), std::string::npos);
}

TEST(TirWriter, RefusesWhatItCannotWrite) {
  tire::TirParameters p = Small();
  p.values["NOT_A_KEY"] = 1.0;
  EXPECT_THROW(WriteTir(p, {}), std::invalid_argument);
  p = Small();
  p.values["PDX1"] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(WriteTir(p, {}), std::invalid_argument);
  p.values["PDX1"] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(WriteTir(p, {}), std::invalid_argument);
}

}  // namespace
}  // namespace tirewear::io
