#include "tirewear/io/road_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tirewear/io/errors.h"
#include "tirewear/road/road_profile.h"

namespace tirewear::io {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

constexpr double kTight = 1e-12;  // one mm -> m conversion and interpolation [m]

// Message of the InputError thrown by parsing `text` as "bad.csv"; fails the test otherwise.
std::string CsvError(const std::string& text) {
  try {
    ParseRoadCsv(text, "bad.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

TEST(ParseRoadCsvTest, ReadsMillimetresAsMetresOnAUniformGrid) {
  const road::RoadProfile road = ParseRoadCsv(R"(# surveyed 2024, left and right wheel paths
distance_m,left_mm,right_mm

0.0, 1.5, -2
0.5, 3.0, 0
# a comment between rows
1.0, -4.25, 10
1.5, 0, 1e1
)",
                                              "survey.csv");
  EXPECT_EQ(road.num_samples(), 4);
  EXPECT_DOUBLE_EQ(road.step(), 0.5);
  EXPECT_DOUBLE_EQ(road.length(), 1.5);
  EXPECT_EQ(road.source(), "survey.csv");
  EXPECT_FALSE(road.periodic());
  EXPECT_NEAR(road.Height(road::kLeftTrack, 0.0), 1.5e-3, kTight);
  EXPECT_NEAR(road.Height(road::kLeftTrack, 1.0), -4.25e-3, kTight);
  EXPECT_NEAR(road.Height(road::kLeftTrack, 0.25), 2.25e-3, kTight);  // linear between rows
  EXPECT_NEAR(road.Height(road::kRightTrack, 1.5), 10e-3, kTight);
  EXPECT_NEAR(road.Height(road::kRightTrack, 9.0), 10e-3, kTight);  // held beyond the end
}

TEST(ParseRoadCsvTest, ResamplesNonUniformDistances) {
  // A ramp of 2 mm/m sampled at uneven distances: resampling at the smallest spacing (0.25 m)
  // keeps it exactly.
  const road::RoadProfile road = ParseRoadCsv(
      "\xEF\xBB\xBF"
      "distance_m,left_mm,right_mm\r\n10,20,0\r\n10.25,20.5,0\r\n11,22,0\r\n12.5,25,0\r\n",
      "ramp.csv");
  EXPECT_DOUBLE_EQ(road.start(), 10.0);
  EXPECT_NEAR(road.step(), 0.25, kTight);
  EXPECT_EQ(road.num_samples(), 11);
  for (double x : {10.0, 10.6, 11.3, 12.5}) {
    EXPECT_NEAR(road.Height(road::kLeftTrack, x), 1e-3 * (20.0 + 2.0 * (x - 10.0)), kTight);
  }
}

TEST(ParseRoadCsvTest, EmptyFileIsAnError) {
  EXPECT_THAT(CsvError(""), AllOf(StartsWith("bad.csv: "), HasSubstr("empty file"),
                                  HasSubstr("distance_m,left_mm,right_mm")));
  EXPECT_THAT(CsvError("# only a comment\n\n"), HasSubstr("empty file"));
}

// The header is named by position and never quoted (issue 8: a message never quotes another
// file's content).
TEST(ParseRoadCsvTest, WrongHeaderNamesTheColumn) {
  EXPECT_EQ(CsvError("distance_m,left_m,right_mm\n0,0,0\n1,0,0\n"),
            "bad.csv:1: column 2 of the header: expected 'left_mm' (the header is exactly "
            "distance_m,left_mm,right_mm)");
  EXPECT_THAT(CsvError("# units!\ntime_s,speed_kmh\n"),
              AllOf(StartsWith("bad.csv:2: column 1 of the header: expected 'distance_m'"),
                    Not(HasSubstr("time_s"))));
  EXPECT_THAT(CsvError("distance_m,left_mm\n"),
              AllOf(StartsWith("bad.csv:1: "), HasSubstr("header has 2 columns")));
  EXPECT_THAT(CsvError("distance_m,left_mm,right_mm,slope_pct\n"),
              AllOf(StartsWith("bad.csv:1: "), HasSubstr("header has 4 columns"),
                    Not(HasSubstr("slope_pct"))));
}

TEST(ParseRoadCsvTest, WrongFieldCountNamesTheLine) {
  EXPECT_THAT(CsvError("distance_m,left_mm,right_mm\n0,1,2\n1,2\n"),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("expected 3 fields"),
                    HasSubstr("header on line 1"), HasSubstr("got 2")));
  EXPECT_THAT(CsvError("distance_m,left_mm,right_mm\n0,1,2,3\n"),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("got 4")));
}

TEST(ParseRoadCsvTest, NonNumbersNameLineAndColumn) {
  const std::string header = "distance_m,left_mm,right_mm\n0,0,0\n";
  EXPECT_THAT(CsvError(header + "1,abc,0\n"),
              AllOf(StartsWith("bad.csv:3: key 'left_mm': column 2: "),
                    HasSubstr("expected a number, got 'abc'")));
  EXPECT_THAT(CsvError(header + "1,0,nan\n"),
              AllOf(StartsWith("bad.csv:3: key 'right_mm': column 3: "),
                    HasSubstr("expected a finite number, got 'nan'")));
  EXPECT_THAT(CsvError(header + "inf,0,0\n"),
              AllOf(StartsWith("bad.csv:3: key 'distance_m': column 1: "),
                    HasSubstr("finite number, got 'inf'")));
  EXPECT_THAT(CsvError(header + "1,,0\n"), HasSubstr("got an empty field"));
  EXPECT_THAT(CsvError(header + "1,1e999,0\n"), HasSubstr("within the range of double"));
  EXPECT_THAT(CsvError(header + "1,2mm,0\n"), HasSubstr("expected a number, got '2mm'"));
}

TEST(ParseRoadCsvTest, NonIncreasingDistanceIsAnError) {
  EXPECT_THAT(CsvError("distance_m,left_mm,right_mm\n0,0,0\n2.5,0,0\n2.5,1,1\n"),
              AllOf(StartsWith("bad.csv:4: key 'distance_m': column 1: "),
                    HasSubstr("distance must increase strictly: 2.5 after 2.5")));
  EXPECT_THAT(CsvError("distance_m,left_mm,right_mm\n5,0,0\n# x\n4,0,0\n"),
              AllOf(StartsWith("bad.csv:4: "), HasSubstr("4 after 5")));
}

TEST(ParseRoadCsvTest, OneSampleIsAnError) {
  EXPECT_THAT(CsvError("distance_m,left_mm,right_mm\n0,0,0\n"),
              AllOf(StartsWith("bad.csv: "), HasSubstr("at least 2 samples"), HasSubstr("got 1")));
}

TEST(ReadRoadCsvTest, FileNotFoundNamesThePath) {
  const std::string path = "/nonexistent/dir/road.csv";
  try {
    ReadRoadCsv(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                AllOf(StartsWith(path + ": "), HasSubstr("file not found"), Not(HasSubstr(":0"))));
  }
}

TEST(ReadRoadCsvTest, ReadsAFileAndNamesItInErrors) {
  const std::filesystem::path dir(::testing::TempDir());
  const std::filesystem::path good = dir / "tirewear_road_file_test_good.csv";
  const std::filesystem::path bad = dir / "tirewear_road_file_test_bad.csv";
  {
    std::ofstream out(good, std::ios::binary);
    out << "distance_m,left_mm,right_mm\n0,1,2\n0.1,3,4\n0.2,5,6\n";
    std::ofstream out_bad(bad, std::ios::binary);
    out_bad << "distance_m,left_mm,right_mm\n0,1,2\n0.1,x,4\n";
  }
  const road::RoadProfile road = ReadRoadCsv(good.string());
  EXPECT_EQ(road.source(), good.string());
  EXPECT_NEAR(road.Height(road::kRightTrack, 0.15), 5e-3, kTight);
  try {
    ReadRoadCsv(bad.string());
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(StartsWith(bad.string() + ":3: "), HasSubstr("key 'left_mm'")));
  }
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace tirewear::io
