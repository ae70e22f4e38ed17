#include "tirewear/io/trace.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "tirewear/common/data_dir.h"
#include "tirewear/io/errors.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::io {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

constexpr double kTight = 1e-12;  // round-off tolerance for single conversions [relative]

// Trapezoidal integral of channel c over the trace's time [SI unit * s].
double TrapezoidIntegral(const Trace& trace, int c) {
  const std::vector<double>& t = trace.time();
  const std::vector<double>& v = trace.channel(c);
  double sum = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) sum += 0.5 * (v[i] + v[i - 1]) * (t[i] - t[i - 1]);
  return sum;
}

// Reference interpolation by linear search, independent of the cursor in Trace::Sample.
double NaiveSample(const std::vector<double>& t, const std::vector<double>& v, double x) {
  if (x <= t.front()) return v.front();
  if (x >= t.back()) return v.back();
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (x < t[i + 1]) return v[i] + (x - t[i]) / (t[i + 1] - t[i]) * (v[i + 1] - v[i]);
  }
  return v.back();
}

// Message of the InputError thrown by parsing `text` as "bad.csv"; fails the test otherwise.
std::string CsvError(const std::string& text) {
  try {
    ParseTraceCsv(text, "bad.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

std::string ChannelUnitError(const std::string& channel) {
  try {
    ParseChannelUnit(channel);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument for channel " << channel;
  return "";
}

double ToSi(const std::string& channel, double value) {
  const ChannelUnit u = ParseChannelUnit(channel);
  return u.scale * value + u.offset;
}

// ---------------------------------------------------------------------------------------------
// Channel units

TEST(ParseChannelUnitTest, KmhConvertsToMetresPerSecond) {
  const ChannelUnit u = ParseChannelUnit("speed_kmh");
  EXPECT_EQ(u.si_name, "speed");
  EXPECT_TRUE(u.non_negative);
  EXPECT_NEAR(u.scale * 36.0 + u.offset, 10.0, 10.0 * kTight);  // 36 km/h = 10 m/s
}

TEST(ParseChannelUnitTest, CelsiusConvertsToKelvinWithOffset) {
  const ChannelUnit u = ParseChannelUnit("temperature_c");
  EXPECT_EQ(u.si_name, "temperature");
  EXPECT_FALSE(u.non_negative);
  EXPECT_NEAR(u.scale * 20.0 + u.offset, 293.15, 293.15 * kTight);  // 20 C = 293.15 K
  EXPECT_DOUBLE_EQ(ToSi("temperature_k", 300.0), 300.0);
}

TEST(ParseChannelUnitTest, HandComputedFactorsForEverySuffix) {
  const double pi = std::numbers::pi;
  EXPECT_DOUBLE_EQ(ToSi("time_s", 12.5), 12.5);
  EXPECT_DOUBLE_EQ(ToSi("speed_ms", 7.0), 7.0);
  EXPECT_DOUBLE_EQ(ToSi("load_n", 4000.0), 4000.0);
  EXPECT_DOUBLE_EQ(ToSi("load_kn", 4.5), 4500.0);
  EXPECT_DOUBLE_EQ(ToSi("pressure_kpa", 220.0), 220000.0);
  EXPECT_DOUBLE_EQ(ToSi("pressure_pa", 101325.0), 101325.0);
  EXPECT_DOUBLE_EQ(ToSi("slip_angle_deg", 180.0), pi);
  EXPECT_DOUBLE_EQ(ToSi("camber_rad", 0.1), 0.1);
  EXPECT_DOUBLE_EQ(ToSi("toe_arcmin", 60.0), pi / 180.0);  // 60 arcmin = 1 deg
  EXPECT_DOUBLE_EQ(ToSi("distance_m", 3.0), 3.0);
  EXPECT_DOUBLE_EQ(ToSi("depth_mm", 8.0), 0.008);
  EXPECT_DOUBLE_EQ(ToSi("distance_km", 1.5), 1500.0);
  EXPECT_DOUBLE_EQ(ToSi("wear_pct", 50.0), 0.5);
  EXPECT_DOUBLE_EQ(ToSi("wheel_speed_rpm", 60.0), 2.0 * pi);  // 1 rev/s
  EXPECT_DOUBLE_EQ(ToSi("wheel_speed_rads", 3.0), 3.0);
}

TEST(ParseChannelUnitTest, SiNameStripsOnlyTheLastSuffix) {
  EXPECT_EQ(ParseChannelUnit("slip_angle_deg").si_name, "slip_angle");
  EXPECT_EQ(ParseChannelUnit("time_s").si_name, "time");
  EXPECT_EQ(ParseChannelUnit("road_distance_km").si_name, "road_distance");
}

TEST(ParseChannelUnitTest, NonNegativeByTheLastWordOfTheQuantity) {
  EXPECT_TRUE(ParseChannelUnit("time_s").non_negative);
  EXPECT_TRUE(ParseChannelUnit("load_kn").non_negative);
  EXPECT_TRUE(ParseChannelUnit("vertical_load_n").non_negative);
  EXPECT_TRUE(ParseChannelUnit("pressure_kpa").non_negative);
  EXPECT_TRUE(ParseChannelUnit("distance_km").non_negative);
  EXPECT_TRUE(ParseChannelUnit("wheel_speed_rpm").non_negative);
  EXPECT_FALSE(ParseChannelUnit("slip_angle_deg").non_negative);
  EXPECT_FALSE(ParseChannelUnit("fy_n").non_negative);        // lateral force is signed
  EXPECT_FALSE(ParseChannelUnit("overload_n").non_negative);  // a word must match whole
}

TEST(ParseChannelUnitTest, DimensionlessNamesAreAcceptedExactly) {
  for (const char* name : {"slip", "slip_ratio", "kappa", "mu"}) {
    const ChannelUnit u = ParseChannelUnit(name);
    EXPECT_EQ(u.si_name, name);
    EXPECT_EQ(u.scale, 1.0);
    EXPECT_EQ(u.offset, 0.0);
    EXPECT_FALSE(u.non_negative);
  }
}

TEST(ParseChannelUnitTest, UnknownSuffixListsTheKnownOnes) {
  EXPECT_THAT(ChannelUnitError("speed_mph"),
              AllOf(HasSubstr("channel 'speed_mph'"), HasSubstr("unknown unit suffix '_mph'"),
                    HasSubstr("_kmh"), HasSubstr("_kpa"), HasSubstr("_rpm"), HasSubstr("slip")));
  EXPECT_THAT(ChannelUnitError("speed"),
              AllOf(HasSubstr("channel 'speed'"), HasSubstr("no unit suffix"), HasSubstr("_kmh")));
  EXPECT_THAT(ChannelUnitError("delta_1"), HasSubstr("unknown unit suffix '_1'"));
  EXPECT_THAT(ChannelUnitError("_kmh"), HasSubstr("no quantity name before"));
  EXPECT_THAT(ChannelUnitError("Speed_KMH"), HasSubstr("unknown unit suffix '_KMH'"));
}

// ---------------------------------------------------------------------------------------------
// Trace sampling

Trace HandTrace() {
  // speed: 1 at t=0, 5 at t=2, -1 at t=5 (a signed quantity, to see the slope change sign).
  return Trace({0.0, 2.0, 5.0}, {"v"}, {{1.0, 5.0, -1.0}}, "hand");
}

TEST(TraceTest, LinearInterpolationMatchesHandValues) {
  const Trace trace = HandTrace();
  const int v = trace.Channel("v");
  EXPECT_DOUBLE_EQ(trace.Sample(v, 1.0), 3.0);  // 1 + (1/2) * 4
  EXPECT_DOUBLE_EQ(trace.Sample(v, 3.5), 2.0);  // 5 + (1.5/3) * (-6)
  EXPECT_DOUBLE_EQ(trace.Sample(v, 0.5), 2.0);  // 1 + (0.5/2) * 4
  EXPECT_DOUBLE_EQ(trace.Sample(v, 2.0), 5.0);  // breakpoint exactly
  EXPECT_DOUBLE_EQ(trace.Sample(v, 4.0), 1.0);  // 5 + (2/3) * (-6)
}

TEST(TraceTest, EndValuesAreHeldOutside) {
  const Trace trace = HandTrace();
  EXPECT_EQ(trace.Sample(0, -10.0), 1.0);
  EXPECT_EQ(trace.Sample(0, 0.0), 1.0);
  EXPECT_EQ(trace.Sample(0, 5.0), -1.0);
  EXPECT_EQ(trace.Sample(0, 1e9), -1.0);
  EXPECT_DOUBLE_EQ(trace.start_time(), 0.0);
  EXPECT_DOUBLE_EQ(trace.end_time(), 5.0);
  EXPECT_DOUBLE_EQ(trace.duration(), 5.0);
}

TEST(TraceTest, RandomAccessAfterMonotoneSweepMatchesNaiveSearch) {
  // Non-uniform grid: t_i = i + 0.3 sin(i), v_i = cos(0.7 i).
  std::vector<double> t;
  std::vector<double> v;
  for (int i = 0; i < 200; ++i) {
    t.push_back(i + 0.3 * std::sin(i));
    v.push_back(std::cos(0.7 * i));
  }
  const Trace trace(t, {"v"}, {v}, "grid");
  // Monotone sweep with steps smaller and larger than a segment.
  for (double dt : {0.01, 0.37, 2.9, 17.0}) {
    for (double x = -1.0; x < 201.0; x += dt) {
      ASSERT_NEAR(trace.Sample(0, x), NaiveSample(t, v, x), 1e-14) << "x = " << x;
    }
  }
  // Backwards and jumping access, which invalidates the cursor each time.
  for (int k = 0; k < 500; ++k) {
    const double x = std::fmod(k * 73.123, 203.0) - 1.0;
    ASSERT_NEAR(trace.Sample(0, x), NaiveSample(t, v, x), 1e-14) << "x = " << x;
  }
}

TEST(TraceTest, ChannelErrorNamesSourceAndAvailableChannels) {
  const Trace trace({0.0, 1.0}, {"speed", "load"}, {{0.0, 1.0}, {2.0, 3.0}}, "cycle.csv");
  EXPECT_EQ(trace.Channel("load"), 1);
  EXPECT_TRUE(trace.HasChannel("speed"));
  EXPECT_FALSE(trace.HasChannel("pressure"));
  try {
    trace.Channel("pressure");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("cycle.csv"), HasSubstr("'pressure'"),
                                HasSubstr("available channels: speed, load")));
  }
}

TEST(TraceTest, ConstructorRejectsInconsistentData) {
  EXPECT_THROW(Trace({0.0, 1.0}, {"v"}, {{1.0}}, "t"), std::invalid_argument);
  EXPECT_THROW(Trace({0.0, 0.0}, {"v"}, {{1.0, 2.0}}, "t"), std::invalid_argument);
  EXPECT_THROW(Trace({0.0}, {"v"}, {{1.0}}, "t"), std::invalid_argument);
  EXPECT_THROW(Trace({0.0, 1.0}, {"v", "v"}, {{1.0, 2.0}, {1.0, 2.0}}, "t"), std::invalid_argument);
  EXPECT_THROW(Trace({0.0, 1.0}, {"v"}, {{1.0, NAN}}, "t"), std::invalid_argument);
  try {
    Trace({0.0, 2.0, 1.0}, {"v"}, {{1.0, 2.0, 3.0}}, "gen");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("'gen'"), HasSubstr("time must increase strictly: 1 "
                                                              "after 2")));
  }
}

