#include "tirewear/io/vehicle_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "tirewear/common/units.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/input_file.h"
#include "tirewear/io/toml_text.h"
#include "tirewear/io/value_check.h"

namespace tirewear::io {
namespace {

using common::kGravity;
using vehicle::AxleExtras;
using vehicle::AxleSpec;
using vehicle::MultiAxleParams;
using vehicle::SteerMode;
using vehicle::VehicleSpec;

/// A file unit: SI = file * multiply / divide. Decimal prefixes divide, so that a value in mm
/// becomes the double nearest to its decimal value in m (1650 mm reads as exactly 1.65 m).
struct Unit {
  double multiply = 1.0;
  double divide = 1.0;
};
constexpr Unit kOne{1.0, 1.0};
constexpr Unit kMm{1.0, 1e3};
constexpr Unit kKmh{1.0, 3.6};
constexpr Unit kDeg{common::kDegToRad, 1.0};  // also deg/N -> rad/N
constexpr Unit kArcmin{common::kArcminToRad, 1.0};
constexpr Unit kArcminPerKn{common::kArcminToRad, 1e3};

double ToSi(double file_value, Unit u) { return file_value * u.multiply / u.divide; }

constexpr std::size_t kMinAxles = 2;
constexpr std::size_t kMaxAxles = 10;
constexpr double kShareTolerance = 1e-6;  ///< drive / brake shares must sum to 1 within this

/// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// Reads the keys of one TOML table: converts to SI, range-checks, and remembers the keys it
/// was asked for, so that Leave() can report every other key as unknown.
class TableReader {
 public:
  TableReader(const std::string& file, const toml::table& table, std::string path)
      : file_(file), table_(table), path_(std::move(path)) {}

  std::string Key(std::string_view k) const { return path_ + "." + std::string(k); }
  int Line() const { return LineOf(table_); }
  bool Has(std::string_view k) const { return table_.get(k) != nullptr; }
  /// The line of key `k` when present, else the table's.
  int LineOfKey(std::string_view k) const {
    const toml::node* n = table_.get(k);
    return n != nullptr ? LineOf(*n) : Line();
  }

  [[noreturn]] void Fail(std::string_view k, const std::string& what) const {
    throw InputError(file_, LineOfKey(k), Key(k), what);
  }

  const toml::node* Find(std::string_view k, Need need, std::string_view expected) {
    if (std::find(known_.begin(), known_.end(), k) == known_.end()) known_.emplace_back(k);
    const toml::node* n = table_.get(k);
    if (n == nullptr && need == Need::kRequired) {
      std::string what = fmt::format("missing required key (expected {}", expected);
      for (const auto& [key, node] : table_) {
        if (EditDistance(key.str(), k) <= 2) {
          what += fmt::format("; is '{}' on line {} misspelt?", key.str(), LineOf(node));
          break;
        }
      }
      throw InputError(file_, Line(), Key(k), what + ")");
    }
    return n;
  }

