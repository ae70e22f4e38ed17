#include "tirewear/road/gps_track.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tirewear::road {

namespace {

// WGS84 ellipsoid (NIMA TR8350.2): semi-major axis [m] and flattening.
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);
constexpr double kDeg = std::numbers::pi / 180.0;

struct Ecef {
  double x, y, z;
};

Ecef ToEcef(double lat_rad, double lon_rad) {  // on the ellipsoid (height 0)
  const double s = std::sin(lat_rad);
  const double n = kA / std::sqrt(1.0 - kE2 * s * s);  // prime-vertical radius
  return {n * std::cos(lat_rad) * std::cos(lon_rad), n * std::cos(lat_rad) * std::sin(lon_rad),
          n * (1.0 - kE2) * s};
}

// Slope of the least-squares line through (x_k, y_k) [dy/dx]; needs two distinct x.
double FitSlope(const std::vector<double>& x, const std::vector<double>& y, std::size_t lo,
                std::size_t hi) {
  double mx = 0.0, my = 0.0;
  const double n = static_cast<double>(hi - lo);
  for (std::size_t k = lo; k < hi; ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= n;
  my /= n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = lo; k < hi; ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
  }
  return sxy / sxx;
}

// Derivative dy/dx at q by the line fitted to the samples (x sorted, uniform) within a window
// centred at q of half-width min(half, q - x.front(), x.back() - q); at least two samples (the
// nearest ones, one-sided, at the very ends).
double WindowSlope(const std::vector<double>& x, const std::vector<double>& y, double q,
                   double half) {
  const double h = std::min({half, q - x.front(), x.back() - q});
  const double tol = 1e-9 * (1.0 + std::abs(q));
  auto lo = static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), q - h - tol) - x.begin());
  auto hi = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q + h + tol) - x.begin());
  if (hi - lo < 2) {
    // The nearest sample and its nearer neighbour (x has at least two samples).
    std::size_t c = static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), q) - x.begin());
    if (c == x.size() || (c > 0 && q - x[c - 1] < x[c] - q)) --c;
    if (c == 0) {
      lo = 0;
    } else if (c + 1 == x.size()) {
      lo = c - 1;
    } else {
      lo = std::abs(x[c + 1] - q) < std::abs(x[c - 1] - q) ? c : c - 1;
    }
    hi = lo + 2;
  }
  return FitSlope(x, y, lo, hi);
}

}  // namespace

void GeodeticToLocal(double lat_deg, double lon_deg, double lat0_deg, double lon0_deg,
                     double* east_m, double* north_m) {
  const double lat0 = lat0_deg * kDeg, lon0 = lon0_deg * kDeg;
  const Ecef p = ToEcef(lat_deg * kDeg, lon_deg * kDeg);
  const Ecef r = ToEcef(lat0, lon0);
  const double dx = p.x - r.x, dy = p.y - r.y, dz = p.z - r.z;
  // ECEF -> ENU rotation at the reference.
  *east_m = -std::sin(lon0) * dx + std::cos(lon0) * dy;
  *north_m = -std::sin(lat0) * std::cos(lon0) * dx - std::sin(lat0) * std::sin(lon0) * dy +
             std::cos(lat0) * dz;
}

void LocalToGeodetic(double east_m, double north_m, double lat0_deg, double lon0_deg,
                     double* lat_deg, double* lon_deg) {
  // Start from the local radii of curvature, then Newton with a finite-difference Jacobian.
  const double s0 = std::sin(lat0_deg * kDeg);
  const double w = std::sqrt(1.0 - kE2 * s0 * s0);
  const double m = kA * (1.0 - kE2) / (w * w * w);  // meridional radius
  const double n = kA / w;
  double lat = lat0_deg + north_m / m / kDeg;
  double lon = lon0_deg + east_m / (n * std::cos(lat0_deg * kDeg)) / kDeg;
  for (int it = 0; it < 50; ++it) {
    double e = 0.0, no = 0.0;
    GeodeticToLocal(lat, lon, lat0_deg, lon0_deg, &e, &no);
    const double re = east_m - e, rn = north_m - no;
    if (std::hypot(re, rn) < 1e-9) break;
    const double d = 1e-7;  // [deg]
    double e1 = 0.0, n1 = 0.0, e2 = 0.0, n2 = 0.0;
    GeodeticToLocal(lat + d, lon, lat0_deg, lon0_deg, &e1, &n1);
    GeodeticToLocal(lat, lon + d, lat0_deg, lon0_deg, &e2, &n2);
    const double j11 = (e1 - e) / d, j21 = (n1 - no) / d;  // d(east, north)/d(lat)
    const double j12 = (e2 - e) / d, j22 = (n2 - no) / d;  // d(east, north)/d(lon)
    const double det = j11 * j22 - j12 * j21;
    lat += (j22 * re - j12 * rn) / det;
    lon += (-j21 * re + j11 * rn) / det;
  }
  *lat_deg = lat;
  *lon_deg = lon;
}