TEST(TraceTest, SampleRejectsBadChannelAndNanTime) {
  const Trace trace = HandTrace();
  EXPECT_THROW(trace.Sample(1, 0.0), std::out_of_range);
  EXPECT_THROW(trace.Sample(-1, 0.0), std::out_of_range);
  EXPECT_THROW(trace.Sample(0, NAN), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// CSV parsing

TEST(ParseTraceCsvTest, ConvertsToSiAndSkipsCommentsBlankLinesCrlfAndSpaces) {
  const std::string text =
      "\xEF\xBB\xBF# drum test\r\n"
      "\r\n"
      " time_s , speed_kmh ,temperature_c, load_kn\r\n"
      "0, 36, 20, 4\r\n"
      "   # a comment between rows\r\n"
      "\t2.5,72,-10,+4.5\r\n"
      "\r\n"
      "5,0,0,0";  // no final newline
  const Trace trace = ParseTraceCsv(text, "inline.csv");
  EXPECT_EQ(trace.source(), "inline.csv");
  ASSERT_EQ(trace.time().size(), 3u);
  EXPECT_EQ(trace.names(), (std::vector<std::string>{"speed", "temperature", "load"}));
  EXPECT_DOUBLE_EQ(trace.time()[1], 2.5);
  const int speed = trace.Channel("speed");
  const int temp = trace.Channel("temperature");
  const int load = trace.Channel("load");
  EXPECT_NEAR(trace.channel(speed)[0], 10.0, 1e-12);  // 36 km/h
  EXPECT_NEAR(trace.channel(speed)[1], 20.0, 1e-12);  // 72 km/h
  EXPECT_NEAR(trace.channel(temp)[0], 293.15, 1e-12);
  EXPECT_NEAR(trace.channel(temp)[1], 263.15, 1e-12);
  EXPECT_DOUBLE_EQ(trace.channel(load)[1], 4500.0);
  EXPECT_NEAR(trace.Sample(speed, 1.25), 15.0, 1e-12);  // midway between 10 and 20 m/s
}

TEST(ParseTraceCsvTest, EmptyFile) {
  for (const std::string text : {"", "\n\n", "# only a comment\r\n  \n"}) {
    EXPECT_THAT(CsvError(text),
                AllOf(StartsWith("bad.csv: "),
                      HasSubstr("empty file: expected a header line such as time_s,speed_kmh")));
  }
}

TEST(ParseTraceCsvTest, HeaderMustStartWithTime) {
  // Named by position, not quoted (issue 8: a message never quotes another file's content).
  EXPECT_EQ(CsvError("# c\nspeed_kmh,time_s\n0,0\n1,1\n"),
            "bad.csv:2: column 1 of the header: expected time_s (time in seconds), as in "
            "time_s,speed_kmh");
  EXPECT_THAT(CsvError("time_s\n0\n1\n"),
              AllOf(StartsWith("bad.csv:1: "), HasSubstr("expected at least one channel")));
}

TEST(ParseTraceCsvTest, DuplicateChannel) {
  // speed_ms and speed_kmh both give "speed".
  EXPECT_THAT(CsvError("time_s,speed_kmh,speed_ms\n0,0,0\n1,1,1\n"),
              AllOf(StartsWith("bad.csv:1: "), HasSubstr("column 3 of the header repeats column 2"),
                    HasSubstr("duplicate channel 'speed'")));
}

TEST(ParseTraceCsvTest, UnknownUnitSuffix) {
  EXPECT_THAT(CsvError("time_s,speed_mph\n0,0\n1,1\n"),
              AllOf(StartsWith("bad.csv:1: column 2 of the header: "),
                    HasSubstr("unknown unit suffix '_mph'"), HasSubstr("_kmh")));
  EXPECT_THAT(
      CsvError("time_s,speed_kmh,\n0,0,\n1,1,\n"),
      AllOf(StartsWith("bad.csv:1: "), HasSubstr("column 3 of the header: empty channel name")));
}

TEST(ParseTraceCsvTest, WrongNumberOfFields) {
  EXPECT_THAT(CsvError("time_s,speed_kmh\n0,0\n\n1,1,1\n"),
              AllOf(StartsWith("bad.csv:4: "),
                    HasSubstr("expected 2 fields as in the header on line 1"), HasSubstr("got 3")));
  EXPECT_THAT(CsvError("time_s,speed_kmh\n0,0\n1\n"),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("expected 2 fields"), HasSubstr("got 1")));
}

TEST(ParseTraceCsvTest, FieldThatIsNotANumber) {
  EXPECT_THAT(CsvError("# c\ntime_s,speed_kmh\n0,0\n\n1,abc\n"),
              AllOf(StartsWith("bad.csv:5: "), HasSubstr("key 'speed_kmh'"),
                    HasSubstr("expected a number, got 'abc'")));
  EXPECT_THAT(CsvError("time_s,speed_kmh\n0,0\n1,12.5x\n"),  // trailing garbage
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("expected a number, got '12.5x'")));
  EXPECT_THAT(CsvError("time_s,speed_kmh\n0,0\n1,1 2\n"),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("got '1 2'")));
  EXPECT_THAT(CsvError("time_s,speed_kmh\n0,\n1,1\n"),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("key 'speed_kmh'"),
                    HasSubstr("got an empty field")));
  EXPECT_THAT(CsvError("time_s,speed_kmh\nzero,0\n1,1\n"),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("key 'time_s'"),
                    HasSubstr("expected a number, got 'zero'")));
  EXPECT_THAT(CsvError("time_s,speed_kmh\n0,0\n1,1e999\n"),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("within the range of double")));
}

