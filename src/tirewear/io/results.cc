#include "tirewear/io/results.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string_view>

#include "tirewear/common/units.h"
#include "tirewear/io/output_file.h"
#include "tirewear/sim/abrasion.h"
#include "tirewear/sim/figures.h"

namespace tirewear::io {

using sim::LateralWear;
using sim::MultiAxleResult;
using sim::PhaseSummary;
using sim::ProjectionResult;

namespace {

void PutFields(nlohmann::ordered_json& j, const std::vector<sim::Field>& fields) {
  for (const sim::Field& f : fields) {
    const std::string key(f.name);
    if (f.flag) {
      j[key] = f.value != 0.0;
    } else if (f.integer) {
      j[key] = static_cast<long long>(f.value);
    } else {
      j[key] = f.value;
    }
  }
}

nlohmann::ordered_json PhaseJson(const PhaseSummary& p) {
  nlohmann::ordered_json j;
  j["name"] = p.name;
  PutFields(j, sim::PhaseFields(p));
  return j;
}

/// The abrasion figures (sim/abrasion.h): the vehicle's with the EMEP Tier 2 factor, then
/// each tire's with its lateral (per strip) and circumferential (per sector) worn depth.
nlohmann::ordered_json AbrasionJson(const RunResult& r) {
  const sim::VehicleAbrasion a = sim::AbrasionOf(r);
  nlohmann::ordered_json j;
  j["definition"] =
      "over the reported phases; mg_per_km_per_t as UN R117 Annex 10: a tyre's mass loss per km "
      "over its test load (static wheel load / g) in tonnes, the vehicle's mg/km over its test "
      "mass in tonnes; depth and life over the distance the tread was worn by (life: linear, "
      "deepest strip to the minimum tread depth); airborne = airborne_fraction x mg/km, PMx its "
      "EMEP/EEA Tier 2 size fractions; emep_*: the Tier 2 factor per vehicle at the mean speed";
  const wear::EmissionParams& e = r.abrasion_setup.emissions;
  j["airborne_fraction"] = e.airborne_fraction;
  j["emep_vehicle"] = std::string(wear::EmepVehicleName(e.vehicle));
  nlohmann::ordered_json all;
  PutFields(all, sim::VehicleAbrasionFields(a));
  j["vehicle"] = all;
  nlohmann::ordered_json tires = nlohmann::ordered_json::array();
  for (const sim::AbrasionFigures& t : a.tires) {
    nlohmann::ordered_json x;
    x["name"] = t.name;
    PutFields(x, sim::TireAbrasionFields(t));
    nlohmann::ordered_json strips = nlohmann::ordered_json::array();
    for (double d : t.strip_depth) strips.push_back(d * 1e3);
    x["strip_worn_depth_mm"] = strips;
    nlohmann::ordered_json sectors = nlohmann::ordered_json::array();
    for (double d : t.sector_depth) sectors.push_back(d * 1e3);
    x["sector_worn_depth_mm"] = sectors;
    tires.push_back(x);
  }
  j["tires"] = tires;
  return j;
}

}  // namespace

nlohmann::ordered_json ProjectionJson(const ProjectionResult& p, double strip_width) {
  nlohmann::ordered_json j;
  j["kind"] = p.linear ? "linear" : "fast_forward";
  PutFields(j, sim::ProjectionFields(p));
  if (!p.seeds.empty()) {
    j["seeds"] = p.seeds;
    nlohmann::ordered_json g = nlohmann::ordered_json::array();
    for (double m : p.seed_mass) g.push_back(m * 1e3);
    j["seed_mass_loss_g"] = g;
  }
  if (!p.strip_mass.empty()) {
    // The lateral wear distribution: grams per mm of tread width, per strip.
    nlohmann::ordered_json g = nlohmann::ordered_json::array();
    for (double m : p.strip_mass) g.push_back(m * 1e3 / (strip_width * 1e3));
    j["strip_wear_g_per_mm"] = g;
  }
  return j;
}

/// The multi-axle steering study's lateral wear per wheel and per axle, over the traces and scaled
/// to the target.
nlohmann::ordered_json MultiAxleJson(const MultiAxleResult& m) {
  nlohmann::ordered_json j;
  j["method"] = "whole-patch power law, multi-axle steering study eqs. 37-43";
  j["tire_forces"] = m.brush ? "brush contact patch" : "UniTire";
  j["trace_distance_km"] = m.distance / 1e3;
  j["target_distance_km"] = m.target_distance / 1e3;
  j["scale"] = m.scale;
  nlohmann::ordered_json wheels = nlohmann::ordered_json::array();
  std::map<int, std::array<double, 4>> axles;  // height, mass, height_linear, mass_linear
  for (const auto& w : m.wheels) {
    nlohmann::ordered_json x;
    x["name"] = w.name;
    x["axle"] = w.axle;
    x["side"] = w.left ? "left" : "right";
    x["height_mm"] = w.height * m.scale * 1e3;
    x["mass_g"] = w.mass * m.scale * 1e3;
    x["friction_energy_j"] = w.friction_energy * m.scale;
    if (m.linear_compared) {
      x["linear_height_mm"] = w.height_linear * m.scale * 1e3;
      x["linear_mass_g"] = w.mass_linear * m.scale * 1e3;
    }
    if (m.brush) x["element_wise_mass_g"] = w.element_mass * m.scale * 1e3;
    wheels.push_back(x);
    auto& a = axles[w.axle];
    a[0] += 0.5 * w.height;  // dh_axle = (dh_L + dh_R) / 2 (eq. 43)
    a[1] += w.mass;
    a[2] += 0.5 * w.height_linear;
    a[3] += w.mass_linear;
  }
  j["wheels"] = wheels;
  nlohmann::ordered_json ax = nlohmann::ordered_json::array();
  double total = 0.0, total_linear = 0.0;
  for (const auto& [axle, a] : axles) {
    nlohmann::ordered_json x;
    x["axle"] = axle;
    x["height_mm"] = a[0] * m.scale * 1e3;
    x["mass_g"] = a[1] * m.scale * 1e3;
    if (m.linear_compared) {
      x["linear_height_mm"] = a[2] * m.scale * 1e3;
      x["linear_mass_g"] = a[3] * m.scale * 1e3;
    }
    total += a[1];
    total_linear += a[3];
    ax.push_back(x);
  }
  j["axles"] = ax;
  j["total_mass_g"] = total * m.scale * 1e3;
  if (m.linear_compared) {
    j["linear_total_mass_g"] = total_linear * m.scale * 1e3;
    j["nonlinear_over_linear"] = total_linear > 0 ? total / total_linear : 0.0;
  }
  return j;
}

std::string SummaryJson(const RunResult& r) {
  nlohmann::ordered_json root;
  root["scenario"] = r.scenario_name;
  root["rig"] = r.rig_type;
  root["tire_model"] = r.tire_model;
  nlohmann::ordered_json tires = nlohmann::ordered_json::array();
  for (const auto& t : r.tires) {
    nlohmann::ordered_json tire;
    tire["name"] = t.name;
    tire["model"] = r.tire_name;
    nlohmann::ordered_json phases = nlohmann::ordered_json::array();
    for (const auto& p : t.phases) {
      if (p.report) phases.push_back(PhaseJson(p));
    }
    tire["phases"] = phases;
    tire["total"] = PhaseJson(t.total);
    if (t.projection.enabled) tire["projection"] = ProjectionJson(t.projection, t.strip_width);
    tires.push_back(tire);
  }
  root["tires"] = tires;
  {
    nlohmann::ordered_json all;
    nlohmann::ordered_json phases = nlohmann::ordered_json::array();
    for (const auto& p : r.phases) {
      if (p.report) phases.push_back(PhaseJson(p));
    }
    all["phases"] = phases;
    all["total"] = PhaseJson(r.total);
    if (r.projection.enabled) {
      all["projection"] = ProjectionJson(r.projection, r.tires[0].strip_width);
      all["projection"].erase("strip_wear_g_per_mm");
    }
    root["all_tires"] = all;
  }
  if (r.multi_axle.enabled) root["lateral_wear"] = MultiAxleJson(r.multi_axle);
  root["abrasion_figures"] = AbrasionJson(r);
  if (r.car.enabled) {
    // The car and its driver (sim/rigs/car_rig.h): test mass, static wheel loads, tracking.
    nlohmann::ordered_json car;
    car["mass_kg"] = r.car.mass;
    nlohmann::ordered_json loads = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < r.car.static_load.size() && i < r.tires.size(); ++i) {
      loads[r.tires[i].name] = r.car.static_load[i];
    }
    car["static_load_n"] = loads;
    car["speed_rms_error_kmh"] = r.car.speed_rms_error * 3.6;
    car["max_speed_error_kmh"] = r.car.max_speed_error * 3.6;
    car["lateral_rms_error_m"] = r.car.lateral_rms_error;
    car["max_lateral_error_m"] = r.car.max_lateral_error;
    root["car"] = car;
  }
  {
    // Always present: reached = false when the tread lasted the run (sim/runner.h EndOfLife).
    const sim::EndOfLife& e = r.end_of_life;
    nlohmann::ordered_json eol;
    eol["reached"] = e.reached;
    if (e.reached) {
      eol["tire"] = e.tire;
      eol["phase"] = e.phase;
      eol["distance_km"] = e.distance / 1e3;
      if (std::isfinite(e.time)) eol["time_s"] = e.time;
      eol["worn_depth_mm"] = e.worn_depth * 1e3;
    }
    root["end_of_life"] = eol;
  }
  root["warnings"] = WarningsJson(r.warnings);
  root["files"] = ResultFilesJson(r);
  return root.dump(2) + "\n";
}

