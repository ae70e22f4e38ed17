// The car's scenario keys and car file (issue 12): what the bundled car file reads to, and bad
// input refused with file, line, key and what was expected.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "tirewear/common/units.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/vehicle_file.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::io {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(TIREWEAR_SOURCE_DIR) + "/scenarios";

std::string Text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string GpsScenario() { return Text(kScenarios + "/passenger_car_gps.toml"); }

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// The message of the InputError that parsing `text` throws ("" when none).
std::string ErrorOf(const std::string& text) {
  try {
    ParseScenario(text, "car.toml", kScenarios);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string CarErrorOf(const std::string& text) {
  try {
    ParseCarFile(text, "car_file.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The bundled car file converts its units to SI (file values by hand: mm / 1000, deg to rad).
TEST(CarFile, BundledCarReadsInSi) {
  const vehicle::CarParams c = ReadCarFile(kScenarios + "/vehicles/c_segment_car.toml");
  EXPECT_EQ(c.mass, 1650.0);
  EXPECT_DOUBLE_EQ(c.wheelbase, 2.637);
  EXPECT_DOUBLE_EQ(c.cg_to_front, 1.16028);
  // R117 Annex 10: 56/44 front/rear axle-load split for front-wheel drive: b / l = 0.56.
  EXPECT_NEAR(c.b() / c.wheelbase, 0.56, 1e-12);
  EXPECT_DOUBLE_EQ(c.max_drive_power, 92e3);
  EXPECT_EQ(c.drive, vehicle::DriveLayout::kFront);
  EXPECT_EQ(c.front_toe, 0.0);
}

TEST(CarFile, MissingUnknownAndOutOfRangeKeysNameFileLineAndKey) {
  const std::string good = Text(kScenarios + "/vehicles/c_segment_car.toml");
  EXPECT_THAT(CarErrorOf(Replace(good, "mass_kg = 1650.0", "")),
              HasSubstr("car_file.toml:5: key 'car.mass_kg': missing required key"));
  EXPECT_THAT(CarErrorOf(Replace(good, "mass_kg = 1650.0", "mass_kg = -1.0")),
              HasSubstr("key 'car.mass_kg': expected a positive number, got -1"));
  EXPECT_THAT(
      CarErrorOf(Replace(good, "steering_ratio = 15.0", "steering_ratio = 15.0\nstearing = 1")),
      HasSubstr("key 'car.stearing': unknown key"));
  EXPECT_THAT(CarErrorOf(Replace(good, "drive = \"front\"", "drive = \"middle\"")),
              HasSubstr("key 'car.drive': expected one of \"front\", \"rear\", \"all\""));
  EXPECT_THAT(CarErrorOf(Replace(good, "drive = \"front\"", "drive = \"all\"")),
              HasSubstr("key 'car.front_drive_share': missing required key"));
  EXPECT_THAT(
      CarErrorOf(Replace(good, "drive = \"front\"", "drive = \"front\"\nfront_drive_share = 0.5")),
      HasSubstr("key 'car.front_drive_share': only drive = \"all\""));
  EXPECT_THAT(CarErrorOf(Replace(good, "cg_to_front_mm = 1160.28", "cg_to_front_mm = 3000.0")),
              HasSubstr("key 'car.cg_to_front_mm': expected a distance below wheelbase_mm"));
  EXPECT_THAT(
      CarErrorOf("[vehicle]\nmass_kg = 1.0\n"),
      HasSubstr(
          "car_file.toml:1: key 'vehicle': unknown section (a car file has one section, [car])"));
  EXPECT_THAT(CarErrorOf(""), HasSubstr("empty car file"));
}

TEST(CarScenario, RouteKeysAndSectionsAreChecked) {
  const std::string s = GpsScenario();
  // A car phase needs a route.
  EXPECT_THAT(ErrorOf(Replace(s, "route = \"gps\"\nroute_file = \"data/gps_loop.gpx\"\n",
                              "duration_s = 10.0\n")),
              HasSubstr("key 'phase[0].route': a rolling phase of the car needs a route"));
  EXPECT_THAT(ErrorOf(Replace(s, "route = \"gps\"", "route = \"teleport\"")),
              HasSubstr("key 'phase[0].route': expected one of \"cycle\", \"nedc\""));
  EXPECT_THAT(ErrorOf(Replace(s, "route_file = \"data/gps_loop.gpx\"\n", "")),
              HasSubstr("key 'phase[0].route_file': route = \"gps\" needs a route_file"));
  EXPECT_THAT(ErrorOf(Replace(s, "route = \"gps\"", "route = \"nedc\"")),
              HasSubstr("key 'phase[0].route_file': route = \"nedc\" reads no file"));
  EXPECT_THAT(ErrorOf(Replace(s, "route = \"gps\"", "route = \"gps\"\nroute_seed = 3")),
              HasSubstr("key 'phase[0].route_seed': not read by route = \"gps\" (only by r117"));
  EXPECT_THAT(ErrorOf(Replace(s, "route = \"gps\"", "route = \"gps\"\nroute_speed = \"profile\"")),
              HasSubstr("key 'phase[0].route_speed': not read by route = \"gps\""));
  EXPECT_THAT(
      ErrorOf(Replace(s, "route_file = \"data/gps_loop.gpx\"", "route_file = \"data/none.gpx\"")),
      HasSubstr("none.gpx"));
  // The car's section is required, and only the car has one.
  EXPECT_THAT(ErrorOf(Replace(s, "[car]\nfile = \"vehicles/c_segment_car.toml\"\n", "")),
              HasSubstr("car"));
  EXPECT_THAT(ErrorOf(Replace(s, "[car]\nfile", "[car]\nfiles = \"x\"\nfile")),
              HasSubstr("key 'car.files'"));
  EXPECT_THAT(ErrorOf(Replace(s, "[rig]\ntype = \"car\"",
                              "[driver]\nmax_steer_deg = -5.0\n\n[rig]\ntype = \"car\"")),
              HasSubstr("key 'driver.max_steer_deg': expected a positive number, got -5"));
}

TEST(CarScenario, RouteKeysOnAnotherRigAreRefused) {
  std::string drum = Text(kScenarios + "/r25b_drum.toml");
  const auto at = drum.find("[[phase]]\nname = ");
  ASSERT_NE(at, std::string::npos);
  const auto line_end = drum.find('\n', drum.find("name = ", at));
  drum.insert(line_end + 1, "route = \"nedc\"\n");
  EXPECT_THAT(ErrorOf(drum),
              HasSubstr("route': not used by rig.type = \"drum\" (only the car drives a route)"));
  std::string car_on_drum = Text(kScenarios + "/r25b_drum.toml") + "\n[car]\nfile = \"x.toml\"\n";
  EXPECT_THAT(ErrorOf(car_on_drum),
              HasSubstr("key 'car': a [car] section needs rig.type = \"car\""));
}

// "data:" names a file in the data directory (common/data_dir.h); a route file there that is
// absent is refused naming the resolved path and the key.
TEST(CarScenario, DataPrefixResolvesInTheDataDirectory) {
  const std::string s =
      Replace(GpsScenario(), "route = \"gps\"\nroute_file = \"data/gps_loop.gpx\"",
              "route = \"cycle\"\nroute_file = \"data:cycles/no_such_cycle.csv\"");
  const std::string e = ErrorOf(s);
  EXPECT_THAT(e, HasSubstr("cycles/no_such_cycle.csv"));
  EXPECT_THAT(e, HasSubstr("phase[0].route_file"));
  EXPECT_THAT(e, ::testing::Not(HasSubstr("data:")));
}

}  // namespace
}  // namespace tirewear::io
