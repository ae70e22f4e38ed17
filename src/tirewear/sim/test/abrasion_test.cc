// Abrasion figures (sim/abrasion.h) of a RunResult built in code, against hand computations:
// UN R117 Annex 10's abrasion rate (mass loss per km over the test load in tonnes, the load
// from the static wheel load / g), the mean and deepest worn depth from the depth map, the
// linear tread life, the EMEP/EEA Tier 2 factor at the trip's mean speed, and the mass balance
// (the vehicle's loss is the sum of its tires').

#include "tirewear/sim/abrasion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "tirewear/sim/figures.h"

namespace tirewear::sim {
namespace {

PhaseSummary Phase(const std::string& name, bool report, double distance, double duration,
                   double mass) {
  PhaseSummary p;
  p.name = name;
  p.report = report;
  p.distance = distance;
  p.duration = duration;
  p.mass_loss = mass;
  return p;
}

/// A four-wheel car: 1500 kg, static loads 4000, 4000, 3300, 3300 N; a reported phase of
/// 10 km in 600 s (60 km/h) and an unreported warm-up of 2 km. Tire i loses (i + 1) * 0.5 g
/// in the reported phase and 0.1 g in the warm-up. Depth map 2 strips x 4 sectors; tire i's
/// element (j, k) is (i + 1) (4 j + k + 1) um.
RunResult Car() {
  RunResult r;
  r.car.enabled = true;
  r.car.mass = 1500.0;
  r.car.static_load = {4000.0, 4000.0, 3300.0, 3300.0};
  r.abrasion_setup.new_tread_depth = 8e-3;
  r.abrasion_setup.min_tread_depth = 1.6e-3;
  const char* names[] = {"front_left", "front_right", "rear_left", "rear_right"};
  double total = 0.0;
  for (int i = 0; i < 4; ++i) {
    TireResult t;
    t.name = names[i];
    const double m = (i + 1) * 0.5e-3;
    t.phases = {Phase("warmup", false, 2000.0, 120.0, 0.1e-3), Phase("drive", true, 1e4, 600, m)};
    t.total = Phase("total", true, 1e4, 600.0, m);
    t.num_strips = 2;
    t.num_sectors = 4;
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 4; ++k) t.depth_map.push_back((i + 1) * (4 * j + k + 1) * 1e-6);
    }
    total += m;
    r.tires.push_back(t);
  }
  r.phases = {Phase("warmup", false, 2000.0, 120.0, 0.4e-3), Phase("drive", true, 1e4, 600, total)};
  r.total = Phase("total", true, 1e4, 600.0, total);
  return r;
}

TEST(Abrasion, TireFiguresByHand) {
  const VehicleAbrasion v = AbrasionOf(Car());
  ASSERT_EQ(v.tires.size(), 4u);
  const AbrasionFigures& a = v.tires[0];
  // 0.5 g over 10 km = 50 mg/km.
  EXPECT_NEAR(a.mg_per_km, 50.0, 1e-9);
  // Test load 4000 N / 9.80665 m/s^2 = 407.886 kg = 0.407886 t; 50 / 0.407886 = 122.583.
  ASSERT_TRUE(a.loaded);
  EXPECT_NEAR(a.test_load_t, 4000.0 / 9.80665 / 1000.0, 1e-12);
  EXPECT_NEAR(a.mg_per_km_per_t, 50.0 * 9.80665 / 4.0, 1e-9);
  // Depth map 1..8 um: strip means 2.5, 6.5 um; sector means 3, 4, 5, 6 um; mean 4.5 um.
  EXPECT_NEAR(a.strip_depth[0], 2.5e-6, 1e-18);
  EXPECT_NEAR(a.strip_depth[1], 6.5e-6, 1e-18);
  EXPECT_NEAR(a.sector_depth[0], 3e-6, 1e-18);
  EXPECT_NEAR(a.sector_depth[3], 6e-6, 1e-18);
  EXPECT_NEAR(a.mean_depth, 4.5e-6, 1e-18);
  // The depth map was worn over every rolling phase, 12 km: 4.5 um / 12 km x 10,000 km
  // = 3.75 mm per 10,000 km.
  EXPECT_NEAR(a.depth_distance, 12e3, 1e-9);
  EXPECT_NEAR(a.depth_loss_per_10000km, 3.75, 1e-9);
  // Life: (8 - 1.6) mm over the deepest strip's 6.5 um per 12 km = 6.4 / 6.5e-3 x 12 km.
  ASSERT_TRUE(a.life_known);
  EXPECT_NEAR(a.projected_life_km, 6.4 / 6.5e-3 * 12.0, 1e-6);
  // Particles: airborne = 10.7 / 110 of 50 mg/km; PM10 = 0.6 of that.
  EXPECT_NEAR(a.particles.airborne, 50.0 * 10.7 / 110.0, 1e-12);
  EXPECT_NEAR(a.particles.pm10, 0.6 * 50.0 * 10.7 / 110.0, 1e-12);
  EXPECT_NEAR(a.particles.pm0_1, 0.048 * 50.0 * 10.7 / 110.0, 1e-12);
  // Rear tire, 3300 N: 1.5 g / 10 km = 150 mg/km; 150 x 9.80665 / 3.3 mg/km/t.
  EXPECT_NEAR(v.tires[2].mg_per_km_per_t, 150.0 * 9.80665 / 3.3, 1e-9);
}