nlohmann::ordered_json WarningsJson(const common::WarningList& warnings) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const common::Warning& w : warnings.items()) {
    nlohmann::ordered_json j;
    j["code"] = w.code;
    j["where"] = w.where;
    j["message"] = w.message;
    j["count"] = w.count;
    if (std::isfinite(w.worst)) j["worst"] = w.worst;  // omitted where the code has none
    if (std::isfinite(w.time)) j["time_s"] = w.time;   // [s]; slip_saturated: time saturated
    if (std::isfinite(w.mean)) j["mean"] = w.mean;     // slip_saturated: mean shortfall [N]
    list.push_back(j);
  }
  return list;
}

namespace {

/// How the stdout line states a warning's count and magnitude, per code (docs/warnings.md).
struct WarningWords {
  std::string_view code;
  std::string_view count;      // what is counted ("steps")
  std::string_view magnitude;  // "force shortfall up to {} N"; empty = none
};

constexpr WarningWords kWarningWords[] = {
    {"slip_saturated", "steps", "force shortfall up to {:.4g} N"},
    {"table_held_at_end", "steps", "up to {:+.4g} K beyond the table's range"},
    {"hardness_extrapolated", "steps", "up to {:+.4g} K beyond the table's range"},
    {"wheel_lift", "steps", ""},
    {"tread_end_of_life", "", "worn {:.4g} mm deep"},
    {"clamped", "steps", "worst {:.4g}"},
};

}  // namespace

