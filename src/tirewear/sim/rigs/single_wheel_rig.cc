#include "tirewear/sim/rigs/single_wheel_rig.h"

#include <fmt/format.h>

#include <cmath>

#include "tirewear/common/errors.h"
#include "tirewear/common/units.h"

namespace tirewear::sim {

SingleWheelRig::SingleWheelRig() {
  wheels_ = {WheelDecl{"tire", 0.0, 0.0}};
  channels_ = {"speed_kmh",
               "slip_ratio",
               "slip_angle_deg",
               "fx_n",
               "fy_n",
               "load_n",
               "friction_power_w",
               "surface_temperature_c",
               "bulk_temperature_c",
               "gas_temperature_c",
               "pressure_kpa",
               "hardness_shore_a",
               "wear_rate_mg_per_s",
               "cumulative_mass_g",
               "sliding_fraction"};
}

void SingleWheelRig::Kinematics(const StepContext& c, std::span<WheelCorner>) {
  const PhaseInputs& in = *c.inputs;
  v_ = in.Speed(c.tm);
  load_ = in.Load(c.tm);
  camber_ = in.Camber(c.tm);
  alpha_in_ = in.SlipAngle(c.tm);
  alpha_ = alpha_in_;
  if (!(v_ >= 0) || !(load_ >= 0)) {
    throw common::InputError(in.source, 0, "phase '" + c.phase->name + "'",
                             fmt::format("speed and load must be >= 0 at t = {} s", c.tm));
  }
  // A load at or below kMinLoad lifts the wheel off the drum or track: no contact, it cools
  // like a standing wheel, and the loop reports wheel_lift.
  lifted_ = load_ <= kMinLoad;
  rolling_ = v_ >= kMinRollingSpeed && !lifted_;
  fx_ = fy_ = kappa_out_ = fric_ = wear_rate_ = sliding_ = 0.0;
}

void SingleWheelRig::Integrate(const StepContext& c, std::span<WheelCorner> corners,
                               StepOutcome* outcome) {
  WheelCorner& corner = corners[0];
  if (lifted_) outcome->lifted[0] = 1;
  if (!rolling_) {
    corner.Rest(c.dt, c.measured_temperature);
    kappa_ = 0.0;
    return;
  }
  const CornerStep st =
      corner.Advance(c.dt, v_, corner.WheelSpeed(v_, kappa_), c.measured_temperature);
  fx_ = corner.forces().fx;
  fy_ = corner.forces().fy;
  fric_ = st.friction_power;
  wear_rate_ = st.wear_rate;
  sliding_ = corner.sliding_fraction();
  kappa_out_ = kappa_;
  outcome->distance += v_ * c.dt;
}

void SingleWheelRig::Record(const StepContext&, std::span<const WheelCorner> corners,
                            std::vector<double>* row) const {
  const WheelCorner& corner = corners[0];
  const auto& th = corner.temperatures();
  row->insert(row->end(),
              {v_ * 3.6, kappa_out_, alpha_ / common::kDegToRad, fx_, fy_, load_, fric_,
               common::KelvinToCelsius(th.surface), common::KelvinToCelsius(th.bulk),
               common::KelvinToCelsius(th.gas), corner.pressure() / 1e3, corner.hardness(),
               wear_rate_ * 1e6, corner.tread().mass_lost() * 1e3, sliding_});
}

}  // namespace tirewear::sim
