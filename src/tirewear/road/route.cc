#include "tirewear/road/route.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tirewear::road {

namespace {

// Index i of the segment [x_i, x_{i+1}] holding q, for x.front() < q < x.back().
std::size_t Segment(const std::vector<double>& x, double q) {
  const auto it = std::upper_bound(x.begin(), x.end(), q);
  return static_cast<std::size_t>(it - x.begin()) - 1;
}

void CheckIncreasing(const std::string& name, const char* what, const std::vector<double>& x) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || (i == 0 && x[i] != 0.0) || (i > 0 && !(x[i] > x[i - 1]))) {
      throw std::invalid_argument("route '" + name + "': " + what + " sample " + std::to_string(i) +
                                  " must be finite and strictly increasing from 0, got " +
                                  std::to_string(x[i]));
    }
  }
}

void CheckFinite(const std::string& name, const char* what, const std::vector<double>& y,
                 double min) {
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i]) || y[i] < min) {
      throw std::invalid_argument("route '" + name + "': " + what + " sample " + std::to_string(i) +
                                  " must be finite" + (min > -1e300 ? " and >= 0" : "") + ", got " +
                                  std::to_string(y[i]));
    }
  }
}

}  // namespace

double InterpolateHeld(const std::vector<double>& x, const std::vector<double>& y, double q) {
  if (x.empty()) return 0.0;
  if (q <= x.front()) return y.front();
  if (q >= x.back()) return y.back();
  const std::size_t i = Segment(x, q);
  const double w = (q - x[i]) / (x[i + 1] - x[i]);
  return y[i] + w * (y[i + 1] - y[i]);
}

Route JoinRoutes(const std::vector<Route>& parts) {
  if (parts.empty()) throw std::invalid_argument("JoinRoutes: no routes to join");
  Route out;
  out.name = parts.front().name;
  out.source = parts.front().source;
  double t0 = 0.0, s0 = 0.0;
  for (const Route& r : parts) {
    // A part's first sample coincides with the previous part's last: skip it (times and
    // distances stay strictly increasing).
    for (std::size_t i = 0; i < r.time.size(); ++i) {
      if (i == 0 && !out.time.empty()) continue;
      out.time.push_back(t0 + r.time[i]);
      out.speed.push_back(r.speed[i]);
    }
    // The next part starts where this one's path ends (a part without a path: where its speed
    // trace ends).
    const double length = r.distance.empty() ? r.TargetDistanceAt(r.Duration()) : r.distance.back();
    if (r.distance.empty()) {
      // A straight level part: two samples so that the path holds zero over it.
      for (double d : {0.0, length}) {
        if (!out.distance.empty() && s0 + d <= out.distance.back()) continue;
        out.distance.push_back(s0 + d);
        out.curvature.push_back(0.0);
        out.grade.push_back(0.0);
      }
    } else {
      for (std::size_t i = 0; i < r.distance.size(); ++i) {
        if (!out.distance.empty() && s0 + r.distance[i] <= out.distance.back()) continue;
        out.distance.push_back(s0 + r.distance[i]);
        out.curvature.push_back(r.curvature[i]);
        out.grade.push_back(r.grade[i]);
      }
    }
    t0 = out.time.back();
    s0 += length;
  }
  return out;
}

double Route::SpeedAt(double t) const { return InterpolateHeld(time, speed, t); }

double Route::AccelerationAt(double t) const {
  if (time.size() < 2 || t < time.front() || t >= time.back()) return 0.0;
  const std::size_t i = Segment(time, t);
  return (speed[i + 1] - speed[i]) / (time[i + 1] - time[i]);
}

double Route::TargetDistanceAt(double t) const {
  if (time.empty() || t <= 0.0) return 0.0;
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < time.size(); ++i) {
    if (t <= time[i]) return s;
    const double t1 = std::min(t, time[i + 1]);
    const double v1 = InterpolateHeld(time, speed, t1);
    s += 0.5 * (speed[i] + v1) * (t1 - time[i]);
  }
  if (t > time.back()) s += speed.back() * (t - time.back());
  return s;
}

double Route::CurvatureAt(double s) const { return InterpolateHeld(distance, curvature, s); }

double Route::GradeAt(double s) const { return InterpolateHeld(distance, grade, s); }

void Route::Validate() const {
  if (speed.size() != time.size() || curvature.size() != distance.size() ||
      grade.size() != distance.size()) {
    throw std::invalid_argument("route '" + name +
                                "': time/speed and distance/curvature/grade must have equal "
                                "sizes");
  }
  if (time.empty()) throw std::invalid_argument("route '" + name + "': no speed samples");
  CheckIncreasing(name, "time", time);
  CheckIncreasing(name, "distance", distance);
  CheckFinite(name, "speed", speed, 0.0);
  CheckFinite(name, "curvature", curvature, -1e308);
  CheckFinite(name, "grade", grade, -1e308);
}

}  // namespace tirewear::road
