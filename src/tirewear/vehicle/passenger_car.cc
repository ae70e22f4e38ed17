#include "tirewear/vehicle/passenger_car.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tirewear/common/units.h"

namespace tirewear::vehicle {

namespace {

constexpr double kG = common::kGravity;
/// Floor on the wheel speed along its heading in the implicit step's Jacobian [m/s]: below it
/// the linear tire's -C/V_x is taken at this speed (the rig stands the wheels below
/// sim::kMinRollingSpeed = 0.5 m/s anyway).
constexpr double kJacobianMinSpeed = 0.5;

void Require(bool ok, const char* field, double value, const char* what) {
  if (!ok) {
    throw std::invalid_argument(fmt::format("car: {} = {} must be {}", field, value, what));
  }
}

/// Solves the 2 x 2 system A x = b (Cramer; A is well conditioned here: I - dt J/2 of a
/// damped oscillator).
void Solve2(const double a[2][2], const double b[2], double x[2]) {
  const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  x[0] = (b[0] * a[1][1] - a[0][1] * b[1]) / det;
  x[1] = (a[0][0] * b[1] - a[1][0] * b[0]) / det;
}

/// Solves the 3 x 3 system A x = b by Gaussian elimination with partial pivoting.
void Solve3(double a[3][3], double b[3], double x[3]) {
  for (int k = 0; k < 3; ++k) {
    int p = k;
    for (int i = k + 1; i < 3; ++i) {
      if (std::abs(a[i][k]) > std::abs(a[p][k])) p = i;
    }
    if (p != k) {
      for (int j = 0; j < 3; ++j) std::swap(a[k][j], a[p][j]);
      std::swap(b[k], b[p]);
    }
    for (int i = k + 1; i < 3; ++i) {
      const double f = a[i][k] / a[k][k];
      for (int j = k; j < 3; ++j) a[i][j] -= f * a[k][j];
      b[i] -= f * b[k];
    }
  }
  for (int k = 2; k >= 0; --k) {
    double s = b[k];
    for (int j = k + 1; j < 3; ++j) s -= a[k][j] * x[j];
    x[k] = s / a[k][k];
  }
}

/// One trapezoidal step of the damped oscillator I q'' = f - k q - c q' (f constant over the
/// step): A-stable, second order, exact steady state.
void OscillatorStep(double dt, double inertia, double stiffness, double damping, double force,
                    double* q, double* qd) {
  // x' = A x + b with A = [[0, 1], [-k/I, -c/I]], b = [0, f/I].
  const double a10 = -stiffness / inertia, a11 = -damping / inertia, b1 = force / inertia;
  const double h = 0.5 * dt;
  const double lhs[2][2] = {{1.0, -h}, {-h * a10, 1.0 - h * a11}};
  const double rhs[2] = {*q + h * *qd, *qd + h * (a10 * *q + a11 * *qd) + dt * b1};
  double x[2];
  Solve2(lhs, rhs, x);
  *q = x[0];
  *qd = x[1];
}

}  // namespace

void CarParams::Validate() const {
  auto finite_pos = [](double v) { return std::isfinite(v) && v > 0; };
  auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0; };
  Require(finite_pos(mass), "mass", mass, "> 0 kg");
  Require(finite_pos(yaw_inertia), "yaw_inertia", yaw_inertia, "> 0 kg m^2");
  Require(finite_pos(roll_inertia), "roll_inertia", roll_inertia, "> 0 kg m^2");
  Require(finite_pos(pitch_inertia), "pitch_inertia", pitch_inertia, "> 0 kg m^2");
  Require(finite_pos(cg_height), "cg_height", cg_height, "> 0 m");
  Require(finite_pos(wheelbase), "wheelbase", wheelbase, "> 0 m");
  Require(std::isfinite(cg_to_front) && cg_to_front > 0 && cg_to_front < wheelbase, "cg_to_front",
          cg_to_front, "in (0, wheelbase) m");
  Require(finite_pos(front_track), "front_track", front_track, "> 0 m");
  Require(finite_pos(rear_track), "rear_track", rear_track, "> 0 m");
  Require(finite_pos(front_roll_stiffness), "front_roll_stiffness", front_roll_stiffness,
          "> 0 N m/rad");
  Require(finite_pos(rear_roll_stiffness), "rear_roll_stiffness", rear_roll_stiffness,
          "> 0 N m/rad");
  Require(finite_nonneg(front_roll_damping), "front_roll_damping", front_roll_damping,
          ">= 0 N m s/rad");
  Require(finite_nonneg(rear_roll_damping), "rear_roll_damping", rear_roll_damping,
          ">= 0 N m s/rad");
  Require(finite_nonneg(front_roll_center_height) && front_roll_center_height < cg_height,
          "front_roll_center_height", front_roll_center_height, "in [0, cg_height) m");
  Require(finite_nonneg(rear_roll_center_height) && rear_roll_center_height < cg_height,
          "rear_roll_center_height", rear_roll_center_height, "in [0, cg_height) m");
  Require(finite_pos(pitch_stiffness), "pitch_stiffness", pitch_stiffness, "> 0 N m/rad");
  Require(finite_nonneg(pitch_damping), "pitch_damping", pitch_damping, ">= 0 N m s/rad");
  Require(finite_nonneg(front_unsprung_mass), "front_unsprung_mass", front_unsprung_mass,
          ">= 0 kg");
  Require(finite_nonneg(rear_unsprung_mass), "rear_unsprung_mass", rear_unsprung_mass, ">= 0 kg");
  Require(finite_nonneg(unsprung_cg_height), "unsprung_cg_height", unsprung_cg_height, ">= 0 m");
  Require(sprung_mass() > 0, "front_unsprung_mass + rear_unsprung_mass", unsprung_mass(), "< mass");
  Require(std::isfinite(front_drive_share) && front_drive_share >= 0 && front_drive_share <= 1,
          "front_drive_share", front_drive_share, "in [0, 1]");
  Require(std::isfinite(brake_front_share) && brake_front_share >= 0 && brake_front_share <= 1,
          "brake_front_share", brake_front_share, "in [0, 1]");
  Require(finite_nonneg(drag_area), "drag_area", drag_area, ">= 0 m^2");
  Require(finite_pos(air_density), "air_density", air_density, "> 0 kg/m^3");
  Require(finite_pos(max_drive_power), "max_drive_power", max_drive_power, "> 0 W");
  Require(finite_pos(max_drive_torque), "max_drive_torque", max_drive_torque, "> 0 N m");
  Require(finite_pos(max_brake_torque), "max_brake_torque", max_brake_torque, "> 0 N m");
  Require(std::isfinite(front_toe) && std::abs(front_toe) < 0.1, "front_toe", front_toe,
          "finite, |toe| < 0.1 rad");
  Require(std::isfinite(rear_toe) && std::abs(rear_toe) < 0.1, "rear_toe", rear_toe,
          "finite, |toe| < 0.1 rad");
  Require(std::isfinite(front_camber) && std::abs(front_camber) < 0.2, "front_camber", front_camber,
          "finite, |camber| < 0.2 rad");
  Require(std::isfinite(rear_camber) && std::abs(rear_camber) < 0.2, "rear_camber", rear_camber,
          "finite, |camber| < 0.2 rad");
  Require(finite_pos(steering_ratio), "steering_ratio", steering_ratio, "> 0");
  // The sprung body above its roll axis and pitch centre must be statically stable.
  const double ms = sprung_mass();
  const double hs = (mass * cg_height - unsprung_mass() * unsprung_cg_height) / ms;
  Require(hs > 0, "cg_height", cg_height, "above the unsprung masses' CG (sprung CG height > 0)");
  const double a = cg_to_front, l = wheelbase;
  const double hra = front_roll_center_height * (l - a) / l + rear_roll_center_height * a / l;
  Require(front_roll_stiffness + rear_roll_stiffness > ms * kG * (hs - hra),
          "front_roll_stiffness + rear_roll_stiffness", front_roll_stiffness + rear_roll_stiffness,
          "> m_s g h' (roll stability)");
  Require(pitch_stiffness > ms * kG * hs, "pitch_stiffness", pitch_stiffness,
          "> m_s g h_s (pitch stability)");
}

