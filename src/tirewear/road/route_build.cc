#include "tirewear/road/route_build.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "tirewear/common/units.h"

namespace tirewear::road {

namespace {

std::string Num(double x) { return std::to_string(x); }

// Breakpoints (time [s], speed [km/h]) -> profile segments: a hold where the speed does not
// change, else a ramp. The first breakpoint must be (0, initial).
std::vector<common::ProfileSegment> FromBreakpoints(
    const std::vector<std::pair<double, double>>& points) {
  std::vector<common::ProfileSegment> segments;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double duration = points[i].first - points[i - 1].first;
    const double v0 = points[i - 1].second * common::kKmhToMs;
    const double v1 = points[i].second * common::kKmhToMs;
    common::ProfileSegment seg;
    seg.duration = duration;
    seg.kind = v1 == v0 ? common::ProfileSegment::Kind::kHold : common::ProfileSegment::Kind::kRamp;
    seg.target = v1;
    segments.push_back(seg);
  }
  return segments;
}

void Append(std::vector<common::ProfileSegment>* to,
            const std::vector<common::ProfileSegment>& from) {
  to->insert(to->end(), from.begin(), from.end());
}

}  // namespace

Route RouteFromCycle(const std::string& name, const std::vector<double>& time,
                     const std::vector<double>& speed, const std::vector<double>& curvature,
                     CurvatureBasis basis, const std::vector<double>& path_distance,
                     const std::string& source) {
  Route route;
  route.name = name;
  route.source = source;
  route.time = time;
  route.speed = speed;
  if (!curvature.empty()) {
    if (basis == CurvatureBasis::kTime) {
      if (curvature.size() != time.size()) {
        throw std::invalid_argument("route '" + name + "': curvature over time has " +
                                    std::to_string(curvature.size()) + " samples for " +
                                    std::to_string(time.size()) + " times");
      }
      route.Validate();  // times and speeds first: the distances below need them
      // Distance of each time sample by the exact integral of the piecewise-linear speed;
      // one pass, accumulating trapezoids.
      double s = 0.0;
      for (std::size_t i = 0; i < time.size(); ++i) {
        if (i > 0) s += 0.5 * (speed[i - 1] + speed[i]) * (time[i] - time[i - 1]);
        if (route.distance.empty() || s > route.distance.back()) {
          route.distance.push_back(s);
          route.curvature.push_back(curvature[i]);
        }
      }
    } else {
      if (curvature.size() != path_distance.size()) {
        throw std::invalid_argument("route '" + name + "': curvature over distance has " +
                                    std::to_string(curvature.size()) + " samples for " +
                                    std::to_string(path_distance.size()) + " distances");
      }
      route.distance = path_distance;
      route.curvature = curvature;
    }
    route.grade.assign(route.distance.size(), 0.0);
  }
  route.Validate();
  return route;
}

std::vector<common::ProfileSegment> Ece15Segments() {
  // UN R83 Annex 4a, elementary urban cycle (manual gearbox; gear changes at constant speed),
  // breakpoints (t [s], v [km/h]) as tabulated there, 195 s (the operations: idle
  // 11 s; 0-15 in 4 s; 15 for 8 s; 15-10 in 2 s, 10-0 in 3 s; idle 21 s; 0-15 in 5 s, gear
  // change 2 s, 15-32 in 5 s; 32 for 24 s; 32-10 in 8 s, 10-0 in 3 s; idle 21 s; 0-15 in 5 s,
  // gear 2 s, 15-35 in 9 s, gear 2 s, 35-50 in 8 s; 50 for 12 s; 50-35 in 8 s; 35 for 13 s and
  // 2 s; 35-10 in 7 s, 10-0 in 3 s; idle 7 s).
  return FromBreakpoints({{0, 0},    {11, 0},   {15, 15},  {23, 15},  {25, 10},  {28, 0},
                          {49, 0},   {54, 15},  {56, 15},  {61, 32},  {85, 32},  {93, 10},
                          {96, 0},   {117, 0},  {122, 15}, {124, 15}, {133, 35}, {135, 35},
                          {143, 50}, {155, 50}, {163, 35}, {176, 35}, {178, 35}, {185, 10},
                          {188, 0},  {195, 0}});
}

