#pragma once
// Two-axle passenger car (docs/passenger_car.md; issue 12 item 1): longitudinal, lateral, yaw,
// roll and pitch motion of the body with the load transfer they give on four wheels. The tire
// forces come from the caller (the car rig, sim/rigs/car_rig.h, gives each wheel its own
// WheelCorner and WheelSpin; the tests here use linear tires), so this file knows no tire model.
//
// Wheels, in this order everywhere: 0 front_left, 1 front_right, 2 rear_left, 3 rear_right.
// Frames and signs (ISO 8855, as vehicle/multi_axle.h): body axes at the CG, x forward, y left,
// z up; yaw rate r > 0 turns left; roll phi > 0 a right-hand rotation about x (the left side
// rises, the sprung CG moves to -y: a left turn rolls the body to phi > 0); pitch theta > 0 a
// right-hand rotation about y (nose down). The front axle is at x = a = cg_to_front, the rear at
// x = -b = -(wheelbase - a); left wheels at y = +track/2. Steer delta > 0 turns the front wheels'
// heading to the left; toe > 0 is toe-in (the left wheel's heading turned right, the right
// wheel's left); camber > 0 is top outward (ISO camber +c on the left wheel, -c on the right).
//
// States: u, v [m/s] velocity of the CG in body axes (u forward, u >= 0), r [rad/s]; the
// roll angle phi and rate of the sprung body about the roll axis, the pitch angle theta and
// rate about the pitch centre (at the ground below the CG); the pose X, Y, psi on the road
// plane (for figures; the driver keeps its own path frame, vehicle/driver.h).
//
// Equations of motion (rigid car, the body's roll and pitch small; Gillespie, "Fundamentals of
// Vehicle Dynamics", 1992, ch. 6-7; Wong, "Theory of Ground Vehicles", ch. 5), with the body
// forces F_X, F_Y and yaw moment N of the four wheels (wheel-frame forces rotated by each
// wheel's heading delta_i), aerodynamic drag D = 1/2 rho C_d A u^2 and the grade angle
// theta_g = atan(grade) (> 0 uphill):
//   m (du/dt - v r) = F_X - D - m g sin(theta_g)
//   m (dv/dt + u r) = F_Y
//   I_z dr/dt       = N
// a_x = du/dt - v r and a_y = dv/dt + u r are the accelerations of the CG in body axes (what an
// accelerometer at the CG reads with gravity removed; the channels ax_ms2, ay_ms2).
// Roll: the sprung mass m_s = m - m_uf - m_ur, CG height h_s = (m h - m_u h_u)/m_s, rolls
// about the roll axis, whose height at the CG h_ra is interpolated between the axles' roll
// centres h_r,f, h_r,r; h' = h_s - h_ra (the roll arm). With K_phi = K_phi,f + K_phi,r and
// C_phi likewise (the coupling of roll acceleration into a_y neglected):
//   (I_x + m_s h'^2) phi'' = m_s a_y h' + m_s g h' phi - K_phi phi - C_phi phi'
// steady: phi_ss = m_s a_y h' / (K_phi - m_s g h'). Lateral load transfer of axle i (f, r) to
// its right wheel (F_z,iR = F_z,i/2 + Delta_i, F_z,iL = F_z,i/2 - Delta_i; a left turn loads
// the right side):
//   Delta_i t_i = K_phi,i phi + C_phi,i phi' + m_s,i a_y h_r,i + m_u,i a_y h_u
// with m_s,i = m_s b/l (front), m_s a/l (rear) the sprung mass the axle carries. In a steady
// turn the two axles' moments add up to sum Delta_i t_i = m a_y h + m_s g h' phi_ss (the
// overturning moment of the whole car plus the weight of the rolled body at its displaced
// CG); with roll centres at the ground and no unsprung mass, Delta_i t_i = (K_phi,i/K_phi)
// (m a_y h + m g h phi_ss).
// Pitch (the sprung body pitches about the ground point below the CG), with f_x = a_x +
// g sin(theta_g) the longitudinal specific force (the weight's component along the road acts
// at the CG as an acceleration does):
//   (I_y + m_s h_s^2) theta'' = -m_s f_x h_s + m_s g h_s theta - K_theta theta - C_theta theta'
// and the axle loads
//   F_z,f = m g cos(theta_g) b/l + (K_theta theta + C_theta theta' - m_u f_x h_u) / l,
//   F_z,r = m g cos(theta_g) - F_z,f:
// in a steady state F_z,f = m g cos(theta_g) b/l - m f_x h/l + m_s g h_s theta_ss/l
// (theta_ss = -m_s f_x h_s / (K_theta - m_s g h_s)). The four loads always sum to
// m g cos(theta_g): a wheel that would go below zero is held at 0 and its axle partner carries
// the axle's load (likewise an axle).
//
// Integration (Advance): u, v, r by linearly implicit (Rosenbrock) Euler with the Jacobian of
// the linear tire F_x = C_kappa,i kappa, F_y = -C_alpha,i alpha at the wheels' current loads
// (the caller's small-slip stiffnesses); roll and pitch by the trapezoidal rule (they are
// linear); the pose by the explicit midpoint. The lateral/yaw and body-longitudinal modes of
// the linear tire are then damped at any step (|lambda| ~ C/(m u) grows without bound as u ->
// 0), roll and pitch are A-stable; steady states are exact (the fixed point f = 0 does not
// depend on the Jacobian). Accuracy bound: dt <= 0.02 s (roll and pitch omega dt <= 0.3,
// the driver's loops 1 rad/s), what the car scenarios use.
// Units: SI (m, kg, N, s, rad) everywhere.