PassengerCar::PassengerCar(const CarParams& params) : params_(params) {
  params_.Validate();
  const double a = params_.cg_to_front, b = params_.b();
  wheel_x_ = {a, a, -b, -b};
  wheel_y_ = {0.5 * params_.front_track, -0.5 * params_.front_track, 0.5 * params_.rear_track,
              -0.5 * params_.rear_track};
  const double ms = params_.sprung_mass();
  sprung_cg_height_ =
      (params_.mass * params_.cg_height - params_.unsprung_mass() * params_.unsprung_cg_height) /
      ms;
  const double l = params_.wheelbase;
  const double hra =
      params_.front_roll_center_height * b / l + params_.rear_roll_center_height * a / l;
  roll_arm_ = sprung_cg_height_ - hra;
}

double PassengerCar::SteadyRoll(double ay) const {
  const double ms = params_.sprung_mass();
  const double k = params_.front_roll_stiffness + params_.rear_roll_stiffness;
  return ms * ay * roll_arm_ / (k - ms * kG * roll_arm_);
}

double PassengerCar::SteadyPitch(double fx) const {
  const double ms = params_.sprung_mass();
  return -ms * fx * sprung_cg_height_ / (params_.pitch_stiffness - ms * kG * sprung_cg_height_);
}

std::array<double, kCarWheels> PassengerCar::StaticLoads(double grade) const {
  CarState s;
  s.pitch = SteadyPitch(kG * std::sin(std::atan(grade)));
  return Loads(s, grade);
}

