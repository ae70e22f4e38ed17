// Route builders (road/route_build.h): NEDC against its regulation totals, drive cycles with
// curvature, distance profiles in both speed modes against closed-form kinematics.
#include "tirewear/road/route_build.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tirewear/common/units.h"

namespace tirewear::road {
namespace {

constexpr double kKmh = common::kKmhToMs;

TEST(NedcTest, MatchesTheRegulationTotals) {
  // UN R83 Annex 4a: ECE-15 195 s x 4 + EUDC 400 s = 1180 s; maximum 120 km/h (EUDC); R83
  // quotes 4 x 1.013 + 6.955 = 11.007 km and a mean speed of 33.6 km/h. The tabulated
  // breakpoints integrate to 11.028 km (ECE part 4 x 1.018 km): the quoted part distance 1.013
  // km is rounded in the regulation text, so the distance and mean speed are checked to 0.3 %.
  const Route nedc = NedcRoute();
  EXPECT_DOUBLE_EQ(nedc.Duration(), 1180.0);
  EXPECT_NEAR(*std::max_element(nedc.speed.begin(), nedc.speed.end()), 120.0 * kKmh, 1e-12);
  const double km = nedc.TargetDistanceAt(1180.0) / 1000.0;
  EXPECT_NEAR(km, 11.007, 0.003 * 11.007);
  EXPECT_NEAR(km / (1180.0 / 3600.0), 33.6, 0.003 * 33.6);
  // The parts: ECE-15 195 s, EUDC 400 s and 6.955 km (R83), reached at the EUDC's end.
  double ece = 0.0, eudc = 0.0;
  for (const auto& s : Ece15Segments()) ece += s.duration;
  for (const auto& s : EudcSegments()) eudc += s.duration;
  EXPECT_DOUBLE_EQ(ece, 195.0);
  EXPECT_DOUBLE_EQ(eudc, 400.0);
  const double eudc_km = (nedc.TargetDistanceAt(1180.0) - nedc.TargetDistanceAt(780.0)) / 1000.0;
  EXPECT_NEAR(eudc_km, 6.955, 0.0005);
  // Idle at the start (11 s) and the end (20 s) of the cycle (R83 operation tables).
  EXPECT_EQ(nedc.SpeedAt(11.0), 0.0);
  EXPECT_GT(nedc.SpeedAt(11.5), 0.0);
  EXPECT_EQ(nedc.SpeedAt(1160.0), 0.0);
  nedc.Validate();
}

TEST(RouteFromCycleTest, CurvatureOverTimeSkipsStandstill) {
  // 0 -> 10 m/s in 10 s (distance 50 m, area of the triangle), standstill 10 s, 10 s at 10 m/s.
  const std::vector<double> t = {0, 10, 11, 20, 21, 31};
  const std::vector<double> v = {0, 10, 0, 0, 10, 10};
  const std::vector<double> k = {0, 0.01, 0.02, 0.03, 0.04, 0.05};
  const Route r = RouteFromCycle("c", t, v, k);
  // Distances: 0, 50, 55, (55 again: dropped), 60, 160.
  ASSERT_EQ(r.distance.size(), 5u);
  EXPECT_DOUBLE_EQ(r.distance[1], 50.0);
  EXPECT_DOUBLE_EQ(r.distance[2], 55.0);
  EXPECT_DOUBLE_EQ(r.curvature[2], 0.02);  // first sample kept at a standstill
  EXPECT_DOUBLE_EQ(r.distance[3], 60.0);
  EXPECT_DOUBLE_EQ(r.distance[4], 160.0);
  EXPECT_THROW(RouteFromCycle("c", t, v, {0.0}), std::invalid_argument);
}

TEST(RouteFromDistanceProfileTest, ProfileModeIsExactForConstantAcceleration) {
  // v(s) = sqrt(2 a s), a = 1 m/s^2, to 200 m: t = v / a = 20 s (uniform acceleration); then
  // 20 m/s for 400 m: 20 s more.
  DistanceProfile p;
  for (int i = 0; i <= 20; ++i) p.distance.push_back(10.0 * i);
  for (double s : p.distance) p.speed.push_back(std::sqrt(2.0 * s));
  p.distance.push_back(600.0);
  p.speed.push_back(20.0);
  p.curvature.assign(p.distance.size(), 0.0);
  p.grade.assign(p.distance.size(), 0.0);
  const Route r = RouteFromDistanceProfile("p", p, SpeedMode::kProfile);
  EXPECT_NEAR(r.time[20], 20.0, 1e-12);
  EXPECT_NEAR(r.Duration(), 40.0, 1e-12);
  EXPECT_NEAR(r.TargetDistanceAt(r.Duration()), 600.0, 1e-9);  // the path and the trace agree
}

TEST(RouteFromDistanceProfileTest, StopsAreHeldAndTwoZerosRefused) {
  DistanceProfile p{{0, 100, 200}, {0, 0, 0}, {0, 0, 0}, {10, 0, 10}};
  DrivingLimits limits;
  limits.stop_dwell_s = 15.0;
  // Constant deceleration from 10 m/s to 0 over 100 m takes 2 * 100 / 10 = 20 s; twice, plus
  // the 15 s standstill.
  const Route r = RouteFromDistanceProfile("s", p, SpeedMode::kProfile, limits);
  EXPECT_NEAR(r.Duration(), 55.0, 1e-12);
  EXPECT_EQ(r.SpeedAt(25.0), 0.0);  // standing from 20 s to 35 s
  p.speed = {10, 0, 0};
  try {
    RouteFromDistanceProfile("s", p, SpeedMode::kProfile);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "route 's': speed 0 at two consecutive samples (distance 100.000000 m and "
              "200.000000 m): the vehicle would not move between them");
  }
}

TEST(RouteFromDistanceProfileTest, LimitModeIsTheFastestProfileUnderTheBounds) {
  // 1000 m under a 20 m/s limit, from and to rest, a_acc = 1, a_dec = 2 m/s^2: accelerating
  // 20 s over 200 m, braking 10 s over 100 m, 700 m at 20 m/s in 35 s: 65 s (kinematics).
  DistanceProfile p{{0, 1000}, {0, 0}, {0, 0}, {20, 20}};
  DrivingLimits limits;
  limits.max_acceleration = 1.0;
  limits.max_deceleration = 2.0;
  const Route r = RouteFromDistanceProfile("l", p, SpeedMode::kLimit, limits);
  EXPECT_NEAR(r.Duration(), 65.0, 1e-9);
  EXPECT_NEAR(r.SpeedAt(10.0), 10.0, 1e-9);
  EXPECT_NEAR(r.SpeedAt(60.0), 10.0, 1e-9);  // 5 s before the end at 2 m/s^2
  // A curve of radius 100 m from 400 to 600 m with max_lateral 1 m/s^2: v <= sqrt(a R) = 10.
  p = {{0, 399, 400, 600, 601, 1000},
       {0, 0, 0.01, 0.01, 0, 0},
       {0, 0, 0, 0, 0, 0},
       {20, 20, 20, 20, 20, 20}};
  limits.max_lateral = 1.0;
  const Route c = RouteFromDistanceProfile("c", p, SpeedMode::kLimit, limits);
  std::vector<double> grid;
  const std::vector<double> v = PlanSpeedUnderLimit(p, limits, &grid);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (grid[i] >= 400.0 && grid[i] <= 600.0) {
      EXPECT_LE(v[i], 10.0 + 1e-12) << grid[i];
    }
  }
  EXPECT_NEAR(*std::max_element(v.begin(), v.end()), 20.0, 1e-12);
  c.Validate();
}

}  // namespace
}  // namespace tirewear::road
