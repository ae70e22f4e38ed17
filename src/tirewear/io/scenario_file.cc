#include "tirewear/io/scenario_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "tirewear/common/units.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/road_file.h"
#include "tirewear/io/toml_text.h"
#include "tirewear/io/trace.h"
#include "tirewear/io/value_check.h"
#include "tirewear/io/vehicle_file.h"
#include "tirewear/road/iso8608.h"

namespace tirewear::io {
namespace {

using common::kDegToRad;

/// A file unit: SI = scale * file + offset.
struct Unit {
  double scale = 1.0;
  double offset = 0.0;
};
constexpr Unit kOne{1.0, 0.0};
constexpr Unit kMm{1e-3, 0.0};
constexpr Unit kKm{1e3, 0.0};
constexpr Unit kKpa{1e3, 0.0};
constexpr Unit kKmh{1.0 / 3.6, 0.0};
constexpr Unit kDeg{kDegToRad, 0.0};
constexpr Unit kCelsius{1.0, common::kKelvinOffset};
constexpr Unit kNPerMm{1e3, 0.0};
constexpr Unit kMpaPerM{1e6, 0.0};
constexpr Unit kMm3{1e-9, 0.0};

/// Reading direction: takes values out of a TOML table, checks and converts them, and
/// remembers which keys were used so that unknown keys are reported.
class Reader {
 public:
  Reader(std::string file) : file_(std::move(file)) {}

  static constexpr bool kReading = true;

  /// Enters table `t` whose dotted name is `path` (for messages).
  void Enter(const toml::table* t, std::string path) {
    table_ = t;
    path_ = std::move(path);
    used_.clear();
  }
  /// Reports the first key of the current table that no field consumed.
  void Leave(std::string_view known_hint = {}) {
    if (table_ == nullptr) return;
    for (const auto& [k, v] : *table_) {
      if (!used_.count(std::string(k.str()))) {
        std::string what = "unknown key";
        if (!known_hint.empty()) what += fmt::format(" (known keys: {})", known_hint);
        throw InputError(file_, LineOf(v), Key(k.str()), what);
      }
    }
  }

  std::string Key(std::string_view k) const {
    return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
  }
  int TableLine() const { return table_ ? LineOf(*table_) : 0; }

  const toml::node* Find(std::string_view key, Need need, std::string_view expected) {
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    used_.insert(std::string(key));
    if (n == nullptr && need == Need::kRequired) {
      throw InputError(file_, TableLine(), Key(key),
                       fmt::format("missing required key (expected {})", expected));
    }
    return n;
  }

  double ToNumber(const toml::node& n, std::string_view key, Check c) {
    double v = 0.0;
    if (auto f = n.as_floating_point()) {
      v = f->get();
    } else if (auto i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else {
      throw InputError(file_, LineOf(n), Key(key),
                       fmt::format("expected {}, got a {}", CheckText(c), TypeName(n)));
    }
    if (!Passes(c, v)) {
      throw InputError(file_, LineOf(n), Key(key),
                       fmt::format("expected {}, got {}", CheckText(c), v));
    }
    return v;
  }

  void Num(std::string_view key, double& v, Unit u, Check c, Need need = Need::kOptional) {
    const toml::node* n = Find(key, need, CheckText(c));
    if (n == nullptr) return;
    v = u.scale * ToNumber(*n, key, c) + u.offset;
  }
  /// A number that may be absent (stays NaN).
  void MaybeNum(std::string_view key, double& v, Unit u, Check c) { Num(key, v, u, c); }

  void Int(std::string_view key, int& v, int min_value, Need need = Need::kOptional) {
    const std::string expected = fmt::format("an integer >= {}", min_value);
    const toml::node* n = Find(key, need, expected);
    if (n == nullptr) return;
    auto i = n->as_integer();
    if (!i || i->get() < min_value || i->get() > 100000000) {
      throw InputError(file_, LineOf(*n), Key(key), "expected " + expected);
    }
    v = static_cast<int>(i->get());
  }

  void Flag(std::string_view key, bool& v) {
    const toml::node* n = Find(key, Need::kOptional, "true or false");
    if (n == nullptr) return;
    auto b = n->as_boolean();
    if (!b) {
      throw InputError(file_, LineOf(*n), Key(key),
                       fmt::format("expected true or false, got a {}", TypeName(*n)));
    }
    v = b->get();
  }

  void Str(std::string_view key, std::string& v, Need need = Need::kOptional) {
    const toml::node* n = Find(key, need, "a string");
    if (n == nullptr) return;
    auto s = n->as_string();
    if (!s) {
      throw InputError(file_, LineOf(*n), Key(key),
                       fmt::format("expected a string, got a {}", TypeName(*n)));
    }
    v = s->get();
  }

  template <class E>
  void Enum(std::string_view key, E& v, std::initializer_list<std::pair<const char*, E>> options,
            Need need = Need::kOptional) {
    std::string names;
    for (const auto& [name, e] : options)
      names += (names.empty() ? "" : ", ") + fmt::format("\"{}\"", name);
    const toml::node* n = Find(key, need, "one of " + names);
    if (n == nullptr) return;
    auto s = n->as_string();
    if (s) {
      for (const auto& [name, e] : options) {
        if (s->get() == name) {
          v = e;
          return;
        }
      }
    }
    throw InputError(file_, LineOf(*n), Key(key),
                     fmt::format("expected one of {}, got {}", names,
                                 s ? Quoted(s->get()) : "a " + TypeName(*n)));
  }

  void NumList(std::string_view key, std::vector<double>& v, Unit u, Check c,
               Need need = Need::kOptional) {
    const toml::node* n = Find(key, need, "a list of numbers");
    if (n == nullptr) return;
    auto arr = n->as_array();
    if (!arr || arr->empty()) {
      throw InputError(file_, LineOf(*n), Key(key), "expected a non-empty list of numbers");
    }
    v.clear();
    for (std::size_t i = 0; i < arr->size(); ++i) {
      v.push_back(u.scale * ToNumber(*arr->get(i), fmt::format("{}[{}]", key, i), c) + u.offset);
    }
  }

  const std::string& file() const { return file_; }

  /// Reports a key-level error found after the key was read (cross-field checks).
  [[noreturn]] void Fail(std::string_view key, const std::string& what) const {
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    throw InputError(file_, n ? LineOf(*n) : TableLine(), Key(key), what);
  }

 private:
  std::string file_;
  const toml::table* table_ = nullptr;
  std::string path_;
  std::set<std::string> used_;
};

/// Writing direction: the same calls emit `key = value` lines in file units.
class Writer {
 public:
  static constexpr bool kReading = false;