std::array<double, kCarWheels> PassengerCar::Loads(const CarState& s, double grade) const {
  const CarParams& p = params_;
  const double theta_g = std::atan(grade);
  const double weight = p.mass * kG * std::cos(theta_g);
  const double l = p.wheelbase, a = p.cg_to_front, b = p.b();
  const double fx = s.ax + kG * std::sin(theta_g);
  double front = weight * b / l + (p.pitch_stiffness * s.pitch + p.pitch_damping * s.pitch_rate -
                                   p.unsprung_mass() * fx * p.unsprung_cg_height) /
                                      l;
  front = std::clamp(front, 0.0, weight);
  const double rear = weight - front;
  const double ms = p.sprung_mass();
  const double df = (p.front_roll_stiffness * s.roll + p.front_roll_damping * s.roll_rate +
                     ms * b / l * s.ay * p.front_roll_center_height +
                     p.front_unsprung_mass * s.ay * p.unsprung_cg_height) /
                    p.front_track;
  const double dr = (p.rear_roll_stiffness * s.roll + p.rear_roll_damping * s.roll_rate +
                     ms * a / l * s.ay * p.rear_roll_center_height +
                     p.rear_unsprung_mass * s.ay * p.unsprung_cg_height) /
                    p.rear_track;
  const double fl = std::clamp(0.5 * front - df, 0.0, front);
  const double rl = std::clamp(0.5 * rear - dr, 0.0, rear);
  return {fl, front - fl, rl, rear - rl};
}

void PassengerCar::Kinematics(const CarState& s, const CarInputs& in,
                              std::array<WheelKinematics, kCarWheels>* out) const {
  const CarParams& p = params_;
  const std::array<double, kCarWheels> loads = Loads(s, in.grade);
  const std::array<double, kCarWheels> heading = {in.steer - p.front_toe, in.steer + p.front_toe,
                                                  -p.rear_toe, p.rear_toe};
  const std::array<double, kCarWheels> camber = {p.front_camber, -p.front_camber, p.rear_camber,
                                                 -p.rear_camber};
  for (int i = 0; i < kCarWheels; ++i) {
    WheelKinematics& w = (*out)[static_cast<std::size_t>(i)];
    const auto k = static_cast<std::size_t>(i);
    w.x = wheel_x_[k];
    w.y = wheel_y_[k];
    w.heading = heading[k];
    w.camber = camber[k];
    w.load = loads[k];
    const double vxb = s.u - s.r * w.y, vyb = s.v + s.r * w.x;
    const double c = std::cos(w.heading), sn = std::sin(w.heading);
    w.vx = vxb * c + vyb * sn;
    w.vy = -vxb * sn + vyb * c;
    w.slip_angle = w.vx > 1e-9 ? std::atan(w.vy / w.vx) : 0.0;
  }
}

