// Particle emissions against the EMEP/EEA air pollutant emission inventory guidebook,
// chapter 1.A.3.b.vi, Tier 2 (tyre wear): the speed correction S(V), the TSP size fractions,
// the category factors and the heavy-duty load correction. Expected values are the
// guidebook's formulas evaluated by hand (shown beside each).

#include "tirewear/wear/emissions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tirewear::wear {
namespace {

TEST(EmepSpeedCorrection, GuidebookValuesAndBreakpoints) {
  EXPECT_DOUBLE_EQ(EmepSpeedCorrection(0.0), 1.39);
  EXPECT_DOUBLE_EQ(EmepSpeedCorrection(30.0), 1.39);
  EXPECT_DOUBLE_EQ(EmepSpeedCorrection(39.999), 1.39);
  // 40 <= V <= 90: -0.00974 V + 1.78.
  EXPECT_NEAR(EmepSpeedCorrection(40.0), 1.78 - 0.3896, 1e-12);  // 1.3904
  EXPECT_NEAR(EmepSpeedCorrection(60.0), 1.78 - 0.5844, 1e-12);  // 1.1956
  EXPECT_NEAR(EmepSpeedCorrection(90.0), 1.78 - 0.8766, 1e-12);  // 0.9034
  EXPECT_DOUBLE_EQ(EmepSpeedCorrection(90.001), 0.902);
  EXPECT_DOUBLE_EQ(EmepSpeedCorrection(130.0), 0.902);
  // The guidebook: S = 1 at 80 km/h (1.0008 to its rounding of the coefficients).
  EXPECT_NEAR(EmepSpeedCorrection(80.0), 1.0, 1e-3);
  // The pieces meet within the guidebook's rounding at the breakpoints.
  EXPECT_NEAR(EmepSpeedCorrection(40.0), 1.39, 1e-3);
  EXPECT_NEAR(EmepSpeedCorrection(90.0), 0.902, 2e-3);
}

TEST(EmepSpeedCorrection, RefusesNegativeOrNaN) {
  EXPECT_THROW(EmepSpeedCorrection(-1.0), std::invalid_argument);
  EXPECT_THROW(EmepSpeedCorrection(std::nan("")), std::invalid_argument);
}

TEST(EmissionParams, DefaultsAreTheGuidebookFractions) {
  const EmissionParams p;
  EXPECT_DOUBLE_EQ(p.pm10_fraction, 0.6);
  EXPECT_DOUBLE_EQ(p.pm2_5_fraction, 0.42);
  EXPECT_DOUBLE_EQ(p.pm1_fraction, 0.06);
  EXPECT_DOUBLE_EQ(p.pm0_1_fraction, 0.048);
  EXPECT_DOUBLE_EQ(p.tsp_factor, 10.7);
  // Derived: EMEP passenger-car TSP 10.7 mg/km over the review's 110 mg/km.
  EXPECT_NEAR(p.airborne_fraction, 10.7 / 110.0, 1e-15);
  EXPECT_EQ(CheckEmissionParams(p), "");
}

TEST(EmepTier2, WorkedPassengerCarFactor) {
  const EmissionParams p;
  // 10.7 mg/km x S(50) = 10.7 x (1.78 - 0.487) = 13.8351 mg/km.
  EXPECT_NEAR(EmepTspEmission(p, 50.0), 13.8351, 1e-9);
  // Urban (V < 40): 10.7 x 1.39 = 14.873; motorway (V > 90): 10.7 x 0.902 = 9.6514.
  EXPECT_NEAR(EmepTspEmission(p, 25.0), 14.873, 1e-9);
  EXPECT_NEAR(EmepTspEmission(p, 110.0), 9.6514, 1e-9);
  // Size fractions of the TSP: PM10 = 0.6 TSP, ...
  const ParticleMass m = ParticlesOfTsp(p, 10.7);
  EXPECT_NEAR(m.pm10, 6.42, 1e-12);
  EXPECT_NEAR(m.pm2_5, 4.494, 1e-12);
  EXPECT_NEAR(m.pm1, 0.642, 1e-12);
  EXPECT_NEAR(m.pm0_1, 0.5136, 1e-12);
}

TEST(EmepTier2, CategoriesAndHeavyDuty) {
  EXPECT_DOUBLE_EQ(EmepCategoryTsp(EmepVehicle::kPassengerCar), 10.7);
  EXPECT_DOUBLE_EQ(EmepCategoryTsp(EmepVehicle::kLightDutyTruck), 16.9);
  EXPECT_DOUBLE_EQ(EmepCategoryTsp(EmepVehicle::kTwoWheeler), 4.6);
  EmissionParams h;
  h.vehicle = EmepVehicle::kHeavyDuty;
  h.axles = 3;
  h.load_factor = 0.5;
  // (3 / 2) x (1.41 + 1.38 x 0.5) x 10.7 = 1.5 x 2.1 x 10.7 = 33.705 mg/km.
  EXPECT_NEAR(EmepTspFactor(h), 33.705, 1e-9);
  EXPECT_NEAR(EmepLoadCorrection(0.0), 1.41, 1e-15);
  EXPECT_NEAR(EmepLoadCorrection(1.0), 2.79, 1e-15);
  // A two-axle heavy vehicle, empty: 1 x 1.41 x 10.7 = 15.087 mg/km.
  h.axles = 2;
  h.load_factor = 0.0;
  EXPECT_NEAR(EmepTspFactor(h), 15.087, 1e-9);
}

TEST(Particles, AirborneShareThenFractions) {
  EmissionParams p;
  p.airborne_fraction = 0.1;
  // 110 mg abraded: 11 mg airborne, PM10 6.6, PM2.5 4.62, PM1 0.66, PM0.1 0.528.
  const ParticleMass m = ParticlesOf(p, 110.0);
  EXPECT_NEAR(m.airborne, 11.0, 1e-12);
  EXPECT_NEAR(m.pm10, 6.6, 1e-12);
  EXPECT_NEAR(m.pm2_5, 4.62, 1e-12);
  EXPECT_NEAR(m.pm1, 0.66, 1e-12);
  EXPECT_NEAR(m.pm0_1, 0.528, 1e-12);
}

TEST(EmissionParams, CheckNamesTheField) {
  EmissionParams p;
  p.pm10_fraction = 1.5;
  EXPECT_EQ(CheckEmissionParams(p), "pm10_fraction: expected a value in [0, 1], got 1.5");
  p = EmissionParams{};
  p.pm1_fraction = 0.5;  // above pm2_5 = 0.42
  EXPECT_NE(CheckEmissionParams(p).find("pm0_1 <= pm1 <= pm2_5 <= pm10"), std::string::npos);
  p = EmissionParams{};
  p.axles = 0;
  EXPECT_EQ(CheckEmissionParams(p), "axles: expected an integer in [1, 20], got 0");
  EXPECT_EQ(ParseEmepVehicle("heavy_duty"), EmepVehicle::kHeavyDuty);
  EXPECT_THROW(ParseEmepVehicle("bus"), std::invalid_argument);
}

}  // namespace
}  // namespace tirewear::wear
