#include "tirewear/sim/rigs/car_rig.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tirewear/common/errors.h"
#include "tirewear/common/units.h"
#include "tirewear/sim/runner.h"

namespace tirewear::sim {

namespace {

constexpr const char* kWheelNames[vehicle::kCarWheels] = {"front_left", "front_right", "rear_left",
                                                          "rear_right"};
/// Slip of the central differences that measure the small-slip stiffnesses at SetUp: well
/// inside the brush tire's linear range (sliding starts near kappa ~ 3 mu F_z / C_kappa ~ 0.03).
constexpr double kSlipProbe = 1e-4;
/// Speed of that measurement [m/s] (the brush patch's small-slip stiffness does not depend on it).
constexpr double kProbeSpeed = 20.0;

}  // namespace

CornerConfig PassengerTireEstimate() {
  CornerConfig c;
  c.tire_model = TireModelKind::kBrush;
  c.tire_name = "205/55 R16 (estimate)";
  c.structure.unloaded_radius = 0.3159;        // 16 in rim / 2 + 0.55 x 205 mm
  c.structure.tread_width = 0.165;             // ESTIMATE: ~0.8 of the 205 mm section
  c.structure.tread_depth = 8.0e-3;            // ESTIMATE: new passenger tread
  c.structure.tread_density = 1150.0;          // docs/model_reference.md, typical tread rubber
  c.structure.net_to_gross = 0.72;             // ESTIMATE: summer tread pattern
  c.structure.vertical_stiffness_base = 80e3;  // ESTIMATE [N/m]
  c.structure.vertical_stiffness_per_pressure = 0.55;  // ESTIMATE: 218 kN/m at 250 kPa
  c.structure.crown_drop = 4.0e-3;                     // ESTIMATE
  c.structure.contact_length = tire::ContactLengthModel::kSwift;
  c.structure.contact_length_sqrt = 0.60147;    // TNO MF 6.1 sample tire's Q_RA1 (ESTIMATE)
  c.structure.contact_length_linear = 0.81974;  // its Q_RA2 (ESTIMATE)
  c.structure.num_strips = 8;
  c.patch.num_elements = 12;
  c.inflation_pressure = 250e3;  // ESTIMATE: a C-segment placard front pressure, 2.5 bar
  c.rrc_0 = 0.009;               // ESTIMATE: EU label class C ~ 0.008-0.0095
  c.rrc_1 = 0.00005;
  c.wheel_inertia = 0.9;  // ESTIMATE: 205/55 R16 tire ~ 8.5 kg as a ring + steel rim
  // Carcass compliance of the rear-axle scenario's passenger tire (ESTIMATE fitted there to
  // the TNO MF 6.1 sample tire's K_x and K_y, docs/tire_fit.md).
  c.carcass_stiffness = 1575e6;
  c.carcass_stiffness_y = 2435e6;
  c.carcass_slip_stiffness_x = 937.5e3;
  c.carcass_slip_stiffness_y = 259.1e3;
  c.friction.model = tire::FrictionModel::kConstant;
  c.friction.mu_constant = 1.0;  // ESTIMATE: dry asphalt
  c.rubber.hardness_temperature = {273.15, 293.15, 323.15, 353.15, 383.15};
  c.rubber.hardness_shore_a = {70.0, 66.0, 63.0, 61.0, 60.0};  // ESTIMATE (rear-axle tire)
  c.thermal.surface_heat_capacity = 400.0;  // ESTIMATES of the rear-axle passenger tire
  c.thermal.bulk_heat_capacity = 4000.0;
  c.thermal.gas_heat_capacity = 1500.0;
  c.thermal.friction_heat_fraction = 0.5;
  c.thermal.hysteresis_bulk_fraction = 0.6;
  c.thermal.air_conductance_static = 3.0;
  c.thermal.air_conductance_speed = 2.0;
  c.thermal.road_conductance = 2.0;
  c.thermal.surface_bulk_conductance = 40.0;
  c.thermal.bulk_gas_conductance = 10.0;
  c.thermal.gas_ambient_conductance = 5.0;
  c.wear_law.kind = wear::WearLawKind::kPowerLaw;
  c.wear_law.power_law_k1 = 0.0;  // uncalibrated: the calibration sets it
  c.wear_law.power_law_k2 = 1.74;
  return c;
}

CarRig::CarRig(const CarConfig& config, const CornerConfig& corner,
               const SimulationConfig& simulation)
    : config_(config),
      wheel_inertia_(corner.wheel_inertia),
      tolerance_(simulation.slip_force_tolerance),
      car_(config.vehicle),
      spin_{WheelSpin(corner.wheel_inertia), WheelSpin(corner.wheel_inertia),
            WheelSpin(corner.wheel_inertia), WheelSpin(corner.wheel_inertia)} {
  config_.driver.Validate();
  for (int i = 0; i < vehicle::kCarWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    wheels_.push_back(WheelDecl{kWheelNames[i], car_.wheel_x()[k], car_.wheel_y()[k]});
  }
  channels_ = {"speed_kmh",
               "target_speed_kmh",
               "ax_ms2",
               "ay_ms2",
               "yaw_rate_degs",
               "steer_deg",
               "road_wheel_angle_deg",
               "lateral_offset_m",
               "heading_error_deg",
               "distance_m",
               "curvature_1pm",
               "grade_pct",
               "roll_deg",
               "pitch_deg",
               "torque_demand_nm"};
  static const char* const kWheelColumns[] = {"fz_n",
                                              "fx_n",
                                              "fy_n",
                                              "slip_ratio",
                                              "slip_angle_deg",
                                              "drive_torque_nm",
                                              "brake_torque_nm",
                                              "friction_power_w",
                                              "surface_temperature_c",
                                              "cumulative_mass_g"};
  for (const char* w : kWheelNames) {
    for (const char* col : kWheelColumns) channels_.push_back(std::string(w) + "_" + col);
  }
}

void CarRig::SetUp(std::span<WheelCorner> corners) {
  if (corners.size() != vehicle::kCarWheels) {
    throw std::invalid_argument(
        fmt::format("car rig: needs 4 wheel corners, got {}", corners.size()));
  }
  const std::array<double, vehicle::kCarWheels> loads = car_.StaticLoads(0.0);
  std::array<vehicle::WheelKinematics, vehicle::kCarWheels> kin{};
  car_.Kinematics(vehicle::CarState{}, vehicle::CarInputs{}, &kin);
  double radius = 0.0;
  std::array<double, vehicle::kCarWheels> c_alpha{};
  for (int i = 0; i < vehicle::kCarWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    WheelCorner& corner = corners[k];
    corner.Prepare(loads[k], kin[k].camber, 0.0);
    radius += 0.25 * corner.effective_radius();
    auto eval = [&](double kappa, double alpha) {
      tire::TireSlip slip;
      slip.speed = kProbeSpeed;
      slip.slip_ratio = kappa;
      slip.slip_angle = alpha;
      return corner.Evaluate(slip);
    };
    const double fx_p = eval(kSlipProbe, 0.0).fx, fx_m = eval(-kSlipProbe, 0.0).fx;
    const double fy_p = eval(0.0, kSlipProbe).fy, fy_m = eval(0.0, -kSlipProbe).fy;
    const double ck = (fx_p - fx_m) / (2.0 * kSlipProbe);
    const double ca = -(fy_p - fy_m) / (2.0 * kSlipProbe);
    if (!(ck > 0) || !(ca > 0)) {
      throw std::runtime_error(
          fmt::format("car rig: the {} tire has no positive small-slip stiffness (C_kappa = {} N, "
                      "C_alpha = {} N/rad at {} N)",
                      kWheelNames[i], ck, ca, loads[k]));
    }
    slip_per_load_[k] = ck / loads[k];
    corner_per_load_[k] = ca / loads[k];
    c_alpha[k] = ca;
  }
  radius0_ = radius;
  // K_us = (W_f/C_f - W_r/C_r)/g (Gillespie ch. 6), axle loads and axle cornering stiffnesses.
  const double wf = loads[0] + loads[1], wr = loads[2] + loads[3];
  const double cf = c_alpha[0] + c_alpha[1], cr = c_alpha[2] + c_alpha[3];
  understeer_gradient_ = (wf / cf - wr / cr) / common::kGravity;
  vehicle::DriverCarModel model;
  const vehicle::CarParams& p = car_.params();
  model.mass = p.mass;
  model.equivalent_mass = p.mass + vehicle::kCarWheels * wheel_inertia_ / (radius0_ * radius0_);
  model.drag_area = p.drag_area;
  model.air_density = p.air_density;
  model.wheelbase = p.wheelbase;
  model.wheel_radius = radius0_;
  model.understeer_gradient = understeer_gradient_;
  driver_ = std::make_unique<vehicle::Driver>(config_.driver, model);
}

void CarRig::BeginPhase(const StepContext& c, std::span<WheelCorner>) {
  if (c.phase == nullptr || !c.phase->route) {
    throw common::InputError("", 0, "phase '" + (c.phase ? c.phase->name : std::string()) + "'",
                             "a car phase needs a route (drive cycle, route file, GPS track "
                             "or generator)");
  }
  route_ = c.phase->route.get();
  try {
    route_->Validate();
  } catch (const std::invalid_argument& e) {
    throw common::InputError(route_->source, 0, "phase '" + c.phase->name + "'.route", e.what());
  }
  // Each phase starts on its route's start, at its initial target speed, straight and level.
  state_ = vehicle::CarState{};
  state_.u = route_->SpeedAt(0.0);
  state_.pitch = car_.SteadyPitch(common::kGravity * std::sin(std::atan(route_->GradeAt(0.0))));
  driver_->Reset();
  car_rolling_ = state_.u >= kMinRollingSpeed;
  for (int i = 0; i < vehicle::kCarWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    spin_[k].Reset(state_.u / radius0_);
    rolling_[k] = false;
  }
}

void CarRig::Kinematics(const StepContext& c, std::span<WheelCorner>) {
  command_ = driver_->Command(*route_, c.t0, c.dt, state_);
  // The wheels see the car at its predicted step end (PassengerCar::Advance with `at`).
  predicted_ = car_.Predict(state_, c.dt);
  car_.Kinematics(predicted_, vehicle::CarInputs{command_.steer, command_.grade}, &kin_);
  bool limited = false;
  torque_ = car_.SplitTorque(command_.torque, state_.u, radius0_, &limited);
  if (limited) ++limited_steps_;
}

void CarRig::TireForces(const StepContext& c, std::span<WheelCorner> corners,
                        StepOutcome* outcome) {
  start_ = state_;
  const vehicle::CarInputs in{command_.steer, command_.grade};
  std::array<vehicle::WheelForce, vehicle::kCarWheels> forces{};
  const bool was_rolling = car_rolling_;
  car_rolling_ = state_.u >= kMinRollingSpeed;
  for (int i = 0; i < vehicle::kCarWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const vehicle::WheelKinematics& w = kin_[k];
    WheelCorner& corner = corners[k];
    const bool lifted = w.load <= kMinLoad;
    if (lifted) outcome->lifted[k] = 1;
    const bool roll = car_rolling_ && !lifted && w.vx >= kMinRollingSpeed;
    const bool starts = roll && !(rolling_[k] && was_rolling);
    rolling_[k] = roll;
    vehicle::WheelForce& f = forces[k];
    if (roll) {
      corner.Prepare(w.load, w.camber, 0.0);
      // A wheel that starts rolling starts free rolling: Omega = V_x / R_e.
      if (starts) spin_[k].Reset(w.vx / corner.effective_radius());
      const double m_rr = corner.RollingMoment(w.vx);
      const SpinStep st =
          spin_[k].Advance(corner, c.dt, w.vx, w.slip_angle,
                           WheelTorque{torque_[k].drive, torque_[k].brake}, m_rr, tolerance_);
      f.fx = st.fx;
      f.fy = corner.forces().fy;
      kappa_[k] = st.kappa;
      if (st.locked) {
        outcome->saturated[k] = 1;
        outcome->shortfall[k] = std::abs(torque_[k].brake / corner.effective_radius() + st.fx);
      }
      f.slip_stiffness = slip_per_load_[k] * w.load;
      f.cornering_stiffness = corner_per_load_[k] * w.load;
    } else {
      // Kinematic creep: rolling without slip, the torques and the rolling resistance passed
      // straight to the body (rolling resistance at the static RRC polynomial's V = 0 value).
      kappa_[k] = 0.0;
      if (!lifted) {
        const double rrc = corner.config().rrc_0;
        f.fx = (torque_[k].drive - torque_[k].brake) / radius0_ - rrc * w.load;
      }
      f.fy = 0.0;
    }
    fx_[k] = f.fx;
    fy_[k] = f.fy;
  }
  body_ = car_.Advance(c.dt, in, forces, predicted_, &state_);
  if (!car_rolling_) {
    // Kinematic steering while creeping: no tire side slip (Gillespie ch. 6, low-speed turning).
    const vehicle::CarParams& p = car_.params();
    state_.r = state_.u * std::tan(command_.steer) / p.wheelbase;
    state_.v = p.b() * state_.r;
  }
  for (double q : {state_.u, state_.v, state_.r, state_.roll, state_.pitch}) {
    if (!std::isfinite(q)) {
      throw std::runtime_error(
          fmt::format("car rig: the car's state is not finite at t = {} s", c.t1));
    }
  }
}

void CarRig::Integrate(const StepContext& c, std::span<WheelCorner> corners, StepOutcome* outcome) {
  for (int i = 0; i < vehicle::kCarWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    WheelCorner& corner = corners[k];
    if (rolling_[k]) {
      const CornerStep st =
          corner.Advance(c.dt, kin_[k].vx, spin_[k].omega(), c.measured_temperature);
      power_[k] = st.friction_power;
    } else {
      corner.Rest(c.dt, c.measured_temperature);
      power_[k] = 0.0;
    }
  }
  driver_->Advance(*route_, c.dt, start_, state_, command_);
  outcome->distance += 0.5 * (start_.u + state_.u) * c.dt;
  // Tracking errors (issue 12 item 2): speed against the target at the step end, lateral
  // offset from the path, over every step of the rolling phases.
  const double ev = std::abs(state_.u - route_->SpeedAt(c.t1));
  const double ey = std::abs(driver_->path().e_y);
  speed_sq_ += ev * ev;
  lateral_sq_ += ey * ey;
  speed_max_ = std::max(speed_max_, ev);
  lateral_max_ = std::max(lateral_max_, ey);
  ++samples_;
}

void CarRig::Record(const StepContext& c, std::span<const WheelCorner> corners,
                    std::vector<double>* row) const {
  const vehicle::PathState& path = driver_->path();
  const double deg = 1.0 / common::kDegToRad;
  row->insert(row->end(),
              {state_.u * 3.6, route_->SpeedAt(c.t1) * 3.6, body_.ax, body_.ay, state_.r * deg,
               command_.steer * car_.params().steering_ratio * deg, command_.steer * deg, path.e_y,
               path.e_psi * deg, path.s, command_.curvature, command_.grade * 100.0,
               state_.roll * deg, state_.pitch * deg, command_.torque});
  for (int i = 0; i < vehicle::kCarWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const WheelCorner& corner = corners[k];
    row->insert(row->end(), {kin_[k].load, fx_[k], fy_[k], kappa_[k], kin_[k].slip_angle * deg,
                             torque_[k].drive, torque_[k].brake, power_[k],
                             common::KelvinToCelsius(corner.temperatures().surface),
                             corner.tread().mass_lost() * 1e3});
  }
}

void CarRig::Finish(std::span<const WheelCorner>, RunResult* result) const {
  CarResult& r = result->car;
  r.enabled = true;
  r.mass = car_.params().mass;
  const std::array<double, vehicle::kCarWheels> loads = car_.StaticLoads(0.0);
  r.static_load.assign(loads.begin(), loads.end());
  const double n = samples_ > 0 ? static_cast<double>(samples_) : 1.0;
  r.speed_rms_error = std::sqrt(speed_sq_ / n);
  r.max_speed_error = speed_max_;
  r.lateral_rms_error = std::sqrt(lateral_sq_ / n);
  r.max_lateral_error = lateral_max_;
}

}  // namespace tirewear::sim
