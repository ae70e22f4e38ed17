#include "tirewear/vehicle/rear_axle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tirewear/common/root.h"
#include "tirewear/common/units.h"

namespace tirewear::vehicle {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("axle." + what);
}

common::Table1D MakeTable(const std::vector<double>& x, const std::vector<double>& y,
                          const char* name, bool default_zero) {
  if (x.empty() && y.empty() && default_zero) {
    return common::Table1D({-1.0, 1.0}, {0.0, 0.0}, common::Interpolation::kLinear, name);
  }
  return common::Table1D(x, y, common::Interpolation::kLinear, name);
}

}  // namespace

void RearAxleParams::Validate() const {
  Require(body_mass > 0, "body_mass_kg must be > 0");
  Require(roll_inertia > 0, "roll_inertia_kg_m2 must be > 0");
  Require(unsprung_mass > 0, "unsprung_mass_kg must be > 0");
  Require(half_track > 0, "track_mm must be > 0");
  Require(spring_travel.size() >= 2 && spring_travel.size() == spring_force.size(),
          "spring table needs at least two (travel, force) points of equal count");
  for (std::size_t i = 1; i < spring_force.size(); ++i) {
    Require(spring_force[i] > spring_force[i - 1],
            "spring_force_n must increase with travel (a spring table must be monotonic)");
  }
  Require(damper_velocity.size() >= 2 && damper_velocity.size() == damper_force.size(),
          "damper table needs at least two (velocity, force) points of equal count");
  for (std::size_t i = 1; i < damper_force.size(); ++i) {
    Require(damper_force[i] >= damper_force[i - 1],
            "damper_force_n must not decrease with velocity");
  }
  Require(
      kinematics_travel.size() == toe_change.size() &&
          kinematics_travel.size() == camber_change.size(),
      "kinematics_travel_mm, toe_change_arcmin and camber_change_arcmin must have equal length");
  Require(bump_stop_stiffness >= 0 && rebound_stop_stiffness >= 0 && anti_roll_stiffness >= 0,
          "stop and anti-roll stiffnesses must be >= 0");
  Require(tire_stiffness > 0, "tire_stiffness (the [tire] vertical stiffness) must be > 0");
  Require(tire_damping >= 0, "tire_damping_n_s_per_m must be >= 0");
  Require(std::isnan(static_travel) ||
              (static_travel > -rebound_stop_travel && static_travel < bump_stop_travel),
          "static_travel_mm must lie between -rebound_stop_travel_mm and bump_stop_travel_mm "
          "(a ride height resting on a stop is no ride height)");
}

RearAxle::RearAxle(const RearAxleParams& params)
    : params_(params),
      spring_(MakeTable(params.spring_travel, params.spring_force, "spring", false)),
      damper_(MakeTable(params.damper_velocity, params.damper_force, "damper", false)),
      toe_(MakeTable(params.kinematics_travel, params.toe_change, "toe", true)),
      camber_(MakeTable(params.kinematics_travel, params.camber_change, "camber", true)) {
  params_.Validate();
  // Static equilibrium: the elastic suspension force carries half the body weight.
  const double target = 0.5 * params_.body_mass * common::kGravity;
  if (!std::isnan(params_.static_travel)) {
    // Preload compensation (paper section 5): shift the spring so that it carries the static
    // share of the body weight at the chosen ride height.
    preload_shift_ = target - ElasticForce(params_.static_travel);
    static_travel_ = params_.static_travel;
    alignment_travel_ = params_.static_travel;
    static_spring_force_ = SuspensionForce(static_travel_, 0.0);
    static_load_ = (0.5 * params_.body_mass + params_.unsprung_mass) * common::kGravity;
    return;
  }
  auto f = [&](double s) { return SuspensionForce(s, 0.0) - target; };
  double lo = params_.spring_travel.front(), hi = params_.spring_travel.back();
  // Widen into the stops if the table alone cannot carry the load.
  for (int i = 0; i < 60 && f(lo) > 0; ++i) lo -= 0.05;
  for (int i = 0; i < 60 && f(hi) < 0; ++i) hi += 0.05;
  const double flo = f(lo), fhi = f(hi);
  if (flo > 0 || fhi < 0) {
    throw std::invalid_argument("axle: the spring cannot carry the static body weight");
  }
  static_travel_ = common::FindRootBrent(f, lo, hi, flo, fhi, 1e-12, 1e-9, 200).x;
  static_spring_force_ = SuspensionForce(static_travel_, 0.0);
  static_load_ = (0.5 * params_.body_mass + params_.unsprung_mass) * common::kGravity;
}