#include <array>
#include <string>

namespace tirewear::vehicle {

inline constexpr int kCarWheels = 4;
/// Wheel indices (rig order).
inline constexpr int kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3;

/// Which axle the engine drives.
enum class DriveLayout {
  kFront,  ///< front-wheel drive
  kRear,   ///< rear-wheel drive
  kAll,    ///< all-wheel drive, front_drive_share of the drive torque on the front axle
};

/// The car (immutable; Validate() once). Defaults: a C-segment hatchback on 205/55 R16 (VW Golf
/// VII class, 1.4 TSI 92 kW, front-wheel drive) with a driver and test load; each default is
/// labelled with its public source or as an ESTIMATE.
struct CarParams {
  /// Test mass m [kg], > 0: 1,320 kg unladen with a 75 kg driver (VW Golf VII 1.4 TSI, EU
  /// type-approval figure, about 1,270-1,345 kg by version) plus about 180 kg of occupants and
  /// test load (ESTIMATE).
  double mass = 1500.0;
  /// I_z, yaw moment of inertia of the whole car about its CG [kg m^2], > 0. ESTIMATE:
  /// I_z ~ m a b k with k ~ 1 for passenger cars (Gillespie ch. 6; 1,500 x 1.06 x 1.58 ~ 2,500).
  double yaw_inertia = 2500.0;
  /// I_x, roll moment of inertia of the sprung mass about its own CG [kg m^2], > 0. ESTIMATE
  /// (m_s k_x^2 with k_x ~ 0.55 m).
  double roll_inertia = 450.0;
  /// I_y, pitch moment of inertia of the sprung mass about its own CG [kg m^2], > 0. ESTIMATE
  /// (m_s k_y^2 with k_y ~ 1.2 m).
  double pitch_inertia = 2100.0;
  /// h, CG height of the whole car above the road [m], > 0. ESTIMATE (C-segment hatchbacks
  /// 0.50-0.58 m laden).
  double cg_height = 0.55;
  /// l, wheelbase [m], > 0: 2.637 m (VW Golf VII technical data).
  double wheelbase = 2.637;
  /// a, CG to front axle [m], in (0, l): 0.40 l, a 60/40 front/rear static split (typical of
  /// front-engined FWD C-segment cars laden; ESTIMATE).
  double cg_to_front = 0.40 * 2.637;
  /// t_f, front track [m], > 0: 1.549 m (VW Golf VII technical data).
  double front_track = 1.549;
  /// t_r, rear track [m], > 0: 1.520 m (VW Golf VII technical data).
  double rear_track = 1.520;
  /// K_phi,f, front roll stiffness (springs and anti-roll bar) [N m/rad], > 0. ESTIMATE: total
  /// roll stiffness for a roll gradient of about 4 deg/g (Gillespie ch. 8 range 3-7 deg/g),
  /// 60 % of it at the front.
  double front_roll_stiffness = 66000.0;
  /// K_phi,r, rear roll stiffness [N m/rad], > 0. ESTIMATE (40 % of the total).
  double rear_roll_stiffness = 44000.0;
  /// C_phi,f, front roll damping [N m s/rad], >= 0. ESTIMATE (about 0.4 of critical in total).
  double front_roll_damping = 4500.0;
  /// C_phi,r, rear roll damping [N m s/rad], >= 0. ESTIMATE.
  double rear_roll_damping = 3000.0;
  /// h_r,f, front roll-centre height above the road [m], >= 0, < cg_height. ESTIMATE (MacPherson
  /// strut, 0.03-0.10 m).
  double front_roll_center_height = 0.06;
  /// h_r,r, rear roll-centre height [m], >= 0, < cg_height. ESTIMATE (twist beam / multi-link).
  double rear_roll_center_height = 0.10;
  /// K_theta, pitch stiffness of the suspension about the pitch centre [N m/rad], > 0. ESTIMATE:
  /// 2 (k_f a^2 + k_r b^2) with wheel rates ~ 30 kN/m (pitch frequency ~ 1.3 Hz).
  double pitch_stiffness = 210000.0;
  /// C_theta, pitch damping [N m s/rad], >= 0. ESTIMATE (about 0.3 of critical).
  double pitch_damping = 12000.0;
  /// m_u,f, unsprung mass of the front axle (both wheels, hubs, brakes, part of the links) [kg],
  /// >= 0, ESTIMATE (2 x 40 kg).
  double front_unsprung_mass = 80.0;
  /// m_u,r, unsprung mass of the rear axle [kg], >= 0, ESTIMATE (2 x 35 kg).
  double rear_unsprung_mass = 70.0;
  /// h_u, height of the unsprung masses' CG (about the loaded tire radius) [m], >= 0, ESTIMATE.
  double unsprung_cg_height = 0.30;
  DriveLayout drive = DriveLayout::kFront;
  /// Share of the drive torque on the front axle with DriveLayout::kAll [-], in [0, 1].
  /// ESTIMATE (a front-biased on-demand system's base split).
  double front_drive_share = 0.6;
  /// Share of the brake torque on the front axle [-], in [0, 1]. ESTIMATE (fixed balance of
  /// C-segment cars 0.65-0.75; the ideal at 0.8 g is (b + 0.8 h)/l ~ 0.77 with these defaults).
  double brake_front_share = 0.70;
  /// C_d A, drag area [m^2], >= 0. ESTIMATE from published Golf VII figures: c_d ~ 0.30 times a
  /// frontal area ~ 2.2 m^2.
  double drag_area = 0.65;
  /// rho, air density [kg/m^3], > 0: 1.2 (standard air at 20 C, 1 atm).
  double air_density = 1.2;
  /// P_max, largest drive power at the wheels [W], > 0: 92 kW (VW Golf VII 1.4 TSI rated power;
  /// driveline losses not deducted).
  double max_drive_power = 92e3;
  /// T_max, largest total drive torque at the wheels (all driven wheels together) [N m], > 0.
  /// ESTIMATE: 200 N m engine torque x first gear ~3.6 x final drive ~4.2.
  double max_drive_torque = 3000.0;
  /// Largest total brake torque (all four wheels together) [N m], > 0. ESTIMATE: above the
  /// ~ 1.0 g stop of m g R_e = 1,500 x 9.81 x 0.30 ~ 4,400 N m, so that the tires limit.
  double max_brake_torque = 6000.0;
  /// Static toe of each front wheel [rad] (> 0 toe-in). Default 0: UN R117 Annex 10's vehicle
  /// conditions for the convoy test, toe and camber 0 +/- 0.1 deg (UN R117 Rev. 6 Amend. 2, as
  /// summarised by Giechaskiel et al., Vehicles 2025, 7(3), 91).
  double front_toe = 0.0;
  /// Static toe of each rear wheel [rad] (> 0 toe-in). Default 0 (R117, as front_toe).
  double rear_toe = 0.0;
  /// Static camber of each front wheel [rad] (> 0 top outward). Default 0 (R117, as front_toe;
  /// a road car's nominal is about -0.5 deg front, -1.3 deg rear, ESTIMATE).
  double front_camber = 0.0;
  /// Static camber of each rear wheel [rad] (> 0 top outward). Default 0 (R117, as front_toe).
  double rear_camber = 0.0;
  /// Steering-wheel angle per front road-wheel angle [-], > 0 (the steer channel). ESTIMATE
  /// (C-segment electric power steering ~ 14-16).
  double steering_ratio = 15.0;
  std::string name = "c_segment_205_55_r16";  ///< for reports
  std::string source;                         ///< file it was read from, or a label

