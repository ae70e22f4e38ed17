#pragma once
// Two-wheel independent rear axle with vertical dynamics and elasto-kinematics
// (docs/model_reference.md, rear-axle wear study; Schuette and Sextro, Vehicles 2021, 3(2),
// 233-256, sections 2-3).
//
// Degrees of freedom (all measured from the static equilibrium on a flat road, z up) [m, rad]:
//   z_b    body heave at the axle,  phi  body roll (positive: left side, y > 0, up),
//   z_u,i  unsprung-mass heave of wheel i (i = L at y = +t, R at y = -t, t = half track).
// Suspension travel (bump positive): s_i = s0_i + z_u,i - (z_b +- t phi), s0 the static
// travel where the spring carries the static share of the body weight. Travel is measured from
// the kinematic design position (s = 0, where the kinematic tables are zero).
// Ride height (issue 11 item 1; Schuette and Sextro section 5: "the changes in suspension
// kinematics result in a different displacement of the wheel center relative to the vehicle
// body. This is compensated by adjusting the preload of the spring, so that the relative
// position of wheel center and body is equal for all simulations"): with static_travel s_st
// given, the spring table's preload is shifted by dF = m_b g / 2 - F_elastic(s_st) (a constant
// added to the table), so that the static body weight sits at s_st for any body mass, spring
// or kinematics; toe0 and camber0 are then the alignment at the static position (the
// production car's initial toe and camber, kept for every setup, paper section 5) and the
// kinematic change is counted from there. Without it (NaN) the table is taken as given, s0
// solved from it, and toe0/camber0 are added to the tables' values at s0 (as before).
// Suspension force (on the body, up; on the wheel, down) [N]:
//   F_s,i = F_spring(s_i) + F_damper(ds_i/dt) + F_bump(s_i) + F_rebound(s_i) + F_arb,i
//   F_bump = k_bump (s - s_bump) for s > s_bump; F_rebound = -k_reb (-s_reb - s) for s < -s_reb
//   F_arb,L = k_arb (s_L - s_R) = -F_arb,R (anti-roll bar, as a coupling spring)
// Tire vertical force from the footprint-averaged road height r_i [N], never negative:
//   F_z,i = max(0, F_z0,i + k_t (r_i - z_u,i) + c_t (dr_i/dt - dz_u,i/dt))
// Equations of motion (deviations from static equilibrium):
//   m_u z_u,i'' = (F_z,i - F_z0,i) - (F_s,i - F_s0,i)
//   m_b z_b''   = sum_i (F_s,i - F_s0,i),   I_x phi'' = t (F_s,L - F_s,R) - t (F_s0,L - F_s0,R)
// Integration: semi-implicit (symplectic) Euler, which keeps the energy of the undamped linear
// system bounded (no drift) at any stable step.
// Elasto-kinematics (K&C), per wheel, in the wheel's own toe/camber convention:
//   toe_i    = toe0 + toe_table(s_i) + g_t s_i + c_tx F_x,i + c_ty F_y,i      (positive = toe-in)
//   camber_i = camber0 + camber_table(s_i) + g_c s_i + c_gx F_x,i + c_gy F_y,i (+ = top outward)
//   (with static_travel given: toe_table(s_i) - toe_table(s_st) + g_t (s_i - s_st), and the
//   same for camber)
// (g_t, g_c: extra linear toe and camber gradients, a design knob for sweeps)
// with F_y,i the lateral force on wheel i taken positive outward (away from the vehicle
// centre), so that left and right behave as mirror images.
// Units: SI (m, kg, N, s, rad).
//
// Validated against: quarter-car natural frequencies sqrt(k/m), energy conservation without
// damping and decay with it, static sag, exact kinematic tables (vehicle/test/rear_axle_test.cc).

#include <array>
#include <limits>
#include <vector>

#include "tirewear/common/table.h"