std::string WarningSummary(const RunResult& r) {
  std::string out;
  for (const common::Warning& w : r.warnings.items()) {
    const WarningWords* words = nullptr;
    for (const WarningWords& k : kWarningWords) {
      if (k.code == w.code) words = &k;
    }
    out += fmt::format("warning: {}: {}: ", w.code, w.where);
    if (words == nullptr || words->count.empty()) {
      out += w.message;
    } else {
      out += fmt::format("{} {}", w.count, words->count);
      if (!words->magnitude.empty() && std::isfinite(w.worst)) {
        double worst = w.worst;
        out += ", " + fmt::vformat(words->magnitude, fmt::make_format_args(worst));
      }
      if (w.code == "slip_saturated" && std::isfinite(w.time)) {
        out += fmt::format(", {:.4g} s saturated, mean shortfall {:.4g} N", w.time,
                           std::isfinite(w.mean) ? w.mean : 0.0);
      }
      // These two name what was clamped or extrapolated (and to what) only in the message.
      if (w.code == "clamped" || w.code == "hardness_extrapolated") {
        out += " (" + w.message + ")";
      }
    }
    out += "\n";
  }
  return out;
}

namespace {

/// A CSV text field (RFC 4180): quoted, quotes doubled, when it holds a comma, a quote or a
/// line break; otherwise as is.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

std::string CsvHeader(const std::vector<std::string>& columns) {
  std::string out;
  for (const auto& c : columns) out.append(out.empty() ? "" : ",").append(CsvField(c));
  return out + "\n";
}

}  // namespace