TEST(ParseTraceCsvTest, NanOrInfinity) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity"}) {
    EXPECT_THAT(CsvError(std::string("time_s,slip_angle_deg\n0,0\n1,") + bad + "\n"),
                AllOf(StartsWith("bad.csv:3: "), HasSubstr("key 'slip_angle_deg'"),
                      HasSubstr(std::string("expected a finite number, got '") + bad + "'")));
  }
}

TEST(ParseTraceCsvTest, NegativeValueInNonNegativeChannel) {
  EXPECT_THAT(CsvError("time_s,speed_kmh,load_n\n0,10,4000\n1,10,-5\n"),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("key 'load_n'"),
                    HasSubstr("expected a non-negative value, got -5")));
  EXPECT_THAT(CsvError("time_s,pressure_kpa\n0,-1\n1,1\n"),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("key 'pressure_kpa'")));
  EXPECT_THAT(CsvError("time_s,speed_kmh\n-1,0\n1,1\n"),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("key 'time_s'")));
  // Signed channels may be negative: a slip angle of -2 deg parses.
  EXPECT_NO_THROW(ParseTraceCsv("time_s,slip_angle_deg\n0,-2\n1,2\n", "ok.csv"));
}

TEST(ParseTraceCsvTest, TimeMustIncreaseStrictly) {
  EXPECT_THAT(CsvError("time_s,speed_kmh\n11.0,0\n12.0,1\n12.0,2\n"),
              AllOf(StartsWith("bad.csv:4: "), HasSubstr("key 'time_s'"),
                    HasSubstr("time must increase strictly: 12.0 after 12.0")));
  EXPECT_THAT(
      CsvError("time_s,speed_kmh\n0,0\n2,1\n1,2\n"),
      AllOf(StartsWith("bad.csv:4: "), HasSubstr("time must increase strictly: 1 after 2")));
}

