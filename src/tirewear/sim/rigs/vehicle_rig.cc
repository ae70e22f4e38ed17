#include "tirewear/sim/rigs/vehicle_rig.h"

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <limits>

#include "tirewear/common/errors.h"
#include "tirewear/common/units.h"
#include "tirewear/sim/runner.h"
#include "tirewear/wear/wear_law.h"

namespace tirewear::sim {
namespace {}  // namespace

VehicleRig::VehicleRig(const MultiAxleConfig& m, const CornerConfig& corner)
    : config_(m), corner_(corner), vehicle_(m.vehicle) {
  if (!std::isnan(m.initial_toe)) {
    for (auto& a : vehicle_.axles) a.toe_offset_left = a.toe_offset_right = m.initial_toe;
  }
  vehicle_.Validate();
  for (const auto& a : vehicle_.axles) {
    linear_stiffness_.push_back(
        tire::UniTireCorneringStiffness(corner.unitire, 0.5 * a.static_load));
  }
  options_.model = m.model;
  linear_options_.model = vehicle::MultiAxleModel::kLinear;
  const std::size_t n = vehicle_.axles.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = vehicle_.axles[i];
    for (int side = 0; side < 2; ++side) {
      wheels_.push_back(WheelDecl{fmt::format("axle{}_{}", i + 1, side == 0 ? "left" : "right"),
                                  a.x, side == 0 ? a.half_track : -a.half_track});
    }
  }
  linear_.assign(2 * n, wear::WholePatchTally{});
  channels_ = {"speed_kmh", "steer_deg", "v_m_per_s", "yaw_rate_deg_per_s", "roll_deg"};
  for (std::size_t i = 1; i <= n; ++i) {
    for (const char* side : {"l", "r"}) {
      for (const char* q : {"alpha_deg", "fz_n", "fy_n", "toe_deg"}) {
        channels_.push_back(fmt::format("axle{}{}_{}", i, side, q));
      }
    }
  }
}

void VehicleRig::SetUp(std::span<WheelCorner> corners) {
  for (auto& c : corners) c.EnableWholePatchTally();
}

void VehicleRig::Forces(const vehicle::WheelInputs& in, vehicle::AxleForces* out,
                        std::span<WheelCorner> corners) {
  const std::size_t n = in.alpha_left.size();
  out->fy_left.resize(n);
  out->fy_right.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int side = 0; side < 2; ++side) {
      const double fz = side == 0 ? in.fz_left[i] : in.fz_right[i];
      double fy = 0.0;
      if (fz > kMinLoad) {
        WheelCorner& c = corners[2 * i + side];
        c.Prepare(fz, 0.0, 0.0);
        tire::TireSlip slip;
        slip.speed = side == 0 ? in.speed_left[i] : in.speed_right[i];
        slip.slip_angle = side == 0 ? in.alpha_left[i] : in.alpha_right[i];
        fy = c.Evaluate(slip).fy;
      }
      (side == 0 ? out->fy_left[i] : out->fy_right[i]) = fy;
    }
  }
}

void VehicleRig::LinearForces(const vehicle::WheelInputs& in, vehicle::AxleForces* out) const {
  // Linear tires: F_y = -C_i alpha (ISO 8855: the force opposes the slip), C_i fixed at the
  // static load whatever the wheel's load now; a lifted wheel carries nothing.
  const std::size_t n = in.alpha_left.size();
  out->fy_left.resize(n);
  out->fy_right.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out->fy_left[i] = in.fz_left[i] > kMinLoad ? -linear_stiffness_[i] * in.alpha_left[i] : 0.0;
    out->fy_right[i] = in.fz_right[i] > kMinLoad ? -linear_stiffness_[i] * in.alpha_right[i] : 0.0;
  }
}

void VehicleRig::Kinematics(const StepContext& c, std::span<WheelCorner>) {
  const PhaseInputs& in = *c.inputs;
  vin_.speed = in.Speed(c.t0);
  vin_.speed_rate = (in.Speed(c.t1) - in.Speed(c.t0)) / c.dt;
  vin_.steer = in.Steer(c.t0) / config_.steering_ratio;
  vin_.steer_rate = (in.Steer(c.t1) - in.Steer(c.t0)) / c.dt / config_.steering_ratio;
}

void VehicleRig::TireForces(const StepContext& c, std::span<WheelCorner> corners, StepOutcome*) {
  const vehicle::TireForceFn tire = [&](const vehicle::WheelInputs& w, vehicle::AxleForces* f) {
    Forces(w, f, corners);
  };
  const vehicle::TireForceFn linear_tire = [&](const vehicle::WheelInputs& w,
                                               vehicle::AxleForces* f) { LinearForces(w, f); };
  try {
    if (linear_main()) {
      vehicle::Advance(vehicle_, vin_, linear_tire, c.dt, options_, &state_, &workspace_);
    } else {
      vehicle::Advance(vehicle_, vin_, tire, c.dt, options_, &state_, &workspace_);
    }
    if (config_.compare_linear) {
      vehicle::Advance(vehicle_, vin_, linear_tire, c.dt, linear_options_, &linear_state_,
                       &linear_workspace_);
    }
  } catch (const std::exception& e) {
    throw common::InputError(c.inputs->source, 0, "phase '" + c.phase->name + "'",
                             fmt::format("at t = {} s: {}", c.t0, e.what()));
  }
}

