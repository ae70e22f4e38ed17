#pragma once
// Driver of the passenger car (docs/passenger_car.md; issue 12 item 2): follows a route's
// speed target over time with a longitudinal controller and its path (curvature over the
// distance actually travelled) with a steering controller; the car rig (sim/rigs/car_rig.h)
// reports its tracking errors.
//
// Longitudinal (feed-forward plus PI on the speed error e_v = V_target(t) - u):
//   a_cmd = dV_target/dt + k_p e_v + k_i integral(e_v dt)      (|k_i int| <= integral limit)
//   F     = m_eq a_cmd + f_r m g cos(theta_g) + 1/2 rho C_d A u^2 + m g sin(theta_g)
//   T     = F R_e   (signed total wheel torque: > 0 drive, < 0 brake; the rig splits it,
//                    PassengerCar::SplitTorque)
// with m_eq = m + sum I_w/R_e^2 the mass with the wheels' rotational inertia, f_r the rolling
// resistance the driver assumes and theta_g = atan(grade) at the travelled distance. Stop: with
// a target below stop_speed and the car below it too, the driver holds the brake (T =
// -hold_torque) and clears the integral, so that the car stands through a cycle's stops.
//
// Lateral, in the path (Frenet) frame of the route: s the distance travelled along the path,
// e_y the CG's lateral offset from it (> 0 to the left), e_psi the body heading relative to the
// path tangent; with the path curvature kappa(s) (> 0 turns left) and the car's u, v, r:
//   ds/dt    = (u cos(e_psi) - v sin(e_psi)) / (1 - kappa e_y)
//   de_y/dt  = u sin(e_psi) + v cos(e_psi)
//   de_psi/dt = r - kappa ds/dt
// (Rajamani, "Vehicle Dynamics and Control", 2nd ed., section 2.6, path coordinates; integrated
// by the trapezoidal rule over the step's start and end states). The steering law is the
// bicycle-model feed-forward, delta_ff = l kappa + K_us a_y with a_y = u^2 kappa (Gillespie,
// "Fundamentals of Vehicle Dynamics", ch. 6: the steady-state steer angle of a car with
// understeer gradient K_us), applied to a commanded curvature that adds a second-order
// feedback on the offset:
//   kappa_cmd = kappa(s) - (omega^2 e_y + 2 zeta omega de_y/dt + k_iy omega^2 int(e_y dt))
//               / max(u, v_min)^2
//   delta     = (l + K_us u^2) kappa_cmd, limited to +-max_steer
// so that the lateral offset obeys e_y'' + 2 zeta omega e_y' + omega^2 e_y = 0 as far as the car
// turns a commanded curvature into u^2 kappa of lateral acceleration (gain scheduled in u; the
// integral removes the offset that an inexact K_us leaves in a steady turn). K_us comes from
// the car when DriverParams leaves it unset (NaN): W_f/C_f - W_r/C_r over g, the axles'
// static loads and small-slip cornering stiffnesses (the rig computes it from its tires).
// Units: SI (m, kg, N, s, rad).

#include <limits>

#include "tirewear/road/route.h"
#include "tirewear/vehicle/passenger_car.h"