GpsPath GpsToPath(const std::vector<GpsSample>& samples, const GpsOptions& options,
                  const std::string& name) {
  const std::string where = "gps track '" + name + "': ";
  if (!(options.step_m > 0.0) || !std::isfinite(options.step_m) ||
      !(options.smoothing_length_m > options.step_m) ||
      !std::isfinite(options.smoothing_length_m)) {
    throw std::invalid_argument(where + "expected step_m > 0 and smoothing_length_m > step_m");
  }
  if (samples.size() < 3) {
    throw std::invalid_argument(where + "expected at least 3 samples, got " +
                                std::to_string(samples.size()));
  }
  std::vector<double> px, py, pz, ps;  // projected points without repeats, chord distance
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const GpsSample& g = samples[i];
    if (!std::isfinite(g.lat_deg) || std::abs(g.lat_deg) > 90.0 || !std::isfinite(g.lon_deg) ||
        std::abs(g.lon_deg) > 180.0 || !std::isfinite(g.elevation_m)) {
      throw std::invalid_argument(where + "sample " + std::to_string(i) +
                                  ": expected latitude in -90..90, longitude in -180..180 and a "
                                  "finite elevation");
    }
    double e = 0.0, n = 0.0;
    GeodeticToLocal(g.lat_deg, g.lon_deg, samples[0].lat_deg, samples[0].lon_deg, &e, &n);
    if (!px.empty()) {
      const double chord = std::hypot(e - px.back(), n - py.back());
      if (!(chord > 1e-6)) continue;  // repeated position (a standstill): no path
      ps.push_back(ps.back() + chord);
    } else {
      ps.push_back(0.0);
    }
    px.push_back(e);
    py.push_back(n);
    pz.push_back(g.elevation_m);
  }
  const double length = ps.back();
  if (px.size() < 3 || length < 2.0 * options.step_m) {
    throw std::invalid_argument(where + "the track's path (" + std::to_string(length) + " m over " +
                                std::to_string(px.size()) +
                                " distinct positions) is shorter than 2 resampling steps");
  }
  // A bound on the grid, so that a hostile track or step cannot exhaust memory: 1e7 points is
  // 20,000 km at the default 2 m step.
  if (length / options.step_m > 1e7) {
    throw std::invalid_argument(where + "a path of " + std::to_string(length) +
                                " m resampled every " + std::to_string(options.step_m) +
                                " m needs more than 10,000,000 points: give a larger step_m");
  }
  // Uniform grid: the length divided into whole steps close to step_m.
  const auto pieces = static_cast<std::size_t>(std::ceil(length / options.step_m - 1e-9));
  const double h = length / static_cast<double>(pieces);
  GpsPath path;
  for (std::size_t k = 0; k <= pieces; ++k) {
    const double s = k == pieces ? length : h * static_cast<double>(k);
    path.distance.push_back(s);
    path.east.push_back(InterpolateHeld(ps, px, s));
    path.north.push_back(InterpolateHeld(ps, py, s));
  }
  std::vector<double> z(pieces + 1);
  for (std::size_t k = 0; k <= pieces; ++k) z[k] = InterpolateHeld(ps, pz, path.distance[k]);
  // Chord headings, unwrapped, at the chord midpoints.
  std::vector<double> mid(pieces), theta(pieces);
  for (std::size_t k = 0; k < pieces; ++k) {
    mid[k] = 0.5 * (path.distance[k] + path.distance[k + 1]);
    theta[k] = std::atan2(path.north[k + 1] - path.north[k], path.east[k + 1] - path.east[k]);
    if (k > 0) {
      while (theta[k] - theta[k - 1] > std::numbers::pi) theta[k] -= 2.0 * std::numbers::pi;
      while (theta[k] - theta[k - 1] < -std::numbers::pi) theta[k] += 2.0 * std::numbers::pi;
    }
  }
  const double half = 0.5 * options.smoothing_length_m;
  path.curvature.resize(pieces + 1);
  path.grade.resize(pieces + 1);
  for (std::size_t k = 0; k <= pieces; ++k) {
    const double s = path.distance[k];
    path.curvature[k] = pieces >= 2 ? WindowSlope(mid, theta, s, half) : 0.0;
    path.grade[k] = WindowSlope(path.distance, z, s, half);
  }
  return path;
}