std::vector<common::ProfileSegment> EudcSegments() {
  // UN R83 Annex 4a, extra-urban driving cycle (400 s, 6.955 km): idle 20 s; 0-70 with gear
  // changes (0-15 5 s, 2 s, 15-35 9 s, 2 s, 35-50 8 s, 2 s, 50-70 13 s); 70 for 50 s; 70-50 in
  // 8 s; 50 for 69 s; 50-70 in 13 s; 70 for 50 s; 70-100 in 35 s; 100 for 30 s; 100-120 in
  // 20 s; 120 for 10 s; 120-80 in 16 s; 80-50 in 8 s; 50-0 in 10 s; idle 20 s.
  return FromBreakpoints({{0, 0},    {20, 0},   {25, 15},   {27, 15},   {36, 35},   {38, 35},
                          {46, 50},  {48, 50},  {61, 70},   {111, 70},  {119, 50},  {188, 50},
                          {201, 70}, {251, 70}, {286, 100}, {316, 100}, {336, 120}, {346, 120},
                          {362, 80}, {370, 50}, {380, 0},   {400, 0}});
}

std::vector<common::ProfileSegment> NedcSegments() {
  std::vector<common::ProfileSegment> segments;
  for (int k = 0; k < 4; ++k) Append(&segments, Ece15Segments());
  Append(&segments, EudcSegments());
  return segments;
}

Route NedcRoute() {
  const common::Trace trace =
      common::ComposeProfile("speed", 0.0, NedcSegments(), 1, "NEDC (UN R83 Annex 4a)");
  Route route;
  route.name = "nedc";
  route.source = trace.source();
  route.time = trace.time();
  route.speed = trace.channel(trace.Channel("speed"));
  route.Validate();
  return route;
}

std::vector<double> PlanSpeedUnderLimit(const DistanceProfile& p, const DrivingLimits& limits,
                                        std::vector<double>* grid) {
  if (!(limits.max_acceleration > 0.0) || !(limits.max_deceleration > 0.0) ||
      !(limits.max_lateral > 0.0) || !(limits.step > 0.0) || !std::isfinite(limits.step)) {
    throw std::invalid_argument(
        "driving limits: max_acceleration, max_deceleration, max_lateral and step must be > 0");
  }
  const std::size_t n = p.distance.size();
  // A bound on the planning grid, so that a hostile length or step cannot exhaust memory:
  // 2e7 points is 20,000 km at the default 1 m step (about 500 MB of planning arrays).
  constexpr double kMaxGridPoints = 2e7;
  if (n > 0 && p.distance.back() / limits.step + static_cast<double>(n) > kMaxGridPoints) {
    throw std::invalid_argument("a route of " + Num(p.distance.back()) + " m planned every " +
                                Num(limits.step) +
                                " m needs more than 20,000,000 points: give a larger step");
  }
  // Grid: every sample, and points every `step` between them.
  grid->clear();
  std::vector<double> cap;  // speed bound at each grid point [m/s]
  for (std::size_t i = 0; i < n; ++i) {
    const auto bound = [&](double s) {
      const double limit = InterpolateHeld(p.distance, p.speed, s);
      const double kappa = std::abs(InterpolateHeld(p.distance, p.curvature, s));
      return kappa > 0.0 ? std::min(limit, std::sqrt(limits.max_lateral / kappa)) : limit;
    };
    grid->push_back(p.distance[i]);
    cap.push_back(bound(p.distance[i]));  // a limit of 0 at a sample: a stop
    if (i + 1 < n) {
      const double length = p.distance[i + 1] - p.distance[i];
      const int pieces = static_cast<int>(std::ceil(length / limits.step - 1e-9));
      for (int k = 1; k < pieces; ++k) {
        const double s = p.distance[i] + length * k / pieces;
        grid->push_back(s);
        // Between a stop and the next sample the limit is linear from 0: the interpolated
        // value (not 0) bounds the speed; only the stop itself is 0.
        cap.push_back(bound(s));
      }
    }
  }
  const std::size_t m = grid->size();
  std::vector<double> v = cap;
  if (limits.start_from_rest) v.front() = 0.0;
  if (limits.end_at_rest) v.back() = 0.0;
  for (std::size_t i = 1; i < m; ++i) {  // forward: acceleration bound
    const double ds = (*grid)[i] - (*grid)[i - 1];
    v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * limits.max_acceleration * ds));
  }
  for (std::size_t i = m - 1; i-- > 0;) {  // backward: deceleration bound
    const double ds = (*grid)[i + 1] - (*grid)[i];
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * limits.max_deceleration * ds));
  }
  return v;
}

