#pragma once
// Route: what a road vehicle (the passenger car, sim/rigs/car_rig.h) drives: a speed target
// over time, and the path it follows over distance (docs/routes.md).
//
// Every route source ends up in this one form: a drive cycle (time, speed) as it is; a route
// CSV of distance, curvature, grade and speed turned into a time trace by integrating
// dt = ds / v(s); a GPS track turned into curvature and grade by smoothing; the UN R117
// Annex 10 convoy-condition generator. The driver (vehicle/driver.h) tracks speed(t) and steers
// along curvature(s) at the distance the car has actually travelled.
//
//   time [s], speed [m/s]: the speed target, times strictly increasing from 0, speeds >= 0,
//     piecewise linear between the samples, held at the last value beyond it;
//   distance [m], curvature [1/m] (> 0 turns left, ISO 8855), grade [-] (dz/ds, > 0 uphill):
//     the path, distances strictly increasing from 0, piecewise linear, held beyond the last
//     sample; an empty path is a straight level road.
// Units: SI throughout.

#include <cstddef>
#include <string>
#include <vector>

namespace tirewear::road {

struct Route {
  std::string name;               ///< e.g. "wltc_class3b", "r117_urban"
  std::string source;             ///< file or generator it came from (provenance, messages)
  std::vector<double> time;       ///< [s]
  std::vector<double> speed;      ///< target speed [m/s] at each time
  std::vector<double> distance;   ///< [m] (path samples)
  std::vector<double> curvature;  ///< [1/m] at each distance
  std::vector<double> grade;      ///< [-] at each distance

  /// Length of the speed trace [s] (0 when empty).
  double Duration() const { return time.empty() ? 0.0 : time.back(); }
  /// Target speed at time t [s] (linear interpolation, held beyond the ends) [m/s].
  double SpeedAt(double t) const;
  /// Slope of the speed trace at time t [m/s^2] (the segment's; 0 beyond the ends).
  double AccelerationAt(double t) const;
  /// Distance the target speed covers from 0 to t [m] (exact integral of the interpolant).
  double TargetDistanceAt(double t) const;
  /// Path curvature at distance s [m] [1/m] (0 without a path).
  double CurvatureAt(double s) const;
  /// Path grade at distance s [m] [-] (0 without a path).
  double GradeAt(double s) const;
  /// Throws std::invalid_argument naming the route and the first offending sample when the
  /// sizes differ, a time or distance is not strictly increasing from 0, a value is not
  /// finite, or a speed is negative.
  void Validate() const;
};

/// The routes one after the other: times and distances of each part offset by the end of the
/// one before (the parts should end and start at the same speed, e.g. at rest). The name and
/// source are the first part's. Throws std::invalid_argument for no parts.
Route JoinRoutes(const std::vector<Route>& parts);

/// Piecewise-linear interpolation of y(x) at q, x strictly increasing, held beyond the ends
/// (0 for empty vectors).
double InterpolateHeld(const std::vector<double>& x, const std::vector<double>& y, double q);

}  // namespace tirewear::road