std::vector<std::string> TimeseriesColumns(const RunResult& r) {
  std::vector<std::string> c = {"phase"};
  c.insert(c.end(), r.timeseries_columns.begin(), r.timeseries_columns.end());
  return c;
}

std::vector<std::string> WearProfileColumns(const RunResult& r) {
  std::vector<std::string> c = {"tire", "strip", "y_mm", "worn_depth_mm",
                                "projected_wear_g_per_mm"};
  const int ns = r.tires.empty() ? 0 : r.tires[0].num_sectors;
  for (int k = 0; k < ns; ++k) c.push_back(fmt::format("sector_{}_mm", k));
  return c;
}

nlohmann::ordered_json ResultFilesJson(const RunResult& r) {
  nlohmann::ordered_json files;
  nlohmann::ordered_json ts;
  ts["rows"] = "one per output interval (output.timeseries_rate_hz); no file when it is 0";
  ts["columns"] = TimeseriesColumns(r);
  files["timeseries.csv"] = ts;
  nlohmann::ordered_json wp;
  wp["rows"] = "one per tire and strip";
  wp["description"] =
      "worn depth per strip (mean over sectors) and per sector [mm]; y_mm is the strip centre "
      "in the wheel frame (left +); projected_wear_g_per_mm is the linear projection's lateral "
      "distribution (0 without one)";
  wp["columns"] = WearProfileColumns(r);
  files["wear_profile.csv"] = wp;
  return files;
}

std::string TimeseriesCsv(const RunResult& r) {
  std::string out = CsvHeader(TimeseriesColumns(r));
  const std::size_t nc = r.timeseries_columns.size();
  for (std::size_t row = 0; row < r.timeseries_phase.size(); ++row) {
    out += CsvField(r.timeseries_phase[row]);
    for (std::size_t c = 0; c < nc; ++c) out += fmt::format(",{:.9g}", r.timeseries[row * nc + c]);
    out += "\n";
  }
  return out;
}

std::string WearProfileCsv(const RunResult& r) {
  // One header row (what the columns mean is in summary.json, ResultFilesJson), then one row
  // per tire and strip: mean worn depth, the projected lateral distribution (if a linear
  // projection ran), then the depth of every sector.
  std::string out = CsvHeader(WearProfileColumns(r));
  for (const auto& t : r.tires) {
    for (int j = 0; j < t.num_strips; ++j) {
      double mean = 0.0;
      for (int k = 0; k < t.num_sectors; ++k) mean += t.depth_map[j * t.num_sectors + k];
      mean /= t.num_sectors;
      const double projected = t.projection.strip_mass.empty()
                                   ? 0.0
                                   : t.projection.strip_mass[j] * 1e3 / (t.strip_width * 1e3);
      out += fmt::format("{},{},{:.9g},{:.9g},{:.9g}", CsvField(t.name), j, t.strip_y[j] * 1e3,
                         mean * 1e3, projected);
      for (int k = 0; k < t.num_sectors; ++k) {
        out += fmt::format(",{:.9g}", t.depth_map[j * t.num_sectors + k] * 1e3);
      }
      out += "\n";
    }
  }
  return out;
}

ResultOptions ResultOptionsFor(const sim::Scenario& s) {
  ResultOptions o;
  o.timeseries = s.output.timeseries_rate > 0.0;
  return o;
}