  /// The SI value of number node `n` (key `k` for messages), checked by `c` after conversion.
  double ToNumber(const toml::node& n, const std::string& k, Unit u, Check c) const {
    double v = 0.0;
    if (auto f = n.as_floating_point()) {
      v = f->get();
    } else if (auto i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else {
      throw InputError(file_, LineOf(n), k,
                       fmt::format("expected {}, got a {}", CheckText(c), TypeName(n)));
    }
    // Converted first, then checked: finite in SI, then the range (io/value_check.h).
    const double si = ToSi(v, u);
    if (const std::string what = CheckFailure(c, v, si); !what.empty()) {
      throw InputError(file_, LineOf(n), k, what);
    }
    return si;
  }

  std::optional<double> MaybeNumber(std::string_view k, Unit u, Check c) {
    const toml::node* n = Find(k, Need::kOptional, CheckText(c));
    if (n == nullptr) return std::nullopt;
    return ToNumber(*n, Key(k), u, c);
  }

  double Number(std::string_view k, Unit u, Check c, Need need, double fallback = 0.0) {
    const toml::node* n = Find(k, need, CheckText(c));
    return n == nullptr ? fallback : ToNumber(*n, Key(k), u, c);
  }

  /// An optional non-empty list of numbers (empty when absent).
  std::vector<double> List(std::string_view k, Unit u, Check c) {
    const toml::node* n = Find(k, Need::kOptional, "a list of numbers");
    std::vector<double> v;
    if (n == nullptr) return v;
    const toml::array* arr = n->as_array();
    if (arr == nullptr || arr->empty()) {
      throw InputError(file_, LineOf(*n), Key(k),
                       n->is_array() ? std::string("expected a non-empty list of numbers")
                                     : "expected a list of numbers, got a " + TypeName(*n));
    }
    for (std::size_t i = 0; i < arr->size(); ++i) {
      v.push_back(ToNumber(*arr->get(i), fmt::format("{}[{}]", Key(k), i), u, c));
    }
    return v;
  }

  /// An optional list of exactly two numbers ([start, end] or [left, right]); a single
  /// number stands for both when `scalar_ok`.
  std::optional<std::array<double, 2>> Pair(std::string_view k, Unit u, Check c,
                                            std::string_view meaning, bool scalar_ok) {
    const std::string expected = scalar_ok
                                     ? fmt::format("a number or a list of 2 numbers {}", meaning)
                                     : fmt::format("a list of 2 numbers {}", meaning);
    const toml::node* n = Find(k, Need::kOptional, expected);
    if (n == nullptr) return std::nullopt;
    if (scalar_ok && (n->is_floating_point() || n->is_integer())) {
      const double v = ToNumber(*n, Key(k), u, c);
      return std::array<double, 2>{v, v};
    }
    const toml::array* arr = n->as_array();
    if (arr == nullptr || arr->size() != 2) {
      throw InputError(file_, LineOf(*n), Key(k),
                       arr == nullptr
                           ? fmt::format("expected {}, got a {}", expected, TypeName(*n))
                           : fmt::format("expected {}, got {} values", expected, arr->size()));
    }
    return std::array<double, 2>{ToNumber(*arr->get(0), Key(k) + "[0]", u, c),
                                 ToNumber(*arr->get(1), Key(k) + "[1]", u, c)};
  }

  std::optional<std::string> MaybeString(std::string_view k) {
    const toml::node* n = Find(k, Need::kOptional, "a string");
    if (n == nullptr) return std::nullopt;
    auto s = n->as_string();
    if (!s) {
      throw InputError(file_, LineOf(*n), Key(k),
                       fmt::format("expected a string, got a {}", TypeName(*n)));
    }
    return s->get();
  }

  template <class E>
  E Enum(std::string_view k, std::initializer_list<std::pair<const char*, E>> options, E fallback,
         Need need) {
    std::string names;
    for (const auto& [name, e] : options) {
      if (!names.empty()) names += ", ";
      names += Quoted(name);
    }
    const toml::node* n = Find(k, need, "one of " + names);
    if (n == nullptr) return fallback;
    auto s = n->as_string();
    if (s) {
      for (const auto& [name, e] : options) {
        if (s->get() == name) return e;
      }
    }
    throw InputError(file_, LineOf(*n), Key(k),
                     fmt::format("expected one of {}, got {}", names,
                                 s ? Quoted(s->get()) : "a " + TypeName(*n)));
  }

  /// The sub-table `k` ([path.k]) when present; marks it known.
  const toml::table* Section(std::string_view k) {
    if (std::find(sections_.begin(), sections_.end(), k) == sections_.end()) {
      sections_.emplace_back(k);
    }
    const toml::node* n = table_.get(k);
    if (n == nullptr) return nullptr;
    const toml::table* t = n->as_table();
    if (t == nullptr) {
      throw InputError(file_, LineOf(*n), Key(k),
                       fmt::format("expected a section [{}], got a {}", Key(k), TypeName(*n)));
    }
    return t;
  }

  /// Reports the first key or sub-table of the table that was never asked for.
  void Leave() const {
    for (const auto& [key, node] : table_) {
      const std::string_view k = key.str();
      if (node.is_table()) {
        if (std::find(sections_.begin(), sections_.end(), k) != sections_.end()) continue;
        std::string known;
        for (const std::string& s : sections_) {
          if (!known.empty()) known += ", ";
          known += "[" + Key(s) + "]";
        }
        throw InputError(file_, LineOf(node), Key(k),
                         known.empty() ? "unknown section (this table has no sections)"
                                       : "unknown section (known: " + known + ")");
      }
      if (std::find(known_.begin(), known_.end(), k) != known_.end()) continue;
      std::string_view nearest;
      std::size_t best = 3;  // suggest only a key within 2 edits
      for (const std::string& known : known_) {
        const std::size_t d = EditDistance(k, known);
        if (d < best) {
          best = d;
          nearest = known;
        }
      }
      throw InputError(
          file_, LineOf(node), Key(k),
          nearest.empty() ? std::string("unknown key (the keys are listed in docs/vehicle_file.md)")
                          : fmt::format("unknown key (did you mean '{}'?)", nearest));
    }
  }

 private:
  const std::string& file_;
  const toml::table& table_;
  std::string path_;
  std::vector<std::string> known_;
  std::vector<std::string> sections_;
};

constexpr std::string_view kModeNames[] = {"front", "follow", "low_speed", "mid_speed", "fixed"};

std::string_view ModeName(SteerMode m) { return kModeNames[static_cast<int>(m)]; }

/// Which key of each alternative an axle used, and where its table starts.
struct AxleKeys {
  int line = 0;
  std::string position;   // "x_mm" or "distance_from_front_mm"
  std::string toe;        // "toe_deg", "toe_arcmin" or ""
  std::string toe_slope;  // "toe_per_fy_deg_per_n", "toe_per_fy_arcmin_per_kn" or ""
  bool has_roll_share = false;
  bool has_static_load = false;
  bool has_drive_share = false;
  bool has_brake_share = false;
  double position_value = 0.0;  // [m], x or distance from the front
};

/// Either of two alternative keys (never both), read by `read`; returns the key used ("" for
/// neither).
template <class Fn>
std::string OneOf(TableReader& r, std::string_view first, std::string_view second, Fn&& read) {
  const bool has_first = r.Has(first), has_second = r.Has(second);
  if (has_first && has_second) {
    r.Fail(second, fmt::format("give either {} or {}, not both", first, second));
  }
  read(first, has_first);
  read(second, has_second);
  if (has_first) return std::string(first);
  if (has_second) return std::string(second);
  return {};
}

void CheckIncreasing(const TableReader& r, std::string_view k, const std::vector<double>& v,
                     bool strict, std::string_view why) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (strict ? !(v[i] > v[i - 1]) : !(v[i] >= v[i - 1])) {
      r.Fail(k, fmt::format("expected {} values{}, but [{}] does not {} [{}]",
                            strict ? "strictly increasing" : "non-decreasing", why, i,
                            strict ? "exceed" : "reach", i - 1));
    }
  }
}

/// A (abscissa, ordinate) table given as two lists: both or neither, equal sizes, >= 2 points.
void CheckTable(const TableReader& r, std::string_view xk, const std::vector<double>& x,
                std::string_view yk, const std::vector<double>& y) {
  if (x.empty() && y.empty()) return;
  if (x.empty()) r.Fail(yk, fmt::format("expected {} as well (the table's abscissa)", xk));
  if (y.empty()) r.Fail(xk, fmt::format("expected {} as well (the table's values)", yk));
  if (x.size() < 2) r.Fail(xk, fmt::format("expected at least 2 points, got {}", x.size()));
  if (y.size() != x.size()) {
    r.Fail(yk, fmt::format("expected {} values, one per {} point, got {}", x.size(), xk, y.size()));
  }
  CheckIncreasing(r, xk, x, true, "");
}

void ReadAxle(TableReader& r, std::size_t n, AxleSpec* a, AxleExtras* e, AxleKeys* keys) {
  keys->line = r.Line();
  keys->position = OneOf(r, "x_mm", "distance_from_front_mm", [&](std::string_view k, bool has) {
    const std::optional<double> v = r.MaybeNumber(k, kMm, Check::kAny);
    if (has) keys->position_value = *v;
  });
  if (keys->position.empty()) {
    r.Find("x_mm", Need::kRequired,
           "the axle's position x_mm from the CG, + forward, or distance_from_front_mm");
  }
  a->half_track = 0.5 * r.Number("track_mm", kMm, Check::kPositive, Need::kRequired);
  a->steer_mode = r.Enum("steer_mode",
                         {{"front", SteerMode::kFront},
                          {"follow", SteerMode::kFollow},
                          {"low_speed", SteerMode::kLowSpeed},
                          {"mid_speed", SteerMode::kMidSpeed},
                          {"fixed", SteerMode::kFixed}},
                         SteerMode::kFixed, Need::kRequired);
  a->roll_steer = r.Number("roll_steer", kOne, Check::kAny, Need::kOptional);
  a->unsprung_mass = r.Number("unsprung_mass_kg", kOne, Check::kNonNegative, Need::kRequired);
  a->unsprung_yaw_inertia =
      r.Number("unsprung_yaw_inertia_kg_m2", kOne, Check::kNonNegative, Need::kRequired);
  a->unsprung_cg_height =
      r.Number("unsprung_cg_height_mm", kMm, Check::kNonNegative, Need::kRequired);
  a->roll_center_height =
      r.Number("roll_center_height_mm", kMm, Check::kNonNegative, Need::kRequired);
  keys->has_roll_share = r.Has("roll_share");
  a->roll_share =
      r.Number("roll_share", kOne, Check::kFraction, Need::kOptional, 1.0 / static_cast<double>(n));
  keys->has_static_load = r.Has("static_load_n");
  a->static_load = r.Number("static_load_n", kOne, Check::kPositive, Need::kOptional);
  keys->toe = OneOf(r, "toe_deg", "toe_arcmin", [&](std::string_view k, bool) {
    // Within the slip-angle bound of the brush patch (io/value_check.h).
    const auto toe =
        r.Pair(k, k == "toe_deg" ? kDeg : kArcmin, Check::kSlipAngle, "[left, right]", true);
    if (toe) {
      a->toe_offset_left = (*toe)[0];
      a->toe_offset_right = (*toe)[1];
    }
  });
  keys->toe_slope =
      OneOf(r, "toe_per_fy_deg_per_n", "toe_per_fy_arcmin_per_kn", [&](std::string_view k, bool) {
        const auto slope = r.Pair(k, k == "toe_per_fy_deg_per_n" ? kDeg : kArcminPerKn, Check::kAny,
                                  "[left, right]", true);
        if (slope) {
          a->toe_slope_left = (*slope)[0];
          a->toe_slope_right = (*slope)[1];
        }
      });
  keys->has_drive_share = r.Has("drive_share");
  e->drive_share = r.Number("drive_share", kOne, Check::kFraction, Need::kOptional);
  keys->has_brake_share = r.Has("brake_share");
  e->brake_share = r.Number("brake_share", kOne, Check::kFraction, Need::kOptional);
  e->spring_travel = r.List("spring_travel_mm", kMm, Check::kAny);
  e->spring_force = r.List("spring_force_n", kOne, Check::kAny);
  e->damper_velocity = r.List("damper_velocity_m_per_s", kOne, Check::kAny);
  e->damper_force = r.List("damper_force_n", kOne, Check::kAny);
  e->kinematics_travel = r.List("kinematics_travel_mm", kMm, Check::kAny);
  e->toe_change = r.List("toe_change_arcmin", kArcmin, Check::kAny);
  e->camber_change = r.List("camber_change_arcmin", kArcmin, Check::kAny);
  e->camber0 = r.Number("camber_arcmin", kArcmin, Check::kCamber, Need::kOptional);
  e->toe_per_fx = r.Number("toe_per_fx_arcmin_per_kn", kArcminPerKn, Check::kAny, Need::kOptional);
  e->camber_per_fx =
      r.Number("camber_per_fx_arcmin_per_kn", kArcminPerKn, Check::kAny, Need::kOptional);
  e->camber_per_fy =
      r.Number("camber_per_fy_arcmin_per_kn", kArcminPerKn, Check::kAny, Need::kOptional);
  r.Leave();

  CheckTable(r, "spring_travel_mm", e->spring_travel, "spring_force_n", e->spring_force);
  CheckIncreasing(r, "spring_force_n", e->spring_force, true, " (a spring table is monotonic)");
  CheckTable(r, "damper_velocity_m_per_s", e->damper_velocity, "damper_force_n", e->damper_force);
  CheckIncreasing(r, "damper_force_n", e->damper_force, false, "");
  if (e->kinematics_travel.empty()) {
    for (const char* k : {"toe_change_arcmin", "camber_change_arcmin"}) {
      if (r.Has(k)) r.Fail(k, "expected kinematics_travel_mm as well (the table's abscissa)");
    }
  } else {
    if (e->toe_change.empty() && e->camber_change.empty()) {
      r.Fail("kinematics_travel_mm",
             "expected toe_change_arcmin or camber_change_arcmin as well (the table's values)");
    }
    if (!e->toe_change.empty()) {
      CheckTable(r, "kinematics_travel_mm", e->kinematics_travel, "toe_change_arcmin",
                 e->toe_change);
    }
    if (!e->camber_change.empty()) {
      CheckTable(r, "kinematics_travel_mm", e->kinematics_travel, "camber_change_arcmin",
                 e->camber_change);
    }
  }
}

/// What the [vehicle] table holds beyond MultiAxleParams, for the checks across tables.
struct VehicleKeys {
  int line = 0;
  bool has_sprung_mass = false;
  std::optional<double> steering_centre;
  std::optional<double> cg_from_front;
  const toml::table* roll = nullptr;
  int roll_line = 0;
};

void ReadVehicleTable(TableReader& r, VehicleSpec* spec, VehicleKeys* keys) {
  MultiAxleParams& p = spec->params;
  keys->line = r.Line();
  if (const auto name = r.MaybeString("name")) spec->name = *name;
  p.mass = r.Number("mass_kg", kOne, Check::kPositive, Need::kRequired);
  keys->has_sprung_mass = r.Has("sprung_mass_kg");
  p.sprung_mass = r.Number("sprung_mass_kg", kOne, Check::kPositive, Need::kOptional);
  p.yaw_inertia = r.Number("yaw_inertia_kg_m2", kOne, Check::kPositive, Need::kRequired);
  p.pitch_inertia = r.Number("pitch_inertia_kg_m2", kOne, Check::kNonNegative, Need::kRequired);
  p.roll_inertia = r.Number("roll_inertia_kg_m2", kOne, Check::kPositive, Need::kRequired);
  p.inertia_xz = r.Number("inertia_xz_kg_m2", kOne, Check::kAny, Need::kOptional);
  p.sprung_cg_height = r.Number("sprung_cg_height_mm", kMm, Check::kNonNegative, Need::kRequired);
  p.roll_axis_height = r.Number("roll_axis_height_mm", kMm, Check::kNonNegative, Need::kRequired);
  keys->steering_centre = r.MaybeNumber("steering_centre_mm", kMm, Check::kAny);
  spec->steering_ratio = r.Number("steering_ratio", kOne, Check::kPositive, Need::kOptional, 1.0);
  // How the toe slopes read the lateral force (vehicle/multi_axle.h ToeForceConvention).
  p.toe_convention = r.Enum("toe_force_convention",
                            {{"mirrored", vehicle::ToeForceConvention::kMirrored},
                             {"vehicle_axes", vehicle::ToeForceConvention::kVehicleAxes}},
                            vehicle::ToeForceConvention::kMirrored, Need::kOptional);
  for (const auto& [k, start, end] :
       {std::tuple{"low_speed_fade_kmh", &p.low_speed_fade_start, &p.low_speed_fade_end},
        std::tuple{"mid_speed_fade_kmh", &p.mid_speed_fade_start, &p.mid_speed_fade_end}}) {
    const auto fade = r.Pair(k, kKmh, Check::kNonNegative, "[start, end]", false);
    if (!fade) continue;
    if (!((*fade)[1] > (*fade)[0])) r.Fail(k, "expected [start, end] with end > start");
    *start = (*fade)[0];
    *end = (*fade)[1];
  }
  keys->cg_from_front = r.MaybeNumber("cg_from_front_mm", kMm, Check::kAny);
  const auto roll_k = r.MaybeNumber("roll_stiffness_n_m_per_rad", kOne, Check::kNonNegative);
  const auto roll_c = r.MaybeNumber("roll_damping_n_m_s_per_rad", kOne, Check::kNonNegative);
  keys->roll = r.Section("roll");
  r.Leave();
  if (keys->roll != nullptr) {
    for (const char* k : {"roll_stiffness_n_m_per_rad", "roll_damping_n_m_s_per_rad"}) {
      if (r.Has(k)) {
        r.Fail(k,
               "give either roll_stiffness_n_m_per_rad and roll_damping_n_m_s_per_rad or a "
               "[vehicle.roll] section, not both");
      }
    }
    keys->roll_line = LineOf(*keys->roll);
    return;
  }
  if (!roll_k || !roll_c) {
    r.Find(roll_k ? "roll_damping_n_m_s_per_rad" : "roll_stiffness_n_m_per_rad", Need::kRequired,
           "a number >= 0, or a [vehicle.roll] section");
  }
  p.roll_stiffness = *roll_k;
  p.roll_damping = *roll_c;
}

/// K_phi and C_phi of eq. 13 from hydro-pneumatic springs (eqs. 20-23): on every wheel one
/// spring at its static displacement under half the axle's sprung load (F_z0,i - m_i g)/2,
/// k_s = dF_s/dx there, and the damping C_eq of eq. 22; spacings B_K, B_C.
void ReadRollSprings(const std::string& file, const VehicleKeys& vk,
                     const std::vector<AxleKeys>& axle_keys, MultiAxleParams* p) {
  TableReader r(file, *vk.roll, "vehicle.roll");
  r.Enum("spring", {{"hydro_pneumatic", 0}}, 0, Need::kRequired);
  const double spring_spacing =
      r.Number("spring_spacing_mm", kMm, Check::kPositive, Need::kRequired);
  const double damper_spacing =
      r.Number("damper_spacing_mm", kMm, Check::kPositive, Need::kRequired);
  r.Leave();
  const std::size_t n = p->axles.size();
  std::vector<double> k(n), c(n, vehicle::kHydroPneumaticDamping);
  for (std::size_t i = 0; i < n; ++i) {
    const AxleSpec& a = p->axles[i];
    const double spring_load = 0.5 * (a.static_load - a.unsprung_mass * kGravity);
    if (!(spring_load > 0.0)) {
      const bool given = axle_keys[i].has_static_load;
      throw InputError(
          file, axle_keys[i].line,
          fmt::format("axle[{}].{}", i, given ? "static_load_n" : "unsprung_mass_kg"),
          fmt::format("the sprung load on the axle's springs, static_load_n - unsprung_mass_kg "
                      "g, must be > 0 for [vehicle.roll] spring = \"hydro_pneumatic\", got {} N",
                      2.0 * spring_load));
    }
    k[i] = vehicle::HydroPneumaticStiffness(vehicle::HydroPneumaticDisplacement(spring_load));
  }
  const vehicle::RollStiffnessDamping roll =
      vehicle::RollStiffnessFromSprings(k, k, c, c, spring_spacing, damper_spacing);
  p->roll_stiffness = roll.stiffness;
  p->roll_damping = roll.damping;
}

/// The file key and line that a MultiAxleParams::Validate() message is about.
struct FileKey {
  std::string key;
  int line = 0;
};

FileKey KeyOfModelMessage(std::string_view message, const VehicleKeys& vk,
                          const std::vector<AxleKeys>& axle_keys) {
  constexpr std::string_view kPrefix = "multi_axle.";
  FileKey fallback{"vehicle", vk.line};
  if (message.substr(0, kPrefix.size()) != kPrefix) return fallback;
  std::string_view field = message.substr(kPrefix.size());
  field = field.substr(0, field.find(' '));
  if (field.substr(0, 6) == "axles[") {
    const std::size_t close = field.find(']');
    if (close == std::string_view::npos || close + 2 > field.size()) return fallback;
    const std::string_view index = field.substr(6, close - 6);
    const std::string_view name = field.substr(close + 2);
    std::size_t i = 0;
    for (char ch : index) {
      if (ch < '0' || ch > '9') return fallback;
      i = 10 * i + static_cast<std::size_t>(ch - '0');
    }
    if (!index.empty() && i >= axle_keys.size()) return fallback;
    const AxleKeys& a = axle_keys[index.empty() ? 0 : i];
    std::string key;
    if (name == "x") {
      key = a.position;
    } else if (name == "half_track") {
      key = "track_mm";
    } else if (name == "toe_offset_left" || name == "toe_offset_right") {
      key = a.toe.empty() ? "toe_deg" : a.toe;
    } else if (name == "toe_slope_left" || name == "toe_slope_right") {
      key = a.toe_slope.empty() ? "toe_per_fy_deg_per_n" : a.toe_slope;
    } else if (name == "unsprung_mass" || name == "static_load") {
      key = std::string(name) + (name == "static_load" ? "_n" : "_kg");
    } else if (name == "unsprung_yaw_inertia") {
      key = "unsprung_yaw_inertia_kg_m2";
    } else if (name == "unsprung_cg_height" || name == "roll_center_height") {
      key = std::string(name) + "_mm";
    } else {
      key = std::string(name);  // roll_steer, roll_share, steer_mode
    }
    return {index.empty() ? "axle[]." + key : fmt::format("axle[{}].{}", i, key), a.line};
  }
  std::string key;
  int line = vk.line;
  if (field == "mass" || (field == "sprung_mass" && !vk.has_sprung_mass)) {
    key = "mass_kg";
  } else if (field == "sprung_mass") {
    key = "sprung_mass_kg";
  } else if (field == "yaw_inertia" || field == "roll_inertia" || field == "pitch_inertia" ||
             field == "inertia_xz") {
    key = std::string(field) + "_kg_m2";
  } else if (field == "sprung_cg_height" || field == "roll_axis_height" ||
             field == "steering_centre") {
    key = std::string(field) + "_mm";
  } else if (field == "roll_stiffness" || field == "roll_damping") {
    if (vk.roll != nullptr) return {"vehicle.roll", vk.roll_line};
    key = std::string(field) + (field == "roll_stiffness" ? "_n_m_per_rad" : "_n_m_s_per_rad");
  } else if (field == "low_speed_fade_start" || field == "low_speed_fade_end") {
    key = "low_speed_fade_kmh";
  } else if (field == "mid_speed_fade_start" || field == "mid_speed_fade_end") {
    key = "mid_speed_fade_kmh";
  } else {
    return fallback;
  }
  return {"vehicle." + key, line};
}

/// The shares of `field` over the axles sum to 1 when any axle gives one.
void CheckShares(const std::string& file, const std::vector<AxleKeys>& keys,
                 const std::vector<AxleExtras>& extras, bool AxleKeys::*has,
                 double AxleExtras::*share, std::string_view name) {
  double sum = 0.0;
  int line = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i].*has && line == 0) line = keys[i].line;
    sum += extras[i].*share;
  }
  if (line == 0) return;
  if (std::abs(sum - 1.0) > kShareTolerance) {
    throw InputError(file, line, fmt::format("axle[].{}", name),
                     fmt::format("expected the axles' shares to sum to 1, got {}", sum));
  }
}

