#pragma once
// Tire-wear particle emissions: the airborne part of the abrasion and its size fractions, and
// the EMEP/EEA inventory's Tier 2 emission factor for the same trip (issue 12 item 5).
//
// Sources (primary documents):
//   [EMEP]  EMEP/EEA air pollutant emission inventory guidebook, chapter 1.A.3.b.vi "Road
//           vehicle tyre and brake wear", Tier 2 (tyre wear): TSP emission factor per vehicle
//           category (passenger car 10.7 mg/km, range 6.7-16.2; light-duty truck 16.9;
//           two-wheeler 4.6), the mass fractions of TSP (PM10 0.6, PM2.5 0.42, PM1 0.06,
//           PM0.1 0.048), the speed correction S(V) on the trip's mean speed, and the heavy-duty
//           form EF = (N_axle / 2) LCF EF_PC, LCF = 1.41 + 1.38 LF.
//   [REV]   Giechaskiel et al., "Tyre wear ... a review", Sustainability 2024, 16, 522
//           (abstract): about 110 mg/km per passenger car, the mean of about 300 on-road
//           measurements.
// The airborne share of the abrasion is not given by either source as such: its default is
// DERIVED as [EMEP]'s passenger-car TSP factor over [REV]'s total abrasion, 10.7 / 110 = 0.0973
// (the rest of the abraded mass settles as coarse particles on and beside the road).
//
// Units: emission factors in mg/km per vehicle, speeds in km/h (the guidebook's units).

#include <string>
#include <string_view>

namespace tirewear::wear {

/// The guidebook's vehicle categories for the Tier 2 tyre-wear factor.
enum class EmepVehicle { kPassengerCar, kLightDutyTruck, kTwoWheeler, kHeavyDuty };

/// Parses "passenger_car", "light_duty_truck", "two_wheeler", "heavy_duty"; throws
/// std::invalid_argument listing the valid names otherwise.
EmepVehicle ParseEmepVehicle(std::string_view name);
std::string_view EmepVehicleName(EmepVehicle v);

/// [EMEP] Tier 2 TSP factors per vehicle [mg/km].
inline constexpr double kEmepTspPassengerCar = 10.7;
inline constexpr double kEmepTspLightDutyTruck = 16.9;
inline constexpr double kEmepTspTwoWheeler = 4.6;
/// [REV] mean abrasion of a passenger car [mg/km per vehicle].
inline constexpr double kReviewCarAbrasion = 110.0;

struct EmissionParams {
  /// Airborne (TSP) share of the abraded mass [-] in [0, 1]. DERIVED default:
  /// [EMEP] 10.7 mg/km over [REV] 110 mg/km.
  double airborne_fraction = kEmepTspPassengerCar / kReviewCarAbrasion;
  /// Mass fractions of the airborne part (TSP) [-] ([EMEP] Tier 2); each in [0, 1] and
  /// pm0_1 <= pm1 <= pm2_5 <= pm10 (each class contains the finer ones).
  double pm10_fraction = 0.6;
  double pm2_5_fraction = 0.42;
  double pm1_fraction = 0.06;
  double pm0_1_fraction = 0.048;
  /// The Tier 2 factor reported beside the simulated figures: the vehicle category, its TSP
  /// factor [mg/km] (default: the category's, [EMEP]), and for heavy duty the axles and the
  /// load factor LF in [0, 1].
  EmepVehicle vehicle = EmepVehicle::kPassengerCar;
  double tsp_factor = kEmepTspPassengerCar;
  int axles = 2;
  double load_factor = 0.5;
};

/// The guidebook's TSP factor of a category [mg/km] (heavy duty: the passenger car's, scaled
/// by EmepTspFactor).
double EmepCategoryTsp(EmepVehicle v);

/// [EMEP] speed correction S(V), V the trip's mean speed [km/h] >= 0:
///   S = 1.39 for V < 40; S = -0.00974 V + 1.78 for 40 <= V <= 90; S = 0.902 for V > 90.
/// (S(80) = 1.0008, 1 to the guidebook's rounding.) Throws std::invalid_argument for a
/// negative or non-finite V.
double EmepSpeedCorrection(double mean_speed_kmh);

/// [EMEP] heavy-duty load correction LCF = 1.41 + 1.38 LF, LF in [0, 1].
double EmepLoadCorrection(double load_factor);

/// The Tier 2 TSP factor of the trip [mg/km per vehicle] before the speed correction:
/// tsp_factor for a passenger car, light-duty truck or two-wheeler;
/// (axles / 2) LCF tsp_factor for heavy duty.
double EmepTspFactor(const EmissionParams& p);

/// The Tier 2 TSP factor with the speed correction: EmepTspFactor(p) S(V) [mg/km].
double EmepTspEmission(const EmissionParams& p, double mean_speed_kmh);

/// Particle masses of an abraded mass (any unit, returned in the same one).
struct ParticleMass {
  double airborne = 0.0;  ///< TSP
  double pm10 = 0.0;
  double pm2_5 = 0.0;
  double pm1 = 0.0;
  double pm0_1 = 0.0;
};

/// airborne = airborne_fraction * abraded; PMx = PMx fraction * airborne.
ParticleMass ParticlesOf(const EmissionParams& p, double abraded);
/// The same fractions applied to a TSP mass (the EMEP factor's PM10 ... PM0.1).
ParticleMass ParticlesOfTsp(const EmissionParams& p, double tsp);

/// Checks the parameters; returns "" or what is wrong, naming the field ("pm10_fraction:
/// expected a value in [0, 1], got 1.5").
std::string CheckEmissionParams(const EmissionParams& p);

}  // namespace tirewear::wear