std::vector<std::pair<std::string, std::string>> ResultFiles(const RunResult& r,
                                                             const ResultOptions& options) {
  std::vector<std::pair<std::string, std::string>> files;
  if (options.timeseries) files.emplace_back("timeseries.csv", TimeseriesCsv(r));
  files.emplace_back("wear_profile.csv", WearProfileCsv(r));
  files.emplace_back("summary.json", SummaryJson(r));
  if (!options.scenario_text.empty()) files.emplace_back("scenario.toml", options.scenario_text);
  return files;
}

void AddResults(const RunResult& r, ResultSet& set, const ResultOptions& options,
                const std::string& prefix) {
  for (const auto& [name, text] : ResultFiles(r, options)) set.Add(prefix + name, text);
}

void WriteResults(const RunResult& r, const std::string& dir, const ResultOptions& options) {
  ResultSet set(dir);
  AddResults(r, set, options);
  set.Publish();
}

std::string SummaryTable(const RunResult& r) {
  std::string out = fmt::format("{}  ({})\n", r.scenario_name, r.tire_name);
  out += fmt::format("{:<10} {:>9} {:>10} {:>9} {:>12} {:>8} {:>8} {:>8}\n", "phase", "dist km",
                     "mass g", "mg/km", "E_fric kJ", "T_mean C", "T_max C", "H_min");
  auto line = [&](const PhaseSummary& p) {
    const double km = p.distance / 1e3;
    out += fmt::format("{:<10} {:>9.3f} {:>10.4f} {:>9.2f} {:>12.3f} {:>8.1f} {:>8.1f} {:>8.1f}\n",
                       p.name, km, p.mass_loss * 1e3, km > 0 ? p.mass_loss * 1e6 / km : 0.0,
                       p.friction_energy / 1e3, common::KelvinToCelsius(p.mean_tread_temperature),
                       common::KelvinToCelsius(p.max_tread_temperature), p.min_hardness);
  };
  for (const auto& p : r.phases) {
    if (p.report) line(p);
  }
  line(r.total);
  if (r.multi_axle.enabled) {
    const MultiAxleResult& m = r.multi_axle;
    out += fmt::format(
        "lateral wear over {:.0f} km (traces {:.2f} km, x{:.1f}), multi-axle steering study eqs. "
        "37-43:\n",
        m.target_distance / 1e3, m.distance / 1e3, m.scale);
    for (std::size_t k = 0; k + 1 < m.wheels.size(); k += 2) {
      const LateralWear& l = m.wheels[k];
      const LateralWear& rt = m.wheels[k + 1];
      out += fmt::format("  axle {}: height {:.4f} mm, mass {:.2f} g (left {:.2f}, right {:.2f})",
                         l.axle, 0.5 * (l.height + rt.height) * m.scale * 1e3,
                         (l.mass + rt.mass) * m.scale * 1e3, l.mass * m.scale * 1e3,
                         rt.mass * m.scale * 1e3);
      if (m.linear_compared) {
        out += fmt::format("; linear model {:.2f} g",
                           (l.mass_linear + rt.mass_linear) * m.scale * 1e3);
      }
      out += "\n";
    }
  } else if (r.tires.size() > 1) {
    for (const auto& t : r.tires) {
      out += fmt::format("  {:<8} total {:.4f} g, E_fric {:.3f} kJ\n", t.name,
                         t.total.mass_loss * 1e3, t.total.friction_energy / 1e3);
    }
  }
  if (r.projection.enabled) {
    out += fmt::format("projection: {:.1f} km of {:.1f} km, {:.3f} g lost, deepest {:.3f} mm{}\n",
                       r.projection.distance / 1e3, r.projection.target_distance / 1e3,
                       r.projection.mass_loss * 1e3, r.projection.max_depth * 1e3,
                       r.projection.limited_by_tread ? " (tread-depth limit)" : "");
  }
  if (r.end_of_life.reached) {
    out += fmt::format("end of tread life: tire '{}' in {} after {:.3f} km\n", r.end_of_life.tire,
                       r.end_of_life.phase == "projection" ? std::string("the projection")
                                                           : "phase '" + r.end_of_life.phase + "'",
                       r.end_of_life.distance / 1e3);
  }
  return out;
}

}  // namespace tirewear::io