void VehicleRig::Integrate(const StepContext& c, std::span<WheelCorner> corners,
                           StepOutcome* outcome) {
  const vehicle::MultiAxleOutput& o = workspace_.start;
  const std::size_t n = vehicle_.axles.size();
  const auto& st = corner_.structure;
  for (std::size_t i = 0; i < n; ++i) {
    for (int side = 0; side < 2; ++side) {
      const std::size_t w = 2 * i + side;
      const double fz = side == 0 ? o.wheels.fz_left[i] : o.wheels.fz_right[i];
      const double alpha = side == 0 ? o.wheels.alpha_left[i] : o.wheels.alpha_right[i];
      const double vx = side == 0 ? o.wheels.speed_left[i] : o.wheels.speed_right[i];
      const double fy = side == 0 ? o.tire.fy_left[i] : o.tire.fy_right[i];
      if (config_.compare_linear) {
        const vehicle::MultiAxleOutput& lo = linear_workspace_.start;
        const double lalpha = side == 0 ? lo.wheels.alpha_left[i] : lo.wheels.alpha_right[i];
        const double lvx = side == 0 ? lo.wheels.speed_left[i] : lo.wheels.speed_right[i];
        // eq. 39 in its small-angle form, V_s = u alpha (the linear model's).
        const double power = std::abs(side == 0 ? lo.tire.fy_left[i] : lo.tire.fy_right[i]) *
                             (lvx * std::abs(lalpha));
        const double load = side == 0 ? lo.wheels.fz_left[i] : lo.wheels.fz_right[i];
        linear_[w].Add(
            wear::WholePatchWear(corner_.wear_law, WholePatchInputOf(corner_, load, power)), power,
            c.dt, st.tread_density, st.tread_width);
      }
      WheelCorner& corner = corners[w];
      if (fz <= kMinLoad) {
        outcome->lifted[w] = 1;
        corner.Rest(c.dt, c.measured_temperature);
        continue;
      }
      tire::TireSlip slip;
      slip.speed = vx;
      slip.slip_angle = alpha;
      if (corner.element_wear()) {
        // Element-wise wear: the patch at the step's start slip angle and load.
        corner.Prepare(fz, 0.0, 0.0);
        corner.Evaluate(slip);
        corner.Advance(c.dt, vx, corner.WheelSpeed(vx, 0.0), c.measured_temperature);
      } else {
        // The step-start forces the vehicle used (its integrator evaluated the tire models
        // at the RK4 stages since).
        ForcesAt at;
        at.load = fz;
        at.forces.fy = fy;
        at.forces.slip_velocity_y = linear_main() ? vx * alpha : vx * std::tan(alpha);
        at.forces.wheel_speed = vx / corner.effective_radius();
        corner.Advance(c.dt, vx, at.forces.wheel_speed, c.measured_temperature, &at);
      }
    }
  }
  outcome->distance += vin_.speed * c.dt;
}

void VehicleRig::Record(const StepContext&, std::span<const WheelCorner>,
                        std::vector<double>* row) const {
  const vehicle::MultiAxleOutput& o = workspace_.start;
  row->insert(row->end(), {vin_.speed * 3.6, vin_.steer / common::kDegToRad, state_.v,
                           state_.r / common::kDegToRad, state_.phi / common::kDegToRad});
  for (std::size_t i = 0; i < vehicle_.axles.size(); ++i) {
    row->insert(row->end(),
                {o.wheels.alpha_left[i] / common::kDegToRad, o.wheels.fz_left[i], o.tire.fy_left[i],
                 o.toe_left[i] / common::kDegToRad, o.wheels.alpha_right[i] / common::kDegToRad,
                 o.wheels.fz_right[i], o.tire.fy_right[i], o.toe_right[i] / common::kDegToRad});
  }
}

void VehicleRig::Finish(std::span<const WheelCorner> corners, RunResult* r) const {
  MultiAxleResult& m = r->multi_axle;
  m.enabled = true;
  m.brush = (corners[0].model().outputs() & tire::kOutputElements) != 0;
  m.linear_compared = config_.compare_linear;
  m.distance = r->total.distance;
  m.target_distance = config_.target_distance;
  m.scale = m.distance > 0 ? m.target_distance / m.distance : 0.0;
  m.wheels.clear();
  for (std::size_t w = 0; w < corners.size(); ++w) {
    LateralWear lw;
    lw.name = wheels_[w].name;
    lw.axle = static_cast<int>(w / 2) + 1;
    lw.left = w % 2 == 0;
    lw.mass = corners[w].whole_patch().mass;
    lw.height = corners[w].whole_patch().height;
    lw.friction_energy = corners[w].whole_patch().friction_energy;
    lw.mass_linear = linear_[w].mass;
    lw.height_linear = linear_[w].height;
    if (corners[w].element_wear()) lw.element_mass = corners[w].tread().mass_lost();
    m.wheels.push_back(lw);
  }
}

}  // namespace tirewear::sim