/// A key given on every [[axle]] or on none.
void CheckAllOrNone(const std::string& file, const std::vector<AxleKeys>& keys, bool AxleKeys::*has,
                    std::string_view name) {
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (keys[i].*has != keys[0].*has) {
      throw InputError(file, keys[i].line, fmt::format("axle[{}].{}", i, name),
                       fmt::format("expected on every [[axle]] or on none: axle[0] {} it and "
                                   "axle[{}] {}",
                                   keys[0].*has ? "gives" : "does not give", i,
                                   keys[i].*has ? "does" : "does not"));
    }
  }
}

std::string ReadText(const std::string& path, const std::string& key) {
  static constexpr InputFileKind kVehicle{"a vehicle file (TOML)", "cannot open vehicle file",
                                          kTomlFileLimitBytes};
  return ReadInputFile(path, key, kVehicle);
}

}  // namespace

VehicleSpec ParseVehicle(std::string_view text, const std::string& source) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(source, 0, "",
                     "empty vehicle file: expected a [vehicle] table and 2 to 10 [[axle]] tables");
  }
  const toml::table root = ParseToml(text, source);
  for (const auto& [key, node] : root) {
    const std::string_view k = key.str();
    if (k == "vehicle" || k == "axle") continue;
    const bool section = node.is_table() || node.is_array_of_tables();
    throw InputError(source, LineOf(node), std::string(k),
                     section ? "unknown section (known: [vehicle], [vehicle.roll], [[axle]])"
                             : "unknown key (keys belong in [vehicle] or an [[axle]] table)");
  }
  const toml::node* vehicle_node = root.get("vehicle");
  if (vehicle_node == nullptr) {
    throw InputError(source, 0, "vehicle", "missing required section [vehicle]");
  }
  const toml::table* vehicle_table = vehicle_node->as_table();
  if (vehicle_table == nullptr) {
    throw InputError(source, LineOf(*vehicle_node), "vehicle",
                     "expected a section [vehicle], got a " + TypeName(*vehicle_node));
  }
  const toml::node* axle_node = root.get("axle");
  if (axle_node == nullptr) {
    throw InputError(source, 0, "axle",
                     "missing required [[axle]] tables (2 to 10, front to rear)");
  }
  const toml::array* axle_array = axle_node->as_array();
  if (axle_array == nullptr || !axle_array->is_array_of_tables() || axle_array->empty()) {
    throw InputError(
        source, LineOf(*axle_node), "axle",
        "expected [[axle]] tables (2 to 10, front to rear), got a " + TypeName(*axle_node));
  }
  const std::size_t n = axle_array->size();
  if (n < kMinAxles) {
    throw InputError(source, LineOf(*axle_array->get(0)), "axle",
                     fmt::format("expected at least {} [[axle]] tables, got {}", kMinAxles, n));
  }
  if (n > kMaxAxles) {
    throw InputError(source, LineOf(*axle_array->get(kMaxAxles)), "axle",
                     fmt::format("expected at most {} [[axle]] tables, got {}", kMaxAxles, n));
  }

  VehicleSpec spec;
  spec.source = source;
  spec.name = std::filesystem::path(source).stem().string();
  MultiAxleParams& p = spec.params;
  VehicleKeys vk;
  {
    TableReader r(source, *vehicle_table, "vehicle");
    ReadVehicleTable(r, &spec, &vk);
  }
  p.axles.resize(n);
  spec.axles.resize(n);
  std::vector<AxleKeys> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    TableReader r(source, *axle_array->get(i)->as_table(), fmt::format("axle[{}]", i));
    ReadAxle(r, n, &p.axles[i], &spec.axles[i], &keys[i]);
  }

  // Positions: x from the CG, or distances from the front with the CG at cg_from_front_mm
  // (default: their mean, so that equal springs carry equal loads).
  for (std::size_t i = 1; i < n; ++i) {
    if (keys[i].position != keys[0].position) {
      throw InputError(source, keys[i].line, fmt::format("axle[{}].{}", i, keys[i].position),
                       fmt::format("expected {} as on axle[0]: every [[axle]] gives its position "
                                   "the same way",
                                   keys[0].position));
    }
  }
  const bool from_front = keys[0].position == "distance_from_front_mm";
  if (vk.cg_from_front && !from_front) {
    throw InputError(source, vk.line, "vehicle.cg_from_front_mm",
                     "needs distance_from_front_mm on the axles (they give x_mm)");
  }
  double cg = 0.0;
  if (from_front) {
    if (vk.cg_from_front) {
      cg = *vk.cg_from_front;
    } else {
      for (const AxleKeys& k : keys) cg += k.position_value / static_cast<double>(n);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    p.axles[i].x = from_front ? cg - keys[i].position_value : keys[i].position_value;
    if (i > 0 && !(p.axles[i].x < p.axles[i - 1].x)) {
      throw InputError(
          source, keys[i].line, fmt::format("axle[{}].{}", i, keys[i].position),
          fmt::format("expected the axles front to rear, {} than axle[{}]'s {} mm, got {} mm",
                      from_front ? "greater" : "less", i - 1, 1e3 * keys[i - 1].position_value,
                      1e3 * keys[i].position_value));
    }
  }

  CheckAllOrNone(source, keys, &AxleKeys::has_roll_share, "roll_share");
  CheckAllOrNone(source, keys, &AxleKeys::has_static_load, "static_load_n");
  CheckShares(source, keys, spec.axles, &AxleKeys::has_drive_share, &AxleExtras::drive_share,
              "drive_share");
  CheckShares(source, keys, spec.axles, &AxleKeys::has_brake_share, &AxleExtras::brake_share,
              "brake_share");

  double unsprung = 0.0;
  for (const AxleSpec& a : p.axles) unsprung += a.unsprung_mass;
  if (!vk.has_sprung_mass) {
    p.sprung_mass = p.mass - unsprung;
    if (!(p.sprung_mass > 0.0)) {
      throw InputError(source, vk.line, "vehicle.mass_kg",
                       fmt::format("expected more than the axles' unsprung masses ({} kg) "
                                   "(sprung_mass_kg defaults to the difference), got {}",
                                   unsprung, p.mass));
    }
  }
  if (!keys[0].has_static_load) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = p.axles[i].x;
    const std::vector<double> loads = vehicle::StaticAxleLoads(x, p.mass * kGravity);
    for (std::size_t i = 0; i < n; ++i) {
      if (!(loads[i] > 0.0)) {
        throw InputError(source, keys[i].line, fmt::format("axle[{}].{}", i, keys[i].position),
                         fmt::format("the equal-spring static load of this axle is {} N, "
                                     "expected > 0: the CG must lie among the axles (or give "
                                     "static_load_n on every axle)",
                                     loads[i]));
      }
      p.axles[i].static_load = loads[i];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const SteerMode m = p.axles[i].steer_mode;
    if ((i == 0) != (m == SteerMode::kFront)) {
      throw InputError(
          source, keys[i].line, fmt::format("axle[{}].steer_mode", i),
          fmt::format("expected {} (the first [[axle]], and only it, takes the steering input), "
                      "got \"{}\"",
                      i == 0 ? "\"front\"" : "a mode other than \"front\"", ModeName(m)));
    }
    const bool geometric =
        m == SteerMode::kFollow || m == SteerMode::kLowSpeed || m == SteerMode::kMidSpeed;
    if (geometric && !vk.steering_centre) {
      throw InputError(source, vk.line, "vehicle.steering_centre_mm",
                       fmt::format("missing required key (axle[{}] steers with steer_mode = "
                                   "\"{}\" about the steering centre; expected a finite number)",
                                   i, ModeName(m)));
    }
  }
  p.steering_centre = vk.steering_centre.value_or(0.0);
  if (vk.roll != nullptr) ReadRollSprings(source, vk, keys, &p);

  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    const FileKey k = KeyOfModelMessage(e.what(), vk, keys);
    throw InputError(source, k.line, k.key,
                     fmt::format("vehicle model check: {} (SI units)", e.what()));
  }
  return spec;
}

