// The calibrated passenger car checked on what it was not fitted to (issue 12 item 6). The
// compound's wear coefficient was fitted to one figure, the review mean of 110 mg/km per car on
// the R117 route; the checks below compare the same car and tire with other published figures and
// dependence laws, and report what comes out (docs/passenger_car.md, "checks not fitted").
//
// With the energy law (docs/wear.md) the worn volume is e_f times the friction energy, so the
// wear rate of a tire is e_f times its patch friction power at every operating point: the trends
// below are those of the friction power of the scenario's brush tire, with e_f as calibrated.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tirewear/common/root.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/sim/wheel_corner.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear {
namespace {

sim::Scenario CarScenario() {
  return io::ReadScenarioFile(std::string(TIREWEAR_SOURCE_DIR) +
                              "/scenarios/passenger_car_r117_route.toml");
}

constexpr double kSpeed = 80.0 / 3.6;  // [m/s], a drum test speed

// Friction power [W] of the car's tire at load fz [N] with the lateral (or longitudinal) force
// |F| = utilisation x F_z, the slip solved for it by Brent's method.
double PowerAt(const sim::CornerConfig& config, double fz, double utilisation, bool lateral) {
  sim::WheelCorner corner(config);
  corner.Prepare(fz, 0.0, 0.0);
  auto force = [&](double slip) {
    tire::TireSlip s;
    s.speed = kSpeed;
    if (lateral) {
      s.slip_angle = slip;
    } else {
      s.slip_ratio = slip;
    }
    const tire::TireForces& f = corner.Evaluate(s);
    return std::abs(lateral ? f.fy : f.fx) - utilisation * fz;
  };
  const double hi = 0.15;  // [rad] or [-]: past the slip of 0.4 F_z on a dry road
  const common::RootResult r =
      common::FindRootBrent(force, 1e-6, hi, force(1e-6), force(hi), 1e-12, 1e-6 * fz);
  force(r.x);
  return corner.forces().patch->friction_power;
}

double Slope(double x0, double y0, double x1, double y1) {
  return std::log(y1 / y0) / std::log(x1 / x0);
}

// Schlaefle et al., "Influence of the load and inflation pressure on tyre particle emission",
// Atmosphere 2024, 15, 502 (drum tests): the emission rises linearly with the vertical load at
// constant grip utilisation. Checked at F_y / F_z = 0.2 from 2,500 to 5,500 N (the car's static
// loads are 3,560-4,530 N): the log-log slope of the wear rate against the load is 1 for
// "linearly"; the band 0.8-1.2 is our reading of the word.
TEST(PassengerCompoundCheck, WearRisesLinearlyWithLoadAtConstantGripUtilisation) {
  const sim::CornerConfig c = CarScenario().corner;
  const std::vector<double> loads = {2500.0, 3500.0, 4500.0, 5500.0};
  std::vector<double> p;
  for (double fz : loads) p.push_back(PowerAt(c, fz, 0.2, true));
  for (std::size_t i = 1; i < p.size(); ++i) EXPECT_GT(p[i], p[i - 1]) << loads[i];
  const double slope = Slope(loads.front(), p.front(), loads.back(), p.back());
  RecordProperty("load_slope", std::to_string(slope));
  EXPECT_GT(slope, 0.8);
  EXPECT_LT(slope, 1.2);
}

// Schlaefle et al., "Tyre particle emission ...", Atmosphere 2023, 14, 1780: the emission rises
// steeply, about to the fourth order, with the lateral force, and lateral far more than
// longitudinal. Checked at 4,000 N: the log-log slope of the wear rate against F_y between
// F_y / F_z = 0.1 and 0.4 lies in 3-5 ("about fourth order", our band).
// KNOWN GAP (ctest label known_gap, issue 12): the brush tire's friction power rises only as
// about F_y^2 over this range (measured 2.05), and the energy law inherits that order. Why
// the brush's order is this low is not established (the carcass compliance in series with the
// tread is suspected, not verified); a law with an exponent on the friction power (power_law)
// could raise it, which one calibration figure cannot fix on its own.
TEST(PassengerCompoundCheckKnownGap, WearRisesAboutToTheFourthPowerOfTheLateralForce) {
  const sim::CornerConfig c = CarScenario().corner;
  const double fz = 4000.0;
  const std::vector<double> u = {0.1, 0.2, 0.3, 0.4};
  std::vector<double> p;
  for (double x : u) p.push_back(PowerAt(c, fz, x, true));
  for (std::size_t i = 1; i < p.size(); ++i) EXPECT_GT(p[i], p[i - 1]) << u[i];
  const double slope = Slope(u.front(), p.front(), u.back(), p.back());
  RecordProperty("lateral_force_slope", std::to_string(slope));
  EXPECT_GT(slope, 3.0);
  EXPECT_LT(slope, 5.0);
}

// The same source: lateral force wears far more than longitudinal force. At the same force
// (0.3 F_z at 4,000 N), lateral slip wears at least twice as fast as longitudinal slip ("far
// more", our threshold).
// KNOWN GAP (ctest label known_gap, issue 12): measured 1.30 (lateral wears more, but not far
// more): at equal force the ratio follows the brush tire's longitudinal and lateral slip
// stiffnesses and friction ellipse; the drum tests' larger ratio is not reproduced.
TEST(PassengerCompoundCheckKnownGap, LateralForceWearsFarMoreThanLongitudinal) {
  const sim::CornerConfig c = CarScenario().corner;
  const double fz = 4000.0;
  const double lateral = PowerAt(c, fz, 0.3, true);
  const double longitudinal = PowerAt(c, fz, 0.3, false);
  RecordProperty("lateral_over_longitudinal", std::to_string(lateral / longitudinal));
  EXPECT_GT(lateral, longitudinal);
  EXPECT_GT(lateral / longitudinal, 2.0);
}

}  // namespace
}  // namespace tirewear
