// The [emissions] section (io/emissions_section.h): defaults, settable keys, the write-back,
// and bad input naming file, line and key (common/errors.h's format).

#include "tirewear/io/emissions_section.h"

#include <gtest/gtest.h>

#include <string>

#include "tirewear/io/errors.h"
#include "tirewear/io/scenario_file.h"

namespace tirewear::io {
namespace {

// A small complete flat-track scenario (as in scenario_file_test.cc); 64 lines, so that an
// appended [emissions] header is on line 65.
const std::string kMinimal = R"(
[scenario]
name = "mini"

[tire]
unloaded_radius_mm = 300.0
tread_width_mm = 200.0
tread_depth_mm = 8.0
tread_density_kg_m3 = 1150.0
vertical_stiffness_base_n_per_mm = 250.0
pressure_kpa = 250.0

[rubber]
hardness_temperature_c = [20.0, 80.0]
hardness_shore_a = [65.0, 60.0]

[thermal]
surface_heat_capacity_j_per_k = 200.0
bulk_heat_capacity_j_per_k = 2000.0
gas_heat_capacity_j_per_k = 1000.0
air_conductance_w_per_k = 5.0
surface_bulk_conductance_w_per_k = 20.0
bulk_gas_conductance_w_per_k = 5.0

[wear]
law = "energy"
energy_coefficient_mm3_per_j = 0.01

[rig]
type = "flat_track"
load_n = 4000.0
speed_kmh = 36.0
slip_angle_deg = 2.0

[[phase]]
name = "abrasion"
duration_s = 10.0
)";

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

std::string ErrorOf(const std::string& emissions) {
  try {
    ParseScenario(kMinimal + emissions, "mini.toml", "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(EmissionsSection, DefaultsWithoutTheSection) {
  const sim::Scenario s = ParseScenario(kMinimal, "mini.toml", "");
  EXPECT_DOUBLE_EQ(s.emissions.airborne_fraction, 10.7 / 110.0);
  EXPECT_DOUBLE_EQ(s.emissions.pm10_fraction, 0.6);
  EXPECT_EQ(s.emissions.vehicle, wear::EmepVehicle::kPassengerCar);
}

TEST(EmissionsSection, ReadsEveryKeyAndWritesItBack) {
  const std::string text = kMinimal +
                           "[emissions]\n"
                           "airborne_fraction = 0.2\n"
                           "pm10_fraction = 0.5\n"
                           "pm2_5_fraction = 0.3\n"
                           "pm1_fraction = 0.1\n"
                           "pm0_1_fraction = 0.05\n"
                           "emep_vehicle = \"heavy_duty\"\n"
                           "axles = 3\n"
                           "load_factor = 0.25\n";
  const sim::Scenario s = ParseScenario(text, "mini.toml", "");
  EXPECT_DOUBLE_EQ(s.emissions.airborne_fraction, 0.2);
  EXPECT_DOUBLE_EQ(s.emissions.pm10_fraction, 0.5);
  EXPECT_DOUBLE_EQ(s.emissions.pm2_5_fraction, 0.3);
  EXPECT_DOUBLE_EQ(s.emissions.pm1_fraction, 0.1);
  EXPECT_DOUBLE_EQ(s.emissions.pm0_1_fraction, 0.05);
  EXPECT_EQ(s.emissions.vehicle, wear::EmepVehicle::kHeavyDuty);
  EXPECT_DOUBLE_EQ(s.emissions.tsp_factor, 10.7);  // heavy duty scales the car's factor
  EXPECT_EQ(s.emissions.axles, 3);
  EXPECT_DOUBLE_EQ(s.emissions.load_factor, 0.25);
  const std::string dumped = WriteScenario(s);
  const sim::Scenario b = ParseScenario(dumped, "dumped.toml", "");
  EXPECT_DOUBLE_EQ(b.emissions.airborne_fraction, 0.2);
  EXPECT_DOUBLE_EQ(b.emissions.pm0_1_fraction, 0.05);
  EXPECT_EQ(b.emissions.vehicle, wear::EmepVehicle::kHeavyDuty);
  EXPECT_EQ(b.emissions.axles, 3);
  EXPECT_DOUBLE_EQ(b.emissions.load_factor, 0.25);
  EXPECT_EQ(WriteScenario(b), dumped);
}

TEST(EmissionsSection, CategorySetsItsFactor) {
  const sim::Scenario s = ParseScenario(
      kMinimal + "[emissions]\nemep_vehicle = \"light_duty_truck\"\n", "mini.toml", "");
  EXPECT_DOUBLE_EQ(s.emissions.tsp_factor, 16.9);  // EMEP/EEA Tier 2, light-duty truck
}

TEST(EmissionsSection, BadInputNamesFileLineAndKey) {
  const int h = Lines(kMinimal) + 1;  // the [emissions] header's line
  EXPECT_EQ(ErrorOf("[emissions]\npm10_fraction = 1.5\n"),
            "mini.toml:" + std::to_string(h + 1) +
                ": key 'emissions.pm10_fraction': expected a number in [0, 1], got 1.5");
  EXPECT_EQ(ErrorOf("[emissions]\nairborne_fraction = \"a lot\"\n"),
            "mini.toml:" + std::to_string(h + 1) +
                ": key 'emissions.airborne_fraction': expected a number in [0, 1], got a string");
  EXPECT_EQ(ErrorOf("[emissions]\npm_fraction = 0.5\n"),
            "mini.toml:" + std::to_string(h + 1) +
                ": key 'emissions.pm_fraction': unknown key (known keys: airborne_fraction, "
                "pm10_fraction, pm2_5_fraction, pm1_fraction, pm0_1_fraction, emep_vehicle, "
                "emep_tsp_mg_per_km, axles, load_factor)");
  EXPECT_EQ(ErrorOf("[emissions]\nemep_vehicle = \"bus\"\n"),
            "mini.toml:" + std::to_string(h + 1) +
                ": key 'emissions.emep_vehicle': expected one of passenger_car, "
                "light_duty_truck, two_wheeler, heavy_duty, got 'bus'");
  EXPECT_EQ(ErrorOf("[emissions]\naxles = 3\n"),
            "mini.toml:" + std::to_string(h + 1) +
                ": key 'emissions.axles': used only with emep_vehicle = \"heavy_duty\"");
  EXPECT_EQ(ErrorOf("[emissions]\nemep_vehicle = \"heavy_duty\"\naxles = 2.5\n"),
            "mini.toml:" + std::to_string(h + 2) +
                ": key 'emissions.axles': expected an integer in [1, 20], got a non-integer "
                "number");
  // PM1 above PM2.5: the size classes nest (each holds the finer ones).
  EXPECT_EQ(ErrorOf("[emissions]\npm1_fraction = 0.5\n"),
            "mini.toml:" + std::to_string(h + 1) +
                ": key 'emissions.pm10_fraction': expected pm0_1 <= pm1 <= pm2_5 <= pm10 (each "
                "size class holds the finer ones), got 0.048, 0.5, 0.42, 0.6");
  // Not a table (a key before the first section is the root's).
  std::string what = "no error";
  try {
    ParseScenario("emissions = 3\n" + kMinimal, "mini.toml", "");
  } catch (const InputError& e) {
    what = e.what();
  }
  EXPECT_EQ(what, "mini.toml:1: key 'emissions': expected a section [emissions], got a integer");
}

}  // namespace
}  // namespace tirewear::io
