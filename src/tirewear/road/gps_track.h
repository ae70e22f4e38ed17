#pragma once
// GPS tracks: geodetic samples -> a path over distance (curvature, grade) and, when the samples
// carry time, a speed trace (docs/routes.md).
//
// Projection: each sample (WGS84 latitude, longitude; elevation above the ellipsoid or the
// geoid, whichever the file gives) is converted to Earth-centred coordinates on the WGS84
// ellipsoid at height 0 and rotated into the local east-north-up tangent plane at the first sample;
// the horizontal coordinates are (east, north) and the height is the sample's elevation itself (not
// the tangent-plane "up", which falls away by d^2 / (2 R), 7.8 m at 10 km, and would corrupt
// the grade). The horizontal error of the tangent plane is a foreshortening by cos(d / R),
// relative 1 - cos(d/R) ~ (d/R)^2 / 2: 1.2e-6 at d = 10 km, 3e-4 at 160 km, so a route of any
// drivable length keeps its curvature to well under 0.1 %.
//
// Resampling: the projected points are joined by straight chords; the path is resampled at a
// uniform step (GpsOptions::step_m) along the chord length.
// Smoothing and derivatives: the heading theta(s) of each chord (unwrapped) and the height
// z(s) are differentiated by a local least-squares straight line over a centred window of
// GpsOptions::smoothing_length_m (a first-order Savitzky-Golay derivative): curvature =
// dtheta/ds, grade = dz/ds. On a symmetric window the slope of the fitted line is exact for
// any quadratic, so a circle (theta linear in s), a clothoid (theta quadratic) and a constant
// ramp come back without bias; noise is averaged over the window. Within half a window of an
// end the window is cut to the samples available (one-sided, less accurate): those ends are
// the margin the tests leave out.
// Speed: with times, the speed at each sample is the central difference of the chord
// distance over time, then a centred moving average over GpsOptions::speed_smoothing_s.
// Errors: std::invalid_argument naming the track (io/route_file.h reports file and line).

#include <optional>
#include <string>
#include <vector>

#include "tirewear/road/route.h"
#include "tirewear/road/route_build.h"

namespace tirewear::road {

struct GpsSample {
  double lat_deg = 0.0;          ///< WGS84 latitude [deg], -90..90
  double lon_deg = 0.0;          ///< WGS84 longitude [deg], -180..180
  double elevation_m = 0.0;      ///< [m]
  std::optional<double> time_s;  ///< [s] from the track's first sample, if recorded
};

struct GpsOptions {
  double step_m = 2.0;               ///< [m] > 0, resampling step along the path
  double smoothing_length_m = 30.0;  ///< [m] > step, window of the curvature and grade fit
  double speed_smoothing_s = 3.0;    ///< [s] >= 0, moving average of the speed from time
};

/// WGS84 geodetic -> local east/north [m] at the reference (lat0, lon0) [deg] (tangent plane).
void GeodeticToLocal(double lat_deg, double lon_deg, double lat0_deg, double lon0_deg,
                     double* east_m, double* north_m);
/// Inverse of GeodeticToLocal (tests build synthetic tracks with it): Newton iteration on
/// GeodeticToLocal until the point maps to (east, north) within 1e-9 m.
void LocalToGeodetic(double east_m, double north_m, double lat0_deg, double lon0_deg,
                     double* lat_deg, double* lon_deg);

/// The path of a track: uniform distance grid [m] and curvature [1/m] (> 0 left), grade [-].
struct GpsPath {
  std::vector<double> distance;
  std::vector<double> east;   ///< [m] resampled position
  std::vector<double> north;  ///< [m]
  std::vector<double> curvature;
  std::vector<double> grade;
};
/// Projects, resamples and smooths. Needs at least 3 samples with a path of at least 2 steps;
/// repeated positions (zero chords) are dropped.
GpsPath GpsToPath(const std::vector<GpsSample>& samples, const GpsOptions& options,
                  const std::string& name = "gps track");

/// A route from a track. With times on every sample the speed trace comes from them; without,
/// `speed` gives it over distance (a DistanceProfile whose distance and speed are used, in
/// `mode`, with `limits`); a track with times on some samples only is refused.
Route RouteFromGps(const std::string& name, const std::vector<GpsSample>& samples,
                   const GpsOptions& options = {}, const DistanceProfile* speed = nullptr,
                   SpeedMode mode = SpeedMode::kLimit, const DrivingLimits& limits = {},
                   const std::string& source = "gps track");

}  // namespace tirewear::road