Route RouteFromGps(const std::string& name, const std::vector<GpsSample>& samples,
                   const GpsOptions& options, const DistanceProfile* speed, SpeedMode mode,
                   const DrivingLimits& limits, const std::string& source) {
  const GpsPath path = GpsToPath(samples, options, name);
  std::size_t timed = 0;
  for (const GpsSample& g : samples) timed += g.time_s.has_value() ? 1 : 0;
  const std::string where = "gps track '" + name + "': ";
  if (timed != 0 && timed != samples.size()) {
    throw std::invalid_argument(where + "time given on " + std::to_string(timed) + " of " +
                                std::to_string(samples.size()) +
                                " samples: expected it on every sample or none");
  }
  if (timed == 0) {
    if (speed == nullptr) {
      throw std::invalid_argument(where +
                                  "the track has no times: a speed limit or profile over "
                                  "distance is needed");
    }
    DistanceProfile profile;
    profile.distance = path.distance;
    profile.curvature = path.curvature;
    profile.grade = path.grade;
    for (double s : path.distance) {
      profile.speed.push_back(InterpolateHeld(speed->distance, speed->speed, s));
    }
    return RouteFromDistanceProfile(name, profile, mode, limits, source);
  }
  if (!(options.speed_smoothing_s >= 0.0) || !std::isfinite(options.speed_smoothing_s)) {
    throw std::invalid_argument(where + "expected speed_smoothing_s >= 0");
  }
  // Speed from times: chord distance over all samples (a repeated position adds nothing).
  const std::size_t n = samples.size();
  std::vector<double> t(n), d(n, 0.0), v(n);
  double e0 = 0.0, n0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = *samples[i].time_s - *samples[0].time_s;
    if (!std::isfinite(t[i]) || (i > 0 && !(t[i] > t[i - 1]))) {
      throw std::invalid_argument(where + "sample " + std::to_string(i) +
                                  ": time must be finite and increase strictly");
    }
    double e = 0.0, no = 0.0;
    GeodeticToLocal(samples[i].lat_deg, samples[i].lon_deg, samples[0].lat_deg, samples[0].lon_deg,
                    &e, &no);
    if (i > 0) d[i] = d[i - 1] + std::hypot(e - e0, no - n0);
    e0 = e;
    n0 = no;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    v[i] = (d[b] - d[a]) / (t[b] - t[a]);
  }
  Route route;
  route.name = name;
  route.source = source;
  route.time = t;
  route.speed.resize(n);
  const double half = 0.5 * options.speed_smoothing_s;
  std::size_t lo = 0, hi = 0;  // window [lo, hi) of samples within half of t[i]
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    while (hi < n && t[hi] <= t[i] + half + 1e-9) sum += v[hi++];
    while (t[lo] < t[i] - half - 1e-9) sum -= v[lo++];
    route.speed[i] = std::max(0.0, sum / static_cast<double>(hi - lo));
  }
  route.distance = path.distance;
  route.curvature = path.curvature;
  route.grade = path.grade;
  route.Validate();
  return route;
}

}  // namespace tirewear::road
