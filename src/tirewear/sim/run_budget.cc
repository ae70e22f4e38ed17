#include "tirewear/sim/run_budget.h"

#include <cmath>

namespace tirewear::sim {
namespace {

constexpr double kDouble = 8.0;      // bytes of a double
constexpr double kRowName = 32.0;    // bytes of the std::string naming each time-series row
constexpr double kChannels1 = 15.0;  // channels of the drum and flat track (single_wheel_rig.cc)

double Or(double phase_value, double rig_value) {
  return std::isnan(phase_value) ? rig_value : phase_value;
}

/// The duration [s] of rolling phase p, as sim/phase_inputs.cc derives it (0 when unknown).
double RollingDuration(const Scenario& s, const PhaseConfig& p) {
  if (p.duration > 0) return p.duration;
  if (p.route) return p.route->Duration();
  if (p.distance > 0) {
    const double v = Or(p.speed, s.rig.speed);
    return v > 0 ? p.distance / v : 0.0;
  }
  if (!p.profile.empty()) {
    for (const auto& pr : s.profiles) {
      if (pr.name != p.profile) continue;
      double d = 0.0;
      for (const auto& seg : pr.segments) d += seg.duration;
      return d * static_cast<double>(pr.repeat);
    }
    return 0.0;
  }
  if (!p.trace.empty()) return p.trace.end_time();
  return 0.0;
}

/// ceil(duration / dt) in double (at least 1 step per phase, as the runner makes).
double Steps(double duration, double dt) {
  if (!(duration > 0) || !(dt > 0)) return 1.0;
  return std::max(1.0, std::ceil(duration / dt - 1e-9));
}

}  // namespace

RunBudget EstimateRunBudget(const Scenario& s) {
  RunBudget b;
  const auto& c = s.corner;
  const double ny = static_cast<double>(c.structure.num_strips);
  const double nx = static_cast<double>(c.patch.num_elements);
  const double ns = static_cast<double>(c.num_sectors);

  double channels = kChannels1;
  b.wheels = 1.0;
  if (s.rig.type == RigType::kRearAxle) {
    b.wheels = 2.0;
    channels = 5.0 + 2.0 * 11.0;  // axle_rig.cc: 5 + 11 per wheel
  } else if (s.rig.type == RigType::kMultiAxle) {
    const double axles = static_cast<double>(s.rig.multi_axle.vehicle.axles.size());
    b.wheels = 2.0 * axles;        // the linear comparison keeps whole-patch tallies only
    channels = 5.0 + 8.0 * axles;  // vehicle_rig.cc: 5 + 4 per wheel
  } else if (s.rig.type == RigType::kCar) {
    b.wheels = 4.0;
    channels = 15.0 + 4.0 * 10.0;  // car_rig.cc: 15 + 10 per wheel
  }

  // Patch outputs exist only for the brush model; the tread map for every model.
  const bool brush = c.tire_model == TireModelKind::kBrush;
  const double patch = brush ? (4.0 * ny * nx + ny) * kDouble : 0.0;
  const double tread = (3.0 * ny * ns + 2.0 * ny) * kDouble;
  const double corner = 2.0 * ny * kDouble;
  b.patch_bytes = b.wheels * (patch + tread + corner);

  double rolling_time = 0.0;
  for (const auto& p : s.phases) {
    if (p.rest) {
      b.rest_steps += Steps(p.duration, s.simulation.rest_time_step);
    } else {
      const double d = RollingDuration(s, p);
      rolling_time += d;
      b.rolling_steps += Steps(d, s.simulation.time_step);
    }
  }
  b.steps = b.rolling_steps + b.rest_steps;

  if (s.output.timeseries_rate > 0) {
    const double rows =
        rolling_time * s.output.timeseries_rate + static_cast<double>(s.phases.size());
    b.timeseries_bytes = rows * ((1.0 + channels) * kDouble + kRowName);
  }
  const bool vehicle = s.rig.type == RigType::kRearAxle || s.rig.type == RigType::kMultiAxle;
  if (vehicle && s.rig.road.type == RoadType::kIso8608 && s.rig.road.step > 0) {
    b.road_bytes = 2.0 * (s.rig.road.length / s.rig.road.step + 1.0) * kDouble;
  }
  b.bytes = b.patch_bytes + b.timeseries_bytes + b.road_bytes;
  return b;
}

}  // namespace tirewear::sim