  double b() const { return wheelbase - cg_to_front; }  ///< CG to rear axle [m]
  double unsprung_mass() const { return front_unsprung_mass + rear_unsprung_mass; }
  double sprung_mass() const { return mass - unsprung_mass(); }
  /// Throws std::invalid_argument naming the first field out of range (the ranges above; the
  /// sprung mass and its CG height h_s above the roll axis must be positive).
  void Validate() const;
};

/// Motion state (see the header comment).
struct CarState {
  double u = 0.0;                 ///< forward speed of the CG [m/s], >= 0
  double v = 0.0;                 ///< lateral speed of the CG [m/s]
  double r = 0.0;                 ///< yaw rate [rad/s]
  double roll = 0.0;              ///< phi [rad]
  double roll_rate = 0.0;         ///< [rad/s]
  double pitch = 0.0;             ///< theta [rad], > 0 nose down
  double pitch_rate = 0.0;        ///< [rad/s]
  double x = 0.0, y = 0.0;        ///< CG position on the road plane [m]
  double heading = 0.0;           ///< psi [rad]
  double ax = 0.0;                ///< a_x of the last step [m/s^2] (load transfer of the next)
  double ay = 0.0;                ///< a_y of the last step [m/s^2]
  double yaw_acceleration = 0.0;  ///< dr/dt of the last step [rad/s^2] (Predict)
};

/// The car's inputs over a step.
struct CarInputs {
  double steer = 0.0;  ///< delta, front road-wheel angle [rad] (both front wheels)
  double grade = 0.0;  ///< dz/ds of the road [-]
};

/// One wheel's kinematics at a state (wheel frame: x_w along the wheel heading).
struct WheelKinematics {
  double x = 0.0, y = 0.0;  ///< position in body axes [m]
  double heading = 0.0;     ///< delta_i: steer and toe, relative to the body x axis [rad]
  double camber = 0.0;      ///< ISO camber of the wheel [rad] (left +c, right -c for top out c)
  double load = 0.0;        ///< F_z [N], >= 0
  double vx = 0.0;          ///< wheel-centre velocity along the wheel heading [m/s]
  double vy = 0.0;          ///< wheel-centre velocity across it [m/s] (+ left)
  double slip_angle = 0.0;  ///< alpha = atan(vy / vx) [rad] (0 for vx <= 0)
};

/// A wheel's force on the car in its wheel frame (F_x along the heading, F_y across), and the
/// small-slip stiffnesses for the implicit step.
struct WheelForce {
  double fx = 0.0;                   ///< [N]
  double fy = 0.0;                   ///< [N] (ISO: < 0 for alpha > 0)
  double slip_stiffness = 0.0;       ///< C_kappa = dF_x/dkappa [N], >= 0
  double cornering_stiffness = 0.0;  ///< C_alpha = -dF_y/dalpha [N/rad], >= 0
};

/// Drive and brake torque of one wheel [N m], both >= 0.
struct CarWheelTorque {
  double drive = 0.0;
  double brake = 0.0;
};

/// What a step of Advance did (at its end unless said otherwise).
struct CarStep {
  double ax = 0.0, ay = 0.0;  ///< a_x, a_y over the step [m/s^2]
  double fx_body = 0.0;       ///< F_X, sum of the wheels' forces along body x [N]
  double fy_body = 0.0;       ///< F_Y [N]
  double yaw_moment = 0.0;    ///< N [N m]
  double drag = 0.0;          ///< D [N]
};

class PassengerCar {
 public:
  /// Validates the parameters (std::invalid_argument).
  explicit PassengerCar(const CarParams& params);
  const CarParams& params() const { return params_; }
  /// Wheel positions in body axes [m], rig order.
  const std::array<double, kCarWheels>& wheel_x() const { return wheel_x_; }
  const std::array<double, kCarWheels>& wheel_y() const { return wheel_y_; }

