#pragma once
// UN R117 Annex 10 convoy conditions: a seeded route generator and the regulation's signal
// processing of accelerations (docs/routes.md).
//
// Targets (UN R117 Rev. 6 Amend. 2, Annex 10, as summarised by UNECE WP.29 GRBP, February 2024,
// and Giechaskiel et al., Vehicles 2025, 7(3), 91): whole route sigma_long 0.45 m/s^2 +/- 10 %,
// sigma_lat 0.93 m/s^2 +/- 10 %; motorway-like sections > 35 % of the distance, sigma_long
// 0.10-0.45, sigma_lat 0.15-1.00; urban-like sections > 25 %, sigma_long 0.45-0.90, sigma_lat
// 0.40-1.20 (rural-like: the rest, no published range).
//
// Processing (ProcessR117): each acceleration is low-pass filtered by a Butterworth filter of
// cut-off 1 Hz (order 2, bilinear transform with the cut-off pre-warped, run forward and
// backward: zero phase, so that the filtered acceleration stays aligned with the speed used for
// the 7 km/h exclusion; the forward-backward gain is |H|^2), then smoothed by a centred moving
// average, 1 s for the longitudinal and 2 s for the lateral acceleration (the summary names
// "1 s and 2 s moving averages" without the assignment; this assignment is our reading and the
// window lengths are settable); samples whose speed is below 7 km/h are excluded; the
// standard deviations (population, about the mean of the kept samples) are the spreads.
// Samples must be uniform in time (the car rig's output is).
//
// Generator (GenerateR117Route): a sequence of urban-, rural- and motorway-like sections, each a
// road of straights and curves (circular arcs joined to the straights by clothoids: curvature
// piecewise linear in distance, exactly what road::Route interpolates), with speed limits per
// straight drawn from the section's range, curve speeds from a lateral-acceleration level,
// stops with a dwell time in urban sections, and the driven speed planned under the limits
// (road::RouteFromDistanceProfile, SpeedMode::kLimit). Each section's acceleration level
// (longitudinal bound) and lateral level are then adjusted, the random draws held fixed, until
// the section's own processed profile (a_x = dv/dt, a_y = v^2 kappa) meets its target spreads
// (R117SectionParams::target_*): a fixed number of multiplicative updates. Everything random is
// drawn from std::mt19937_64 seeded by R117Options::seed through explicit integer-to-real maps
// (no std::distribution, whose output is implementation-defined): same seed, same route.

#include <cstdint>
#include <string>
#include <vector>

#include "tirewear/road/route.h"

