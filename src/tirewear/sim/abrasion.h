#pragma once
// Abrasion figures per tire and per vehicle from a RunResult (issue 12 item 4), and the particle
// emissions of that abrasion beside the EMEP/EEA Tier 2 factor for the same trip (item 5).
//
// Over the reported phases (RunResult::total and TireResult::total):
//   mass_loss_g, distance_km, mg_per_km      = mass_loss / distance;
//   mg_per_km_per_t (UN R117 Annex 10, "abrasion rate"): a tyre's mass loss per km over its
//     test load in tonnes, the load taken as the wheel's static load / g / 1000 (the car:
//     CarResult::static_load; a drum or flat track: rig.load_n). For the vehicle: its mg/km
//     over its test mass in tonnes (the car: CarResult::mass; a single-wheel rig: the load
//     / g), the definition of the on-road review (Giechaskiel et al., Sustainability 2024, 16,
//     522: 110 mg/km and 68 mg/km/t per vehicle). Only where the loads are known.
// Over the distance the depth map was worn by (every rolling phase, reported or not, and the
// fast-forward projection's distance when one ran; a linear projection leaves the map alone):
//   depth_loss_mm_per_10000km: the mean worn depth of the tread (all strips and sectors) per
//     10,000 km;
//   projected_life_km: linear, (h0 - min_tread_depth) / (deepest strip's mean depth per km),
//     the distance at which the deepest strip reaches the minimum tread depth (the vehicle:
//     its first tire); absent where nothing wore;
//   lateral distribution: each strip's worn depth (mean over the sectors) [mm];
//   circumferential distribution: each sector's worn depth (mean over the strips) [mm].
// Particles (wear/emissions.h): airborne = airborne_fraction * mg/km; PM10 ... PM0.1 its size
// fractions. EMEP Tier 2 (vehicle only): the category factor with the speed correction S(V) at
// V = the reported phases' distance over their duration, and its size fractions.
// Mass balance: the vehicle's mass loss is the sum of its tires' (RunResult::total).

#include <string>
#include <vector>

#include "tirewear/sim/figures.h"
#include "tirewear/sim/runner.h"
#include "tirewear/wear/emissions.h"

namespace tirewear::sim {

/// Standard gravity [m/s^2] (the load-to-mass conversion of the test load).
inline constexpr double kStandardGravity = 9.80665;

/// One tire's (or the vehicle's) abrasion figures, SI except where named.
struct AbrasionFigures {
  std::string name;                     ///< wheel name; "" for the vehicle
  double mass_loss = 0.0;               ///< [kg], reported phases
  double distance = 0.0;                ///< [m], reported phases
  double mg_per_km = 0.0;               ///< [mg/km]
  bool loaded = false;                  ///< the test load (mass) is known
  double test_load_t = 0.0;             ///< tire: static load / g [t]; vehicle: test mass [t]
  double mg_per_km_per_t = 0.0;         ///< [mg/km/t] (loaded only)
  double depth_distance = 0.0;          ///< distance the depth map was worn by [m]
  double mean_depth = 0.0;              ///< mean worn depth [m] (vehicle: mean over its tires)
  double depth_loss_per_10000km = 0.0;  ///< [mm per 10,000 km]
  bool life_known = false;              ///< something wore
  double projected_life_km = 0.0;       ///< [km] (life_known only)
  wear::ParticleMass particles;         ///< [mg/km]
  std::vector<double> strip_depth;      ///< tire: worn depth per strip [m]
  std::vector<double> sector_depth;     ///< tire: worn depth per sector [m]
};

/// The vehicle's figures and the EMEP Tier 2 factor of its trip.
struct VehicleAbrasion {
  AbrasionFigures all;
  std::vector<AbrasionFigures> tires;  ///< in the rig's order
  double mean_speed_kmh = 0.0;         ///< reported phases: distance / duration
  double emep_speed_correction = 0.0;  ///< S(V)
  double emep_tsp_mg_per_km = 0.0;     ///< Tier 2 TSP with S(V) [mg/km per vehicle]
  wear::ParticleMass emep;             ///< its PM fractions [mg/km]
};

/// Computes the figures of every tire and the vehicle.
VehicleAbrasion AbrasionOf(const RunResult& r);

/// A tire's figures in summary.json order and units (the distributions are not among them).
std::vector<Field> TireAbrasionFields(const AbrasionFigures& a);
/// The vehicle's figures and its EMEP Tier 2 factor, in summary.json order and units.
std::vector<Field> VehicleAbrasionFields(const VehicleAbrasion& v);

}  // namespace tirewear::sim