  /// Wheel loads of the car standing on a grade [N], rig order: a_x = a_y = 0, no roll, the
  /// pitch at its steady state under f_x = g sin(theta_g) (on the level m g b/(2 l) front and
  /// m g a/(2 l) rear per wheel).
  std::array<double, kCarWheels> StaticLoads(double grade = 0.0) const;
  /// Wheel loads at a state: static loads plus the roll and pitch transfer of the header
  /// comment (from state.ax, state.ay, the roll and pitch states) [N], rig order.
  std::array<double, kCarWheels> Loads(const CarState& state, double grade) const;
  /// Loads, headings, camber and wheel-centre velocities of the four wheels.
  void Kinematics(const CarState& state, const CarInputs& inputs,
                  std::array<WheelKinematics, kCarWheels>* out) const;
  /// Advances the state by dt [s] > 0 under the wheels' forces (taken at the step start, as
  /// from Kinematics at `state`): the integration of the header comment. u is held >= 0.
  CarStep Advance(double dt, const CarInputs& inputs,
                  const std::array<WheelForce, kCarWheels>& forces, CarState* state) const {
    return Advance(dt, inputs, forces, *state, state);
  }
  /// The same with the forces taken at `at` (u, v, r of a predicted step end, Predict; the
  /// other fields as *state): one Newton step of backward Euler from `at`,
  ///   (I - dt J)(z_{n+1} - z_at) = z_n - z_at + dt f(z_at),   z = (u, v, r),
  /// which for the rig's wheels (each turned by backward Euler at the predicted speed) keeps
  /// the force the wheel feels and the force the body gets equal up to C_kappa (z_{n+1} -
  /// z_at)/V_x (at the step start they would differ by C_kappa a_x dt / V_x: with C_kappa ~
  /// 100 kN and a_x dt / V_x ~ 2e-4 a 20 N leak per wheel, a coast-down 5 % off).
  CarStep Advance(double dt, const CarInputs& inputs,
                  const std::array<WheelForce, kCarWheels>& forces, const CarState& at,
                  CarState* state) const;
  /// u, v, r at the end of a step of dt [s] extrapolated with the last step's accelerations
  /// (state.ax, ay, yaw_acceleration); the other fields as given. u is held >= 0.
  CarState Predict(const CarState& state, double dt) const;
  /// Steady roll angle at lateral acceleration a_y [rad] (header comment).
  double SteadyRoll(double ay) const;
  /// Steady pitch angle at specific force f_x [rad].
  double SteadyPitch(double fx) const;

  /// Splits a signed total wheel-torque demand [N m] (> 0 drive, < 0 brake) at forward speed u
  /// [m/s] over the four wheels: drive by the layout (equal per wheel on an axle) and limited to
  /// min(max_drive_torque, max_drive_power R_e / u) (R_e [m] > 0 the wheels' effective
  /// radius), brake by brake_front_share and limited to max_brake_torque. *limited (may be
  /// nullptr) is set when a limit cut the demand.
  std::array<CarWheelTorque, kCarWheels> SplitTorque(double demand, double u, double radius,
                                                     bool* limited) const;

 private:
  CarParams params_;
  std::array<double, kCarWheels> wheel_x_{}, wheel_y_{};
  double sprung_cg_height_ = 0.0;  // h_s [m]
  double roll_arm_ = 0.0;          // h' = h_s - h_ra [m]
};

}  // namespace tirewear::vehicle
