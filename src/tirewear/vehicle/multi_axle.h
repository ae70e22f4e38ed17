#pragma once
// n-axle steered vehicle: lateral, yaw and roll dynamics with speed-dependent steering modes,
// dynamic toe and lateral load transfer (docs/model_reference.md, multi-axle steering vehicle;
// the multi-axle steering study, "Tire Wear Estimation Based on Nonlinear Lateral Dynamic of
// Multi-Axle Steering Vehicle", Int. J. Automotive Technology, section 2: eqs. 3-19 vehicle model,
// 17 slip angles, 18 vertical loads, 20-23 hydro-pneumatic spring, 32-36 steering modes, table 2
// dynamic toe). The paper's text lost characters and all its vehicle parameters; the equations
// below are re-derived where the print is damaged and every departure from the print is listed with
// its reason.
//
// States: v lateral velocity of the CG [m/s], r yaw rate [rad/s], phi roll angle of the sprung
// body about the roll axis [rad], phi_dot [rad/s]. Inputs (measured traces in the paper):
// forward speed u [m/s] > 0 and du/dt, axle-1 steer angle delta_1 [rad] and d(delta_1)/dt.
//
// Frames and signs (ISO 8855, docs/notation.md): vehicle axes at the CG, x forward, y left,
// z up; r > 0 turns left. phi > 0 is a right-hand rotation about x: the left side rises and
// the sprung CG moves to -y (the paper's eqs. 2 and 5), so a left turn rolls the body to
// phi > 0. delta > 0 turns a wheel's heading to the left; toe > 0 is toe-in (the left wheel's
// heading turned to the right, the right wheel's to the left). Axle i (i = 1 front .. n rear)
// sits at X_i (+ forward of the CG), its left wheel at y = +B_w,i/2, its right at -B_w,i/2.
//
// Wheel heading and slip angle (eq. 17):
//   psi_iL = delta_i - E_i phi - toe_iL,   psi_iR = delta_i - E_i phi + toe_iR   (heading)
//   nonlinear: alpha_iL = atan((v + X_i r)/(u - B_w,i r/2)) - psi_iL
//              alpha_iR = atan((v + X_i r)/(u + B_w,i r/2)) - psi_iR
//   linear:    alpha_iL,R = (v + X_i r)/u - psi_iL,R      (first order in v, r, phi, delta, toe)
// The printed eq. 17 is the ratio (v + X_i r)/(u -+ B_w r/2) without the atan; the nonlinear
// variant takes the exact angle of the wheel-centre velocity, the linear one its first-order
// term. alpha is the angle of the wheel-centre velocity minus the wheel heading, which is ISO
// 8855's alpha = atan(V_sy/|V_x|) in the wheel frame: alpha > 0 when the wheel slides to its
// left. tirewear's tire models (tire/unitire.h, tire/contact_patch.h) return, in the wheel
// frame, F_y < 0 for alpha > 0 (the force opposes the slip; a linear tire is F_y = -C alpha,
// and the paper's UniTire S_y = -tan(alpha) gives the same sign). The model passes alpha to
// the caller's tire function unchanged and takes its F_y as it comes: no sign flip anywhere.
// E_i > 0 turns axle i's heading by -E_i phi (to the right) as the body rolls to phi > 0.
// Camber is not modelled (the paper has none).
//
// Dynamic toe (table 2): toe = t F + g per wheel. The paper does not say in which axes F is
// read (its Fig. 6 shows axle 1 only), so the reading is a setting (ToeForceConvention):
//   kMirrored (default): F is the wheel's OUTWARD lateral force, F = F_Y,iL on the left and
//     F = -F_Y,iR on the right (F_Y in vehicle axes, y left, the quantity eq. 16 sums): the same
//     outward force gives the same toe-in change on both wheels, so a vehicle whose left and
//     right slopes are equal stays mirror-symmetric;
//   kVehicleAxes: F = F_Y for both wheels (the reading before issue 11). With the same-signed
//     slopes of table 2 it is a negative feedback on one side and a positive one on the other,
//     so a straight road at zero steer wears left and right differently (docs/multi_axle.md).
// The table is printed in degrees per newton and degrees; AxleSpec stores rad/N and rad.
//
// Steering (eqs. 32-36), per axle by its SteerMode, about the steering centre x_s:
//   geometric  delta_i^g = atan((X_i - x_s)/(X_1 - x_s) tan(delta_1))  (linear: the ratio times
//              delta_1);  kFront: delta_1;  kFollow: delta_i^g;  kFixed: 0;
//   kLowSpeed: f(u; u_a, u_b) delta_i^g with u_a, u_b = 10, 30 km/h (axles 3-4 of the crane);
//   kMidSpeed: f(u; u_c, u_d) delta_i^g with u_c, u_d = 40, 60 km/h (axles 5-6);
//   f(u; a, b) = 1 for u <= a, 1 - (u - a)/(b - a) for a < u < b, 0 for u >= b.
// Corrections: (1) eqs. 32-36 print |(X_i + A)/(X_1 + A)| with A the distance from the CG to
// the steering centre (A = -x_s). The absolute value is dropped: to roll about the steering
// centre, an axle behind it must steer against axle 1 (with the absolute value every axle
// would steer in phase). (2) eqs. 35-36 print (1 - (u - 10)/20) between 40 and 60 km/h, which
// jumps from 1 to -0.5 at 40 km/h; the fade is (1 - (u - 40)/20), continuous
// (docs/model_reference.md, multi-axle steering vehicle).
// For n != 6 the modes carry over as they are: one kFront axle, listed first, then any mix;
// the four fade speeds are parameters.
//
// Static loads: F_z0,i per axle (both wheels) is a parameter; for n > 2 the split is
// statically indeterminate. StaticAxleLoads gives the rigid body on springs of equal (or
// given) stiffness k_i: F_z0,i = k_i (a + b X_i) with sum F_z0,i = m g and sum F_z0,i X_i = 0;
// with equal k_i this is also the least-squares split (smallest sum F_z0,i^2), for n = 2 the
// exact one. Validate() requires the given loads to meet both balances.
//
// Vertical loads (eq. 18, reconstructed from the moment balance of axle i about its ground
// line): with a_i = v_dot + X_i r_dot + u r the lateral acceleration of axle i and
// F_b,i = F_Y,i - m_i a_i the lateral force axle i passes to the body at its roll centre,
//   T_i = w_i (K_phi phi + C_phi phi_dot) + h_a,i F_b,i + R_i m_i a_i       [N m]
//   F_z,iL = F_z0,i/2 - T_i/B_w,i,   F_z,iR = F_z0,i/2 + T_i/B_w,i
// (w_i the axle's share of the roll stiffness and damping, R_i the unsprung CG height). This is
// the paper's eq. 18, whose K_iL B_K^2 phi/(2 B_w) is w_i K_phi phi/B_w and whose
// (m_i R + m_b h_a,i/n)(v_dot + u r) splits the body's lateral force equally over the axles;
// the actual F_b,i replaces that equal split (which also carries eq. 18's phi_ddot term), so
// that the per-axle moments add up to the whole vehicle's: in a steady turn of the linear
// model sum_i T_i = m h_cg a_y + m_b g h phi exactly, for any roll-centre heights (CgHeight). The
// wheel pair always carries F_z0,i: a wheel that would go below zero is held at 0 (lift), its
// partner at F_z0,i, so the loads sum to the weight at every step (past lift the axle's moment
// balance is not met).
//
// Equations of motion (eq. 19, re-derived): Lagrange's equations in quasi-coordinates (eq. 3)
//   d/dt dT/dv + r dT/du = F_Y,   d/dt dT/dr + u dT/dv - v dT/du = N,
//   d/dt dT/dphi_dot - dT/dphi + dV/dphi + dD/dphi_dot = Q_phi
// for the energies of eqs. 12-15, the sprung CG at P = x_b a_1 + h b_3 from the roll-axis
// point O (eq. 5 plus the offset x_b, see (f) below), s = sin(phi), c = cos(phi):
//   T = sum [m_i (u^2 + (v + X_i r)^2) + I_zz,i r^2]/2
//       + m_b [(u + h r s)^2 + (v + x_b r - h phi_dot c)^2 + (h phi_dot s)^2]/2
//       + [I_11 phi_dot^2 + I_22 r^2 s^2 + I_33 r^2 c^2 - 2 I_13 phi_dot r c]/2,
//   V = K_phi phi^2/2 - m_b g h (1 - c),   D = C_phi phi_dot^2/2.
// With m = m_b + sum m_i, x_b = -sum m_i X_i / m_b (the vehicle CG at x = 0),
// J_u = sum (m_i X_i^2 + I_zz,i), the body's own yaw inertia I_33 = I_z - J_u - m_b x_b^2 and
// its product of inertia about O, I'_13 = I_13 + m_b x_b h, they give (nonlinear variant):
//   m v_dot - m_b h c phi_ddot + m u r + m_b h s (phi_dot^2 + r^2) = F_Y
//   [I_z + (I_22 + m_b h^2 - I_33) s^2] r_dot - I'_13 c phi_ddot + I'_13 s phi_dot^2
//     + 2 (m_b h^2 + I_22 - I_33) s c r phi_dot + m_b h s (du/dt - v r) = N
//   (I_11 + m_b h^2) phi_ddot - m_b h c (v_dot + u r) - I'_13 c r_dot
//     - (m_b h^2 + I_22 - I_33) s c r^2 + C_phi phi_dot + K_phi phi - m_b g h s = Q_phi
// Linear variant (c = 1, s = phi, products of small quantities dropped; the textbook
// roll-yaw model with I_x = I_11 + m_b h^2 the roll inertia about the roll axis):
//   m (v_dot + u r) - m_b h phi_ddot = F_Y
//   I_z r_dot - I'_13 phi_ddot = N
//   I_x phi_ddot - I'_13 r_dot = m_b h (v_dot + u r) + m_b g h phi - K_phi phi - C_phi phi_dot
//     + Q_phi
// Generalized forces (eq. 16, corrected): F_Y = sum (F_Y,iL + F_Y,iR) and
//   N = sum X_i (F_Y,iL + F_Y,iR) + sum (B_w,i/2)(F_iL sin(psi_iL) - F_iR sin(psi_iR)),
//   Q_phi = sum (h_a0 - h_a,i) F_b,i,
// where F is the tire function's wheel-frame force and F_Y = F cos(psi) its vehicle-y part
// (linear variant: F_Y = F and no sin(psi) moment). Q_phi: the force F_b,i acting on the body at
// the roll centre height h_a,i has the lever (h_a0 - h_a,i) about the roll axis at O (height
// h_a0); its unsprung-inertia part -m_i a_i moves to the left-hand side (the mass matrix is
// then not symmetric). Q_phi = 0 when every roll centre is at h_a0.
// Departures from the printed eq. 19, each checked against the derivation above:
//   (a) v_dot where the print has u beta_dot (beta = v/u; equal only at constant u);
//   (b) yaw: 2 (m_b h^2 + I_22 - I_33) s c r phi_dot; the print has I_33 - I_22, but
//       d/dt (I_22 r s^2 + I_33 r c^2) gives 2 (I_22 - I_33) s c r phi_dot;
//   (c) yaw: the m_b h s du/dt term (zero at the paper's constant u);
//   (d) roll: no m_b h^2 phi_dot^2 s c term: in m_b's translational energy
//       (v + x_b r - h phi_dot c)^2 + (h phi_dot s)^2 has no phi-dependent phi_dot^2 part
//       (the print's eq. 9 also has sin where eq. 8 has cos);
//   (e) Q_phi: eq. 16 prints sum F_Y,i (h_a,i - h_a0), the tire force (not the force on the
//       body) with the opposite sign: with phi > 0 rolling the CG to -y, a force to the left
//       applied above O gives a negative roll moment;
//   (f) no sum m_i X_i terms: the print keeps them while placing the sprung CG on the vertical
//       through the vehicle CG, which contradicts a CG at x = 0 unless sum m_i X_i = 0. Here
//       the X_i are measured from the vehicle CG (the static loads must balance about it) and
//       the sprung CG sits at x_b; its offset appears only through I_33 and I'_13. With
//       sum m_i X_i = 0 (the crane) this is the print's model exactly.
// The longitudinal equation is not solved: u is imposed.
//
// Algebraic loop: the toe and the loads depend on the tire forces, which depend on them; the
// accelerations in a_i depend on the forces too. Each evaluation solves this by fixed-point
// iteration on the wheel-frame forces with a per-wheel Aitken (secant) acceleration, from the
// previous evaluation's forces, to MultiAxleOptions::force_tolerance; it throws if it does not
// converge. Per wheel the toe loop gain is -C t_L (left) and -C t_R (right, kMirrored; +C t_R
// with kVehicleAxes) for a cornering stiffness C: any negative gain converges, a positive gain
// >= 1 is a static divergence. Table 2 with C ~ 400 kN/rad gives |gains| up to 0.17 (2-6 tire
// evaluations per evaluation).
//
// Hydro-pneumatic spring (eqs. 20-23): F_s(x) = -50.1307 + 0.4912 x - 4.3e-3 x^2
// + 3.2484e-5 x^3 [kN, x in mm], k_s = dF_s/dx (eq. 21 is its exact derivative), C_eq =
// 2.9876e5 N s/m; K_iL = K_iR = k_s, C_iL = C_iR = C_eq (eq. 23); roll stiffness and damping
// eq. 13: K_phi = B_K^2/4 sum (K_iL + K_iR), C_phi = B_C^2/4 sum (C_iL + C_iR). The fit's
// displacement range is not printed (the low-frequency test has 50 mm amplitude); F_s is
// monotonic (k_s >= 0.3015 kN/mm). The printed eq. 22, Delta E = 2 f (2 pi A)^2 C_eq, does not
// give the printed C_eq from Delta E = 1.364e4 J, f = 0.54 Hz, A = 50 mm (it gives 1.28e5;
// the usual pi C omega A^2 gives 5.12e5); the printed C_eq is used.
//
// Integration: classic RK4 on (v, r, phi, phi_dot); u and delta_1 move linearly inside the
// step with their rates. RK4 is stable for |lambda| dt < 2.7; the lateral modes have
// |lambda| ~ sum C_alpha/(m u), so dt must shrink at low speed (crane with ~800 kN/rad
// tires: dt < ~0.03 s at 5 km/h).
// Units: SI (m, kg, N, s, rad) everywhere.
//
// Validated against (vehicle/test/multi_axle_test.cc): the two-axle bicycle model's steady
// yaw-rate gain and understeer gradient (Gillespie, "Fundamentals of Vehicle Dynamics", 1992,
// ch. 6; Wong, "Theory of Ground Vehicles", ch. 5); nonlinear vs linear at small angles; the
// steering modes' values and continuity (eqs. 32-36); table 2 values; k_s against finite
// differences of F_s; eq. 13 by hand; the toe loop against its closed form; loads summing to
// the weight and the whole-vehicle overturning moment in a steady turn. Not validated against the
// paper's measured traces (Figs. 7-8 are not reproducible without its parameters).