namespace tirewear::vehicle {

struct RearAxleParams {
  double body_mass = 600.0;             ///< m_b, sprung mass carried by this axle [kg], > 0
  double roll_inertia = 250.0;          ///< I_x of that body share [kg m^2], > 0
  double unsprung_mass = 45.0;          ///< m_u per wheel [kg], > 0
  double half_track = 0.78;             ///< t [m], > 0
  std::vector<double> spring_travel;    ///< spring table abscissa s [m], strictly increasing
  std::vector<double> spring_force;     ///< F_spring(s) [N] (preload included), increasing
  std::vector<double> damper_velocity;  ///< damper table abscissa ds/dt [m/s]
  std::vector<double> damper_force;     ///< F_damper [N] (positive in compression)
  bool damping = true;                  ///< false: damper and tire damping off (energy tests)
  double bump_stop_travel = 0.06;       ///< s_bump [m]
  double bump_stop_stiffness = 2e5;     ///< k_bump [N/m], >= 0
  double rebound_stop_travel = 0.08;    ///< s_reb [m]
  double rebound_stop_stiffness = 2e5;  ///< k_reb [N/m], >= 0
  /// s_st, travel from the design position at which the static load sits [m] (bump +), in
  /// (-s_reb, s_bump); NaN: the spring table's own preload decides (see the header comment).
  double static_travel = std::numeric_limits<double>::quiet_NaN();
  double anti_roll_stiffness = 0.0;  ///< k_arb [N/m], >= 0
  double tire_stiffness = 2.5e5;     ///< k_t [N/m], > 0
  double tire_damping = 100.0;       ///< c_t [N s/m], >= 0
  // Elasto-kinematics
  double toe0 = 0.0;                      ///< static toe [rad]
  double camber0 = 0.0;                   ///< static camber [rad]
  std::vector<double> kinematics_travel;  ///< abscissa s [m] of the toe and camber tables
  std::vector<double> toe_change;         ///< toe_table(s) [rad]
  std::vector<double> camber_change;      ///< camber_table(s) [rad]
  double toe_gradient = 0.0;              ///< g_t, added toe per travel [rad/m]
  double camber_gradient = 0.0;           ///< g_c, added camber per travel [rad/m]
  double toe_per_fx = 0.0;                ///< c_tx [rad/N]
  double toe_per_fy = 0.0;                ///< c_ty [rad/N]
  double camber_per_fx = 0.0;             ///< c_gx [rad/N]
  double camber_per_fy = 0.0;             ///< c_gy [rad/N]
  void Validate() const;                  ///< throws std::invalid_argument naming the field
};

/// State of the axle (deviations from static equilibrium) [m, m/s, rad, rad/s].
struct RearAxleState {
  double body_heave = 0.0, body_heave_rate = 0.0;
  double roll = 0.0, roll_rate = 0.0;
  std::array<double, 2> wheel_heave{0.0, 0.0};       ///< z_u (L, R)
  std::array<double, 2> wheel_heave_rate{0.0, 0.0};  ///< dz_u/dt (L, R)
};

/// Per-step outputs, index 0 = left, 1 = right.
struct RearAxleOutput {
  std::array<double, 2> vertical_load{};     ///< F_z [N]
  std::array<double, 2> travel{};            ///< s [m]
  std::array<double, 2> suspension_force{};  ///< F_s [N]
};

class RearAxle {
 public:
  explicit RearAxle(const RearAxleParams& params);  ///< validates, solves the static state

  /// Advances by dt [s] with road heights r (L, R) [m] and their rates [m/s].
  void Advance(double dt, const std::array<double, 2>& road,
               const std::array<double, 2>& road_rate);
  /// Forces and travels of the current state for the given road input.
  RearAxleOutput Evaluate(const std::array<double, 2>& road,
                          const std::array<double, 2>& road_rate) const;
  /// Toe and camber of wheel i [rad] at travel s with the wheel's forces: F_x [N] and the
  /// lateral force taken positive outward [N].
  double Toe(double travel, double fx, double fy_outward) const;
  double Camber(double travel, double fx, double fy_outward) const;

  double static_travel() const { return static_travel_; }  ///< s0 [m]
  /// dF added to the spring table so that the body weight sits at static_travel [N] (0 unset).
  double preload_shift() const { return preload_shift_; }
  double static_wheel_load() const { return static_load_; }  ///< F_z0 per wheel [N]
  /// Total mechanical energy (kinetic + elastic, springs from static) [J]; used by tests.
  double Energy(const std::array<double, 2>& road) const;
  const RearAxleState& state() const { return state_; }
  RearAxleState& mutable_state() { return state_; }
  const RearAxleParams& params() const { return params_; }

 private:
  double ElasticForce(double travel) const;  // spring (end slopes held) and stops [N]
  double SuspensionForce(double travel, double travel_rate) const;  // without the anti-roll bar
  double SpringEnergy(double travel) const;  // integral of spring + stops from s0 [J]

  RearAxleParams params_;
  common::Table1D spring_;
  common::Table1D damper_;
  common::Table1D toe_;
  common::Table1D camber_;
  double static_travel_ = 0.0;
  double preload_shift_ = 0.0;
  double alignment_travel_ = 0.0;  // where toe0/camber0 hold: s_st, or 0 (design) if unset
  double static_spring_force_ = 0.0;
  double static_load_ = 0.0;
  RearAxleState state_;
};

}  // namespace tirewear::vehicle