namespace tirewear::road {

// ---------------------------------------------------------------- signal processing

struct R117Processing {
  double cutoff_hz = 1.0;      ///< Butterworth cut-off [Hz]
  int order = 2;               ///< filter order per pass (1..8)
  bool zero_phase = true;      ///< forward-backward (gain |H|^2) or causal forward only
  double window_long_s = 1.0;  ///< centred moving average of a_x [s] (0: none)
  double window_lat_s = 2.0;   ///< centred moving average of a_y [s] (0: none)
  double min_speed_kmh = 7.0;  ///< samples below are excluded
};

/// Closed-form gain of an analogue Butterworth low-pass: 1 / sqrt(1 + (f/fc)^(2n)).
double ButterworthGain(double f_hz, double cutoff_hz, int order);
/// Low-pass filter of a uniform series x sampled every dt [s]: cascaded second-order sections
/// (and one first-order section for an odd order) from the bilinear transform with the
/// cut-off pre-warped; forward only, or forward then backward (zero phase). The initial state
/// is the steady state of the first (and, backward, the last) sample, so a constant passes
/// unchanged. Throws std::invalid_argument for dt <= 0, cutoff >= Nyquist, order outside 1..8.
std::vector<double> ButterworthLowPass(const std::vector<double>& x, double dt, double cutoff_hz,
                                       int order, bool zero_phase);
/// Centred moving average over window_s [s] (n = round(window_s / dt) samples, made odd by
/// adding one when even, so the window is centred); near the ends the window is cut to the
/// available samples, symmetric about the sample. window_s <= dt returns x.
std::vector<double> MovingAverage(const std::vector<double>& x, double dt, double window_s);

struct R117Spread {
  double sigma_long = 0.0;  ///< [m/s^2]
  double sigma_lat = 0.0;   ///< [m/s^2]
  double mean_long = 0.0;   ///< [m/s^2] of the kept samples
  double mean_lat = 0.0;
  std::size_t samples = 0;  ///< kept samples (speed >= min_speed)
  double distance_m = 0.0;  ///< distance covered by the samples (trapezoid of speed)
};

/// R117 spreads of recorded accelerations: time [s] uniform, speed [m/s], ax, ay [m/s^2].
/// Throws std::invalid_argument for unequal sizes, fewer than 3 samples, a non-uniform time
/// step (relative deviation > 1e-6) or no sample at or above min_speed.
R117Spread ProcessR117(const std::vector<double>& time, const std::vector<double>& speed,
                       const std::vector<double>& ax, const std::vector<double>& ay,
                       const R117Processing& processing = {});
/// The same, filtered over the whole record, with the statistics taken per section: section k
/// holds the samples with section_end_times[k-1] <= t < section_end_times[k] (the first from
/// the start; the last end may be +inf). A section without a kept sample gets samples = 0 and
/// zero spreads.
std::vector<R117Spread> ProcessR117Sections(const std::vector<double>& time,
                                            const std::vector<double>& speed,
                                            const std::vector<double>& ax,
                                            const std::vector<double>& ay,
                                            const std::vector<double>& section_end_times,
                                            const R117Processing& processing = {});

// ---------------------------------------------------------------- generator

enum class R117SectionKind { kUrban, kRural, kMotorway };
/// "urban", "rural", "motorway".
const char* R117SectionKindName(R117SectionKind kind);

struct R117SectionParams {
  double speed_min_kmh = 0.0;  ///< range of the straights' speed limits [km/h]
  double speed_max_kmh = 0.0;
  double straight_min_m = 0.0;  ///< range of straight lengths [m]
  double straight_max_m = 0.0;
  double radius_min_m = 0.0;  ///< range of arc radii [m]
  double radius_max_m = 0.0;
  double turn_min_deg = 0.0;  ///< range of the heading change of a curve [deg]
  double turn_max_deg = 0.0;
  double clothoid_fraction = 0.3;  ///< share of a curve's turn taken by its two clothoids
  double stops_per_km = 0.0;       ///< mean number of stops per km (at ends of straights)
  double stop_dwell_min_s = 0.0;   ///< dwell time range at a stop [s]
  double stop_dwell_max_s = 0.0;
  double target_sigma_long = 0.0;  ///< [m/s^2] the section's processed spreads aim here
  double target_sigma_lat = 0.0;
  double accel_initial = 1.0;    ///< starting longitudinal bound [m/s^2] (adjusted)
  double lateral_initial = 1.5;  ///< starting curve lateral level [m/s^2] (adjusted)
};
/// Defaults per kind (documented in docs/routes.md, estimates within the R117 ranges).
R117SectionParams DefaultR117SectionParams(R117SectionKind kind);

struct R117Options {
  std::uint64_t seed = 1;
  /// Section sequence (kinds) with their lengths [m]; default: urban, rural, motorway, rural,
  /// urban, motorway with lengths making 30 % urban, 30 % rural, 40 % motorway of 60 km.
  std::vector<R117SectionKind> kinds;
  std::vector<double> lengths_m;
  R117SectionParams urban = DefaultR117SectionParams(R117SectionKind::kUrban);
  R117SectionParams rural = DefaultR117SectionParams(R117SectionKind::kRural);
  R117SectionParams motorway = DefaultR117SectionParams(R117SectionKind::kMotorway);
  int adjust_iterations = 12;  ///< multiplicative updates of the section levels
  double sample_dt_s = 0.1;    ///< [s] time step for processing the generated profile
  R117Processing processing;   ///< applied to the generated profile while adjusting
};

struct R117Section {
  R117SectionKind kind = R117SectionKind::kUrban;
  Route route;                ///< this section alone (time and distance from 0)
  double start_time_s = 0.0;  ///< where it starts in the whole route
  double start_distance_m = 0.0;
  double accel_level = 0.0;  ///< adjusted longitudinal bound [m/s^2]
  double lateral_level = 0.0;
  R117Spread spread;  ///< processed spreads of the generated profile
};

struct R117Route {
  Route whole;  ///< sections joined (each starts and ends at rest)
  std::vector<R117Section> sections;
  R117Spread spread;  ///< processed spreads of the whole generated profile
};

/// Generates the route. Throws std::invalid_argument for inconsistent options (sizes, a
/// non-positive length, an empty range reversed).
R117Route GenerateR117Route(const R117Options& options = {});

/// a_x = dv/dt and a_y = v^2 kappa of a route sampled every dt [s] (time, speed, ax, ay out):
/// the generated profile as a perfect driver would drive it; used by the generator and tests.
void SampleRouteAccelerations(const Route& route, double dt, std::vector<double>* time,
                              std::vector<double>* speed, std::vector<double>* ax,
                              std::vector<double>* ay);

}  // namespace tirewear::road