#include <array>
#include <functional>
#include <span>
#include <vector>

namespace tirewear::vehicle {

/// How an axle steers (eqs. 32-36), see the header comment.
enum class SteerMode {
  kFront,     ///< delta_1, the steering input (exactly one axle, listed first)
  kFollow,    ///< Ackermann about the steering centre at every speed (crane axle 2)
  kLowSpeed,  ///< geometric, faded from low_speed_fade_start to _end (crane axles 3-4)
  kMidSpeed,  ///< geometric, faded from mid_speed_fade_start to _end (crane axles 5-6)
  kFixed,     ///< never steers
};

/// Which equations of motion and kinematics to use (see the header comment).
enum class MultiAxleModel { kNonlinear, kLinear };

/// In which axes the table-2 toe slopes read the lateral force (see the header comment).
enum class ToeForceConvention {
  kMirrored,     ///< the wheel's outward force: F_Y on the left, -F_Y on the right (default)
  kVehicleAxes,  ///< F_Y (vehicle y, left) on both wheels
};

/// One axle. Wheels: index L at y = +half_track, R at y = -half_track.
struct AxleSpec {
  double x = 0.0;                     ///< X_i, signed distance from the CG, + forward [m]
  double half_track = 1.0;            ///< B_w,i/2 [m], > 0
  double roll_steer = 0.0;            ///< E_i [rad/rad], finite
  double toe_slope_left = 0.0;        ///< t_iL, toe per lateral force F_Y,iL [rad/N]
  double toe_offset_left = 0.0;       ///< g_iL, toe at F_Y = 0 [rad] (> 0 toe-in)
  double toe_slope_right = 0.0;       ///< t_iR [rad/N]
  double toe_offset_right = 0.0;      ///< g_iR [rad]
  double unsprung_mass = 0.0;         ///< m_i, axle with its wheels [kg], >= 0
  double unsprung_yaw_inertia = 0.0;  ///< I_zz,i about the axle's own vertical axis [kg m^2]
  double unsprung_cg_height = 0.0;    ///< R_i, unsprung CG height (~ loaded radius) [m], >= 0
  double roll_center_height = 0.0;    ///< h_a,i [m], >= 0
  double roll_share = 0.0;            ///< w_i, share of K_phi and C_phi at this axle [-], sum = 1
  double static_load = 0.0;           ///< F_z0,i, static load of the axle (both wheels) [N], > 0
  SteerMode steer_mode = SteerMode::kFixed;
};

/// Vehicle parameters (immutable; Validate() once, the stage functions check it again cheaply).
struct MultiAxleParams {
  std::vector<AxleSpec> axles;    ///< (n), front to rear (x strictly decreasing), n >= 2
  double mass = 0.0;              ///< m, total [kg]; must equal sprung_mass + sum m_i (1e-6)
  double sprung_mass = 0.0;       ///< m_b [kg], > 0
  double yaw_inertia = 0.0;       ///< I_z, whole vehicle about the CG's z axis at phi = 0 [kg m^2]
  double roll_inertia = 0.0;      ///< I_11, sprung body about its own CG's x axis [kg m^2], > 0
  double pitch_inertia = 0.0;     ///< I_22, sprung body about its CG's y axis [kg m^2], >= 0
  double inertia_xz = 0.0;        ///< I_13, integral of x z dm, body about its CG [kg m^2]
  double sprung_cg_height = 0.0;  ///< h, sprung CG over the roll axis [m], >= 0
  double roll_axis_height = 0.0;  ///< h_a0, roll axis height under the sprung CG [m], >= 0
  double roll_stiffness = 0.0;    ///< K_phi [N m/rad], >= 0 (see RollStiffnessFromSprings)
  double roll_damping = 0.0;      ///< C_phi [N m s/rad], >= 0
  double steering_centre = 0.0;   ///< x_s [m], behind axles[0].x
  double low_speed_fade_start = 10.0 / 3.6;  ///< u_a [m/s] (eqs. 33-34: 10 km/h)
  double low_speed_fade_end = 30.0 / 3.6;    ///< u_b [m/s] (30 km/h), > u_a
  double mid_speed_fade_start = 40.0 / 3.6;  ///< u_c [m/s] (eqs. 35-36: 40 km/h)
  double mid_speed_fade_end = 60.0 / 3.6;    ///< u_d [m/s] (60 km/h), > u_c
  /// How the toe slopes read F (table 2 does not say; mirrored keeps a symmetric vehicle
  /// symmetric, see the header comment).
  ToeForceConvention toe_convention = ToeForceConvention::kMirrored;
  /// Throws std::invalid_argument "multi_axle.<field> must be <expectation>, got <value>",
  /// axle fields as "multi_axle.axles[i].<field>". Also checks: I_33 = I_z - J_u - m_b x_b^2 > 0,
  /// I_11 + m_b h^2 > 0, sum w_i = 1, sum F_z0,i = m g and sum F_z0,i X_i = 0 (relative 1e-6),
  /// axles[0] is the only kFront axle.
  void Validate() const;
};

/// Static axle loads [N] (n) for axles at x (n) carrying weight [N]: a rigid body on springs,
/// F_i = k_i (a + b x_i) with sum F_i = weight and sum F_i x_i = 0 (moments about x = 0, the
/// CG). stiffness (n) weights the axles; empty means equal springs (then also the
/// least-squares split). Throws std::invalid_argument on a size mismatch, n < 2, coincident
/// axles or a non-positive stiffness. Loads can come out negative for a CG outside the axles.
std::vector<double> StaticAxleLoads(std::span<const double> x, double weight,
                                    std::span<const double> stiffness = {});

/// h_cg = (m_b (h_a0 + h) + sum m_i R_i)/m, the whole vehicle's CG height at phi = 0 [m]
/// (derived, so that it cannot contradict h, h_a0 and R_i).
double CgHeight(const MultiAxleParams& params);

/// Table 2 of the multi-axle study, as printed: toe [deg] = slope [deg/N] * F_Y [N] + offset [deg].
struct PaperToeRow {
  double slope_left;    ///< [deg/N]
  double offset_left;   ///< [deg]
  double slope_right;   ///< [deg/N]
  double offset_right;  ///< [deg]
};
inline constexpr std::array<PaperToeRow, 6> kPaperToeTable = {{
    {1.458e-5, 0.208, 1.933e-5, 0.208},      // axle 1
    {-1.541e-5, -0.259, -1.041e-5, -0.259},  // axle 2
    {-1.129e-5, -0.126, -0.963e-5, -0.126},  // axle 3
    {1.652e-5, -0.226, 2.443e-5, -0.226},    // axle 4
    {0.871e-5, 0.209, 1.382e-5, 0.209},      // axle 5
    {-1.045e-5, 0.302, 0.687e-5, 0.302},     // axle 6
}};

/// Writes kPaperToeTable into the axles' toe fields, converted to rad/N and rad. Throws
/// std::invalid_argument "ApplyPaperToeTable: axle count must be 6 (...), got <n>".
void ApplyPaperToeTable(MultiAxleParams* params);

/// Dynamic toe of the left / right wheel [rad] (> 0 toe-in) at its vehicle-y lateral force
/// F_Y [N]. The left wheel's outward force is F_Y in either convention; the right wheel's is
/// -F_Y, which kMirrored reads and kVehicleAxes does not.
inline double ToeLeft(const AxleSpec& axle, double fy_left) {
  return axle.toe_slope_left * fy_left + axle.toe_offset_left;
}
inline double ToeRight(const AxleSpec& axle, double fy_right, ToeForceConvention convention) {
  const double f = convention == ToeForceConvention::kMirrored ? -fy_right : fy_right;
  return axle.toe_slope_right * f + axle.toe_offset_right;
}

/// Hydro-pneumatic spring force F_s [N] at displacement x [m] (eq. 20, x in mm, F in kN).
double HydroPneumaticForce(double displacement);
/// k_s = dF_s/dx [N/m] at x [m] (eq. 21).
double HydroPneumaticStiffness(double displacement);
/// The displacement x [m] at which F_s(x) = load [N] (unique: F_s is monotonic).
double HydroPneumaticDisplacement(double load);
/// C_eq, equivalent damping of one hydro-pneumatic spring [N s/m] (eq. 22).
inline constexpr double kHydroPneumaticDamping = 2.9876e5;

struct RollStiffnessDamping {
  double stiffness = 0.0;  ///< K_phi [N m/rad]
  double damping = 0.0;    ///< C_phi [N m s/rad]
};

/// eq. 13: K_phi = B_K^2/4 sum (K_iL + K_iR), C_phi = B_C^2/4 sum (C_iL + C_iR). Spring rates
/// [N/m] and damping [N s/m] per wheel (n each), spring and damper spacings B_K, B_C [m] > 0.
/// Throws std::invalid_argument on unequal sizes or negative values.
RollStiffnessDamping RollStiffnessFromSprings(std::span<const double> k_left,
                                              std::span<const double> k_right,
                                              std::span<const double> c_left,
                                              std::span<const double> c_right,
                                              double spring_spacing, double damper_spacing);

/// Steer angle delta_i of every axle [rad] (n) for axle-1 angle delta_1 [rad], |delta_1| < pi/2,
/// at speed u [m/s] >= 0 (eqs. 32-36, corrected as in the header comment). The linear model
/// uses the geometric ratio times delta_1 in place of the atan/tan form.
std::vector<double> SteeringAngles(const MultiAxleParams& params, double delta_1, double speed_u,
                                   MultiAxleModel model = MultiAxleModel::kNonlinear);

/// Representative six-axle crane, about 72 t (58.9 kN per tire static), with the paper's
/// table 2 toe and hydro-pneumatic springs. Every other value is an ESTIMATE (the multi-axle
/// study prints none); the reasoning is in multi_axle.cc.
MultiAxleParams CraneSixAxleEstimate();

struct MultiAxleState {
  double v = 0.0;        ///< lateral velocity of the CG [m/s]
  double r = 0.0;        ///< yaw rate [rad/s]
  double phi = 0.0;      ///< roll angle [rad]
  double phi_dot = 0.0;  ///< roll rate [rad/s]
};

/// Time derivative of MultiAxleState.
struct MultiAxleRates {
  double v_dot = 0.0;     ///< [m/s^2]
  double r_dot = 0.0;     ///< [rad/s^2]
  double phi_dot = 0.0;   ///< [rad/s]
  double phi_ddot = 0.0;  ///< [rad/s^2]
};

/// Inputs at the start of a step.
struct MultiAxleInputs {
  double speed = 0.0;       ///< u [m/s], > 0
  double speed_rate = 0.0;  ///< du/dt [m/s^2]
  double steer = 0.0;       ///< delta_1 [rad], |delta_1| < pi/2
  double steer_rate = 0.0;  ///< d(delta_1)/dt [rad/s]
};

/// What the tire function sees, per wheel (each vector n, index = axle).
struct WheelInputs {
  std::vector<double> alpha_left, alpha_right;  ///< slip angle alpha [rad] (ISO 8855)
  std::vector<double> fz_left, fz_right;        ///< vertical load F_z [N], >= 0
  std::vector<double> speed_left, speed_right;  ///< wheel-centre V_x in the wheel frame [m/s]
};

/// Lateral tire forces per wheel (each vector n, index = axle) [N].
struct AxleForces {
  std::vector<double> fy_left, fy_right;
};

/// Fills the lateral force of every wheel, in that wheel's own frame (ISO 8855 W-axis: y to
/// the left of the wheel heading; F_y < 0 for alpha > 0), resizing the vectors to n. UniTire,
/// the brush patch or a linear tire (F_y = -C alpha) all fit.
using TireForceFn = std::function<void(const WheelInputs&, AxleForces*)>;

struct MultiAxleOptions {
  MultiAxleModel model = MultiAxleModel::kNonlinear;
  double force_tolerance = 1e-3;  ///< convergence of the toe / load loop [N], > 0
  int max_iterations = 50;        ///< tire evaluations per derivative evaluation, >= 1
};

/// Everything one evaluation computes, per axle / wheel (vectors n, index = axle).
struct MultiAxleOutput {
  std::vector<double> delta;                        ///< delta_i [rad]
  std::vector<double> toe_left, toe_right;          ///< toe [rad] (> 0 toe-in)
  std::vector<double> heading_left, heading_right;  ///< psi, wheel heading vs vehicle x [rad]
  WheelInputs wheels;                               ///< alpha, F_z, V_x given to the tire function
  AxleForces tire;     ///< the tire function's forces (wheel frame) [N]
  AxleForces vehicle;  ///< their vehicle-y components F_Y [N]
  MultiAxleRates rates;
  double lateral_accel = 0.0;  ///< a_y = v_dot + u r at the CG [m/s^2]
  int iterations = 0;          ///< tire evaluations used
  // Scratch of the fixed-point iteration (kept here so that no step allocates).
  AxleForces next, previous, previous_next;
};

/// State derivative at (state, inputs), filling out (which also warm-starts the loop when it
/// holds forces of n axles). Validates params, options and inputs; throws
/// std::invalid_argument "MultiAxleDerivatives: speed u must be > 0 m/s ..., got <u>" and for
/// a wheel whose forward speed u -+ B_w r/2 is not positive (the slip angles divide by it),
/// for a tire function that returns the wrong number of forces or a non-finite one, and
/// std::runtime_error when the toe / load loop does not converge.
MultiAxleRates MultiAxleDerivatives(const MultiAxleParams& params, const MultiAxleState& state,
                                    const MultiAxleInputs& inputs, const TireForceFn& tire,
                                    const MultiAxleOptions& options, MultiAxleOutput* out);

/// Per-step scratch and output of Advance.
struct MultiAxleWorkspace {
  MultiAxleOutput start;  ///< the evaluation at the start of the last step (t_n, state_n)
  MultiAxleOutput stage;  ///< scratch for RK4 stages 2-4
};

/// Advances the state by dt [s] > 0 with RK4; inputs are those at the start of the step.
/// workspace->start holds the wheel quantities (slip angles, loads, forces) at the step start.
/// Throws as MultiAxleDerivatives and "Advance: dt must be > 0 s, got <dt>".
void Advance(const MultiAxleParams& params, const MultiAxleInputs& inputs, const TireForceFn& tire,
             double dt, const MultiAxleOptions& options, MultiAxleState* state,
             MultiAxleWorkspace* workspace);

}  // namespace tirewear::vehicle
