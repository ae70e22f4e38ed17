#include "tirewear/sim/rigs/make_rig.h"

#include <cmath>

#include "tirewear/sim/rigs/axle_rig.h"
#include "tirewear/sim/rigs/car_rig.h"
#include "tirewear/sim/rigs/drum_rig.h"
#include "tirewear/sim/rigs/flat_track_rig.h"
#include "tirewear/sim/rigs/vehicle_rig.h"

namespace tirewear::sim {

namespace {

/// A flat-track scenario with a torque on the wheel somewhere: [rig] or a phase's
/// drive_torque_nm, a phase trace's drive_torque column or a drive-torque profile.
bool UsesDriveTorque(const Scenario& s) {
  if (!std::isnan(s.rig.drive_torque)) return true;
  for (const PhaseConfig& p : s.phases) {
    if (!std::isnan(p.drive_torque)) return true;
    if (!p.trace.empty() && p.trace.HasChannel("drive_torque")) return true;
  }
  for (const ProfileConfig& pr : s.profiles) {
    if (pr.channel.starts_with("drive_torque_")) return true;
  }
  return false;
}

}  // namespace

std::unique_ptr<Rig> MakeRig(const Scenario& s) {
  switch (s.rig.type) {
    case RigType::kDrum:
      return std::make_unique<DrumRig>(s.rig.drum, s.simulation.slip_force_tolerance,
                                       s.corner.wheel_inertia);
    case RigType::kFlatTrack:
      return std::make_unique<FlatTrackRig>(s.corner.relaxation_length_x,
                                            s.corner.relaxation_length_y, s.corner.wheel_inertia,
                                            UsesDriveTorque(s), s.simulation.slip_force_tolerance);
    case RigType::kRearAxle:
      return std::make_unique<AxleRig>(
          s.rig.axle, BuildRoad(s.rig.road),
          s.corner.structure.VerticalStiffness(s.corner.inflation_pressure), s.simulation,
          s.corner.wheel_inertia);
    case RigType::kMultiAxle:
      break;
    case RigType::kCar:
      return std::make_unique<CarRig>(s.rig.car, s.corner, s.simulation);
  }
  return std::make_unique<VehicleRig>(s.rig.multi_axle, s.corner);
}

}  // namespace tirewear::sim
