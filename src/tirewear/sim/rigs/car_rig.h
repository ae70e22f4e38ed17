#pragma once
// The passenger car on its phases' routes (rig.type = "car"; docs/passenger_car.md, issue 12
// items 1-2): the two-axle body (vehicle/passenger_car.h) driven by the driver
// (vehicle/driver.h) along each rolling phase's route (PhaseConfig::route, road/route.h), four
// wheel corners "front_left", "front_right", "rear_left", "rear_right" (that order), each with
// its own tire, thermal model and tread, and each turning under its drive and brake torque by
// sim/wheel_spin.h. Per step, in the rig order:
//   1. Kinematics: the driver's command at the step start (signed wheel torque, steer), split
//      over the wheels (PassengerCar::SplitTorque: layout, torque split, power and torque
//      limits, brake balance); loads, headings, camber and wheel-centre velocities at the
//      step end predicted from the last step's accelerations (PassengerCar::Predict);
//   2. TireForces: each rolling wheel's backward-Euler spin step (WheelSpin::Advance) at its
//      load, camber, speed along its heading and slip angle: F_x and F_y of the tire at
//      combined slip; then the body's step (PassengerCar::Advance: one Newton step of backward
//      Euler from the prediction, with the tires' small-slip stiffnesses, measured once per
//      corner at SetUp and scaled with load, as its Jacobian);
//   3. Integrate: each corner's heat and wear over the step at the step's slip (the spin leaves
//      it evaluated there), the driver's path frame and integrals, the tracking errors.
// Standstill and drive-off: while the car is below sim::kMinRollingSpeed (0.5 m/s, sim/rig.h)
// its wheels stand (WheelCorner::Rest, no patch) and the car creeps kinematically: the wheels
// roll without slip, each passes F_x = (T_drive - T_brake)/R_e,0 - F_rr to the body (the brake
// a friction force: it cannot push the car backwards, PassengerCar::Advance holds u >= 0), no
// tire side force, the yaw rate the kinematic r = u tan(delta)/l and v = b r; the rolling
// wheels take over with Omega = V_x/R_e (free rolling) once the car passes 0.5 m/s, and hand
// back when it falls below it. The driver holds the brake at a stop (vehicle/driver.h).
// Time step: the integration is stable at any step (PassengerCar::Advance, WheelSpin); the car
// scenarios use 0.02 s or less for accuracy (the accuracy bound stated in passenger_car.h).
// Needs F_x and F_y from the tire model.

#include <array>
#include <memory>
#include <vector>

#include "tirewear/sim/rig.h"
#include "tirewear/sim/scenario.h"
#include "tirewear/sim/wheel_spin.h"
#include "tirewear/vehicle/driver.h"
#include "tirewear/vehicle/passenger_car.h"

namespace tirewear::sim {

/// A 205/55 R16 passenger tire as a brush-tire corner (R0 = 0.3159 m from the size: 16 in rim
/// + 2 x 0.55 x 205 mm; tread width about 0.8 of the section; the carcass, thermal and rubber
/// values of the rear-axle scenario's passenger tire, ESTIMATE), for the tests, the benchmark
/// and as a starting point of the car scenarios. Patch grid 8 strips x 12 elements (the car's
/// default: see bench/car_bench.cc), wear law unset (k1 = 0: no wear until calibrated).
CornerConfig PassengerTireEstimate();

class CarRig final : public Rig {
 public:
  /// corner: [tire] (for the wheels' inertia); simulation: the slip force tolerance.
  CarRig(const CarConfig& config, const CornerConfig& corner, const SimulationConfig& simulation);
  std::string_view type() const override { return "car"; }
  tire::TireOutputSet required_outputs() const override {
    return tire::kOutputFx | tire::kOutputFy;
  }
  bool needs_speed_input() const override { return false; }
  void SetUp(std::span<WheelCorner> corners) override;
  void BeginPhase(const StepContext& c, std::span<WheelCorner> corners) override;
  void Kinematics(const StepContext& c, std::span<WheelCorner> corners) override;
  void TireForces(const StepContext& c, std::span<WheelCorner> corners,
                  StepOutcome* outcome) override;
  void Integrate(const StepContext& c, std::span<WheelCorner> corners,
                 StepOutcome* outcome) override;
  void Record(const StepContext& c, std::span<const WheelCorner> corners,
              std::vector<double>* row) const override;
  void Finish(std::span<const WheelCorner> corners, RunResult* result) const override;

  const vehicle::PassengerCar& car() const { return car_; }
  const vehicle::CarState& state() const { return state_; }
  const vehicle::Driver& driver() const { return *driver_; }
  /// Small-slip stiffnesses per newton of load, per wheel (SetUp): C_kappa/F_z [-] and
  /// C_alpha/F_z [1/rad].
  const std::array<double, vehicle::kCarWheels>& slip_stiffness_per_load() const {
    return slip_per_load_;
  }
  const std::array<double, vehicle::kCarWheels>& cornering_stiffness_per_load() const {
    return corner_per_load_;
  }
  /// The car's understeer gradient K_us from its tires at the static loads [rad/(m/s^2)].
  double understeer_gradient() const { return understeer_gradient_; }
  /// Steps whose drive or brake demand a limit cut (power, torque).
  std::int64_t limited_steps() const { return limited_steps_; }

 private:
  CarConfig config_;
  double wheel_inertia_ = 1.0;
  double tolerance_ = 1e-3;
  vehicle::PassengerCar car_;
  std::unique_ptr<vehicle::Driver> driver_;
  std::array<WheelSpin, vehicle::kCarWheels> spin_;
  std::array<double, vehicle::kCarWheels> slip_per_load_{}, corner_per_load_{};
  double understeer_gradient_ = 0.0;
  double radius0_ = 0.3;  // R_e at the static loads (mean of the four) [m]
  const road::Route* route_ = nullptr;

  vehicle::CarState state_, start_, predicted_;
  vehicle::DriverCommand command_;
  vehicle::CarStep body_;
  std::array<vehicle::WheelKinematics, vehicle::kCarWheels> kin_{};
  std::array<vehicle::CarWheelTorque, vehicle::kCarWheels> torque_{};
  std::array<double, vehicle::kCarWheels> fx_{}, fy_{}, kappa_{}, power_{};
  std::array<bool, vehicle::kCarWheels> rolling_{};
  bool car_rolling_ = false;

  // Tracking errors over the rolling steps.
  double speed_sq_ = 0.0, speed_max_ = 0.0, lateral_sq_ = 0.0, lateral_max_ = 0.0;
  std::int64_t samples_ = 0;
  std::int64_t limited_steps_ = 0;
};

}  // namespace tirewear::sim
