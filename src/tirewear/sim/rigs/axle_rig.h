#pragma once
// Rear axle on a road (docs/rear_axle.md; docs/model_reference.md, rear-axle wear study, after
// Schuette and Sextro, Vehicles 2021): two wheels "left" (y > 0) and "right", body heave and
// roll, two unsprung masses, elasto-kinematic toe and camber (vehicle/rear_axle.h) on a flat,
// ISO 8608 or measured road. Per step, in the rig order:
//   1. Kinematics: the axle advances along the road by V dt; footprint-averaged road heights
//      under each wheel -> tire loads from the suspension state -> toe and camber from travel
//      and the last step's forces; the longitudinal demand F_x = (m a + drag + resistance)/2;
//   2. TireForces: each tire's slip solved for its share of the demand (multi-rate: every
//      patch_time_step, the solution held in between);
//   3. Integrate: corners and axle advanced.
// Half-shaft drive (AxleDrive::kHalfShaft; Schuette and Sextro section 5, figure 14): instead
// of a force demand, the differential side of both half shafts turns at Omega_d(t) =
// V_profile(t) / R_e,0 (R_e,0 the tire's effective radius at the static load); per wheel, over
// the patch interval h (backward Euler, theta the half shaft's twist):
//   T_hs = k_hs theta + c_hs (Omega_d - Omega),   dtheta/dt = Omega_d - Omega,
//   I dOmega/dt = T_hs - M_rr - F_x(kappa) R_e,   kappa = Omega R_e / V_x - 1,
// and the axle's forward speed from m dV/dt = F_x,L + F_x,R - (f0 + rho/2 C_d A V^2),
// linearly implicit in V (the tire's slip stiffness makes it stiff at low speed). A lifted wheel
// spins under T_hs alone. Below kMinRollingSpeed of the profile the axle stands (as before).
// Toe-in turns the left wheel's heading to -y and the right wheel's to +y; camber (top
// outward) tilts the left wheel's top to +y and the right wheel's to -y. Needs F_x and F_y.

#include <array>
#include <cstdint>
#include <optional>

#include "tirewear/road/road_profile.h"
#include "tirewear/sim/rig.h"
#include "tirewear/sim/scenario.h"
#include "tirewear/sim/slip_solver.h"
#include "tirewear/sim/wheel_spin.h"
#include "tirewear/vehicle/drum_rig.h"
#include "tirewear/vehicle/rear_axle.h"

namespace tirewear::sim {

/// The road a scenario describes: flat, ISO 8608 (generated from its seed), or the measured
/// profile loaded with the scenario. Throws common::InputError for a CSV road not loaded.
road::RoadProfile BuildRoad(const RoadConfig& config);

class AxleRig final : public Rig {
 public:
  /// tire_stiffness [N/m]: the tires' vertical stiffness at the inflation pressure.
  /// wheel_inertia: I [kg m^2] of each wheel, for the steps the grip cannot carry.
  AxleRig(const AxleConfig& axle, road::RoadProfile road, double tire_stiffness,
          const SimulationConfig& simulation, double wheel_inertia = 1.0);
  std::string_view type() const override { return "rear_axle"; }
  tire::TireOutputSet required_outputs() const override {
    return tire::kOutputFx | tire::kOutputFy;
  }
  void BeginPhase(const StepContext& c, std::span<WheelCorner> corners) override;
  void Kinematics(const StepContext& c, std::span<WheelCorner> corners) override;
  void TireForces(const StepContext& c, std::span<WheelCorner> corners,
                  StepOutcome* outcome) override;
  void Integrate(const StepContext& c, std::span<WheelCorner> corners,
                 StepOutcome* outcome) override;
  void Record(const StepContext& c, std::span<const WheelCorner> corners,
              std::vector<double>* row) const override;

 private:
  vehicle::RearAxle axle_;
  road::RoadProfile road_;
  vehicle::DrumRigParams longitudinal_;  // F_x demand of the axle's share of the vehicle
  SimulationConfig simulation_;
  std::int64_t patch_every_ = 1;
  // State carried across steps and phases.
  double x_ = 0.0;  // distance along the road [m]
  bool road_started_ = false;
  std::array<double, 2> last_height_{};
  std::array<double, 2> half_length_{0.05, 0.05};  // footprint half-length per wheel [m]
  std::array<double, 2> last_fx_{};
  std::array<double, 2> last_fy_out_{};
  std::array<bool, 2> patch_valid_{false, false};  // a held patch solution exists
  // The held solution's saturation and shortfall [N]: reported on every step it is held, so
  // that slip_saturated counts steps and time at the suspension's rate.
  std::array<bool, 2> held_saturated_{false, false};
  std::array<double, 2> held_shortfall_{0.0, 0.0};
  std::array<SlipState, 2> slip_{};
  std::array<DemandWheel, 2> wheel_;  // quasi-static or dynamic (sim/wheel_spin.h)
  // The step (stages 1-3, and the record).
  double v_ = 0.0, demand_ = 0.0;
  vehicle::RearAxleOutput ax_;
  std::array<double, 2> heights_{}, rates_{};
  std::array<double, 2> fz_{}, fx_{}, fy_{}, alpha_{}, gamma_{}, toe_{}, camber_{}, fric_{};
  std::array<bool, 2> standing_{};
  std::array<bool, 2> lifted_{};  // load at or below kMinLoad
  // Half-shaft drive (see the header comment).
  void HalfShaftStep(const StepContext& c, std::span<WheelCorner> corners);
  AxleDrive drive_ = AxleDrive::kForceDemand;
  double shaft_k_ = 0.0, shaft_c_ = 0.0, wheel_inertia_ = 1.0;
  double mass_ = 0.0;                // m [kg]
  double radius0_ = 0.0;             // R_e,0 [m] (0: not yet known)
  bool rolling_ = false;             // the dynamic state runs (profile speed reached)
  double speed_ = 0.0;               // V [m/s] while rolling_
  double omega_d_ = 0.0;             // Omega_d [rad/s]
  std::array<double, 2> omega_{};    // Omega per wheel [rad/s]
  std::array<double, 2> twist_{};    // theta per wheel [rad]
  std::array<double, 2> slope_{};    // dF_x/dkappa of the last solve (secant) [N]
  std::array<double, 2> held_fx_{};  // F_x of the last patch solve [N]
};

}  // namespace tirewear::sim
