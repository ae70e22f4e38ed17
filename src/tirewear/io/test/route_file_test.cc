// Route file readers (io/route_file.h): good files and hostile ones, each hostile one with the
// exact message (file, line, column as key, what was expected), as the house rules require.
#include "tirewear/io/route_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "tirewear/common/data_dir.h"
#include "tirewear/common/units.h"
#include "tirewear/io/errors.h"

namespace tirewear::io {
namespace {

// Message of the InputError thrown by `parse`; fails the test otherwise.
std::string ErrorOf(const std::function<void()>& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(DriveCycleCsvTest, ReadsTimeAndSpeedInAnyColumnOrder) {
  const road::Route r =
      ParseDriveCycleCsv("# a cycle\nspeed_kmh,time_s\n0,0\n36,10\n36,20\n", "cycle.csv", "test");
  ASSERT_EQ(r.time.size(), 3u);
  EXPECT_EQ(r.name, "test");
  EXPECT_EQ(r.source, "cycle.csv");
  EXPECT_DOUBLE_EQ(r.time[2], 20.0);
  EXPECT_NEAR(r.speed[1], 10.0, 1e-12);  // 36 km/h = 10 m/s (definition of the km/h)
  EXPECT_TRUE(r.distance.empty());       // no curvature column: straight and level
}

TEST(DriveCycleCsvTest, CurvatureOverTimeBecomesCurvatureOverDistance) {
  // 10 m/s from t = 0: the distance of each sample is 10 t (integral of a constant speed).
  const road::Route r =
      ParseDriveCycleCsv("time_s,speed_kmh,curvature_1pm\n0,36,0\n1,36,0.01\n2,36,0.02\n", "c.csv");
  ASSERT_EQ(r.distance.size(), 3u);
  EXPECT_NEAR(r.distance[2], 20.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.CurvatureAt(15.0), 0.015);
}

TEST(DriveCycleCsvTest, HostileFilesNameFileLineAndColumn) {
  EXPECT_EQ(ErrorOf([] { ParseDriveCycleCsv("time_s\n0\n1\n", "c.csv"); }),
            "c.csv:1: missing column 'speed_kmh'; expected the columns time_s, speed_kmh, "
            "curvature_1pm (optional)");
  EXPECT_EQ(ErrorOf([] { ParseDriveCycleCsv("time_s,speed_kmh\n0,0\n1,abc\n", "c.csv"); }),
            "c.csv:3: key 'speed_kmh': column 2: expected a number, got 'abc'");
  EXPECT_EQ(ErrorOf([] { ParseDriveCycleCsv("time_s,speed_kmh\n0,0\n2,5\n1,5\n", "c.csv"); }),
            "c.csv:4: key 'time_s': column 1: must increase strictly: 1 after 2");
  EXPECT_EQ(ErrorOf([] { ParseDriveCycleCsv("time_s,speed_kmh\n0,0\n1,-5\n", "c.csv"); }),
            "c.csv:3: key 'speed_kmh': column 2: expected a non-negative value, got -5");
  EXPECT_EQ(ErrorOf([] { ParseDriveCycleCsv("time_s,speed_kmh\n3,0\n4,5\n", "c.csv"); }),
            "c.csv:2: key 'time_s': column 1: expected the first value to be 0, got 3");
  EXPECT_EQ(ErrorOf([] { ParseDriveCycleCsv("time_s,speed_kmh,grade_pct\n0,0,0\n", "c.csv"); }),
            "c.csv:1: column 3 of the header: unknown column 'grade_pct'; expected the columns "
            "time_s, speed_kmh, curvature_1pm (optional)");
  EXPECT_EQ(ErrorOf([] { ParseDriveCycleCsv("time_s,speed_kmh\n0,0\n1\n", "c.csv"); }),
            "c.csv:3: expected 2 fields as in the header on line 1, got 1");
  EXPECT_EQ(ErrorOf([] { ParseDriveCycleCsv("# nothing\n", "c.csv"); }),
            "c.csv: empty file: expected a header line with the columns time_s, speed_kmh, "
            "curvature_1pm (optional)");
  EXPECT_EQ(ErrorOf([] { ParseDriveCycleCsv("time_s,speed_kmh,time_s\n", "c.csv"); }),
            "c.csv:1: column 3 of the header: column 'time_s' given twice");
}

TEST(DriveCycleCsvTest, ComposedNedcMatchesTheDataDirectoryFile) {
  // The composed NEDC (road::NedcRoute, UN R83 breakpoints) against the data directory's
  // nedc.csv (1 Hz, the same R83 table, written to 6 decimals): equal at every second.
  const std::string path = common::DataFile("cycles/nedc.csv", TIREWEAR_DEFAULT_DATA_DIR);
  if (path.empty()) GTEST_SKIP() << "cycles/nedc.csv not in the data directory";
  const road::Route file = ReadDriveCycleCsv(path, "", "nedc");
  const road::Route composed = road::NedcRoute();
  EXPECT_DOUBLE_EQ(file.Duration(), composed.Duration());
  for (double t : file.time) {
    EXPECT_NEAR(file.SpeedAt(t), composed.SpeedAt(t), 1e-6 * common::kKmhToMs) << t;
  }
}

TEST(DriveCycleCsvTest, MissingFileNamesTheScenarioKey) {
  const std::string message =
      ErrorOf([] { ReadDriveCycleCsv("no_such_cycle.csv", "phase[0].route.cycle_file"); });
  EXPECT_EQ(message.rfind("no_such_cycle.csv: key 'phase[0].route.cycle_file': ", 0), 0u)
      << message;
}

TEST(RouteCsvTest, ReadsSiValuesAndBuildsARoute) {
  const std::string text =
      "distance_m,curvature_1pm,grade_pct,speed_kmh\n0,0,2,72\n500,0.01,2,72\n1000,0,-1,72\n";
  const road::DistanceProfile p = ParseRouteCsv(text, "r.csv");
  ASSERT_EQ(p.distance.size(), 3u);
  EXPECT_DOUBLE_EQ(p.grade[0], 0.02);  // 2 % = 0.02 (definition of the percent)
  EXPECT_NEAR(p.speed[0], 20.0, 1e-12);
  // As a profile at a constant 20 m/s: 1000 m take 50 s (dt = ds / v).
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "tw_route_test.csv";
  std::ofstream(file) << text;
  const road::Route r = ReadRouteCsvAsRoute(file.string(), road::SpeedMode::kProfile);
  EXPECT_NEAR(r.Duration(), 50.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.GradeAt(0.0), 0.02);
  std::filesystem::remove(file);
}

TEST(RouteCsvTest, HostileFiles) {
  EXPECT_EQ(ErrorOf([] { ParseRouteCsv("distance_m,curvature_1pm,speed_kmh\n0,0,5\n", "r.csv"); }),
            "r.csv:1: missing column 'grade_pct'; expected the columns distance_m, "
            "curvature_1pm, grade_pct, speed_kmh");
  EXPECT_EQ(ErrorOf([] {
              ParseRouteCsv(
                  "distance_m,curvature_1pm,grade_pct,speed_kmh\n0,0,0,50\n10,0,0,50\n5,0,0,50\n",
                  "r.csv");
            }),
            "r.csv:4: key 'distance_m': column 1: must increase strictly: 5 after 10");
  EXPECT_EQ(ErrorOf([] {
              ParseRouteCsv("distance_m,curvature_1pm,grade_pct,speed_kmh\n0,0,0,50\n10,0,0,-1\n",
                            "r.csv");
            }),
            "r.csv:3: key 'speed_kmh': column 4: expected a non-negative value, got -1");
  EXPECT_EQ(ErrorOf([] {
              ParseRouteCsv("distance_m,curvature_1pm,grade_pct,speed_kmh\n0,x,0,50\n10,0,0,1\n",
                            "r.csv");
            }),
            "r.csv:2: key 'curvature_1pm': column 2: expected a number, got 'x'");
}

TEST(RouteCsvTest, ConsecutiveStopsAreRefusedWithTheFile) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "tw_route_stop.csv";
  std::ofstream(file) << "distance_m,curvature_1pm,grade_pct,speed_kmh\n0,0,0,0\n10,0,0,0\n";
  const std::string message = ErrorOf([&] {
    ReadRouteCsvAsRoute(file.string(), road::SpeedMode::kProfile, {}, "phase[1].route.file");
  });
  EXPECT_EQ(message, file.string() +
                         ": key 'phase[1].route.file': route 'route': speed 0 at two "
                         "consecutive samples (distance 0.000000 m and 10.000000 m): the vehicle "
                         "would not move between them");
  std::filesystem::remove(file);
}

TEST(RouteCsvTest, AHugeDistanceIsRefusedNotPlanned) {
  // 1e12 m at the 1 m planning step would need 1e12 points: refused with the file and key
  // before any memory is taken.
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "tw_route_huge.csv";
  std::ofstream(file) << "distance_m,curvature_1pm,grade_pct,speed_kmh\n0,0,0,50\n1e12,0,0,50\n";
  const std::string message = ErrorOf([&] {
    ReadRouteCsvAsRoute(file.string(), road::SpeedMode::kLimit, {}, "phase[0].route_file");
  });
  EXPECT_EQ(message, file.string() +
                         ": key 'phase[0].route_file': route 'route': a route of "
                         "1000000000000.000000 m planned every 1.000000 m needs more than "
                         "20,000,000 points: give a larger step");
  std::filesystem::remove(file);
}

TEST(GpsCsvTest, ReadsSamplesWithAndWithoutTime) {
  const std::vector<road::GpsSample> a =
      ParseGpsCsv("lat_deg,lon_deg,elevation_m\n48.1,11.5,520\n48.2,11.6,521\n", "g.csv");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_DOUBLE_EQ(a[1].lon_deg, 11.6);
  EXPECT_FALSE(a[0].time_s.has_value());
  const std::vector<road::GpsSample> b = ParseGpsCsv(
      "time_s,lat_deg,lon_deg,elevation_m\n0,48.1,11.5,520\n1.5,48.2,11.6,521\n", "g.csv");
  ASSERT_TRUE(b[1].time_s.has_value());
  EXPECT_DOUBLE_EQ(*b[1].time_s, 1.5);
}

TEST(GpsCsvTest, HostileFiles) {
  EXPECT_EQ(ErrorOf([] { ParseGpsCsv("lat_deg,elevation_m\n1,2\n", "g.csv"); }),
            "g.csv:1: missing column 'lon_deg'; expected the columns lat_deg, lon_deg, "
            "elevation_m, time_s (optional)");
  EXPECT_EQ(ErrorOf([] { ParseGpsCsv("lat_deg,lon_deg,elevation_m\n91,0,0\n", "g.csv"); }),
            "g.csv:2: key 'lat_deg': column 1: expected a latitude in -90..90 degrees, got 91");
  EXPECT_EQ(ErrorOf([] {
              ParseGpsCsv("lat_deg,lon_deg,elevation_m,time_s\n0,0,0,5\n0,1,0,5\n", "g.csv");
            }),
            "g.csv:3: key 'time_s': column 4: must increase strictly: 5 after 5");
}

constexpr const char* kGpx = R"(<?xml version="1.0" encoding="UTF-8"?>
<gpx version="1.1" creator="test" xmlns="http://www.topografix.com/GPX/1/1">
  <trk><name>t</name>
    <trkseg>
      <trkpt lat="48.1000" lon="11.5000"><ele>520.5</ele><time>2024-05-01T10:00:00Z</time></trkpt>
      <trkpt lat="48.1001" lon="11.5001"><ele>521</ele><time>2024-05-01T10:00:01.5Z</time></trkpt>
    </trkseg>
    <trkseg>
      <trkpt lat="48.1002" lon="11.5002"><ele>522</ele><time>2024-05-01T12:00:03+02:00</time></trkpt>
    </trkseg>
  </trk>
</gpx>
)";

TEST(GpxTest, ReadsTrackPointsOfAllSegmentsWithTimesFromTheFirst) {
  const std::vector<road::GpsSample> g = ParseGpx(kGpx, "t.gpx");
  ASSERT_EQ(g.size(), 3u);
  EXPECT_DOUBLE_EQ(g[0].lat_deg, 48.1);
  EXPECT_DOUBLE_EQ(g[0].elevation_m, 520.5);
  EXPECT_DOUBLE_EQ(*g[0].time_s, 0.0);
  EXPECT_DOUBLE_EQ(*g[1].time_s, 1.5);
  // 12:00:03+02:00 is 10:00:03Z (ISO 8601 zone offset): 3 s after the first point.
  EXPECT_DOUBLE_EQ(*g[2].time_s, 3.0);
}

TEST(GpxTest, Iso8601) {
  double t = 0.0;
  ASSERT_TRUE(ParseIso8601("1970-01-02T00:00:00Z", &t));
  EXPECT_DOUBLE_EQ(t, 86400.0);  // one day after the POSIX epoch
  ASSERT_TRUE(ParseIso8601("2000-03-01T00:00:00Z", &t));
  EXPECT_DOUBLE_EQ(t, 951868800.0);  // POSIX time of 2000-03-01 (2000 is a leap year)
  EXPECT_FALSE(ParseIso8601("2023-02-29T00:00:00Z", &t));  // not a leap year
  EXPECT_FALSE(ParseIso8601("2024-05-01T10:00:00", &t));   // no zone
  EXPECT_FALSE(ParseIso8601("2024-05-01 10:00:00Z", &t));
}

TEST(GpxTest, HostileFiles) {
  EXPECT_EQ(
      ErrorOf([] { ParseGpx("<gpx><trk><trkseg>\n<trkpt lat='1' lon='2'>\n</gpx>", "b.gpx"); }),
      "b.gpx:3: not well-formed XML: Start-end tags mismatch");
  EXPECT_EQ(ErrorOf([] {
              ParseGpx("<?xml version='1.0'?>\n<gpx version='1.1'>\n<trk/>\n</gpx>\n", "b.gpx");
            }),
            "b.gpx:2: no <trkpt> in <gpx>/<trk>/<trkseg>: expected a GPX 1.1 track");
  EXPECT_EQ(ErrorOf([] { ParseGpx("<kml/>", "b.gpx"); }),
            "b.gpx:1: expected a <gpx> root element (GPX 1.1)");
  EXPECT_EQ(ErrorOf([] {
              ParseGpx("<gpx><trk><trkseg>\n<trkpt lat='1'/>\n</trkseg></trk></gpx>", "b.gpx");
            }),
            "b.gpx:2: key 'lon': <trkpt> without the attribute");
  EXPECT_EQ(ErrorOf([] {
              ParseGpx("<gpx><trk><trkseg>\n<trkpt lat='x' lon='2'/>\n</trkseg></trk></gpx>",
                       "b.gpx");
            }),
            "b.gpx:2: key 'lat': expected a number, got 'x'");
  EXPECT_EQ(ErrorOf([] {
              ParseGpx(
                  "<gpx><trk><trkseg>\n<trkpt lat='1' lon='2'><time>noon</time></trkpt>\n"
                  "</trkseg></trk></gpx>",
                  "b.gpx");
            }),
            "b.gpx:2: key 'time': expected an ISO 8601 date-time such as 2024-05-01T10:00:00Z, "
            "got 'noon'");
  EXPECT_EQ(ErrorOf([] {
              ParseGpx(
                  "<gpx><trk><trkseg>\n"
                  "<trkpt lat='1' lon='2'><time>2024-01-01T00:00:05Z</time></trkpt>\n"
                  "<trkpt lat='1' lon='3'><time>2024-01-01T00:00:04Z</time></trkpt>\n"
                  "</trkseg></trk></gpx>",
                  "b.gpx");
            }),
            "b.gpx:3: key 'time': must increase strictly: 2024-01-01T00:00:04Z is not after the "
            "previous point's time");
  EXPECT_EQ(ErrorOf([] {
              ParseGpx(
                  "<gpx><trk><trkseg>\n<trkpt lat='1' lon='2'><ele>5</ele></trkpt>\n"
                  "<trkpt lat='1' lon='3'/>\n</trkseg></trk></gpx>",
                  "b.gpx");
            }),
            "b.gpx:3: key 'ele': given on some <trkpt> only: expected it on every point or none");
}

}  // namespace
}  // namespace tirewear::io
