#pragma once
// The n-axle vehicle (docs/multi_axle.md; docs/model_reference.md, multi-axle steering
// vehicle, after "Tire Wear Estimation Based on Nonlinear Lateral Dynamic of Multi-Axle
// Steering Vehicle", Int. J. Automotive Technology): lateral, yaw and roll dynamics
// (vehicle/multi_axle.h) driven by the phase's speed and steering traces, one wheel corner per
// wheel ("axle1_left", "axle1_right", ...). Per step, in the rig order:
//   1. Kinematics: the vehicle inputs u, du/dt, delta_1 and its rate at the step's start
//      (the steer channel divided by the steering ratio);
//   2. TireForces: the vehicle's RK4 step; its four stage evaluations ask the corners' tire
//      models for F_y at each stage's slip angles and loads (the vehicle's algebraic toe/load
//      loop included); with compare_linear, the linear comparison beside it;
//   3. Integrate: each corner's heat and wear over the step at the step-start loads, slip
//      angles and forces (element-wise models are evaluated again there, at those values).
// Lateral wear by the whole-patch law (wear/wear_law.h WholePatchWear, the study's eqs.
// 37-43) is tallied for every wheel and both models and reported, scaled to the target
// distance, in RunResult::multi_axle. Needs F_y from the tire model.
//
// The linear comparison (model = "linear", and the compare_linear run beside the nonlinear
// one), as the multi-axle study makes it (section 2.6: the linear model ignores the nonlinear
// terms of eq. 19 and the measured nonlinear characteristics of suspension, tire, steering and
// toe): the linearised vehicle (MultiAxleModel::kLinear: small angles, linear steering ratio,
// slip angles (v + X_i r)/u - psi) on LINEAR tires F_y = -C_i alpha, C_i the cornering
// stiffness K_y of the scenario's [unitire] tire at the wheel's static load F_z0,i/2 (eq. 29;
// constant: no load sensitivity, no saturation), and the sliding speed u alpha of eq. 39's
// small-angle form in the wear power. The toe of table 2 is affine in the force and the load
// transfer linear in the accelerations: both are kept (nothing in them is a nonlinear term to
// drop; the loads set the contact area of eq. 42 in the wear formula only).

#include <vector>

#include "tirewear/sim/rig.h"
#include "tirewear/sim/scenario.h"
#include "tirewear/tire/unitire.h"
#include "tirewear/vehicle/multi_axle.h"
#include "tirewear/wear/wear_law.h"

namespace tirewear::sim {

class VehicleRig final : public Rig {
 public:
  VehicleRig(const MultiAxleConfig& config, const CornerConfig& corner);
  std::string_view type() const override { return "multi_axle"; }
  tire::TireOutputSet required_outputs() const override { return tire::kOutputFy; }
  void SetUp(std::span<WheelCorner> corners) override;
  void Kinematics(const StepContext& c, std::span<WheelCorner> corners) override;
  void TireForces(const StepContext& c, std::span<WheelCorner> corners,
                  StepOutcome* outcome) override;
  void Integrate(const StepContext& c, std::span<WheelCorner> corners,
                 StepOutcome* outcome) override;
  void Record(const StepContext& c, std::span<const WheelCorner> corners,
              std::vector<double>* row) const override;
  void Finish(std::span<const WheelCorner> corners, RunResult* result) const override;

 private:
  void Forces(const vehicle::WheelInputs& in, vehicle::AxleForces* out,
              std::span<WheelCorner> corners);
  void LinearForces(const vehicle::WheelInputs& in, vehicle::AxleForces* out) const;
  bool linear_main() const { return config_.model == vehicle::MultiAxleModel::kLinear; }

  MultiAxleConfig config_;
  CornerConfig corner_;
  vehicle::MultiAxleParams vehicle_;      // the vehicle (both models)
  std::vector<double> linear_stiffness_;  // C_i per axle [N/rad]: K_y at F_z0,i/2
  vehicle::MultiAxleOptions options_, linear_options_;
  vehicle::MultiAxleState state_, linear_state_;
  vehicle::MultiAxleWorkspace workspace_, linear_workspace_;
  vehicle::MultiAxleInputs vin_;
  std::vector<wear::WholePatchTally> linear_;  // per wheel, the linear model's whole-patch wear
};

}  // namespace tirewear::sim
