#include "tirewear/sim/rigs/drum_rig.h"

#include <cmath>

namespace tirewear::sim {

DrumRig::DrumRig(const vehicle::DrumRigParams& params, double slip_force_tolerance)
    : params_(params), tolerance_(slip_force_tolerance) {}

void DrumRig::TireForces(const StepContext& c, std::span<WheelCorner> corners,
                         StepOutcome* outcome) {
  if (!rolling_) {
    slip_.kappa = 0.0;
    return;
  }
  WheelCorner& corner = corners[0];
  corner.Prepare(load_, camber_, params_.drum_radius);
  const PhaseInputs& in = *c.inputs;
  const double accel = (in.Speed(c.t1) - in.Speed(c.t0)) / c.dt;
  const double demand = vehicle::DrumForceDemand(params_, v_, accel);
  bool saturated = false;
  kappa_ = SolveSlip(corner, v_, alpha_, demand, tolerance_, &slip_, &saturated);
  if (saturated) {
    // The solve stopped at a slip bound, where the tire gives its largest |F_x|.
    outcome->saturated[0] = 1;
    outcome->shortfall[0] = std::abs(demand - corner.forces().fx);
  }
}

}  // namespace tirewear::sim