TEST(ParseTraceCsvTest, FewerThanTwoSamples) {
  EXPECT_THAT(
      CsvError("time_s,speed_kmh\n0,0\n"),
      AllOf(StartsWith("bad.csv: "), HasSubstr("expected at least 2 samples"), HasSubstr("got 1")));
  EXPECT_THAT(CsvError("time_s,speed_kmh\n# nothing\n"), HasSubstr("got 0"));
}

// ---------------------------------------------------------------------------------------------
// Reading files

TEST(ReadTraceCsvTest, FileNotFoundNamesThePathWithoutLine) {
  const std::string path = "/nonexistent/dir/cycle.csv";
  try {
    ReadTraceCsv(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                AllOf(StartsWith(path + ": "), HasSubstr("file not found"), Not(HasSubstr(":0"))));
  }
}

TEST(ReadTraceCsvTest, ErrorInAFileNamesThePathAndLine) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / "tirewear_trace_test_bad.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "time_s,speed_kmh\r\n0,0\r\n1,-3\r\n";
  }
  try {
    ReadTraceCsv(path.string());
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(StartsWith(path.string() + ":3: "), HasSubstr("key 'speed_kmh'"),
                                HasSubstr("non-negative")));
  }
  std::filesystem::remove(path);
}

TEST(ReadTraceCsvTest, NedcDistanceMatchesSources) {
  // SOURCES.md: nedc.csv has 1181 samples, last t = 1180 s, v_max 120 km/h, and a trapezoidal
  // distance of 11.028 km (ECE part 4.073 km + EUDC 6.955 km).
  // The cycle comes from another project: read from the data directory, skipped without it.
  const std::string file = common::DataFile("cycles/nedc.csv", TIREWEAR_DEFAULT_DATA_DIR);
  if (file.empty()) {
    GTEST_SKIP() << "cycles/nedc.csv not found in the data directory ("
                 << common::DataDir(TIREWEAR_DEFAULT_DATA_DIR)
                 << "); set TIREWEAR_DATA_DIR to run this test";
  }
  const Trace nedc = ReadTraceCsv(file);
  ASSERT_EQ(nedc.time().size(), 1181u);
  EXPECT_DOUBLE_EQ(nedc.end_time(), 1180.0);
  const int speed = nedc.Channel("speed");
  double v_max = 0.0;
  for (double v : nedc.channel(speed)) v_max = std::max(v_max, v);
  EXPECT_NEAR(v_max, 120.0 / 3.6, 1e-9);
  constexpr double kDistanceToleranceKm = 0.01;
  EXPECT_NEAR(TrapezoidIntegral(nedc, speed) / 1000.0, 11.028, kDistanceToleranceKm);
  // ECE-15 breakpoint (15 s, 15 km/h) and its ramp start (11 s, 0): 13 s is halfway.
  EXPECT_NEAR(nedc.Sample(speed, 13.0), 7.5 / 3.6, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Profile composer

Trace DrumCycle() {
  const double kmh = 1.0 / 3.6;
  using Kind = ProfileSegment::Kind;
  const std::vector<ProfileSegment> cycle = {
      {Kind::kRamp, 28.0, 85.0 * kmh},
      {Kind::kHold, 2.0, 0.0},
      {Kind::kRamp, 28.0, 15.0 * kmh},
      {Kind::kHold, 2.0, 0.0},
  };
  return ComposeProfile("speed", 15.0 * kmh, cycle, 15, "drum");
}

TEST(ComposeProfileTest, DrumCycleDurationValuesAndDistance) {
  const Trace drum = DrumCycle();
  const double kmh = 1.0 / 3.6;
  EXPECT_EQ(drum.source(), "drum");
  EXPECT_EQ(drum.names(), std::vector<std::string>{"speed"});
  EXPECT_DOUBLE_EQ(drum.duration(), 900.0);  // 15 x 60 s
  ASSERT_EQ(drum.time().size(), 61u);        // start + 15 x 4 breakpoints
  const int v = drum.Channel("speed");
  EXPECT_NEAR(drum.Sample(v, 14.0), 50.0 * kmh, 1e-12);             // 15 + 70 * 14/28
  EXPECT_NEAR(drum.Sample(v, 29.0), 85.0 * kmh, 1e-12);             // hold at the top
  EXPECT_NEAR(drum.Sample(v, 59.0), 15.0 * kmh, 1e-12);             // hold at the bottom
  EXPECT_NEAR(drum.Sample(v, 60.0 * 7 + 14.0), 50.0 * kmh, 1e-12);  // same in every repeat
  // Symmetric ramps around 50 km/h and equal holds at 85 and 15: the mean speed is 50 km/h,
  // so the distance is 50/3.6 m/s x 900 s = 12.5 km (trapezoids are exact here).
  const double distance = TrapezoidIntegral(drum, v);
  EXPECT_NEAR(distance / drum.duration(), 50.0 * kmh, 1e-12);
  EXPECT_NEAR(distance / 1000.0, 12.5, 1e-12);
}

TEST(ComposeProfileTest, BreakpointsAreExactAndStrictlyIncreasing) {
  const Trace drum = DrumCycle();
  const std::vector<double>& t = drum.time();
  for (std::size_t i = 1; i < t.size(); ++i) ASSERT_GT(t[i], t[i - 1]) << "i = " << i;
  for (int r = 0; r <= 15; ++r) EXPECT_EQ(t[static_cast<std::size_t>(4 * r)], 60.0 * r);
  // A period that is not a binary fraction still ends each repeat exactly at r x period.
  using Kind = ProfileSegment::Kind;
  const Trace fine =
      ComposeProfile("slip", 0.0, {{Kind::kRamp, 0.1, 0.05}, {Kind::kRamp, 0.2, 0.0}}, 1000);
  EXPECT_EQ(fine.end_time(), 1000.0 * (0.1 + 0.2));
  for (std::size_t i = 1; i < fine.time().size(); ++i) {
    ASSERT_GT(fine.time()[i], fine.time()[i - 1]);
  }
}

TEST(ComposeProfileTest, RejectsBadSegments) {
  using Kind = ProfileSegment::Kind;
  auto error = [](const std::vector<ProfileSegment>& segments, int repeat, double initial) {
    try {
      ComposeProfile("speed", initial, segments, repeat, "rig");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "no exception";
    return std::string();
  };
  EXPECT_THAT(error({{Kind::kRamp, 0.0, 1.0}}, 1, 0.0),
              AllOf(HasSubstr("'rig'"), HasSubstr("segment 1: duration must be > 0 s, got 0")));
  EXPECT_THAT(error({{Kind::kHold, 1.0, 0.0}, {Kind::kHold, -2.0, 0.0}}, 1, 0.0),
              HasSubstr("segment 2: duration must be > 0 s, got -2"));
  EXPECT_THAT(error({{Kind::kHold, 1.0, 0.0}}, 0, 0.0), HasSubstr("repeat must be >= 1, got 0"));
  EXPECT_THAT(error({}, 1, 0.0), HasSubstr("at least one segment"));
  EXPECT_THAT(error({{Kind::kRamp, 1.0, -1.0}}, 1, 0.0),
              HasSubstr("segment 1 target must be non-negative, got -1"));
  // 1e6 s + 1e-20 s rounds to 1e6 s: the breakpoint would repeat, so it is refused.
  EXPECT_THAT(error({{Kind::kHold, 1e6, 0.0}, {Kind::kHold, 1e-20, 0.0}}, 1, 0.0),
              HasSubstr("segment 2 of repeat 1: duration 1e-20 s is too short to resolve"));
}

}  // namespace
}  // namespace tirewear::io
