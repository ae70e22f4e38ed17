#include "tirewear/sim/phase_inputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tirewear/common/errors.h"

namespace tirewear::sim {
namespace {

double Or(double phase_value, double rig_value) {
  return std::isnan(phase_value) ? rig_value : phase_value;
}

}  // namespace

PhaseInputs BuildPhaseInputs(const Scenario& s, const PhaseConfig& p, bool needs_speed_input) {
  PhaseInputs in;
  in.c_speed = Or(p.speed, s.rig.speed);
  in.c_load = Or(p.load, s.rig.load);
  in.c_slip_angle = Or(p.slip_angle, s.rig.slip_angle);
  in.c_slip_ratio = Or(p.slip_ratio, s.rig.slip_ratio);
  in.c_camber = Or(p.camber, s.rig.camber);
  if (!p.profile.empty()) {
    const auto it = std::find_if(s.profiles.begin(), s.profiles.end(),
                                 [&](const ProfileConfig& pr) { return pr.name == p.profile; });
    if (it == s.profiles.end()) {
      throw common::InputError(s.source, 0, "phase '" + p.name + "'.profile",
                               "no [profile." + p.profile + "] in the scenario");
    }
    const common::ChannelUnit unit = common::ParseChannelUnit(it->channel);
    in.trace = common::ComposeProfile(unit.si_name, it->initial, it->segments, it->repeat,
                                      s.source + " [profile." + it->name + "]");
  } else if (!p.trace.empty()) {
    in.trace = p.trace;
  }
  in.source = in.trace.empty() ? s.source : in.trace.source();
  if (!in.trace.empty()) {
    auto channel = [&](const char* name) {
      return in.trace.HasChannel(name) ? in.trace.Channel(name) : -1;
    };
    in.speed = channel("speed");
    in.load = channel("load");
    in.slip_angle = channel("slip_angle");
    in.slip_ratio = channel("slip_ratio");
    in.camber = channel("camber");
    in.steer = channel("steer");
    in.drive_torque = channel("drive_torque");
  }
  const std::string key = "phase '" + p.name + "'";
  if (s.rig.type == RigType::kCar && !p.route) {
    throw common::InputError(s.source, 0, key,
                             "a car phase needs a route (drive cycle, route file, GPS track or "
                             "generator)");
  }
  if (s.rig.type == RigType::kFlatTrack) {
    // Torque or slip (docs/wheel_dynamics.md): the phase's own inputs (its keys and trace
    // columns) replace the rig's; within one level only one of the two may be given.
    const bool own_torque = !std::isnan(p.drive_torque) || in.drive_torque >= 0;
    const bool own_slip = !std::isnan(p.slip_ratio) || in.slip_ratio >= 0;
    if (own_torque && own_slip) {
      throw common::InputError(in.source, 0, key + ".drive_torque_nm",
                               "the phase gives both a slip ratio and a drive torque (keys or "
                               "trace columns slip_ratio, drive_torque_nm); give one");
    }
    in.c_drive_torque = own_torque ? p.drive_torque : own_slip ? kUnset : s.rig.drive_torque;
    if (own_torque && in.drive_torque < 0 && std::isnan(in.c_drive_torque)) in.c_drive_torque = 0;
  } else {
    in.drive_torque = -1;
  }
  if (p.duration > 0) {
    in.duration = p.duration;
  } else if (p.distance > 0) {
    if (in.speed >= 0 || in.c_speed <= 0) {
      throw common::InputError(s.source, 0, key + ".distance_km",
                               "distance_km needs a constant positive speed_kmh (phase or rig)");
    }
    in.duration = p.distance / in.c_speed;
  } else if (p.route) {
    in.duration = p.route->Duration();  // a car phase lasts its route's speed trace
  } else if (!in.trace.empty()) {
    in.duration = in.trace.end_time();
  }
  if (!in.trace.empty() && in.duration > in.trace.end_time() + 1e-9) {
    throw common::InputError(in.trace.source(), 0, key + ".duration_s",
                             fmt::format("the phase lasts {} s but its input ends at {} s",
                                         in.duration, in.trace.end_time()));
  }
  // A car phase takes its speed target from its route (sim/rigs/car_rig.h).
  if (p.route) return in;
  if (in.speed < 0 && needs_speed_input) {
    throw common::InputError(
        s.source, 0, key,
        "a drum or axle phase needs a speed input (profile or trace with speed_*)");
  }
  if (in.speed < 0 && in.c_speed <= 0) {
    throw common::InputError(s.source, 0, key + ".speed_kmh", "a rolling phase needs a speed > 0");
  }
  return in;
}

}  // namespace tirewear::sim