double RearAxle::ElasticForce(double s) const {
  const auto& p = params_;
  double f = spring_(s) + preload_shift_;
  // Hold the table's end slopes beyond its range (a spring does not saturate).
  const auto& x = spring_.x();
  const auto& y = spring_.y();
  const std::size_t n = x.size();
  if (s > x[n - 1]) f += (s - x[n - 1]) * (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
  if (s < x[0]) f += (s - x[0]) * (y[1] - y[0]) / (x[1] - x[0]);
  if (s > p.bump_stop_travel) f += p.bump_stop_stiffness * (s - p.bump_stop_travel);
  if (s < -p.rebound_stop_travel) f -= p.rebound_stop_stiffness * (-p.rebound_stop_travel - s);
  return f;
}

double RearAxle::SuspensionForce(double s, double rate) const {
  return ElasticForce(s) + (params_.damping ? damper_(rate) : 0.0);
}

RearAxleOutput RearAxle::Evaluate(const std::array<double, 2>& road,
                                  const std::array<double, 2>& road_rate) const {
  const auto& p = params_;
  const auto& st = state_;
  RearAxleOutput out;
  const double side[2] = {+p.half_track, -p.half_track};
  for (int i = 0; i < 2; ++i) {
    const double body = st.body_heave + side[i] * st.roll;
    const double body_rate = st.body_heave_rate + side[i] * st.roll_rate;
    out.travel[i] = static_travel_ + st.wheel_heave[i] - body;
    const double rate = st.wheel_heave_rate[i] - body_rate;
    out.suspension_force[i] = SuspensionForce(out.travel[i], rate);
    const double ct = p.damping ? p.tire_damping : 0.0;
    out.vertical_load[i] =
        std::max(0.0, static_load_ + p.tire_stiffness * (road[i] - st.wheel_heave[i]) +
                          ct * (road_rate[i] - st.wheel_heave_rate[i]));
  }
  const double arb = p.anti_roll_stiffness * (out.travel[0] - out.travel[1]);
  out.suspension_force[0] += arb;
  out.suspension_force[1] -= arb;
  return out;
}

void RearAxle::Advance(double dt, const std::array<double, 2>& road,
                       const std::array<double, 2>& road_rate) {
  const auto& p = params_;
  const RearAxleOutput o = Evaluate(road, road_rate);
  auto& st = state_;
  const double fs0 = static_spring_force_;
  const double dl = o.suspension_force[0] - fs0, dr = o.suspension_force[1] - fs0;
  // Semi-implicit Euler: velocities from the forces at the current state, then positions.
  for (int i = 0; i < 2; ++i) {
    const double acc =
        ((o.vertical_load[i] - static_load_) - (o.suspension_force[i] - fs0)) / p.unsprung_mass;
    st.wheel_heave_rate[i] += dt * acc;
  }
  st.body_heave_rate += dt * (dl + dr) / p.body_mass;
  st.roll_rate += dt * p.half_track * (dl - dr) / p.roll_inertia;
  for (int i = 0; i < 2; ++i) st.wheel_heave[i] += dt * st.wheel_heave_rate[i];
  st.body_heave += dt * st.body_heave_rate;
  st.roll += dt * st.roll_rate;
}

double RearAxle::Toe(double travel, double fx, double fy_outward) const {
  const double s0 = alignment_travel_;
  return params_.toe0 + (toe_(travel) - (s0 != 0.0 ? toe_(s0) : 0.0)) +
         params_.toe_gradient * (travel - s0) + params_.toe_per_fx * fx +
         params_.toe_per_fy * fy_outward;
}

double RearAxle::Camber(double travel, double fx, double fy_outward) const {
  const double s0 = alignment_travel_;
  return params_.camber0 + (camber_(travel) - (s0 != 0.0 ? camber_(s0) : 0.0)) +
         params_.camber_gradient * (travel - s0) + params_.camber_per_fx * fx +
         params_.camber_per_fy * fy_outward;
}

double RearAxle::SpringEnergy(double s) const {
  // Simpson's rule on the elastic force minus its static value, from s0 to s.
  constexpr int kN = 64;
  const double h = (s - static_travel_) / kN;
  if (h == 0.0) return 0.0;
  auto f = [&](double x) { return ElasticForce(x) - static_spring_force_; };
  double sum = f(static_travel_) + f(s);
  for (int k = 1; k < kN; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(static_travel_ + k * h);
  return sum * h / 3.0;
}

double RearAxle::Energy(const std::array<double, 2>& road) const {
  const auto& p = params_;
  const auto& st = state_;
  double e = 0.5 * p.body_mass * st.body_heave_rate * st.body_heave_rate +
             0.5 * p.roll_inertia * st.roll_rate * st.roll_rate;
  const RearAxleOutput o = Evaluate(road, {0.0, 0.0});
  for (int i = 0; i < 2; ++i) {
    e += 0.5 * p.unsprung_mass * st.wheel_heave_rate[i] * st.wheel_heave_rate[i];
    const double tire = road[i] - st.wheel_heave[i];
    e += 0.5 * p.tire_stiffness * tire * tire;
    e += SpringEnergy(o.travel[i]);
  }
  const double ds = o.travel[0] - o.travel[1];
  e += 0.5 * p.anti_roll_stiffness * ds * ds;
  return e;
}

}  // namespace tirewear::vehicle