TEST(Abrasion, VehicleFiguresAndMassBalance) {
  const RunResult r = Car();
  const VehicleAbrasion v = AbrasionOf(r);
  double sum = 0.0;
  for (const auto& t : v.tires) sum += t.mass_loss;
  // Mass balance: the vehicle's loss is the sum of its tires' (0.5 + 1 + 1.5 + 2 = 5 g).
  EXPECT_DOUBLE_EQ(v.all.mass_loss, sum);
  EXPECT_NEAR(v.all.mass_loss, 5e-3, 1e-15);
  EXPECT_NEAR(v.all.mg_per_km, 500.0, 1e-9);
  // The vehicle's test mass 1500 kg = 1.5 t: 500 / 1.5 mg/km/t.
  ASSERT_TRUE(v.all.loaded);
  EXPECT_NEAR(v.all.test_load_t, 1.5, 1e-15);
  EXPECT_NEAR(v.all.mg_per_km_per_t, 500.0 / 1.5, 1e-9);
  // Life: the first tire, the fourth (deepest strip 4 x 6.5 um).
  EXPECT_NEAR(v.all.projected_life_km, 6.4 / 26e-3 * 12.0, 1e-6);
  // Mean depth over the tires: 4.5 x (1 + 2 + 3 + 4) / 4 = 11.25 um over 12 km.
  EXPECT_NEAR(v.all.depth_loss_per_10000km, 11.25e-3 / 12.0 * 1e4, 1e-9);
  // EMEP Tier 2 at 10 km / 600 s = 60 km/h: S = -0.00974 x 60 + 1.78 = 1.1956;
  // 10.7 x 1.1956 = 12.79292 mg/km, PM2.5 0.42 of it.
  EXPECT_NEAR(v.mean_speed_kmh, 60.0, 1e-12);
  EXPECT_NEAR(v.emep_speed_correction, 1.1956, 1e-12);
  EXPECT_NEAR(v.emep_tsp_mg_per_km, 12.79292, 1e-9);
  EXPECT_NEAR(v.emep.pm2_5, 0.42 * 12.79292, 1e-9);
}

TEST(Abrasion, PerTonneOnlyWhereLoadsAreKnown) {
  RunResult r = Car();
  r.car = CarResult{};  // not a car, and no rig load
  const VehicleAbrasion v = AbrasionOf(r);
  EXPECT_FALSE(v.all.loaded);
  EXPECT_FALSE(v.tires[0].loaded);
  const auto figures = Figures(r);
  const auto has = [&](const std::string& name) {
    return std::any_of(figures.begin(), figures.end(),
                       [&](const auto& f) { return f.first == name; });
  };
  EXPECT_TRUE(has("abrasion_figures.mg_per_km"));
  EXPECT_TRUE(has("front_left.abrasion_figures.mg_per_km"));
  EXPECT_FALSE(has("abrasion_figures.mg_per_km_per_t"));
  EXPECT_FALSE(has("front_left.abrasion_figures.mg_per_km_per_t"));
  // A single-wheel rig's load (drum, flat track): 4 wheels of 3000 N here, so the vehicle's
  // test mass is 4 x 3000 / g.
  r.abrasion_setup.rig_load = 3000.0;
  const VehicleAbrasion w = AbrasionOf(r);
  ASSERT_TRUE(w.all.loaded);
  EXPECT_NEAR(w.all.test_load_t, 12000.0 / 9.80665 / 1000.0, 1e-12);
  EXPECT_NEAR(w.tires[0].mg_per_km_per_t, 50.0 / (3000.0 / 9.80665 / 1000.0), 1e-9);
}

TEST(Abrasion, FiguresCarryTheUnits) {
  const auto figures = Figures(Car());
  const auto value = [&](const std::string& name) {
    for (const auto& f : figures) {
      if (f.first == name) return f.second;
    }
    ADD_FAILURE() << "no figure " << name;
    return 0.0;
  };
  EXPECT_NEAR(value("abrasion_figures.mass_loss_g"), 5.0, 1e-12);
  EXPECT_NEAR(value("abrasion_figures.distance_km"), 10.0, 1e-12);
  EXPECT_NEAR(value("abrasion_figures.test_mass_t"), 1.5, 1e-12);
  EXPECT_NEAR(value("rear_right.abrasion_figures.mass_loss_g"), 2.0, 1e-12);
  EXPECT_NEAR(value("rear_right.abrasion_figures.test_load_t"), 3.3 / 9.80665, 1e-12);
  EXPECT_NEAR(value("abrasion_figures.emep_tsp_mg_per_km"), 12.79292, 1e-9);
}

TEST(Abrasion, NoWearGivesNoLife) {
  RunResult r = Car();
  for (auto& t : r.tires) std::fill(t.depth_map.begin(), t.depth_map.end(), 0.0);
  const VehicleAbrasion v = AbrasionOf(r);
  EXPECT_FALSE(v.all.life_known);
  EXPECT_FALSE(v.tires[0].life_known);
  EXPECT_DOUBLE_EQ(v.all.depth_loss_per_10000km, 0.0);
}

}  // namespace
}  // namespace tirewear::sim