CarState PassengerCar::Predict(const CarState& state, double dt) const {
  CarState p = state;
  p.u = std::max(0.0, state.u + dt * (state.ax + state.v * state.r));
  p.v = state.v + dt * (state.ay - state.u * state.r);
  p.r = state.r + dt * state.yaw_acceleration;
  if (p.u == 0.0) p.v = p.r = 0.0;
  return p;
}

CarStep PassengerCar::Advance(double dt, const CarInputs& in,
                              const std::array<WheelForce, kCarWheels>& forces,
                              const CarState& at_state, CarState* state) const {
  if (!(dt > 0) || !std::isfinite(dt)) {
    throw std::invalid_argument(fmt::format("PassengerCar::Advance: dt must be > 0 s, got {}", dt));
  }
  const CarParams& p = params_;
  const CarState start = *state;
  // The forces, their Jacobian and f are taken at `at` (u, v, r of the prediction).
  const CarState at = at_state;
  const CarState& s = at;
  const std::array<double, kCarWheels> heading = {in.steer - p.front_toe, in.steer + p.front_toe,
                                                  -p.rear_toe, p.rear_toe};
  // Body forces and the linear tire's Jacobian d(F_X, F_Y, N)/d(u, v, r) = -sum G^T R D R^T G
  // (G maps (u, v, r) to the wheel-centre velocity in body axes, R rotates the wheel frame
  // into the body, D = diag(C_kappa, C_alpha)/V_x the linear tire's damping).
  CarStep out;
  double jf[3][3] = {};
  for (int i = 0; i < kCarWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const WheelForce& f = forces[k];
    const double c = std::cos(heading[k]), sn = std::sin(heading[k]);
    const double fxb = f.fx * c - f.fy * sn, fyb = f.fx * sn + f.fy * c;
    const double x = wheel_x_[k], y = wheel_y_[k];
    out.fx_body += fxb;
    out.fy_body += fyb;
    out.yaw_moment += x * fyb - y * fxb;
    const double vxb = s.u - s.r * y, vyb = s.v + s.r * x;
    const double vxw = std::max(vxb * c + vyb * sn, kJacobianMinSpeed);
    const double dx = f.slip_stiffness / vxw, dy = f.cornering_stiffness / vxw;
    // B = R D R^T (body axes, 2 x 2 symmetric).
    const double b00 = dx * c * c + dy * sn * sn, b11 = dx * sn * sn + dy * c * c;
    const double b01 = (dx - dy) * c * sn;
    // G = [[1, 0, -y], [0, 1, x]]; G^T B G.
    const double g[2][3] = {{1.0, 0.0, -y}, {0.0, 1.0, x}};
    const double bm[2][2] = {{b00, b01}, {b01, b11}};
    for (int r = 0; r < 3; ++r) {
      for (int q = 0; q < 3; ++q) {
        double sum = 0.0;
        for (int m = 0; m < 2; ++m) {
          for (int n = 0; n < 2; ++n) sum += g[m][r] * bm[m][n] * g[n][q];
        }
        jf[r][q] -= sum;
      }
    }
  }
  const double theta_g = std::atan(in.grade);
  out.drag = 0.5 * p.air_density * p.drag_area * s.u * s.u;
  const double m = p.mass, iz = p.yaw_inertia;
  const double f[3] = {(out.fx_body - out.drag - m * kG * std::sin(theta_g)) / m + s.v * s.r,
                       out.fy_body / m - s.u * s.r, out.yaw_moment / iz};
  // J = M^-1 (tire Jacobian, drag) + the transport terms (v r, -u r).
  double jac[3][3];
  const double inv[3] = {1.0 / m, 1.0 / m, 1.0 / iz};
  for (int r = 0; r < 3; ++r) {
    for (int q = 0; q < 3; ++q) jac[r][q] = inv[r] * jf[r][q];
  }
  jac[0][0] -= p.air_density * p.drag_area * s.u / m;
  jac[0][1] += s.r;
  jac[0][2] += s.v;
  jac[1][0] -= s.r;
  jac[1][2] -= s.u;
  // One Newton step of backward Euler from `at`: (I - dt J) dz = z_n - z_at + dt f(z_at).
  double a[3][3], rhs[3], dz[3];
  const double z0[3] = {start.u - at.u, start.v - at.v, start.r - at.r};
  for (int r = 0; r < 3; ++r) {
    for (int q = 0; q < 3; ++q) a[r][q] = (r == q ? 1.0 : 0.0) - dt * jac[r][q];
    rhs[r] = z0[r] + dt * f[r];
  }
  Solve3(a, rhs, dz);
  CarState& e = *state;
  e.u = std::max(0.0, at.u + dz[0]);
  e.v = at.v + dz[1];
  e.r = at.r + dz[2];
  if (e.u == 0.0) {
    // Stopped: no lateral creep either (the rig stands the car).
    e.v = 0.0;
    e.r = 0.0;
  }
  const double um = 0.5 * (start.u + e.u), vm = 0.5 * (start.v + e.v), rm = 0.5 * (start.r + e.r);
  out.ax = (e.u - start.u) / dt - vm * rm;
  out.ay = (e.v - start.v) / dt + um * rm;
  e.ax = out.ax;
  e.ay = out.ay;
  e.yaw_acceleration = (e.r - start.r) / dt;
  // Roll and pitch, forced by the step's accelerations (trapezoidal rule).
  const double ms = p.sprung_mass();
  const double hp = roll_arm_, hs = sprung_cg_height_;
  OscillatorStep(dt, p.roll_inertia + ms * hp * hp,
                 p.front_roll_stiffness + p.rear_roll_stiffness - ms * kG * hp,
                 p.front_roll_damping + p.rear_roll_damping, ms * out.ay * hp, &e.roll,
                 &e.roll_rate);
  const double fx = out.ax + kG * std::sin(theta_g);
  OscillatorStep(dt, p.pitch_inertia + ms * hs * hs, p.pitch_stiffness - ms * kG * hs,
                 p.pitch_damping, -ms * fx * hs, &e.pitch, &e.pitch_rate);
  // Pose (explicit midpoint).
  const double psi = start.heading + 0.5 * dt * rm;
  e.x = start.x + dt * (um * std::cos(psi) - vm * std::sin(psi));
  e.y = start.y + dt * (um * std::sin(psi) + vm * std::cos(psi));
  e.heading = start.heading + dt * rm;
  return out;
}