  void Enter(std::string_view header) { out_ += fmt::format("\n[{}]\n", header); }
  void Leave(std::string_view = {}) {}

  static std::string Number(double v) {
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) {
      return fmt::format("{:.1f}", v);
    }
    return fmt::format("{}", v);
  }
  static std::string Quote(const std::string& s) {
    std::ostringstream os;
    os << toml::value<std::string>(s);
    return os.str();
  }

  void Num(std::string_view key, const double& v, Unit u, Check, Need = Need::kOptional) {
    out_ += fmt::format("{} = {}\n", key, Number((v - u.offset) / u.scale));
  }
  void MaybeNum(std::string_view key, const double& v, Unit u, Check c) {
    if (!std::isnan(v)) Num(key, v, u, c);
  }
  void Int(std::string_view key, const int& v, int, Need = Need::kOptional) {
    out_ += fmt::format("{} = {}\n", key, v);
  }
  void Flag(std::string_view key, const bool& v) {
    out_ += fmt::format("{} = {}\n", key, v ? "true" : "false");
  }
  void Str(std::string_view key, const std::string& v, Need = Need::kOptional) {
    out_ += fmt::format("{} = {}\n", key, Quote(v));
  }
  template <class E>
  void Enum(std::string_view key, const E& v,
            std::initializer_list<std::pair<const char*, E>> options, Need = Need::kOptional) {
    for (const auto& [name, e] : options) {
      if (e == v) {
        out_ += fmt::format("{} = \"{}\"\n", key, name);
        return;
      }
    }
  }
  void NumList(std::string_view key, const std::vector<double>& v, Unit u, Check,
               Need = Need::kOptional) {
    std::string items;
    for (double x : v) items += (items.empty() ? "" : ", ") + Number((x - u.offset) / u.scale);
    out_ += fmt::format("{} = [{}]\n", key, items);
  }
  void Raw(const std::string& s) { out_ += s; }
  std::string& text() { return out_; }

