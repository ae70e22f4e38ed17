#include "tirewear/sim/abrasion.h"

#include <algorithm>
#include <cmath>

namespace tirewear::sim {

namespace {

/// The distance the final depth map was worn by [m]: every rolling phase (reported or not),
/// or the fast-forward projection's distance (which starts with the simulated cycle).
double DepthDistance(const RunResult& r) {
  const ProjectionResult& p = r.projection;
  if (p.enabled && !p.linear && p.seeds.empty()) return p.distance;
  double d = 0.0;
  for (const PhaseSummary& ph : r.phases) d += ph.distance;
  return d;
}

double MgPerKm(double mass_kg, double distance_m) {
  return distance_m > 0 ? mass_kg * 1e6 / (distance_m / 1e3) : 0.0;
}

}  // namespace

VehicleAbrasion AbrasionOf(const RunResult& r) {
  VehicleAbrasion v;
  const AbrasionSetup& setup = r.abrasion_setup;
  const wear::EmissionParams& e = setup.emissions;
  const double depth_distance = DepthDistance(r);
  const double usable = setup.new_tread_depth - setup.min_tread_depth;
  const bool car_loads = r.car.enabled && r.car.static_load.size() == r.tires.size();
  double depth_sum = 0.0, load_sum = 0.0;
  bool all_loaded = !r.tires.empty();
  for (std::size_t i = 0; i < r.tires.size(); ++i) {
    const TireResult& t = r.tires[i];
    AbrasionFigures a;
    a.name = t.name;
    a.mass_loss = t.total.mass_loss;
    a.distance = t.total.distance;
    a.mg_per_km = MgPerKm(a.mass_loss, a.distance);
    const double load = car_loads ? r.car.static_load[i] : setup.rig_load;
    if (load > 0) {
      a.loaded = true;
      a.test_load_t = load / kStandardGravity / 1e3;
      a.mg_per_km_per_t = a.mg_per_km / a.test_load_t;
      load_sum += load;
    } else {
      all_loaded = false;
    }
    a.depth_distance = depth_distance;
    const int ny = t.num_strips, ns = t.num_sectors;
    a.strip_depth.assign(ny, 0.0);
    a.sector_depth.assign(ns, 0.0);
    if (ny > 0 && ns > 0 && t.depth_map.size() == static_cast<std::size_t>(ny) * ns) {
      for (int j = 0; j < ny; ++j) {
        for (int k = 0; k < ns; ++k) {
          const double d = t.depth_map[static_cast<std::size_t>(j) * ns + k];
          a.strip_depth[j] += d / ns;
          a.sector_depth[k] += d / ny;
          a.mean_depth += d / (static_cast<double>(ny) * ns);
        }
      }
    }
    if (depth_distance > 0) {
      a.depth_loss_per_10000km = a.mean_depth / depth_distance * 1e7 * 1e3;
      const double deepest = a.strip_depth.empty()
                                 ? 0.0
                                 : *std::max_element(a.strip_depth.begin(), a.strip_depth.end());
      if (deepest > 0 && usable > 0) {
        a.life_known = true;
        a.projected_life_km = usable / (deepest / depth_distance) / 1e3;
      }
    }
    a.particles = wear::ParticlesOf(e, a.mg_per_km);
    depth_sum += a.mean_depth;
    v.tires.push_back(std::move(a));
  }
  AbrasionFigures& all = v.all;
  for (const AbrasionFigures& a : v.tires) all.mass_loss += a.mass_loss;  // mass balance
  all.distance = r.total.distance;
  all.mg_per_km = MgPerKm(all.mass_loss, all.distance);
  if (r.car.enabled && r.car.mass > 0) {
    all.loaded = true;
    all.test_load_t = r.car.mass / 1e3;
  } else if (all_loaded) {
    all.loaded = true;
    all.test_load_t = load_sum / kStandardGravity / 1e3;
  }
  if (all.loaded) all.mg_per_km_per_t = all.mg_per_km / all.test_load_t;
  all.depth_distance = depth_distance;
  if (!v.tires.empty()) all.mean_depth = depth_sum / static_cast<double>(v.tires.size());
  if (depth_distance > 0) all.depth_loss_per_10000km = all.mean_depth / depth_distance * 1e10;
  for (const AbrasionFigures& a : v.tires) {
    if (!a.life_known) continue;
    all.projected_life_km =
        all.life_known ? std::min(all.projected_life_km, a.projected_life_km) : a.projected_life_km;
    all.life_known = true;
  }
  all.particles = wear::ParticlesOf(e, all.mg_per_km);
  v.mean_speed_kmh = r.total.duration > 0 ? r.total.distance / r.total.duration * 3.6 : 0.0;
  v.emep_speed_correction = wear::EmepSpeedCorrection(v.mean_speed_kmh);
  v.emep_tsp_mg_per_km = wear::EmepTspEmission(e, v.mean_speed_kmh);
  v.emep = wear::ParticlesOfTsp(e, v.emep_tsp_mg_per_km);
  return v;
}

namespace {

std::vector<Field> CommonFields(const AbrasionFigures& a, std::string_view load_name) {
  std::vector<Field> f = {
      {"mass_loss_g", a.mass_loss * 1e3},
      {"distance_km", a.distance / 1e3},
      {"mg_per_km", a.mg_per_km},
  };
  if (a.loaded) {
    f.push_back({load_name, a.test_load_t});
    f.push_back({"mg_per_km_per_t", a.mg_per_km_per_t});
  }
  f.push_back({"depth_loss_mm_per_10000km", a.depth_loss_per_10000km});
  if (a.life_known) f.push_back({"projected_life_km", a.projected_life_km});
  f.push_back({"airborne_mg_per_km", a.particles.airborne});
  f.push_back({"pm10_mg_per_km", a.particles.pm10});
  f.push_back({"pm2_5_mg_per_km", a.particles.pm2_5});
  f.push_back({"pm1_mg_per_km", a.particles.pm1});
  f.push_back({"pm0_1_mg_per_km", a.particles.pm0_1});
  return f;
}

}  // namespace

std::vector<Field> TireAbrasionFields(const AbrasionFigures& a) {
  return CommonFields(a, "test_load_t");
}

std::vector<Field> VehicleAbrasionFields(const VehicleAbrasion& v) {
  std::vector<Field> f = CommonFields(v.all, "test_mass_t");
  f.push_back({"mean_speed_kmh", v.mean_speed_kmh});
  f.push_back({"emep_speed_correction", v.emep_speed_correction});
  f.push_back({"emep_tsp_mg_per_km", v.emep_tsp_mg_per_km});
  f.push_back({"emep_pm10_mg_per_km", v.emep.pm10});
  f.push_back({"emep_pm2_5_mg_per_km", v.emep.pm2_5});
  f.push_back({"emep_pm1_mg_per_km", v.emep.pm1});
  f.push_back({"emep_pm0_1_mg_per_km", v.emep.pm0_1});
  return f;
}

}  // namespace tirewear::sim