std::array<CarWheelTorque, kCarWheels> PassengerCar::SplitTorque(double demand, double u,
                                                                 double radius,
                                                                 bool* limited) const {
  const CarParams& p = params_;
  std::array<CarWheelTorque, kCarWheels> t{};
  bool cut = false;
  if (demand >= 0) {
    double limit = p.max_drive_torque;
    if (u > 0) limit = std::min(limit, p.max_drive_power * radius / u);
    double total = demand;
    if (total > limit) {
      total = limit;
      cut = true;
    }
    double front = 1.0;
    if (p.drive == DriveLayout::kRear) front = 0.0;
    if (p.drive == DriveLayout::kAll) front = p.front_drive_share;
    t[kFrontLeft].drive = t[kFrontRight].drive = 0.5 * front * total;
    t[kRearLeft].drive = t[kRearRight].drive = 0.5 * (1.0 - front) * total;
  } else {
    double total = -demand;
    if (total > p.max_brake_torque) {
      total = p.max_brake_torque;
      cut = true;
    }
    t[kFrontLeft].brake = t[kFrontRight].brake = 0.5 * p.brake_front_share * total;
    t[kRearLeft].brake = t[kRearRight].brake = 0.5 * (1.0 - p.brake_front_share) * total;
  }
  if (limited != nullptr) *limited = cut;
  return t;
}

}  // namespace tirewear::vehicle