 private:
  std::string out_;
};

// ---- the field lists: one per section, used by both directions -------------------------

template <class A, class S>
void ScenarioFields(A& a, S& s) {
  a.Str("name", s.name, Need::kRequired);
  a.Str("description", s.description);
}

template <class A, class C>
void TireFields(A& a, C& c) {
  auto& t = c.structure;
  a.Str("name", c.tire_name);
  // The tire force model (tire/tire_force_model.h): the brush patch, or UniTire ([unitire]).
  a.Enum("model", c.tire_model,
         {{"brush", sim::TireModelKind::kBrush}, {"unitire", sim::TireModelKind::kUniTire}});
  a.Num("unloaded_radius_mm", t.unloaded_radius, kMm, Check::kPositive, Need::kRequired);
  a.Num("tread_width_mm", t.tread_width, kMm, Check::kPositive, Need::kRequired);
  a.Num("tread_depth_mm", t.tread_depth, kMm, Check::kPositive, Need::kRequired);
  a.Num("tread_density_kg_m3", t.tread_density, kOne, Check::kPositive, Need::kRequired);
  a.Num("net_to_gross", t.net_to_gross, kOne, Check::kFraction);
  a.Num("vertical_stiffness_base_n_per_mm", t.vertical_stiffness_base, kNPerMm, Check::kNonNegative,
        Need::kRequired);
  // N/mm per kPa = 1e3 N/m per 1e3 Pa = 1 N/m per Pa.
  a.Num("vertical_stiffness_per_pressure_n_per_mm_per_kpa", t.vertical_stiffness_per_pressure, kOne,
        Check::kNonNegative);
  a.Num("crown_drop_mm", t.crown_drop, kMm, Check::kNonNegative);
  a.Num("crown_exponent", t.crown_exponent, kOne, Check::kPositive);
  a.Num("load_share_exponent", t.load_share_exponent, kOne, Check::kNonNegative);
  a.Int("num_strips", t.num_strips, 1);
  a.Num("pressure_kpa", c.inflation_pressure, kKpa, Check::kPositive, Need::kRequired);
  a.Flag("gas_law", c.gas_law);
  a.Num("rolling_resistance_coefficient", c.rrc_0, kOne, Check::kNonNegative);
  a.Num("rolling_resistance_speed_s_per_m", c.rrc_1, kOne, Check::kAny);
  a.Num("rolling_resistance_speed2_s2_per_m2", c.rrc_2, kOne, Check::kAny);
  a.Num("relaxation_length_x_mm", c.relaxation_length_x, kMm, Check::kNonNegative);
  a.Num("relaxation_length_y_mm", c.relaxation_length_y, kMm, Check::kNonNegative);
  a.Num("camber_reduction_factor", c.camber_reduction, kOne, Check::kFraction);
}

template <class A, class C>
void PatchFields(A& a, C& c) {
  a.Int("num_elements", c.patch.num_elements, 2);
  a.Flag("micro_slip", c.patch.micro_slip);
  a.Num("carcass_stiffness_mpa_per_m", c.carcass_stiffness, kMpaPerM, Check::kNonNegative);
}

template <class A, class F>
void FrictionFields(A& a, F& f) {
  a.Enum(
      "model", f.model,
      {{"constant", tire::FrictionModel::kConstant}, {"unitire", tire::FrictionModel::kUniTire}});
  a.Num("mu", f.mu_constant, kOne, Check::kPositive);
  a.Num("mu_0", f.mu_0, kOne, Check::kPositive);
  a.Num("mu_s", f.mu_s, kOne, Check::kPositive);
  a.Num("mu_1", f.mu_1, kOne, Check::kNonNegative);
  a.Num("v_m_ms", f.v_m, kOne, Check::kPositive);
  a.Num("shape_n", f.shape_n, kOne, Check::kPositive);
  a.Flag("wlf_shift", f.wlf_shift);
  a.Num("wlf_c1", f.wlf_c1, kOne, Check::kAny);
  a.Num("wlf_c2_k", f.wlf_c2, kOne, Check::kPositive);
  a.Num("glass_temperature_c", f.glass_temperature, kCelsius, Check::kAny);
  a.Num("pressure_exponent", f.pressure_exponent, kOne, Check::kNonNegative);
  a.Num("reference_pressure_kpa", f.reference_pressure, kKpa, Check::kPositive);
}

template <class A, class C>
void RubberFields(A& a, C& c) {
  a.NumList("hardness_temperature_c", c.rubber.hardness_temperature, kCelsius, Check::kAny,
            Need::kRequired);
  a.NumList("hardness_shore_a", c.rubber.hardness_shore_a, kOne, Check::kPositive, Need::kRequired);
  a.Enum("interpolation", c.rubber.interpolation,
         {{"pchip", common::Interpolation::kPchip}, {"linear", common::Interpolation::kLinear}});
}

template <class A, class C>
void ThermalFields(A& a, C& c) {
  auto& t = c.thermal;
  a.Enum("model", c.temperature_from_trace, {{"lumped", false}, {"trace", true}});
  a.Str("trace_file", c.temperature_trace_file);
  a.Num("initial_temperature_c", c.initial_temperature, kCelsius, Check::kAny);
  a.Num("ambient_temperature_c", c.ambient_temperature, kCelsius, Check::kAny);
  a.Num("road_temperature_c", c.road_temperature, kCelsius, Check::kAny);
  const Need need = c.temperature_from_trace ? Need::kOptional : Need::kRequired;
  a.Num("surface_heat_capacity_j_per_k", t.surface_heat_capacity, kOne, Check::kPositive, need);
  a.Num("bulk_heat_capacity_j_per_k", t.bulk_heat_capacity, kOne, Check::kPositive, need);
  a.Num("gas_heat_capacity_j_per_k", t.gas_heat_capacity, kOne, Check::kPositive, need);
  a.Num("friction_heat_fraction", t.friction_heat_fraction, kOne, Check::kFraction);
  a.Num("hysteresis_bulk_fraction", t.hysteresis_bulk_fraction, kOne, Check::kFraction);
  a.Num("air_conductance_w_per_k", t.air_conductance_static, kOne, Check::kNonNegative, need);
  a.Num("air_conductance_speed_w_per_k_per_ms08", t.air_conductance_speed, kOne,
        Check::kNonNegative);
  a.Num("road_conductance_w_per_k", t.road_conductance, kOne, Check::kNonNegative);
  a.Num("surface_bulk_conductance_w_per_k", t.surface_bulk_conductance, kOne, Check::kPositive,
        need);
  a.Num("bulk_gas_conductance_w_per_k", t.bulk_gas_conductance, kOne, Check::kPositive, need);
  a.Num("gas_ambient_conductance_w_per_k", t.gas_ambient_conductance, kOne, Check::kNonNegative);
}

template <class A, class C>
void WearFields(A& a, C& c) {
  auto& w = c.wear_law;
  a.Enum("law", w.kind,
         {{"archard", wear::WearLawKind::kArchard},
          {"archard_hardness", wear::WearLawKind::kArchardHardness},
          {"energy", wear::WearLawKind::kEnergy},
          {"power_law", wear::WearLawKind::kPowerLaw}},
         Need::kRequired);
  a.Num("archard_k", w.archard_k, kOne, Check::kNonNegative);
  a.Num("archard_hardness_k_mm3_shore_per_j", w.archard_hardness_k, kMm3, Check::kNonNegative);
  a.Num("energy_coefficient_mm3_per_j", w.energy_coefficient, kMm3, Check::kNonNegative);
  a.Num("power_law_k1_kg_per_m2_s", w.power_law_k1, kOne, Check::kNonNegative);
  a.Num("power_law_k2", w.power_law_k2, kOne, Check::kPositive);
  // Element-wise or whole-patch (sim/wheel_corner.h); auto: element-wise where the tire model
  // has element outputs.
  a.Enum("patch_model", c.patch_wear,
         {{"auto", sim::PatchWearModel::kAuto},
          {"elements", sim::PatchWearModel::kElements},
          {"whole_patch", sim::PatchWearModel::kWholePatch}});
  a.Int("num_sectors", c.num_sectors, 1);
  a.Num("step_depth_mm", c.step_depth, kMm, Check::kPositive);
  a.Num("step_distance_km", c.step_distance, kKm, Check::kNonNegative);
  a.Num("min_tread_depth_mm", c.min_tread_depth, kMm, Check::kNonNegative);
}

template <class A, class R>
void RigFields(A& a, R& r) {
  a.Enum("type", r.type,
         {{"drum", RigType::kDrum},
          {"flat_track", RigType::kFlatTrack},
          {"rear_axle", RigType::kRearAxle},
          {"multi_axle", RigType::kMultiAxle}},
         Need::kRequired);
  // Drum diameter in the file, radius inside.
  double diameter = 2.0 * r.drum.drum_radius;
  a.Num("drum_diameter_mm", diameter, kMm, Check::kPositive);
  if constexpr (A::kReading) r.drum.drum_radius = 0.5 * diameter;
  a.Num("equivalent_mass_kg", r.drum.equivalent_mass, kOne, Check::kNonNegative);
  a.Int("driven_wheels", r.drum.driven_wheels, 1);
  a.Num("road_load_n", r.drum.road_load_f0, kOne, Check::kNonNegative);
  a.Num("road_load_n_per_ms", r.drum.road_load_f1, kOne, Check::kNonNegative);
  a.Num("road_load_n_per_ms2", r.drum.road_load_f2, kOne, Check::kNonNegative);
  // The axle's loads come from its suspension; the other rigs need a load.
  // The vehicles' loads come from their suspension; the rigs need a load.
  const bool vehicle = r.type == RigType::kRearAxle || r.type == RigType::kMultiAxle;
  if (A::kReading || !vehicle) {
    a.Num("load_n", r.load, kOne, Check::kPositive, vehicle ? Need::kOptional : Need::kRequired);
  }
  a.Num("camber_deg", r.camber, kDeg, Check::kAny);
  a.Num("slip_angle_deg", r.slip_angle, kDeg, Check::kAny);
  a.Num("slip_ratio", r.slip_ratio, kOne, Check::kAny);
  a.Num("speed_kmh", r.speed, kKmh, Check::kNonNegative);
}

constexpr Unit kArcmin{common::kArcminToRad, 0.0};
constexpr Unit kArcminPerKn{common::kArcminToRad * 1e-3, 0.0};
constexpr Unit kArcminPerMm{common::kArcminToRad * 1e3, 0.0};

template <class A, class X>
void AxleFields(A& a, X& x) {
  auto& p = x.params;
  a.Num("body_mass_kg", p.body_mass, kOne, Check::kPositive, Need::kRequired);
  a.Num("roll_inertia_kg_m2", p.roll_inertia, kOne, Check::kPositive);
  a.Num("unsprung_mass_kg", p.unsprung_mass, kOne, Check::kPositive, Need::kRequired);
  double track = 2.0 * p.half_track;
  a.Num("track_mm", track, kMm, Check::kPositive, Need::kRequired);
  if constexpr (A::kReading) p.half_track = 0.5 * track;
  a.NumList("spring_travel_mm", p.spring_travel, kMm, Check::kAny, Need::kRequired);
  a.NumList("spring_force_n", p.spring_force, kOne, Check::kAny, Need::kRequired);
  a.NumList("damper_velocity_m_per_s", p.damper_velocity, kOne, Check::kAny, Need::kRequired);
  a.NumList("damper_force_n", p.damper_force, kOne, Check::kAny, Need::kRequired);
  a.Flag("damping", p.damping);
  a.Num("bump_stop_travel_mm", p.bump_stop_travel, kMm, Check::kAny);
  a.Num("bump_stop_stiffness_n_per_mm", p.bump_stop_stiffness, kNPerMm, Check::kNonNegative);
  a.Num("rebound_stop_travel_mm", p.rebound_stop_travel, kMm, Check::kAny);
  a.Num("rebound_stop_stiffness_n_per_mm", p.rebound_stop_stiffness, kNPerMm, Check::kNonNegative);
  a.Num("anti_roll_stiffness_n_per_mm", p.anti_roll_stiffness, kNPerMm, Check::kNonNegative);
  a.Num("tire_damping_n_s_per_m", p.tire_damping, kOne, Check::kNonNegative);
  a.Num("toe_arcmin", p.toe0, kArcmin, Check::kAny);
  a.Num("camber_arcmin", p.camber0, kArcmin, Check::kAny);
  a.NumList("kinematics_travel_mm", p.kinematics_travel, kMm, Check::kAny);
  a.NumList("toe_change_arcmin", p.toe_change, kArcmin, Check::kAny);
  a.NumList("camber_change_arcmin", p.camber_change, kArcmin, Check::kAny);
  a.Num("toe_gradient_arcmin_per_mm", p.toe_gradient, kArcminPerMm, Check::kAny);
  a.Num("camber_gradient_arcmin_per_mm", p.camber_gradient, kArcminPerMm, Check::kAny);
  a.Num("toe_per_fx_arcmin_per_kn", p.toe_per_fx, kArcminPerKn, Check::kAny);
  a.Num("toe_per_fy_arcmin_per_kn", p.toe_per_fy, kArcminPerKn, Check::kAny);
  a.Num("camber_per_fx_arcmin_per_kn", p.camber_per_fx, kArcminPerKn, Check::kAny);
  a.Num("camber_per_fy_arcmin_per_kn", p.camber_per_fy, kArcminPerKn, Check::kAny);
  a.Num("inertia_mass_kg", x.inertia_mass, kOne, Check::kNonNegative);
  a.Num("drag_area_m2", x.drag_area, kOne, Check::kNonNegative);
  a.Num("air_density_kg_m3", x.air_density, kOne, Check::kNonNegative);
  a.Num("resistance_n", x.resistance, kOne, Check::kNonNegative);
}

template <class A, class M>
void MultiAxleFields(A& a, M& m) {
  // The vehicle itself is a data file (io/vehicle_file.h), read at load time.
  a.Str("file", m.file, Need::kRequired);
  a.Enum("model", m.model,
         {{"nonlinear", vehicle::MultiAxleModel::kNonlinear},
          {"linear", vehicle::MultiAxleModel::kLinear}});
  a.Flag("compare_linear", m.compare_linear);
  a.MaybeNum("initial_toe_deg", m.initial_toe, kDeg, Check::kAny);
  a.Num("target_distance_km", m.target_distance, kKm, Check::kPositive);
}

/// UniTire lateral force (tire/unitire.h). Defaults: the crane ESTIMATE.
template <class A, class U>
void UniTireFields(A& a, U& u) {
  a.Num("reference_load_n", u.reference_load, kOne, Check::kPositive);
  a.Num("s1", u.s1, kOne, Check::kAny);
  a.Num("s2", u.s2, kOne, Check::kAny);
  a.Num("s3", u.s3, kOne, Check::kAny);
  a.Num("s4", u.s4, kOne, Check::kAny);
  a.Num("s5", u.s5, kOne, Check::kAny);
  a.Num("mu_0", u.mu_0, kOne, Check::kPositive);
  a.Num("mu_s", u.mu_s, kOne, Check::kPositive);
  a.Num("mu_1", u.mu_1, kOne, Check::kNonNegative);
  a.Num("v_m_ms", u.v_m, kOne, Check::kPositive);
}

template <class A, class R>
void RoadFields(A& a, R& r) {
  a.Enum("type", r.type,
         {{"flat", RoadType::kFlat}, {"iso8608", RoadType::kIso8608}, {"csv", RoadType::kCsv}});
  a.Enum("class", r.road_class,
         {{"A", 0}, {"B", 1}, {"C", 2}, {"D", 3}, {"E", 4}, {"F", 5}, {"G", 6}, {"H", 7}});
  a.Int("seed", r.seed, 0);
  a.Num("length_m", r.length, kOne, Check::kPositive);
  a.Num("step_mm", r.step, kMm, Check::kPositive);
  a.Num("coherence", r.coherence, kOne, Check::kFraction);
  a.Int("num_waves", r.num_waves, 0);
  a.Str("file", r.file);
}

template <class A, class S>
void SimulationFields(A& a, S& s) {
  a.Num("time_step_s", s.time_step, kOne, Check::kPositive);
  a.Num("rest_time_step_s", s.rest_time_step, kOne, Check::kPositive);
  a.Num("slip_force_tolerance_n", s.slip_force_tolerance, kOne, Check::kPositive);
  a.Num("patch_time_step_s", s.patch_time_step, kOne, Check::kNonNegative);
}

template <class A, class O>
void OutputFields(A& a, O& o) {
  a.Str("directory", o.directory);
  a.Num("timeseries_rate_hz", o.timeseries_rate, kOne, Check::kPositive);
  a.Flag("progress", o.progress);
}

template <class A, class P>
void ProjectionFields(A& a, P& p) {
  a.Num("target_distance_km", p.target_distance, kKm, Check::kNonNegative);
  a.Num("max_update_depth_mm", p.max_update_depth, kMm, Check::kPositive);
  a.Str("phase", p.phase);
}

template <class A, class P>
void PhaseFields(A& a, P& p) {
  a.Str("name", p.name, Need::kRequired);
  a.Flag("rest", p.rest);
  a.Flag("report", p.report);
  a.Num("duration_s", p.duration, kOne, Check::kNonNegative);
  a.Str("profile", p.profile);
  a.Str("trace_file", p.trace_file);
  a.Num("distance_km", p.distance, kKm, Check::kNonNegative);
  a.MaybeNum("load_n", p.load, kOne, Check::kPositive);
  a.MaybeNum("speed_kmh", p.speed, kKmh, Check::kNonNegative);
  a.MaybeNum("slip_angle_deg", p.slip_angle, kDeg, Check::kAny);
  a.MaybeNum("slip_ratio", p.slip_ratio, kOne, Check::kAny);
  a.MaybeNum("camber_deg", p.camber, kDeg, Check::kAny);
}

constexpr std::string_view kSections =
    "scenario, tire, contact_patch, friction, rubber, thermal, wear, rig, axle, vehicle, road, "
    "simulation, output, projection, profile, phase, sweep";

// ---- reading ------------------------------------------------------------------------------

const toml::table* SubTable(Reader& r, const toml::table& root, std::string_view name,
                            bool required) {
  const toml::node* n = root.get(name);
  if (n == nullptr) {
    if (required) {
      throw InputError(r.file(), 0, std::string(name),
                       fmt::format("missing required section [{}]", name));
    }
    return nullptr;
  }
  const toml::table* t = n->as_table();
  if (t == nullptr) {
    throw InputError(r.file(), LineOf(*n), std::string(name),
                     fmt::format("expected a section [{}], got a {}", name, TypeName(*n)));
  }
  return t;
}

template <class Fn>
void ReadSection(Reader& r, const toml::table& root, std::string_view name, bool required,
                 Fn&& fields) {
  const toml::table* t = SubTable(r, root, name, required);
  if (t == nullptr) return;  // an optional section left out: its defaults stand
  r.Enter(t, std::string(name));
  fields();
  r.Leave();
}

std::string ResolvePath(const std::string& base_dir, const std::string& p) {
  if (p.empty()) return p;
  std::filesystem::path path(p);
  if (path.is_absolute() || base_dir.empty()) return path.lexically_normal().string();
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

void ReadProfiles(Reader& r, const toml::table& root, Scenario& s) {
  const toml::table* profiles = SubTable(r, root, "profile", false);
  if (profiles == nullptr) return;
  for (const auto& [k, v] : *profiles) {
    const std::string path = "profile." + std::string(k.str());
    const toml::table* t = v.as_table();
    if (t == nullptr) {
      throw InputError(r.file(), LineOf(v), path, "expected a table [profile.NAME]");
    }
    ProfileConfig p;
    p.name = std::string(k.str());
    r.Enter(t, path);
    r.Str("channel", p.channel);
    ChannelUnit unit;
    try {
      unit = ParseChannelUnit(p.channel);
    } catch (const std::invalid_argument& e) {
      throw InputError(r.file(), LineOf(*t), path + ".channel", e.what());
    }
    const Unit u{unit.scale, unit.offset};
    r.Num("initial", p.initial, u, unit.non_negative ? Check::kNonNegative : Check::kAny,
          Need::kRequired);
    r.Int("repeat", p.repeat, 1);
    r.Str("note", p.note);
    const toml::node* segs = r.Find("segments", Need::kRequired, "a list of segments");
    r.Leave();
    const toml::array* arr = segs->as_array();
    if (arr == nullptr || arr->empty()) {
      throw InputError(r.file(), LineOf(*segs), path + ".segments",
                       "expected a non-empty list of { ramp_to = X, duration_s = T } or "
                       "{ hold_s = T }");
    }
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::table* st = arr->get(i)->as_table();
      const std::string spath = fmt::format("{}.segments[{}]", path, i);
      if (st == nullptr) {
        throw InputError(r.file(), LineOf(*arr->get(i)), spath, "expected an inline table");
      }
      r.Enter(st, spath);
      ProfileSegment seg;
      if (st->contains("hold_s")) {
        seg.kind = ProfileSegment::Kind::kHold;
        r.Num("hold_s", seg.duration, kOne, Check::kPositive, Need::kRequired);
      } else {
        seg.kind = ProfileSegment::Kind::kRamp;
        r.Num("ramp_to", seg.target, u, unit.non_negative ? Check::kNonNegative : Check::kAny,
              Need::kRequired);
        r.Num("duration_s", seg.duration, kOne, Check::kPositive, Need::kRequired);
      }
      r.Leave("ramp_to, duration_s, hold_s");
      p.segments.push_back(seg);
    }
    s.profiles.push_back(std::move(p));
  }
}

void ReadPhases(Reader& r, const toml::table& root, Scenario& s) {
  const toml::node* n = root.get("phase");
  if (n == nullptr) {
    throw InputError(r.file(), 0, "phase", "missing required [[phase]] list (at least one phase)");
  }
  const toml::array* arr = n->as_array();
  if (arr == nullptr || arr->empty() || !arr->is_array_of_tables()) {
    throw InputError(r.file(), LineOf(*n), "phase", "expected a list of [[phase]] tables");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table* t = arr->get(i)->as_table();
    PhaseConfig p;
    r.Enter(t, fmt::format("phase[{}]", i));
    PhaseFields(r, p);
    r.Leave();
    const int line = LineOf(*t);
    const std::string key = fmt::format("phase[{}]", i);
    if (!names.insert(p.name).second) {
      throw InputError(r.file(), line, key + ".name", "duplicate phase name '" + p.name + "'");
    }
    if (!p.profile.empty() && !p.trace_file.empty()) {
      throw InputError(r.file(), line, key,
                       "give either 'profile' or 'trace_file' for a phase, not both");
    }
    if (!p.profile.empty()) {
      bool found = false;
      for (const auto& pr : s.profiles) found = found || pr.name == p.profile;
      if (!found) {
        throw InputError(r.file(), line, key + ".profile",
                         "no [profile." + p.profile + "] in the scenario");
      }
    }
    if (p.rest && p.duration <= 0) {
      throw InputError(r.file(), line, key + ".duration_s",
                       "a rest phase needs a positive duration_s");
    }
    if (!p.rest && p.profile.empty() && p.trace_file.empty() && p.duration <= 0 &&
        p.distance <= 0) {
      throw InputError(r.file(), line, key,
                       "a rolling phase needs a profile, a trace_file, a duration_s or a "
                       "distance_km");
    }
    p.trace_file = ResolvePath(s.base_dir, p.trace_file);
    s.phases.push_back(std::move(p));
  }
}

void ValidateModels(const Scenario& s) {
  auto check = [&](const char* section, auto&& fn) {
    try {
      fn();
    } catch (const std::invalid_argument& e) {
      throw InputError(s.source, 0, section, e.what());
    }
  };
  const auto& c = s.corner;
  check("tire", [&] { c.structure.Validate(); });
  check("contact_patch", [&] { c.patch.Validate(); });
  check("friction", [&] { c.friction.Validate(); });
  check("rubber", [&] { c.rubber.Validate(); });
  if (!c.temperature_from_trace) check("thermal", [&] { c.thermal.Validate(); });
  check("wear", [&] {
    wear::WearLawParams w = c.wear_law;
    w.density = c.structure.tread_density;
    w.Validate();
  });
  check("rig", [&] { s.rig.drum.Validate(); });
  if (s.rig.type == RigType::kRearAxle) check("axle", [&] { s.rig.axle.params.Validate(); });
  if (c.tire_model == sim::TireModelKind::kUniTire) check("unitire", [&] { c.unitire.Validate(); });
  if (s.rig.road.type == RoadType::kIso8608) {
    check("road", [&] {
      road::Iso8608Params p;
      p.road_class = static_cast<road::RoadClass>(s.rig.road.road_class);
      p.length = s.rig.road.length;
      p.step = s.rig.road.step;
      p.coherence = s.rig.road.coherence;
      p.num_waves = s.rig.road.num_waves;
      p.Validate();
    });
  }
  if (s.rig.road.type == RoadType::kCsv && s.rig.road.file.empty()) {
    throw InputError(s.source, 0, "road.file", "road.type = \"csv\" needs a file");
  }
  if (!s.projection.phase.empty()) {
    bool found = false;
    for (const auto& p : s.phases) found = found || p.name == s.projection.phase;
    if (!found) {
      throw InputError(s.source, 0, "projection.phase",
                       "no phase named '" + s.projection.phase + "'");
    }
  }
  if (c.structure.VerticalStiffness(c.inflation_pressure) <= 0) {
    throw InputError(s.source, 0, "tire.vertical_stiffness_base_n_per_mm",
                     "the vertical stiffness at the inflation pressure must be > 0");
  }
  if (c.temperature_from_trace && c.temperature_trace_file.empty()) {
    throw InputError(s.source, 0, "thermal.trace_file",
                     "thermal.model = \"trace\" needs a trace_file (time_s,temperature_c)");
  }
}

/// Reads every file the scenario names, once, into the scenario (the simulation opens none).
void LoadFiles(Scenario& s) {
  for (auto& p : s.phases) {
    if (!p.trace_file.empty()) {
      p.trace =
          ReadTraceCsv(p.trace_file, fmt::format("phase[{}].trace_file", &p - s.phases.data()));
    }
  }
  if (s.corner.temperature_from_trace) {
    s.corner.temperature_trace =
        ReadTraceCsv(s.corner.temperature_trace_file, "thermal.trace_file");
    if (!s.corner.temperature_trace.HasChannel("temperature")) {
      throw InputError(s.corner.temperature_trace_file, 0, "thermal.trace_file",
                       "expected a column temperature_c (or temperature_k) in the trace");
    }
  }
  if (s.rig.type == RigType::kMultiAxle) {
    const vehicle::VehicleSpec v = ReadVehicleFile(s.rig.multi_axle.file, "vehicle.file");
    s.rig.multi_axle.vehicle = v.params;
    s.rig.multi_axle.steering_ratio = v.steering_ratio;
  }
  if (s.rig.road.type == RoadType::kCsv) {
    s.rig.road.measured =
        std::make_shared<const road::RoadProfile>(ReadRoadCsv(s.rig.road.file, "road.file"));
  }
}

}  // namespace

Scenario ParseScenario(std::string_view text, const std::string& source,
                       const std::string& base_dir) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(source, 0, "", "empty scenario file: expected TOML sections");
  }
  const toml::table root = ParseToml(text, source);
  Scenario s;
  s.source = source;
  s.base_dir = base_dir;
  Reader r(source);

  static const std::set<std::string> known = {
      "scenario",   "tire",    "unitire", "contact_patch", "friction", "rubber",     "thermal",
      "wear",       "rig",     "axle",    "vehicle",       "road",     "simulation", "output",
      "projection", "profile", "phase",   "sweep"};  // [sweep] is read by
                                                     // io/sweep_file.h
  for (const auto& [k, v] : root) {
    if (!known.count(std::string(k.str()))) {
      throw InputError(source, LineOf(v), std::string(k.str()),
                       fmt::format("unknown section (known: {})", kSections));
    }
  }

  ReadSection(r, root, "scenario", true, [&] { ScenarioFields(r, s); });
  ReadSection(r, root, "tire", true, [&] { TireFields(r, s.corner); });
  ReadSection(r, root, "unitire", false, [&] { UniTireFields(r, s.corner.unitire); });
  if (s.corner.tire_model != sim::TireModelKind::kUniTire && root.contains("unitire")) {
    throw InputError(source, LineOf(*root.get("unitire")), "unitire",
                     "a [unitire] section needs tire.model = \"unitire\"");
  }
  ReadSection(r, root, "contact_patch", false, [&] { PatchFields(r, s.corner); });
  ReadSection(r, root, "friction", false, [&] { FrictionFields(r, s.corner.friction); });
  ReadSection(r, root, "rubber", true, [&] { RubberFields(r, s.corner); });
  ReadSection(r, root, "thermal", true, [&] { ThermalFields(r, s.corner); });
  ReadSection(r, root, "wear", true, [&] { WearFields(r, s.corner); });
  ReadSection(r, root, "rig", true, [&] { RigFields(r, s.rig); });
  const bool multi = s.rig.type == RigType::kMultiAxle;
  ReadSection(r, root, "vehicle", multi, [&] { MultiAxleFields(r, s.rig.multi_axle); });
  if (!multi && root.contains("vehicle")) {
    throw InputError(source, LineOf(*root.get("vehicle")), "vehicle",
                     "a [vehicle] section needs rig.type = \"multi_axle\"");
  }
  const bool axle = s.rig.type == RigType::kRearAxle;
  ReadSection(r, root, "axle", axle, [&] { AxleFields(r, s.rig.axle); });
  ReadSection(r, root, "road", false, [&] { RoadFields(r, s.rig.road); });
  if (!axle && root.contains("axle")) {
    throw InputError(source, LineOf(*root.get("axle")), "axle",
                     "an [axle] section needs rig.type = \"rear_axle\"");
  }
  ReadSection(r, root, "simulation", false, [&] { SimulationFields(r, s.simulation); });
  ReadSection(r, root, "output", false, [&] { OutputFields(r, s.output); });
  ReadSection(r, root, "projection", false, [&] { ProjectionFields(r, s.projection); });
  ReadProfiles(r, root, s);
  ReadPhases(r, root, s);

  s.corner.wear_law.density = s.corner.structure.tread_density;
  s.corner.temperature_trace_file = ResolvePath(base_dir, s.corner.temperature_trace_file);
  s.rig.road.file = ResolvePath(base_dir, s.rig.road.file);
  s.rig.multi_axle.file = ResolvePath(base_dir, s.rig.multi_axle.file);
  if (s.output.directory.empty()) s.output.directory = "results/" + s.name;
  ValidateModels(s);
  LoadFiles(s);
  return s;
}

