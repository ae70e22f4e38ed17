#pragma once
// Route builders: every route source turned into the one road::Route form (road/route.h,
// docs/routes.md).
//
//   RouteFromCycle: a drive cycle (time [s], speed [m/s]) as it is, with an optional path
//     curvature given over time (mapped to distance by the cycle's own integral of speed) or
//     over distance.
//   NedcRoute: the NEDC composed from its regulation definition (UN R83 / R101 Annex: four
//     ECE-15 elementary urban cycles and one EUDC, breakpoint table of the manual-gearbox
//     profile) by the profile composer (common/trace.h ComposeProfile), so that a
//     self-contained cycle exists without the data directory.
//   RouteFromDistanceProfile: a route given over distance (curvature, grade, speed) with the
//     speed either a limit (SpeedMode::kLimit: the driven profile is the fastest one under the
//     limit within acceleration, deceleration and lateral-acceleration bounds, by a forward and a
//     backward pass) or the profile to drive (SpeedMode::kProfile). The time trace comes from
//     integrating dt = ds / v with each distance step driven at constant acceleration (v^2
//     linear in s), which gives dt = 2 ds / (v_i + v_i+1) exactly and stays finite at a stop; a
//     stop is one sample of speed 0 (never two in a row: the vehicle would not move), held for
//     DrivingLimits::stop_dwell_s.
// Errors: std::invalid_argument naming the route and the offending sample (the file readers in
// io/route_file.h turn their own input errors into io::InputError before this).

#include <string>
#include <vector>

#include "tirewear/common/trace.h"
#include "tirewear/road/route.h"

namespace tirewear::road {

/// Whether a curvature channel of a drive cycle is sampled at the cycle's times or over
/// distance.
enum class CurvatureBasis { kTime, kDistance };

/// A drive cycle as a route: time [s] strictly increasing from 0, speed [m/s] >= 0. With a
/// curvature over time [1/m] (same size as time) the path distance of each sample is the
/// exact integral of the piecewise-linear speed (Route::TargetDistanceAt); samples where the
/// distance does not increase (standstill) are dropped, keeping the first. With a curvature over
/// distance, `path_distance` [m] (strictly increasing from 0) gives its abscissae. Grade is 0.
Route RouteFromCycle(const std::string& name, const std::vector<double>& time,
                     const std::vector<double>& speed, const std::vector<double>& curvature = {},
                     CurvatureBasis basis = CurvatureBasis::kTime,
                     const std::vector<double>& path_distance = {},
                     const std::string& source = "drive cycle");

/// The NEDC as profile segments (speeds in m/s): ECE-15 (195 s) four times, then the EUDC
/// (400 s); breakpoints of UN R83 Annex 4a (manual gearbox, gear changes held at constant
/// speed). Total 1180 s.
std::vector<common::ProfileSegment> NedcSegments();
/// The ECE-15 elementary urban cycle alone (195 s) and the EUDC alone (400 s).
std::vector<common::ProfileSegment> Ece15Segments();
std::vector<common::ProfileSegment> EudcSegments();
/// The NEDC composed by common::ComposeProfile from NedcSegments(), sampled at its
/// breakpoints (exact: the cycle is piecewise linear), straight and level. Name "nedc".
Route NedcRoute();

enum class SpeedMode {
  kLimit,    ///< the speed column is a limit; the driven speed is planned under it
  kProfile,  ///< the speed column is the speed to drive
};

/// Bounds of the planned speed (SpeedMode::kLimit) and the stop handling (both modes).
struct DrivingLimits {
  double max_acceleration = 1.5;  ///< [m/s^2] > 0, forward pass
  double max_deceleration = 2.0;  ///< [m/s^2] > 0, backward pass
  double max_lateral = 2.5;       ///< [m/s^2] > 0: v <= sqrt(max_lateral / |curvature|)
  double step = 1.0;              ///< [m] > 0: planning grid (the given samples are kept too)
  double stop_dwell_s = 0.0;      ///< [s] >= 0: standstill held at each interior stop
  bool start_from_rest = true;    ///< the planned speed starts at 0 (kLimit)
  bool end_at_rest = true;        ///< and ends at 0 (kLimit)
};

/// A route given over distance: distance [m] strictly increasing from 0, curvature [1/m],
/// grade [-] (dz/ds), speed [m/s] >= 0 (a limit or the profile, by SpeedMode).
struct DistanceProfile {
  std::vector<double> distance;
  std::vector<double> curvature;
  std::vector<double> grade;
  std::vector<double> speed;
};

/// Plans the fastest speed over distance under `limit` (each sample a limit [m/s], linear
/// between samples and sampled on the grid `limits.step` plus the sample points): v(s) <=
/// min(limit(s), sqrt(max_lateral / |kappa(s)|)), forward pass v_i+1^2 <= v_i^2 + 2 a_acc ds,
/// backward pass v_i^2 <= v_i+1^2 + 2 a_dec ds. A limit of 0 is a stop. Returns the grid in
/// *grid [m] and the speeds [m/s].
std::vector<double> PlanSpeedUnderLimit(const DistanceProfile& profile, const DrivingLimits& limits,
                                        std::vector<double>* grid);

/// Speed over distance -> time trace: dt = 2 ds / (v_i + v_i+1) (constant acceleration per
/// step), plus stop_dwell_s at each interior zero. Returns the route's time and speed; throws
/// std::invalid_argument for two consecutive zero speeds or a negative or non-finite speed.
void IntegrateSpeedOverDistance(const std::vector<double>& distance,
                                const std::vector<double>& speed, double stop_dwell_s,
                                std::vector<double>* time, std::vector<double>* speed_out);

/// A route over distance in either speed mode; the path is the given samples.
Route RouteFromDistanceProfile(const std::string& name, const DistanceProfile& profile,
                               SpeedMode mode, const DrivingLimits& limits = {},
                               const std::string& source = "route");

}  // namespace tirewear::road
