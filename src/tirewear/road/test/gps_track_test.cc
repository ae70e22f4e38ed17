// GPS tracks (road/gps_track.h): synthetic tracks of known geometry (a circle, a clothoid, a
// ramp) written as WGS84 latitude/longitude, read back as curvature and grade.
#include "tirewear/road/gps_track.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace tirewear::road {
namespace {

constexpr double kLat0 = 48.137;  // a mid-latitude reference point [deg]
constexpr double kLon0 = 11.575;

// Gaussian noise of standard deviation sigma from a seeded engine (Box-Muller on 53-bit
// uniforms: the same numbers on every platform).
class Noise {
 public:
  explicit Noise(double sigma) : sigma_(sigma), rng_(12345) {}
  double operator()() {
    const double u1 = (static_cast<double>(rng_() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    return sigma_ * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  double sigma_;
  std::mt19937_64 rng_;
};

GpsSample At(double east, double north, double elevation) {
  GpsSample g;
  LocalToGeodetic(east, north, kLat0, kLon0, &g.lat_deg, &g.lon_deg);
  g.elevation_m = elevation;
  return g;
}

TEST(GpsProjectionTest, SmallOffsetsFollowTheEllipsoidRadii) {
  // A step of dphi in latitude is M dphi north, a step dlambda in longitude N cos(phi) dlambda
  // east, with the WGS84 meridional and prime-vertical radii M = a (1 - e^2) / W^3, N = a / W,
  // W = sqrt(1 - e^2 sin^2 phi) (geodesy textbook closed forms); for 11 m offsets the tangent
  // plane's (d/R)^2 error is 1e-12.
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double phi = kLat0 * std::numbers::pi / 180.0;
  const double w = std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
  const double d = 1e-4;  // [deg]
  double e = 0.0, n = 0.0;
  GeodeticToLocal(kLat0 + d, kLon0, kLat0, kLon0, &e, &n);
  EXPECT_NEAR(n, a * (1.0 - e2) / (w * w * w) * d * std::numbers::pi / 180.0, 1e-6);
  GeodeticToLocal(kLat0, kLon0 + d, kLat0, kLon0, &e, &n);
  EXPECT_NEAR(e, a / w * std::cos(phi) * d * std::numbers::pi / 180.0, 1e-6);
  // And the inverse returns to the point (its stated 1e-9 m tolerance).
  GpsSample g = At(1234.5, -987.25, 0.0);
  GeodeticToLocal(g.lat_deg, g.lon_deg, kLat0, kLon0, &e, &n);
  EXPECT_NEAR(e, 1234.5, 1e-8);
  EXPECT_NEAR(n, -987.25, 1e-8);
}

// Worst relative curvature error on a counter-clockwise circle of radius 80 m (left, curvature
// +1/80), 1.5 laps sampled every 2.5 m, with position noise sigma [m], checked away from the ends
// by one smoothing length.
double CircleWorstError(double sigma, double smoothing_m) {
  const double radius = 80.0, step = 2.5;
  Noise noise(sigma);
  std::vector<GpsSample> track;
  for (double s = 0.0; s <= 1.5 * 2.0 * std::numbers::pi * radius; s += step) {
    const double a = s / radius;
    track.push_back(
        At(radius * std::sin(a) + noise(), radius * (1.0 - std::cos(a)) + noise(), 500.0));
  }
  GpsOptions options;
  options.smoothing_length_m = smoothing_m;
  const GpsPath path = GpsToPath(track, options);
  const double length = path.distance.back();
  EXPECT_NEAR(length, 1.5 * 2.0 * std::numbers::pi * radius, 0.01 * length);
  double worst = 0.0;
  for (std::size_t i = 0; i < path.distance.size(); ++i) {
    const double s = path.distance[i];
    if (s < smoothing_m || s > length - smoothing_m) continue;
    worst = std::max(worst, std::abs(path.curvature[i] * radius - 1.0));
    EXPECT_NEAR(path.grade[i], 0.0, 1e-9);
  }
  return worst;
}

TEST(GpsTrackTest, CircleCurvatureWithinTwoPercent) {
  // The issue asks for the curvature of a circle within 2 % after smoothing. Without noise the
  // windowed heading fit is exact for a circle but for the resampling onto the chords between
  // the raw samples, which bends the resampled headings where a grid step straddles a raw
  // sample: an error of order (raw step / R)^2 = 1e-3, checked to 0.5 % at the default 30 m
  // window. With 2 cm position noise (a good dual-frequency receiver) the heading noise needs a
  // 50 m window to stay within 2 %.
  EXPECT_LT(CircleWorstError(0.0, GpsOptions{}.smoothing_length_m), 0.005);
  EXPECT_LT(CircleWorstError(0.02, 50.0), 0.02);
  // Driven clockwise the sign turns (ISO 8855: > 0 left).
  const double radius = 80.0;
  std::vector<GpsSample> cw;
  for (double s = 0.0; s <= 300.0; s += 2.5) {
    const double a = s / radius;
    cw.push_back(At(radius * std::sin(a), -radius * (1.0 - std::cos(a)), 0.0));
  }
  const GpsPath right = GpsToPath(cw, GpsOptions{});
  EXPECT_NEAR(right.curvature[right.curvature.size() / 2] * radius, -1.0, 0.02);
}

TEST(GpsTrackTest, ClothoidCurvatureWithinTwoPercent) {
  // Clothoid kappa(s) = s / A^2, A^2 = 200 m * 50 m: from straight to radius 50 m over 200 m
  // (heading s^2 / (2 A^2)); positions by integrating the heading in 1 cm steps (midpoint
  // rule), sampled every 2 m.
  const double a2 = 200.0 * 50.0;
  std::vector<GpsSample> track;
  double x = 0.0, y = 0.0;
  const double h = 0.01;
  for (int k = 0; k <= 20000; ++k) {
    const double s = k * h;
    if (k % 200 == 0) track.push_back(At(x, y, 0.0));
    const double theta = (s + 0.5 * h) * (s + 0.5 * h) / (2.0 * a2);
    x += h * std::cos(theta);
    y += h * std::sin(theta);
  }
  GpsOptions options;
  const GpsPath path = GpsToPath(track, options);
  for (std::size_t i = 0; i < path.distance.size(); ++i) {
    const double s = path.distance[i];
    if (s < options.smoothing_length_m || s > path.distance.back() - options.smoothing_length_m) {
      continue;
    }
    EXPECT_NEAR(path.curvature[i], s / a2, 0.02 * s / a2) << s;
  }
}

TEST(GpsTrackTest, RampGradeAndSpeedFromTime) {
  // A straight ramp of 4 % (0.04 m per m) heading north-east, a sample every 2 m each 0.2 s
  // (10 m/s along the path): grade 0.04 and speed 10 m/s everywhere (linear: exact).
  std::vector<GpsSample> track;
  const double c = std::sqrt(0.5);
  for (int k = 0; k <= 200; ++k) {
    const double s = 2.0 * k;
    GpsSample g = At(c * s, c * s, 300.0 + 0.04 * s);
    g.time_s = 0.2 * k;
    track.push_back(g);
  }
  const Route r = RouteFromGps("ramp", track);
  for (double g : r.grade) EXPECT_NEAR(g, 0.04, 1e-6);
  for (double k : r.curvature) EXPECT_NEAR(k, 0.0, 1e-6);
  for (double v : r.speed) EXPECT_NEAR(v, 10.0, 1e-5);
  EXPECT_NEAR(r.Duration(), 40.0, 1e-12);
  EXPECT_NEAR(r.distance.back(), 400.0, 1e-3);
  // Without times a speed over distance is needed: a limit of 15 m/s.
  for (GpsSample& g : track) g.time_s.reset();
  EXPECT_THROW(RouteFromGps("ramp", track), std::invalid_argument);
  DistanceProfile limit{{0.0}, {0.0}, {0.0}, {15.0}};
  const Route l = RouteFromGps("ramp", track, {}, &limit, SpeedMode::kLimit);
  EXPECT_NEAR(*std::max_element(l.speed.begin(), l.speed.end()), 15.0, 1e-9);
  // A track across half the globe at a 1 mm step would need 2e10 points: refused.
  GpsOptions fine;
  fine.step_m = 0.001;
  fine.smoothing_length_m = 0.01;
  std::vector<GpsSample> far = {GpsSample{0.0, 0.0, 0.0, {}}, GpsSample{0.0, 90.0, 0.0, {}},
                                GpsSample{0.0, 179.0, 0.0, {}}};
  EXPECT_THROW(GpsToPath(far, fine), std::invalid_argument);
  track[3].time_s = 1.0;  // a time on one sample only
  EXPECT_THROW(RouteFromGps("ramp", track, {}, &limit), std::invalid_argument);
}

}  // namespace
}  // namespace tirewear::road