namespace tirewear::vehicle {

/// Driver parameters (Validate() once). Gains are ESTIMATES chosen so that the WLTC and a
/// constant-radius circle are followed well inside the 2 km/h RMS and 0.1 m
/// (vehicle/test/driver_test.cc, sim/test/car_rig_test.cc).
struct DriverParams {
  /// k_p, speed-error gain [1/s] (acceleration per m/s of error), >= 0.
  double speed_gain = 2.0;
  /// k_i, integral gain on the speed error [1/s^2], >= 0.
  double speed_integral_gain = 0.5;
  /// Bound on |k_i integral(e_v)| [m/s^2], >= 0 (anti-windup).
  double speed_integral_limit = 1.0;
  /// f_r, rolling-resistance coefficient the feed-forward assumes [-], >= 0. ESTIMATE (class C
  /// passenger-car tires ~ 0.008-0.012).
  double rolling_resistance = 0.010;
  /// Target and car speed below which the driver holds the car at a stop [m/s], >= 0.
  double stop_speed = 0.1;
  /// Brake torque the driver holds a stopped car with (total over the wheels) [N m], >= 0.
  double hold_torque = 1500.0;
  /// omega, natural frequency of the lateral-offset loop [rad/s], > 0.
  double lateral_frequency = 1.0;
  /// zeta, damping ratio of the lateral-offset loop [-], > 0.
  double lateral_damping = 0.9;
  /// k_iy, integral gain of the offset loop [1/s], >= 0 (0 = no integral).
  double lateral_integral_gain = 0.2;
  /// v_min, speed below which the offset gains are held at their value there [m/s], > 0.
  double lateral_min_speed = 3.0;
  /// K_us, understeer gradient the feed-forward uses [rad/(m/s^2)]; NaN = the car's (see the
  /// header comment).
  double understeer_gradient = std::numeric_limits<double>::quiet_NaN();
  /// false: a coast-down (SAE J2263 style): no drive or brake torque at all, the route's speed
  /// only sets the start speed; the steering works as ever.
  bool speed_control = true;
  /// Largest road-wheel steer angle [rad], > 0. ESTIMATE (C-segment lock ~ 35 deg).
  double max_steer = 35.0 * 3.14159265358979323846 / 180.0;
  /// Throws std::invalid_argument naming the first field out of range.
  void Validate() const;
};

/// What the driver knows of the car it drives (the rig fills it from CarParams and the tires).
struct DriverCarModel {
  double mass = 1500.0;             ///< m [kg], > 0
  double equivalent_mass = 1500.0;  ///< m_eq = m + sum I_w/R_e^2 [kg], >= mass
  double drag_area = 0.65;          ///< C_d A [m^2]
  double air_density = 1.2;         ///< [kg/m^3]
  double wheelbase = 2.637;         ///< l [m], > 0
  double wheel_radius = 0.3;        ///< R_e [m], > 0
  double understeer_gradient =
      0.0;  ///< K_us of the car [rad/(m/s^2)] (used when the params' is NaN)
};

/// The driver's path frame (see the header comment).
struct PathState {
  double s = 0.0;      ///< distance along the path [m]
  double e_y = 0.0;    ///< lateral offset of the CG, > 0 left of the path [m]
  double e_psi = 0.0;  ///< heading error [rad]
};

/// The driver's command for a step, and what it saw.
struct DriverCommand {
  double torque = 0.0;               ///< signed total wheel torque [N m] (> 0 drive, < 0 brake)
  double steer = 0.0;                ///< front road-wheel angle [rad]
  double target_speed = 0.0;         ///< V_target(t) [m/s]
  double target_acceleration = 0.0;  ///< dV_target/dt [m/s^2]
  double curvature = 0.0;            ///< kappa(s) [1/m]
  double grade = 0.0;                ///< grade at s [-]
  bool hold = false;                 ///< holding the car at a stop
};

class Driver {
 public:
  /// Validates the parameters (std::invalid_argument).
  Driver(const DriverParams& params, const DriverCarModel& car);
  const DriverParams& params() const { return params_; }
  /// K_us in use [rad/(m/s^2)].
  double understeer_gradient() const { return understeer_gradient_; }
  /// Back at the start of the path, integrals cleared (a phase begins).
  void Reset();
  /// The command at time t [s] of the route for a step of dt [s] > 0 from the car's state.
  DriverCommand Command(const road::Route& route, double t, double dt, const CarState& car) const;
  /// Integrates the path frame and the integrals over a step of dt [s] from the car's state at
  /// its start to its end (after PassengerCar::Advance), with the command that was applied.
  void Advance(const road::Route& route, double dt, const CarState& start, const CarState& end,
               const DriverCommand& command);
  const PathState& path() const { return path_; }

 private:
  DriverParams params_;
  DriverCarModel car_;
  double understeer_gradient_ = 0.0;
  PathState path_;
  double speed_integral_ = 0.0;   // integral of e_v dt [m]
  double offset_integral_ = 0.0;  // integral of e_y dt [m s]
};

}  // namespace tirewear::vehicle