void IntegrateSpeedOverDistance(const std::vector<double>& distance,
                                const std::vector<double>& speed, double stop_dwell_s,
                                std::vector<double>* time, std::vector<double>* speed_out) {
  if (!(stop_dwell_s >= 0.0) || !std::isfinite(stop_dwell_s)) {
    throw std::invalid_argument("stop_dwell_s must be finite and >= 0");
  }
  time->clear();
  speed_out->clear();
  double t = 0.0;
  for (std::size_t i = 0; i < distance.size(); ++i) {
    if (!std::isfinite(speed[i]) || speed[i] < 0.0) {
      throw std::invalid_argument("speed sample " + std::to_string(i) +
                                  " must be finite and >= 0, got " + Num(speed[i]));
    }
    if (i > 0) {
      const double sum = speed[i - 1] + speed[i];
      if (!(sum > 0.0)) {
        throw std::invalid_argument("speed 0 at two consecutive samples (distance " +
                                    Num(distance[i - 1]) + " m and " + Num(distance[i]) +
                                    " m): the vehicle would not move between them");
      }
      // Constant acceleration over the step: v^2 linear in s, so dt = 2 ds / (v_i-1 + v_i).
      t += 2.0 * (distance[i] - distance[i - 1]) / sum;
    }
    time->push_back(t);
    speed_out->push_back(speed[i]);
    const bool interior = i > 0 && i + 1 < distance.size();
    if (interior && speed[i] == 0.0 && stop_dwell_s > 0.0) {
      t += stop_dwell_s;  // standstill: a hold at 0 in the time trace
      time->push_back(t);
      speed_out->push_back(0.0);
    }
  }
}

Route RouteFromDistanceProfile(const std::string& name, const DistanceProfile& profile,
                               SpeedMode mode, const DrivingLimits& limits,
                               const std::string& source) {
  Route route;
  route.name = name;
  route.source = source;
  route.distance = profile.distance;
  route.curvature = profile.curvature;
  route.grade = profile.grade;
  const std::size_t n = profile.distance.size();
  if (profile.speed.size() != n || profile.curvature.size() != n || profile.grade.size() != n) {
    throw std::invalid_argument("route '" + name +
                                "': distance, curvature, grade and speed must have equal sizes");
  }
  if (n < 2) throw std::invalid_argument("route '" + name + "': expected at least 2 samples");
  // Path checks (distance increasing from 0, finite values) through Validate on a probe.
  Route probe = route;
  probe.time = {0.0};
  probe.speed = {0.0};
  probe.Validate();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(profile.speed[i]) || profile.speed[i] < 0.0) {
      throw std::invalid_argument("route '" + name + "': speed sample " + std::to_string(i) +
                                  " must be finite and >= 0, got " + Num(profile.speed[i]));
    }
  }
  try {
    if (mode == SpeedMode::kLimit) {
      std::vector<double> grid;
      const std::vector<double> v = PlanSpeedUnderLimit(profile, limits, &grid);
      IntegrateSpeedOverDistance(grid, v, limits.stop_dwell_s, &route.time, &route.speed);
    } else {
      IntegrateSpeedOverDistance(profile.distance, profile.speed, limits.stop_dwell_s, &route.time,
                                 &route.speed);
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("route '" + name + "': " + e.what());
  }
  route.Validate();
  return route;
}

}  // namespace tirewear::road