VehicleSpec ReadVehicleFile(const std::string& path, const std::string& key) {
  return ParseVehicle(ReadText(path, key), path);
}

vehicle::CarParams ParseCarFile(std::string_view text, const std::string& source) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(source, 0, "", "empty car file: expected a [car] table");
  }
  const toml::table root = ParseToml(text, source);
  for (const auto& [key, node] : root) {
    const std::string_view k = key.str();
    if (k == "car") continue;
    const bool section = node.is_table() || node.is_array_of_tables();
    throw InputError(source, LineOf(node), std::string(k),
                     section ? "unknown section (a car file has one section, [car])"
                             : "unknown key (keys belong in [car])");
  }
  const toml::node* car_node = root.get("car");
  if (car_node == nullptr) throw InputError(source, 0, "car", "missing required section [car]");
  const toml::table* t = car_node->as_table();
  if (t == nullptr) {
    throw InputError(source, LineOf(*car_node), "car",
                     fmt::format("expected a section [car], got a {}", TypeName(*car_node)));
  }
  TableReader r(source, *t, "car");
  vehicle::CarParams c;
  const Need req = Need::kRequired;
  c.name = r.MaybeString("name").value_or(std::filesystem::path(source).stem().string());
  c.source = source;
  c.mass = r.Number("mass_kg", kOne, Check::kPositive, req);
  c.yaw_inertia = r.Number("yaw_inertia_kg_m2", kOne, Check::kPositive, req);
  c.roll_inertia = r.Number("roll_inertia_kg_m2", kOne, Check::kPositive, req);
  c.pitch_inertia = r.Number("pitch_inertia_kg_m2", kOne, Check::kPositive, req);
  c.cg_height = r.Number("cg_height_mm", kMm, Check::kPositive, req);
  c.wheelbase = r.Number("wheelbase_mm", kMm, Check::kPositive, req);
  c.cg_to_front = r.Number("cg_to_front_mm", kMm, Check::kPositive, req);
  c.front_track = r.Number("front_track_mm", kMm, Check::kPositive, req);
  c.rear_track = r.Number("rear_track_mm", kMm, Check::kPositive, req);
  c.front_roll_stiffness =
      r.Number("front_roll_stiffness_n_m_per_rad", kOne, Check::kPositive, req);
  c.rear_roll_stiffness = r.Number("rear_roll_stiffness_n_m_per_rad", kOne, Check::kPositive, req);
  c.front_roll_damping =
      r.Number("front_roll_damping_n_m_s_per_rad", kOne, Check::kNonNegative, req);
  c.rear_roll_damping = r.Number("rear_roll_damping_n_m_s_per_rad", kOne, Check::kNonNegative, req);
  c.front_roll_center_height =
      r.Number("front_roll_center_height_mm", kMm, Check::kNonNegative, req);
  c.rear_roll_center_height = r.Number("rear_roll_center_height_mm", kMm, Check::kNonNegative, req);
  c.pitch_stiffness = r.Number("pitch_stiffness_n_m_per_rad", kOne, Check::kPositive, req);
  c.pitch_damping = r.Number("pitch_damping_n_m_s_per_rad", kOne, Check::kNonNegative, req);
  c.front_unsprung_mass = r.Number("front_unsprung_mass_kg", kOne, Check::kNonNegative, req);
  c.rear_unsprung_mass = r.Number("rear_unsprung_mass_kg", kOne, Check::kNonNegative, req);
  c.unsprung_cg_height = r.Number("unsprung_cg_height_mm", kMm, Check::kNonNegative, req);
  c.drive = r.Enum<vehicle::DriveLayout>("drive",
                                         {{"front", vehicle::DriveLayout::kFront},
                                          {"rear", vehicle::DriveLayout::kRear},
                                          {"all", vehicle::DriveLayout::kAll}},
                                         vehicle::DriveLayout::kFront, req);
  if (c.drive == vehicle::DriveLayout::kAll) {
    c.front_drive_share = r.Number("front_drive_share", kOne, Check::kFraction, req);
  } else if (r.Has("front_drive_share")) {
    r.Fail("front_drive_share", "only drive = \"all\" splits the drive torque between the axles");
  }
  c.brake_front_share = r.Number("brake_front_share", kOne, Check::kFraction, req);
  c.drag_area = r.Number("drag_area_m2", kOne, Check::kNonNegative, req);
  c.air_density = r.Number("air_density_kg_m3", kOne, Check::kPositive, Need::kOptional, 1.2);
  c.max_drive_power = r.Number("max_drive_power_kw", Unit{1e3, 1.0}, Check::kPositive, req);
  c.max_drive_torque = r.Number("max_drive_torque_nm", kOne, Check::kPositive, req);
  c.max_brake_torque = r.Number("max_brake_torque_nm", kOne, Check::kPositive, req);
  c.front_toe = r.Number("front_toe_deg", kDeg, Check::kAny, Need::kOptional, 0.0);
  c.rear_toe = r.Number("rear_toe_deg", kDeg, Check::kAny, Need::kOptional, 0.0);
  c.front_camber = r.Number("front_camber_deg", kDeg, Check::kCamber, Need::kOptional, 0.0);
  c.rear_camber = r.Number("rear_camber_deg", kDeg, Check::kCamber, Need::kOptional, 0.0);
  c.steering_ratio = r.Number("steering_ratio", kOne, Check::kPositive, Need::kOptional, 15.0);
  r.Leave();
  if (!(c.cg_to_front < c.wheelbase)) {
    r.Fail("cg_to_front_mm",
           fmt::format("expected a distance below wheelbase_mm = {} mm, got {} mm",
                       c.wheelbase * 1e3, c.cg_to_front * 1e3));
  }
  try {
    c.Validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(source, r.Line(), "car",
                     fmt::format("car model check: {} (SI units)", e.what()));
  }
  return c;
}

vehicle::CarParams ReadCarFile(const std::string& path, const std::string& key) {
  static constexpr InputFileKind kCar{"a car file (TOML)", "cannot open car file",
                                      kTomlFileLimitBytes};
  return ParseCarFile(ReadInputFile(path, key, kCar), path);
}

}  // namespace tirewear::io
