#pragma once
// Rig: what the simulation loop (sim/runner.h) drives, whatever it is: a drum, a flat track,
// a rear axle on a road, an n-axle vehicle, or a toy rig defined in a test. A rig owns its
// parameters and state, declares its wheels (names, positions) and its output channels up
// front, and advances one step in the same order for every rig:
//   1. Kinematics: loads and kinematics of every wheel at the step (speeds, loads, camber,
//      slip angles, suspension travel, the longitudinal force demand);
//   2. TireForces: tire forces from the wheel corners (Prepare, Evaluate, slip solves); a
//      vehicle whose integrator needs the forces at intermediate states evaluates the corners'
//      tire models there too (the RK4 stages of the n-axle vehicle);
//   3. Integrate: the corners' heat and wear over the step (WheelCorner::Advance or Rest) and
//      the rig's own state.
// The loop owns the phases, rests, the step size, recording, progress, wear steps and the
// projections; it knows no rig type. Each wheel gets one WheelCorner (sim/wheel_corner.h), in
// the order of wheels().

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tirewear/sim/phase_inputs.h"
#include "tirewear/sim/wheel_corner.h"
#include "tirewear/tire/tire_force_model.h"

namespace tirewear::sim {

struct RunResult;

inline constexpr double kMinRollingSpeed = 0.5;  ///< below this a wheel stands [m/s]
inline constexpr double kMinLoad = 1.0;          ///< below this a wheel is airborne [N]

/// One wheel of a rig: its name in results and figures, its position in the rig frame.
struct WheelDecl {
  std::string name;  ///< "tire", "left", "axle1_left", ...
  double x = 0.0;    ///< [m], + forward
  double y = 0.0;    ///< [m], + left
};

/// The step the loop asks for: phase-local times and the measured tread temperature.
struct StepContext {
  const PhaseConfig* phase = nullptr;
  const PhaseInputs* inputs = nullptr;
  std::int64_t index = 0;               ///< step index in the phase
  std::int64_t steps = 1;               ///< steps in the phase (index < steps)
  double t0 = 0.0, t1 = 0.0, dt = 0.0;  ///< [s], phase-local
  double tm = 0.0;                      ///< (t0 + t1)/2 [s]
  double measured_temperature = 0.0;    ///< [K]; NaN without a temperature trace
};

/// What a step did, filled by the rig. The loop clears it before each step and turns the
/// per-wheel flags into the warnings slip_saturated and wheel_lift (docs/warnings.md).
struct StepOutcome {
  double distance = 0.0;          ///< distance the rig or vehicle rolled [m]
  std::vector<char> saturated;    ///< per wheel: the force demand exceeded the grip
  std::vector<double> shortfall;  ///< per wheel, when saturated: |demand - F_x reached| [N]
  std::vector<char> lifted;       ///< per wheel: load at or below kMinLoad (wheel in the air)
};

class Rig {
 public:
  virtual ~Rig() = default;
  virtual std::string_view type() const = 0;  ///< "drum", "flat_track", ...
  /// The tire-model outputs the rig needs (tire::kOutputFx ...).
  virtual tire::TireOutputSet required_outputs() const = 0;
  /// The rig takes the speed from a profile or trace (no constant speed).
  virtual bool needs_speed_input() const { return true; }
  const std::vector<WheelDecl>& wheels() const { return wheels_; }
  /// Time-series columns after time_s, with units in the names.
  const std::vector<std::string>& channels() const { return channels_; }

  /// Once, before the first phase, with one corner per wheel.
  virtual void SetUp(std::span<WheelCorner> corners) { (void)corners; }
  /// A rolling phase begins.
  virtual void BeginPhase(const StepContext& context, std::span<WheelCorner> corners) {
    (void)context;
    (void)corners;
  }
  virtual void Kinematics(const StepContext& context, std::span<WheelCorner> corners) = 0;
  virtual void TireForces(const StepContext& context, std::span<WheelCorner> corners,
                          StepOutcome* outcome) = 0;
  virtual void Integrate(const StepContext& context, std::span<WheelCorner> corners,
                         StepOutcome* outcome) = 0;
  /// The channels' values of the step just done (channels().size() values appended).
  virtual void Record(const StepContext& context, std::span<const WheelCorner> corners,
                      std::vector<double>* row) const = 0;
  /// Adds what only this rig reports, once the run is over.
  virtual void Finish(std::span<const WheelCorner> corners, RunResult* result) const {
    (void)corners;
    (void)result;
  }

 protected:
  std::vector<WheelDecl> wheels_;
  std::vector<std::string> channels_;
};

}  // namespace tirewear::sim
