#include "tirewear/io/emissions_section.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string_view>

#include "tirewear/io/errors.h"
#include "tirewear/io/toml_text.h"

namespace tirewear::io {

namespace {

constexpr std::string_view kKnown =
    "airborne_fraction, pm10_fraction, pm2_5_fraction, pm1_fraction, pm0_1_fraction, "
    "emep_vehicle, emep_tsp_mg_per_km, axles, load_factor";

/// A number in [lo, hi] (hi may be infinite) at key `key` of table t, or nullopt-like: false
/// when absent.
bool Number(const toml::table& t, const std::string& source, std::string_view key, double lo,
            double hi, double* out) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return false;
  const std::string name = "emissions." + std::string(key);
  const std::string range = std::isinf(hi) ? fmt::format("a number >= {}", lo)
                                           : fmt::format("a number in [{}, {}]", lo, hi);
  double v = 0.0;
  if (auto f = n->as_floating_point()) {
    v = f->get();
  } else if (auto i = n->as_integer()) {
    v = static_cast<double>(i->get());
  } else {
    throw InputError(source, LineOf(*n), name,
                     fmt::format("expected {}, got a {}", range, TypeName(*n)));
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw InputError(source, LineOf(*n), name, fmt::format("expected {}, got {}", range, v));
  }
  *out = v;
  return true;
}

}  // namespace

void ReadEmissionsSection(const toml::table& root, const std::string& source,
                          wear::EmissionParams* p) {
  const toml::node* node = root.get("emissions");
  if (node == nullptr) return;
  const toml::table* t = node->as_table();
  if (t == nullptr) {
    throw InputError(source, LineOf(*node), "emissions",
                     fmt::format("expected a section [emissions], got a {}", TypeName(*node)));
  }
  static const std::set<std::string, std::less<>> known = {
      "airborne_fraction", "pm10_fraction",      "pm2_5_fraction", "pm1_fraction", "pm0_1_fraction",
      "emep_vehicle",      "emep_tsp_mg_per_km", "axles",          "load_factor"};
  for (const auto& [k, v] : *t) {
    if (!known.count(k.str())) {
      throw InputError(source, LineOf(v), "emissions." + std::string(k.str()),
                       fmt::format("unknown key (known keys: {})", kKnown));
    }
  }
  wear::EmissionParams e = *p;
  if (const toml::node* n = t->get("emep_vehicle")) {
    const auto* s = n->as_string();
    try {
      if (s == nullptr) throw std::invalid_argument("expected a string, got a " + TypeName(*n));
      e.vehicle = wear::ParseEmepVehicle(s->get());
    } catch (const std::invalid_argument& x) {
      throw InputError(source, LineOf(*n), "emissions.emep_vehicle", x.what());
    }
    e.tsp_factor = wear::EmepCategoryTsp(e.vehicle);
  }
  const double inf = std::numeric_limits<double>::infinity();
  Number(*t, source, "airborne_fraction", 0.0, 1.0, &e.airborne_fraction);
  Number(*t, source, "pm10_fraction", 0.0, 1.0, &e.pm10_fraction);
  Number(*t, source, "pm2_5_fraction", 0.0, 1.0, &e.pm2_5_fraction);
  Number(*t, source, "pm1_fraction", 0.0, 1.0, &e.pm1_fraction);
  Number(*t, source, "pm0_1_fraction", 0.0, 1.0, &e.pm0_1_fraction);
  Number(*t, source, "emep_tsp_mg_per_km", 0.0, inf, &e.tsp_factor);
  Number(*t, source, "load_factor", 0.0, 1.0, &e.load_factor);
  if (const toml::node* n = t->get("axles")) {
    const auto* i = n->as_integer();
    if (i == nullptr || i->get() < 1 || i->get() > 20) {
      throw InputError(
          source, LineOf(*n), "emissions.axles",
          i == nullptr ? fmt::format("expected an integer in [1, 20], got a {}",
                                     n->is_floating_point() ? "non-integer number" : TypeName(*n))
                       : fmt::format("expected an integer in [1, 20], got {}", i->get()));
    }
    e.axles = static_cast<int>(i->get());
  }
  for (std::string_view key : {"axles", "load_factor"}) {
    if (t->contains(key) && e.vehicle != wear::EmepVehicle::kHeavyDuty) {
      throw InputError(source, LineOf(*t->get(key)), "emissions." + std::string(key),
                       "used only with emep_vehicle = \"heavy_duty\"");
    }
  }
  if (const std::string what = wear::CheckEmissionParams(e); !what.empty()) {
    // The size classes out of order: named at the first fraction key given.
    const toml::node* at = t->get("pm10_fraction");
    for (std::string_view k : {"pm0_1_fraction", "pm1_fraction", "pm2_5_fraction"}) {
      if (t->get(k) != nullptr) at = t->get(k);
    }
    throw InputError(source, at ? LineOf(*at) : LineOf(*t), "emissions.pm10_fraction",
                     what.substr(what.find(": ") + 2));
  }
  *p = e;
}

std::string WriteEmissionsSection(const wear::EmissionParams& p) {
  std::string out = "\n[emissions]\n";
  const auto num = [&](std::string_view key, double v, std::string_view doc) {
    out += fmt::format(
        "# {}\n{} = {}\n", doc, key,
        v == std::floor(v) && std::abs(v) < 1e15 ? fmt::format("{:.1f}", v) : fmt::format("{}", v));
  };
  num("airborne_fraction", p.airborne_fraction,
      "share of the abraded mass that is airborne (TSP) [-]; default DERIVED: EMEP/EEA Tier 2 "
      "10.7 mg/km over the review's 110 mg/km");
  num("pm10_fraction", p.pm10_fraction, "PM10 share of the airborne mass [-] (EMEP/EEA Tier 2)");
  num("pm2_5_fraction", p.pm2_5_fraction, "PM2.5 share of the airborne mass [-]");
  num("pm1_fraction", p.pm1_fraction, "PM1 share of the airborne mass [-]");
  num("pm0_1_fraction", p.pm0_1_fraction, "PM0.1 share of the airborne mass [-]");
  out += fmt::format(
      "# EMEP/EEA Tier 2 category of the factor reported beside the figures\n"
      "emep_vehicle = \"{}\"\n",
      wear::EmepVehicleName(p.vehicle));
  num("emep_tsp_mg_per_km", p.tsp_factor, "Tier 2 TSP factor of the category [mg/km]");
  if (p.vehicle == wear::EmepVehicle::kHeavyDuty) {
    out += fmt::format("# heavy duty: number of axles\naxles = {}\n", p.axles);
    num("load_factor", p.load_factor, "heavy duty: load factor LF [-] in [0, 1]");
  }
  return out;
}

}  // namespace tirewear::io
