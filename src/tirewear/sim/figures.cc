#include "tirewear/sim/figures.h"

#include "tirewear/common/units.h"
#include "tirewear/sim/abrasion.h"

namespace tirewear::sim {

std::vector<Field> PhaseFields(const PhaseSummary& p) {
  const double km = p.distance / 1e3;
  return {
      {"duration_s", p.duration},
      {"distance_km", km},
      {"mass_loss_g", p.mass_loss * 1e3},
      {"volume_loss_mm3", p.volume_loss * 1e9},
      {"mg_per_km", km > 0 ? p.mass_loss * 1e6 / km : 0.0},
      {"friction_energy_j", p.friction_energy},
      {"mean_tread_temperature_c", common::KelvinToCelsius(p.mean_tread_temperature)},
      {"max_tread_temperature_c", common::KelvinToCelsius(p.max_tread_temperature)},
      {"min_hardness_shore_a", p.min_hardness},
      {"wear_steps", static_cast<double>(p.wear_steps), true},
      {"saturated_steps", static_cast<double>(p.saturated_steps), true},
  };
}

std::vector<Field> ProjectionFields(const ProjectionResult& p) {
  std::vector<Field> f = {
      {"target_distance_km", p.target_distance / 1e3},
      {"distance_km", p.distance / 1e3},
      {"mass_loss_g", p.mass_loss * 1e3},
      {"max_worn_depth_mm", p.max_depth * 1e3},
      {"updates", static_cast<double>(p.updates), true},
      {"limited_by_tread_depth", p.limited_by_tread ? 1.0 : 0.0, false, true},
  };
  if (!p.seeds.empty()) {
    // Dedicated projection runs: the spread of mass_loss_g (their mean) over the road seeds.
    f.push_back({"num_seeds", static_cast<double>(p.seeds.size()), true});
    f.push_back({"phase_distance_km", p.phase_distance / 1e3});
    f.push_back({"mass_loss_sd_g", p.mass_sd * 1e3});
    f.push_back({"mass_loss_cv", p.MassCv()});
  }
  return f;
}

namespace {

void Add(std::vector<std::pair<std::string, double>>* out, const std::string& owner,
         const std::vector<Field>& fields) {
  for (const Field& f : fields) out->emplace_back(owner + "." + std::string(f.name), f.value);
}

void AddOwner(std::vector<std::pair<std::string, double>>* out, const std::string& prefix,
              const std::vector<PhaseSummary>& phases, const PhaseSummary& total,
              const ProjectionResult& projection) {
  for (const auto& p : phases) {
    if (p.report) Add(out, prefix + p.name, PhaseFields(p));
  }
  Add(out, prefix + "total", PhaseFields(total));
  if (projection.enabled) Add(out, prefix + "projection", ProjectionFields(projection));
}

}  // namespace

std::vector<std::pair<std::string, double>> Figures(const RunResult& r) {
  std::vector<std::pair<std::string, double>> out;
  AddOwner(&out, "", r.phases, r.total, r.projection);
  for (const auto& t : r.tires) AddOwner(&out, t.name + ".", t.phases, t.total, t.projection);
  if (r.multi_axle.enabled) {
    const MultiAxleResult& m = r.multi_axle;
    double total = 0.0;
    for (const auto& w : m.wheels) {
      out.emplace_back(w.name + ".lateral_wear.mass_g", w.mass * m.scale * 1e3);
      out.emplace_back(w.name + ".lateral_wear.height_mm", w.height * m.scale * 1e3);
      out.emplace_back(w.name + ".lateral_wear.friction_energy_j", w.friction_energy * m.scale);
      total += w.mass;
    }
    out.emplace_back("lateral_wear.total_mass_g", total * m.scale * 1e3);
  }
  // Abrasion and particle figures (sim/abrasion.h): "abrasion_figures.FIELD" for the vehicle (with
  // the EMEP Tier 2 factor of the trip), "WHEEL.abrasion_figures.FIELD" per tire (not
  // "abrasion": phases are often named so).
  const VehicleAbrasion a = AbrasionOf(r);
  Add(&out, "abrasion_figures", VehicleAbrasionFields(a));
  for (const AbrasionFigures& t : a.tires)
    Add(&out, t.name + ".abrasion_figures", TireAbrasionFields(t));
  return out;
}

}  // namespace tirewear::sim
