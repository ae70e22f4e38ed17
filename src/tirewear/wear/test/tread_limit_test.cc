// The tread is finite (issue 8 item 3): no cell of the tread state is ever worn deeper than
// the tread depth h0, the volume counted as lost is what was actually removed (conservation:
// mass lost <= rho x tread volume), and MaxDepth, now tracked as deposits arrive, equals the
// largest cell of the depth map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "tirewear/wear/tread_state.h"

namespace tirewear::wear {
namespace {

TreadStateParams Params() {
  TreadStateParams p;
  p.num_strips = 4;
  p.num_sectors = 8;
  p.strip_width = 0.01;  // [m]
  p.radius = 0.3;        // [m]
  p.tread_depth = 3e-3;  // h0 [m]
  p.density = 1000.0;    // [kg/m^3]
  p.step_depth = 1e-6;
  return p;
}

double SectorArea(const TreadStateParams& p) {
  return p.strip_width * p.radius * 2.0 * std::numbers::pi / p.num_sectors;
}

double TreadVolume(const TreadStateParams& p) {
  return p.tread_depth * p.strip_width * p.num_strips * 2.0 * std::numbers::pi * p.radius;
}

double MapMax(const TreadState& t) {
  const std::vector<double> m = t.DepthMap();
  return *std::max_element(m.begin(), m.end());
}

// 9.5 mm onto one sector of a 3 mm tread (the example): the sector ends at h0 exactly,
// the volume lost is h0 x sector area, the 6.5 mm beyond are not removed.
TEST(TreadLimit, PointDepositDeeperThanTheTreadIsCutAtTheTreadDepth) {
  const TreadStateParams p = Params();
  TreadState t(p);
  const double a = SectorArea(p);
  const double centre = 0.5 * 2.0 * std::numbers::pi / p.num_sectors;
  t.Deposit(1, 9.5e-3 * a, centre, centre, 0.0);
  EXPECT_DOUBLE_EQ(t.MaxDepth(), p.tread_depth);
  EXPECT_DOUBLE_EQ(MapMax(t), p.tread_depth);
  EXPECT_NEAR(t.volume_lost(), p.tread_depth * a, 1e-18);
  EXPECT_NEAR(t.volume_beyond_tread(), 6.5e-3 * a, 1e-18);
}

// Layers totalling three tread depths on every strip: every cell at h0 and the mass lost is
// the whole tread's, rho x h0 x w x N_y x 2 pi R0, not three times it.
TEST(TreadLimit, LayersBeyondTheTreadLeaveNoMoreThanTheTreadMass) {
  const TreadStateParams p = Params();
  TreadState t(p);
  const double layer_volume = 1e-3 * p.strip_width * 2.0 * std::numbers::pi * p.radius;  // 1 mm
  for (int i = 0; i < 9; ++i) t.DepositLayer(layer_volume);
  for (double d : t.DepthMap()) EXPECT_DOUBLE_EQ(d, p.tread_depth);
  EXPECT_NEAR(t.mass_lost(), p.density * TreadVolume(p), 1e-12 * p.density * TreadVolume(p));
}

// Whole revolutions (the uniform layer) and arcs together, past the tread on one strip only:
// that strip is cut, the others keep what they got, and volume is conserved:
// volume lost + volume beyond the tread = volume deposited.
TEST(TreadLimit, MixedDepositsConserveVolumeAndStayWithinTheTread) {
  const TreadStateParams p = Params();
  TreadState t(p);
  const double a = SectorArea(p);
  double deposited = 0.0;
  // 2.5 revolutions of wear on strip 0, 1 mm deep per revolution, five times: 12.5 mm.
  for (int i = 0; i < 5; ++i) {
    const double v = 2.5e-3 * a * p.num_sectors;
    t.Deposit(0, v, 0.0, 2.5 * 2.0 * std::numbers::pi, 0.0);
    deposited += v;
  }
  t.Deposit(2, 0.5e-3 * a, 0.1, 0.1, 0.0);
  deposited += 0.5e-3 * a;
  EXPECT_LE(MapMax(t), p.tread_depth);
  EXPECT_DOUBLE_EQ(t.MaxDepth(), MapMax(t));
  EXPECT_NEAR(t.volume_lost() + t.volume_beyond_tread(), deposited, 1e-15 * deposited);
  const std::vector<double> mean = t.StripMeanDepth();
  EXPECT_DOUBLE_EQ(mean[0], p.tread_depth);
  EXPECT_NEAR(mean[2], 0.5e-3 / p.num_sectors, 1e-15);
  // Conservation in depth terms: volume lost = sector area x the sum of the map.
  double sum = 0.0;
  for (double d : t.DepthMap()) sum += d;
  EXPECT_NEAR(t.volume_lost(), sum * a, 1e-12 * t.volume_lost());
}

// MaxDepth is kept incrementally; it must equal the brute-force maximum of the map after any
// sequence of deposits (random arcs, points, layers, commits), within and beyond the tread.
TEST(TreadLimit, TrackedMaxDepthEqualsTheMapMaximum) {
  const TreadStateParams p = Params();
  TreadState t(p);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = SectorArea(p);
  for (int i = 0; i < 2000; ++i) {
    const int strip = static_cast<int>(rng() % static_cast<std::uint64_t>(p.num_strips));
    const double theta = 20.0 * u(rng);
    const double arc = 15.0 * u(rng) * u(rng);
    switch (rng() % 4) {
      case 0:
        t.Deposit(strip, 2e-6 * a * u(rng), theta, theta + arc, 0.05 * u(rng));
        break;
      case 1:
        t.Deposit(strip, 1e-3 * a * u(rng), theta, theta, 0.0);
        break;
      case 2:
        t.DepositLayer(1e-6 * a * u(rng));
        break;
      default:
        t.CommitStep();
    }
    ASSERT_DOUBLE_EQ(t.MaxDepth(), MapMax(t)) << "after deposit " << i;
    ASSERT_LE(t.MaxDepth(), p.tread_depth);
  }
}

}  // namespace
}  // namespace tirewear::wear