Scenario ReadScenarioFile(const std::string& path) {
  const std::string base = std::filesystem::path(path).parent_path().string();
  return ParseScenario(ReadScenarioText(path), path, base);
}

std::string WriteScenario(const Scenario& s_in) {
  Scenario s = s_in;  // the field lists take non-const references
  Writer w;
  w.Raw(
      "# Fully resolved tirewear scenario: every default filled in. SI values converted\n"
      "# back to the units named in each key.\n");
  w.Enter("scenario");
  ScenarioFields(w, s);
  w.Enter("tire");
  TireFields(w, s.corner);
  if (s.corner.tire_model == sim::TireModelKind::kUniTire) {
    w.Enter("unitire");
    UniTireFields(w, s.corner.unitire);
  }
  w.Enter("contact_patch");
  PatchFields(w, s.corner);
  w.Enter("friction");
  FrictionFields(w, s.corner.friction);
  w.Enter("rubber");
  RubberFields(w, s.corner);
  w.Enter("thermal");
  ThermalFields(w, s.corner);
  w.Enter("wear");
  WearFields(w, s.corner);
  w.Enter("rig");
  RigFields(w, s.rig);
  if (s.rig.type == RigType::kRearAxle) {
    w.Enter("axle");
    AxleFields(w, s.rig.axle);
  }
  if (s.rig.type == RigType::kMultiAxle) {
    w.Enter("vehicle");
    MultiAxleFields(w, s.rig.multi_axle);
  }
  w.Enter("road");
  RoadFields(w, s.rig.road);
  w.Enter("simulation");
  SimulationFields(w, s.simulation);
  w.Enter("output");
  OutputFields(w, s.output);
  w.Enter("projection");
  ProjectionFields(w, s.projection);
  for (auto& p : s.profiles) {
    w.Enter("profile." + p.name);
    ChannelUnit unit = ParseChannelUnit(p.channel);
    const Unit u{unit.scale, unit.offset};
    w.Str("channel", p.channel);
    w.Num("initial", p.initial, u, Check::kAny);
    w.Int("repeat", p.repeat, 1);
    w.Str("note", p.note);
    std::string segs = "segments = [\n";
    for (const auto& seg : p.segments) {
      if (seg.kind == ProfileSegment::Kind::kHold) {
        segs += fmt::format("  {{ hold_s = {} }},\n", Writer::Number(seg.duration));
      } else {
        segs += fmt::format("  {{ ramp_to = {}, duration_s = {} }},\n",
                            Writer::Number((seg.target - u.offset) / u.scale),
                            Writer::Number(seg.duration));
      }
    }
    w.Raw(segs + "]\n");
  }
  for (auto& p : s.phases) {
    w.Raw("\n[[phase]]\n");
    PhaseFields(w, p);
  }
  return w.text();
}

}  // namespace tirewear::io
