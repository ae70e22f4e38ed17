#include "tirewear/vehicle/driver.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tirewear/common/units.h"

namespace tirewear::vehicle {

namespace {

constexpr double kG = common::kGravity;

void Require(bool ok, const char* field, double value, const char* what) {
  if (!ok) {
    throw std::invalid_argument(fmt::format("driver: {} = {} must be {}", field, value, what));
  }
}

/// Path-frame rates (header comment) at curvature kappa for the car's u, v, r.
PathState PathRates(const PathState& p, double kappa, double u, double v, double r) {
  PathState d;
  const double c = std::cos(p.e_psi), s = std::sin(p.e_psi);
  // 1 - kappa e_y > 0 while the CG is inside the path's centre of curvature (|e_y| < R).
  const double den = std::max(1.0 - kappa * p.e_y, 1e-3);
  d.s = (u * c - v * s) / den;
  d.e_y = u * s + v * c;
  d.e_psi = r - kappa * d.s;
  return d;
}

}  // namespace

void DriverParams::Validate() const {
  auto nonneg = [](double v) { return std::isfinite(v) && v >= 0; };
  auto pos = [](double v) { return std::isfinite(v) && v > 0; };
  Require(nonneg(speed_gain), "speed_gain", speed_gain, ">= 0 1/s");
  Require(nonneg(speed_integral_gain), "speed_integral_gain", speed_integral_gain, ">= 0 1/s^2");
  Require(nonneg(speed_integral_limit), "speed_integral_limit", speed_integral_limit, ">= 0 m/s^2");
  Require(nonneg(rolling_resistance), "rolling_resistance", rolling_resistance, ">= 0");
  Require(nonneg(stop_speed), "stop_speed", stop_speed, ">= 0 m/s");
  Require(nonneg(hold_torque), "hold_torque", hold_torque, ">= 0 N m");
  Require(pos(lateral_frequency), "lateral_frequency", lateral_frequency, "> 0 rad/s");
  Require(pos(lateral_damping), "lateral_damping", lateral_damping, "> 0");
  Require(nonneg(lateral_integral_gain), "lateral_integral_gain", lateral_integral_gain,
          ">= 0 1/s");
  Require(pos(lateral_min_speed), "lateral_min_speed", lateral_min_speed, "> 0 m/s");
  Require(std::isnan(understeer_gradient) || std::isfinite(understeer_gradient),
          "understeer_gradient", understeer_gradient, "finite (or unset)");
  Require(pos(max_steer) && max_steer < 1.2, "max_steer", max_steer, "in (0, 1.2) rad");
}

Driver::Driver(const DriverParams& params, const DriverCarModel& car) : params_(params), car_(car) {
  params_.Validate();
  Require(std::isfinite(car_.mass) && car_.mass > 0, "car mass", car_.mass, "> 0 kg");
  Require(std::isfinite(car_.equivalent_mass) && car_.equivalent_mass >= car_.mass,
          "car equivalent_mass", car_.equivalent_mass, ">= mass");
  Require(std::isfinite(car_.wheelbase) && car_.wheelbase > 0, "car wheelbase", car_.wheelbase,
          "> 0 m");
  Require(std::isfinite(car_.wheel_radius) && car_.wheel_radius > 0, "car wheel_radius",
          car_.wheel_radius, "> 0 m");
  Require(std::isfinite(car_.understeer_gradient), "car understeer_gradient",
          car_.understeer_gradient, "finite");
  understeer_gradient_ = std::isnan(params_.understeer_gradient) ? car_.understeer_gradient
                                                                 : params_.understeer_gradient;
}

void Driver::Reset() {
  path_ = PathState{};
  speed_integral_ = 0.0;
  offset_integral_ = 0.0;
}

DriverCommand Driver::Command(const road::Route& route, double t, double dt,
                              const CarState& car) const {
  const DriverParams& p = params_;
  DriverCommand c;
  c.target_speed = route.SpeedAt(t);
  c.target_acceleration = route.AccelerationAt(t + 0.5 * dt);
  c.curvature = route.CurvatureAt(path_.s);
  c.grade = route.GradeAt(path_.s);
  const double u = car.u;

  // Longitudinal.
  const double theta_g = std::atan(c.grade);
  if (!p.speed_control) {
    c.torque = 0.0;
  } else if (c.target_speed <= p.stop_speed && route.SpeedAt(t + dt) <= p.stop_speed &&
             u <= p.stop_speed) {
    c.hold = true;
    c.torque = -p.hold_torque;
  } else {
    const double ev = c.target_speed - u;
    const double integral = std::clamp(p.speed_integral_gain * speed_integral_,
                                       -p.speed_integral_limit, p.speed_integral_limit);
    const double a_cmd = c.target_acceleration + p.speed_gain * ev + integral;
    const double force =
        car_.equivalent_mass * a_cmd + p.rolling_resistance * car_.mass * kG * std::cos(theta_g) +
        0.5 * car_.air_density * car_.drag_area * u * u + car_.mass * kG * std::sin(theta_g);
    c.torque = force * car_.wheel_radius;
  }

  // Lateral.
  const double w = p.lateral_frequency, z = p.lateral_damping;
  const PathState rate = PathRates(path_, c.curvature, u, car.v, car.r);
  const double us = std::max(u, p.lateral_min_speed);
  const double kappa_cmd = c.curvature - (w * w * path_.e_y + 2.0 * z * w * rate.e_y +
                                          p.lateral_integral_gain * w * w * offset_integral_) /
                                             (us * us);
  c.steer = std::clamp((car_.wheelbase + understeer_gradient_ * u * u) * kappa_cmd, -p.max_steer,
                       p.max_steer);
  return c;
}

void Driver::Advance(const road::Route& route, double dt, const CarState& start,
                     const CarState& end, const DriverCommand& command) {
  // Trapezoidal rule on the path frame: predictor with the start rates, corrector with the end.
  const double k0 = route.CurvatureAt(path_.s);
  const PathState d0 = PathRates(path_, k0, start.u, start.v, start.r);
  PathState pred{path_.s + dt * d0.s, path_.e_y + dt * d0.e_y, path_.e_psi + dt * d0.e_psi};
  const double k1 = route.CurvatureAt(pred.s);
  const PathState d1 = PathRates(pred, k1, end.u, end.v, end.r);
  const double e_y0 = path_.e_y;
  path_.s += 0.5 * dt * (d0.s + d1.s);
  path_.e_y += 0.5 * dt * (d0.e_y + d1.e_y);
  path_.e_psi += 0.5 * dt * (d0.e_psi + d1.e_psi);
  if (command.hold) {
    speed_integral_ = 0.0;
  } else {
    const double ev = command.target_speed - 0.5 * (start.u + end.u);
    speed_integral_ += dt * ev;
    // Anti-windup: keep the integral inside the bound it is clipped to.
    if (params_.speed_integral_gain > 0) {
      const double bound = params_.speed_integral_limit / params_.speed_integral_gain;
      speed_integral_ = std::clamp(speed_integral_, -bound, bound);
    }
  }
  // The offset integral runs only while the car is rolling (no steering authority at a stop).
  if (end.u > params_.stop_speed) offset_integral_ += 0.5 * dt * (e_y0 + path_.e_y);
}

}  // namespace tirewear::vehicle
