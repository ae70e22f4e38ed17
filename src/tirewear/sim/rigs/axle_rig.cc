#include "tirewear/sim/rigs/axle_rig.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "tirewear/common/errors.h"
#include "tirewear/common/root.h"
#include "tirewear/common/units.h"
#include "tirewear/road/iso8608.h"

namespace tirewear::sim {
namespace {

vehicle::RearAxleParams WithTireStiffness(vehicle::RearAxleParams p, double k) {
  p.tire_stiffness = k;
  return p;
}

constexpr double kSide[2] = {+1.0, -1.0};  // left wheel at y > 0, right at y < 0

}  // namespace

road::RoadProfile BuildRoad(const RoadConfig& r) {
  switch (r.type) {
    case RoadType::kFlat:
      return road::FlatRoad(r.length);
    case RoadType::kCsv:
      if (!r.measured) {
        throw common::InputError(r.file, 0, "road.file", "the measured road profile is not loaded");
      }
      return *r.measured;
    case RoadType::kIso8608:
      break;
  }
  road::Iso8608Params p;
  p.road_class = static_cast<road::RoadClass>(r.road_class);
  p.length = r.length;
  p.step = r.step;
  p.seed = static_cast<std::uint64_t>(r.seed);
  p.coherence = r.coherence;
  p.num_waves = r.num_waves;
  return road::GenerateIso8608(p);
}

AxleRig::AxleRig(const AxleConfig& axle, road::RoadProfile road, double tire_stiffness,
                 const SimulationConfig& simulation, double wheel_inertia)
    : axle_(WithTireStiffness(axle.params, tire_stiffness)),
      road_(std::move(road)),
      simulation_(simulation),
      wheel_{DemandWheel(wheel_inertia), DemandWheel(wheel_inertia)} {
  longitudinal_.equivalent_mass = axle.inertia_mass;
  longitudinal_.driven_wheels = 2;
  longitudinal_.road_load_f0 = axle.resistance;
  longitudinal_.road_load_f2 = 0.5 * axle.air_density * axle.drag_area;
  drive_ = axle.drive;
  shaft_k_ = axle.half_shaft_stiffness;
  shaft_c_ = axle.half_shaft_damping;
  wheel_inertia_ = wheel_inertia;
  mass_ = axle.inertia_mass;
  if (drive_ == AxleDrive::kHalfShaft && !(mass_ > 0)) {
    throw std::invalid_argument("axle.inertia_mass_kg must be > 0 with drive = \"half_shaft\"");
  }
  const double half_track = axle.params.half_track;
  wheels_ = {WheelDecl{"left", 0.0, half_track}, WheelDecl{"right", 0.0, -half_track}};
  static const char* const kWheelColumns[] = {"fz_n",
                                              "fx_n",
                                              "fy_n",
                                              "slip_ratio",
                                              "slip_angle_deg",
                                              "toe_arcmin",
                                              "camber_arcmin",
                                              "travel_mm",
                                              "friction_power_w",
                                              "surface_temperature_c",
                                              "cumulative_mass_g"};
  channels_ = {"speed_kmh", "road_left_mm", "road_right_mm", "body_heave_mm", "roll_deg"};
  for (const char* side : {"left_", "right_"}) {
    for (const char* w : kWheelColumns) channels_.push_back(std::string(side) + w);
  }
}

void AxleRig::BeginPhase(const StepContext& c, std::span<WheelCorner> corners) {
  if (drive_ == AxleDrive::kHalfShaft && radius0_ == 0.0) {
    // R_e,0: the effective radius at the static load and static camber (the imposed Omega_d
    // is V_profile / R_e,0, so that a wheel rolling freely at the static load keeps the
    // profile's speed).
    corners[0].Prepare(axle_.static_wheel_load(), axle_.params().camber0, 0.0);
    radius0_ = corners[0].effective_radius();
  }
  // Multi-rate: the patch is solved every patch_every steps and held in between.
  // In double first: a patch step far above the step (or a tiny dt) must not overflow the
  // integer; beyond the phase's step count the patch is solved once, at the first step.
  const double every = std::round(simulation_.patch_time_step / c.dt);
  const double most = static_cast<double>(c.steps);
  if (!(every > 1.0)) {
    patch_every_ = 1;  // also NaN
  } else if (every >= most) {
    patch_every_ = std::max<std::int64_t>(1, c.steps);
  } else {
    patch_every_ = static_cast<std::int64_t>(every);
  }
  for (int w = 0; w < 2; ++w) {
    heights_[w] = road_.MeanHeight(w, x_, half_length_[w]);
    if (!road_started_) last_height_[w] = heights_[w];
  }
  road_started_ = true;
}

void AxleRig::Kinematics(const StepContext& c, std::span<WheelCorner>) {
  const PhaseInputs& in = *c.inputs;
  v_ = in.Speed(c.tm);
  if (!(v_ >= 0)) {
    throw common::InputError(in.source, 0, "phase '" + c.phase->name + "'",
                             fmt::format("speed must be >= 0 at t = {} s", c.tm));
  }
  if (drive_ == AxleDrive::kHalfShaft) {
    omega_d_ = v_ / radius0_;
    if (!rolling_ && v_ >= kMinRollingSpeed) {
      // Starts rolling freely at the profile's speed, the half shafts untwisted.
      rolling_ = true;
      speed_ = v_;
      omega_ = {omega_d_, omega_d_};
      twist_ = {0.0, 0.0};
    } else if (rolling_ && (v_ < kMinRollingSpeed || speed_ < kMinRollingSpeed)) {
      rolling_ = false;  // the profile (or the axle) has stopped: the axle stands again
    }
    if (rolling_) v_ = speed_;
  }
  x_ += v_ * c.dt;
  for (int w = 0; w < 2; ++w) {
    heights_[w] = road_.MeanHeight(w, x_, half_length_[w]);
    rates_[w] = (heights_[w] - last_height_[w]) / c.dt;
    last_height_[w] = heights_[w];
  }
  ax_ = axle_.Evaluate(heights_, rates_);
  const double accel = (in.Speed(c.t1) - in.Speed(c.t0)) / c.dt;
  demand_ = vehicle::DrumForceDemand(longitudinal_, v_, accel);
  for (int w = 0; w < 2; ++w) {
    fz_[w] = ax_.vertical_load[w];
    toe_[w] = axle_.Toe(ax_.travel[w], last_fx_[w], last_fy_out_[w]);
    camber_[w] = axle_.Camber(ax_.travel[w], last_fx_[w], last_fy_out_[w]);
    alpha_[w] = kSide[w] * toe_[w];
    gamma_[w] = kSide[w] * camber_[w];
    lifted_[w] = fz_[w] <= kMinLoad;
    standing_[w] = v_ < kMinRollingSpeed || lifted_[w];
  }
}

void AxleRig::HalfShaftStep(const StepContext& c, std::span<WheelCorner> corners) {
  const double h = c.dt * static_cast<double>(patch_every_);
  const double i_h = wheel_inertia_ / h;         // [N m s]
  const double shaft = shaft_k_ * h + shaft_c_;  // d T_hs / d(Omega_d - Omega) [N m s]
  double fx_sum = 0.0, stiff = 0.0;              // sum F_x [N], -d(sum F_x)/dV [N s/m]
  for (int w = 0; w < 2; ++w) {
    // T_hs at Omega_{n+1} = Omega: k (theta_n + h (Omega_d - Omega)) + c (Omega_d - Omega).
    auto torque = [&](double omega) { return shaft_k_ * twist_[w] + shaft * (omega_d_ - omega); };
    if (lifted_[w]) {
      // No tire force: I (Omega - Omega_n)/h = T_hs(Omega), linear in Omega.
      omega_[w] = (i_h * omega_[w] + shaft_k_ * twist_[w] + shaft * omega_d_) / (i_h + shaft);
      twist_[w] += h * (omega_d_ - omega_[w]);
      held_fx_[w] = 0.0;
      continue;
    }
    WheelCorner& corner = corners[w];
    corner.Prepare(fz_[w], gamma_[w], 0.0);
    const double vx = v_ * std::cos(toe_[w]);
    const double re = corner.effective_radius();
    const double m_rr = corner.RollingMoment(vx);
    const double omega_n = omega_[w];
    const double omega_lock = kLockSlipOffset * vx / re;
    auto kappa_of = [&](double omega) {
      return omega <= omega_lock ? -1.0 + kLockSlipOffset : omega * re / vx - 1.0;
    };
    auto fx_at = [&](double omega) {
      tire::TireSlip slip;
      slip.speed = vx;
      slip.slip_ratio = kappa_of(omega);
      slip.slip_angle = alpha_[w];
      return corner.Evaluate(slip).fx;
    };
    // R(Omega) = I (Omega - Omega_n)/h - T_hs(Omega) + M_rr + F_x R_e [N m]: increasing in
    // Omega wherever dF_x/dkappa > -(I/h + k h + c) V / R_e^2 (always on the stable side).
    auto residual = [&](double omega) {
      return i_h * (omega - omega_n) - torque(omega) + m_rr + fx_at(omega) * re;
    };
    const double tol = simulation_.slip_force_tolerance * re;  // [N m]
    const double c_guess = slope_[w] > 0 ? slope_[w] : 29.0 * std::max(fz_[w], kMinLoad);
    double w1 = std::max(omega_n, 0.0);
    double r1 = residual(w1);
    double omega = w1;
    if (std::abs(r1) > tol) {
      double step = -r1 / (i_h + shaft + c_guess * re * re / vx);
      bool found = false;
      for (int i = 0; i < 200 && !found; ++i) {
        double w2 = w1 + step;
        if (w2 <= 0.0) {
          const double r0 = residual(0.0);
          if (r0 >= 0) {  // the wheel stops turning (locks): complementarity, no reversal
            omega = 0.0;
            found = true;
            break;
          }
          w2 = 0.0;
          const common::RootResult root =
              common::FindRootBrent(residual, w2, w1, r0, r1, 1e-14 * w1, tol);
          omega = root.x;
          found = true;
          break;
        }
        const double r2 = residual(w2);
        if (std::abs(r2) <= tol) {
          omega = w2;
          found = true;
        } else if ((r2 > 0) != (r1 > 0)) {
          const bool up = w1 < w2;
          const common::RootResult root =
              common::FindRootBrent(residual, up ? w1 : w2, up ? w2 : w1, up ? r1 : r2,
                                    up ? r2 : r1, 1e-14 * (w1 + w2), tol);
          omega = root.x;
          found = true;
        } else {
          w1 = w2;
          r1 = r2;
          step *= 2.0;
        }
      }
      if (!found) {
        throw std::runtime_error(fmt::format(
            "half-shaft drive: no bracket for the wheel's implicit step (Omega_n = {} rad/s)",
            omega_n));
      }
    }
    // The step's slip and force; the local slip stiffness by a small secant for the next
    // step's start and for the linearly implicit speed update.
    const double kappa = kappa_of(omega);
    const double dk = 1e-4;
    const double f_plus = fx_at(omega + dk * vx / re);
    const double fx = fx_at(omega);  // leaves the corner evaluated at the step's slip
    const double secant = (f_plus - fx) / dk;
    if (secant > 0) slope_[w] = secant;
    slip_[w].kappa = kappa;
    omega_[w] = omega;
    twist_[w] += h * (omega_d_ - omega);
    held_fx_[w] = fx;
    fx_sum += fx;
    // dF_x/dV at fixed Omega: -(dF_x/dkappa) (1 + kappa) / V.
    if (secant > 0) stiff += secant * (1.0 + kappa) / v_;
  }
  // m (V_{n+1} - V_n)/h = sum F_x - D(V), linearly implicit in the tires' dependence on V.
  const double drag = longitudinal_.road_load_f0 + longitudinal_.road_load_f2 * v_ * v_;
  speed_ = std::max(0.0, v_ + h * (fx_sum - drag) / (mass_ + h * stiff));
}

void AxleRig::TireForces(const StepContext& c, std::span<WheelCorner> corners,
                         StepOutcome* outcome) {
  if (drive_ == AxleDrive::kHalfShaft) {
    if (!rolling_) return;
    if (c.index % patch_every_ == 0 || !patch_valid_[0] || !patch_valid_[1]) {
      HalfShaftStep(c, corners);
      patch_valid_ = {true, true};
    }  // between patch solves the solution (slip, evaluated patch) is held, as below
    return;
  }
  for (int w = 0; w < 2; ++w) {
    if (standing_[w]) continue;
    if (c.index % patch_every_ == 0 || !patch_valid_[w]) {
      WheelCorner& corner = corners[w];
      corner.Prepare(fz_[w], gamma_[w], 0.0);
      // Quasi-static while the grip carries the demand, else wheel dynamics over the patch
      // interval (sim/wheel_spin.h DemandWheel); M_rr = RRC(V) F_z R_e [N m].
      const double vx = v_ * std::cos(toe_[w]);
      const double m_rr = corner.RollingMoment(vx);
      const DemandWheel::Result r =
          wheel_[w].Solve(corner, c.dt * static_cast<double>(patch_every_), vx, alpha_[w], demand_,
                          m_rr, simulation_.slip_force_tolerance);
      slip_[w].kappa = r.kappa;
      held_saturated_[w] = r.saturated;
      held_shortfall_[w] = r.shortfall;
      patch_valid_[w] = true;
    }
    if (held_saturated_[w]) {
      outcome->saturated[w] = 1;
      outcome->shortfall[w] = held_shortfall_[w];
    }
  }
}

void AxleRig::Integrate(const StepContext& c, std::span<WheelCorner> corners,
                        StepOutcome* outcome) {
  for (int w = 0; w < 2; ++w) {
    WheelCorner& corner = corners[w];
    if (lifted_[w]) outcome->lifted[w] = 1;
    if (standing_[w]) {
      corner.Rest(c.dt, c.measured_temperature);
      slip_[w].kappa = 0.0;
      wheel_[w].Stand();
      held_saturated_[w] = false;
      fx_[w] = fy_[w] = fric_[w] = 0.0;
      // A lifted wheel behind a half shaft keeps its own (held) rotation state.
      if (!(drive_ == AxleDrive::kHalfShaft && rolling_)) patch_valid_[w] = false;
    } else {
      const double vx = v_ * std::cos(toe_[w]);
      const CornerStep st =
          corner.Advance(c.dt, vx, corner.WheelSpeed(vx, slip_[w].kappa), c.measured_temperature);
      fx_[w] = corner.forces().fx;
      fy_[w] = corner.forces().fy;
      fric_[w] = st.friction_power;
      half_length_[w] = corner.contact_half_length();
    }
    last_fx_[w] = fx_[w];
    last_fy_out_[w] = kSide[w] * fy_[w];
  }
  axle_.Advance(c.dt, heights_, rates_);
  outcome->distance += v_ * c.dt;
}

void AxleRig::Record(const StepContext&, std::span<const WheelCorner> corners,
                     std::vector<double>* row) const {
  const auto& st = axle_.state();
  row->insert(row->end(), {v_ * 3.6, heights_[0] * 1e3, heights_[1] * 1e3, st.body_heave * 1e3,
                           st.roll / common::kDegToRad});
  for (int w = 0; w < 2; ++w) {
    const WheelCorner& c = corners[w];
    row->insert(
        row->end(),
        {fz_[w], fx_[w], fy_[w], slip_[w].kappa, alpha_[w] / common::kDegToRad,
         toe_[w] / common::kArcminToRad, camber_[w] / common::kArcminToRad, ax_.travel[w] * 1e3,
         fric_[w], common::KelvinToCelsius(c.temperatures().surface), c.tread().mass_lost() * 1e3});
  }
}

}  // namespace tirewear::sim
