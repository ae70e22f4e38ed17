#pragma once
// What the drum and the flat track share: one wheel named "tire", imposed speed, load, camber
// and slip angle from the phase inputs (constants or traces), a standing wheel below
// kMinRollingSpeed, and the single-wheel time-series channels. Each of them decides in
// TireForces how the slip ratio comes about (sim/rigs/drum_rig.h, flat_track_rig.h).

#include <span>
#include <vector>

#include "tirewear/sim/rig.h"

namespace tirewear::sim {

class SingleWheelRig : public Rig {
 public:
  SingleWheelRig();
  void Kinematics(const StepContext& c, std::span<WheelCorner> corners) override;
  void Integrate(const StepContext& c, std::span<WheelCorner> corners,
                 StepOutcome* outcome) override;
  void Record(const StepContext& c, std::span<const WheelCorner> corners,
              std::vector<double>* row) const override;

 protected:
  // The step's imposed state (stage 1) and what the wheel did (stages 2 and 3).
  double v_ = 0.0, load_ = 0.0, camber_ = 0.0, alpha_in_ = 0.0;
  double alpha_ = 0.0;  // slip angle the tire sees [rad]
  double kappa_ = 0.0;  // slip ratio [-]
  bool rolling_ = false;
  bool lifted_ = false;  // load at or below kMinLoad
  double fx_ = 0.0, fy_ = 0.0, kappa_out_ = 0.0, fric_ = 0.0, wear_rate_ = 0.0, sliding_ = 0.0;
};

}  // namespace tirewear::sim
