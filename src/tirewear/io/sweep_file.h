#pragma once
// Parameter sweeps: a [sweep] table in a scenario file turns it into a family of cases.
//
//   [sweep]
//   mode = "grid"                  # "grid" (default) or "list"
//   figure = "total.mass_loss_g"   # the figure cases are ranked by (default shown)
//   goal = "min"                   # "min" (default) or "max"
//   report_figures = ["total.friction_energy_j"]   # optional: more figures in the HTML report
//   [sweep.values]
//   "rig.load_n" = [900.0, 978.6, 1100.0]
//   "tire.pressure_kpa" = [70.0, 82.74]
//
// Keys are dotted scenario keys exactly as the scenario reader names them in its messages:
// "section.key", "profile.NAME.key", "phase[I].key". They may be quoted ("rig.load_n") or
// written as TOML dotted keys (rig.load_n); either way they keep the order of the file.
// Values are numbers, strings or booleans, given in the file's units.
//   grid: the Cartesian product, the first key varying slowest (N_1 x N_2 x ... cases);
//   list: every list the same length N; case i takes element i of each (N cases).
// Each case is the scenario without [sweep], with the swept keys set and the scenario name
// "<name>_case<NNN>" (NNN = case index, three digits at least), serialized by toml++.
//
// Checked here (io::InputError naming the file, the line, the key and what was expected):
// no [sweep] table, unknown keys in [sweep], a bad mode or goal, an empty or non-list value,
// a value that is not a number, string or boolean, lists of different lengths in list mode,
// a swept key whose section does not exist in the scenario, a swept key that the scenario
// reader does not know (its own "unknown key" message), a figure name that no case can
// report, and more than kMaxSweepCases cases. A value that is out of range (load_n = -1) is
// not an error of the sweep: that case fails when it is run, and the others still run.
//
// Figures (the names of sim/sweep.h and summary.json): "<P>.<field>" for P = "total" or a
// reported phase name, field one of kSweepPhaseFigures; "projection.<field>" for the fields
// of kSweepProjectionFigures when the scenario has a [projection] section; "lateral_wear.<f>"
// for the n-axle vehicle; "abrasion_figures.<field>" for kSweepAbrasionFigures. On every rig
// "WHEEL.<P>.<field>" names one wheel's figure (sim/figures.h); the wheel names are not checked
// here (a figure that no case reports leaves the sweep without a best case).

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "tirewear/sim/scenario.h"

namespace tirewear::io {

inline constexpr int kMaxSweepCases = 100000;

/// Per-phase figures, in summary.json order and units.
inline constexpr std::array<std::string_view, 11> kSweepPhaseFigures = {
    "duration_s",
    "distance_km",
    "mass_loss_g",
    "volume_loss_mm3",
    "mg_per_km",
    "friction_energy_j",
    "mean_tread_temperature_c",
    "max_tread_temperature_c",
    "min_hardness_shore_a",
    "wear_steps",
    "saturated_steps",
};
/// The n-axle vehicle's lateral wear scaled to the target distance ("lateral_wear.FIELD" and
/// "WHEEL.lateral_wear.FIELD", sim/figures.h).
inline constexpr std::array<std::string_view, 4> kSweepLateralWearFigures = {
    "mass_g", "height_mm", "friction_energy_j", "total_mass_g"};
/// Projection figures (summary.json "projection"; limited_by_tread_depth as 0 or 1).
inline constexpr std::array<std::string_view, 6> kSweepProjectionFigures = {
    "target_distance_km", "distance_km", "mass_loss_g",
    "max_worn_depth_mm",  "updates",     "limited_by_tread_depth"};
/// Projection figures of dedicated projection runs only (projection.num_seeds or
/// phase_length_km; sim/figures.h): the spread over the road seeds.
inline constexpr std::array<std::string_view, 4> kSweepProjectionSpreadFigures = {
    "num_seeds", "phase_distance_km", "mass_loss_sd_g", "mass_loss_cv"};

/// Abrasion figures (sim/abrasion.h): "abrasion_figures.FIELD" for the vehicle,
/// "WHEEL.abrasion_figures.FIELD"
/// per tire. test_load_t, test_mass_t and mg_per_km_per_t only where the loads are known,
/// projected_life_km only where the tread wore, mean_speed_kmh and emep_* the vehicle's only.
inline constexpr std::array<std::string_view, 20> kSweepAbrasionFigures = {
    "mass_loss_g",
    "distance_km",
    "mg_per_km",
    "test_load_t",
    "test_mass_t",
    "mg_per_km_per_t",
    "depth_loss_mm_per_10000km",
    "projected_life_km",
    "airborne_mg_per_km",
    "pm10_mg_per_km",
    "pm2_5_mg_per_km",
    "pm1_mg_per_km",
    "pm0_1_mg_per_km",
    "mean_speed_kmh",
    "emep_speed_correction",
    "emep_tsp_mg_per_km",
    "emep_pm10_mg_per_km",
    "emep_pm2_5_mg_per_km",
    "emep_pm1_mg_per_km",
    "emep_pm0_1_mg_per_km"};

struct SweepCase {
  int index = 0;  ///< 0-based case number
  /// (swept key, value as printed: numbers shortest round-trip, strings unquoted), in the
  /// order of SweepSpec::keys.
  std::vector<std::pair<std::string, std::string>> values;
  std::string scenario_text;  ///< the complete scenario of this case (TOML, no [sweep])
};

struct SweepSpec {
  std::string name;                          ///< [scenario] name of the file (cases add _caseNNN)
  std::string mode = "grid";                 ///< "grid" or "list"
  std::string figure = "total.mass_loss_g";  ///< ranking figure
  std::string goal = "min";                  ///< "min" or "max"
  /// [sweep] report_figures: more figures the sweep's HTML report plots against each swept key
  /// (checked as `figure` is), in file order.
  std::vector<std::string> report_figures;
  std::vector<std::string> keys;  ///< swept keys, in file order
  std::vector<SweepCase> cases;   ///< in case-index order
};

/// A dotted scenario key set to a number by SetScenarioKeys; source and line name where the
/// key was given (a measurement file's [[parameter]]), for messages.
struct ScenarioKeyValue {
  std::string key;  ///< as a swept key: "wear.power_law_k2", "phase[0].duration_s"
  double value = 0.0;
  std::string source;
  int line = 0;
};

/// Scenario text with the keys set as a sweep case sets its swept keys (the same key syntax
/// and checks: every section on the way must exist), serialized by toml++; a [sweep] table is
/// dropped. Throws InputError naming the key's source, line and key.
std::string SetScenarioKeys(std::string_view text, const std::string& text_source,
                            const std::vector<ScenarioKeyValue>& keys);

/// A value of any scalar TOML type, in the file's units.
using ScenarioValue = std::variant<bool, std::int64_t, double, std::string>;

/// A dotted scenario key set to a value of any scalar type (the Python module's
/// scenario["rig.load_n"] = 900); source and line name where it was set, for messages.
struct ScenarioKeySetting {
  std::string key;
  ScenarioValue value;
  std::string source;
  int line = 0;
};

/// Scenario text with the keys set (the key syntax of a swept key); unlike SetScenarioKeys, a
/// missing section on the way is created (a list entry "phase[I]" must exist) and a [sweep]
/// table is kept. Throws InputError naming the key's source, line and key. The result is not
/// parsed as a scenario: the caller does (an unknown key or a bad value is refused there).
std::string SetScenarioValues(std::string_view text, const std::string& text_source,
                              const std::vector<ScenarioKeySetting>& keys);

/// Scenario text with its [sweep] table replaced by one built from the arguments (mode "grid"
/// or "list", the ranking figure and goal, and each swept key's values in order). ParseSweep
/// checks the result.
std::string SweepText(std::string_view text, const std::string& text_source,
                      const std::vector<std::pair<std::string, std::vector<ScenarioValue>>>& values,
                      const std::string& mode, const std::string& figure, const std::string& goal);

/// The value of a dotted key ("rig.load_n", "phase[1].duration_s") in the resolved scenario
/// (every default filled in, file units: what `tirewear run --dump-scenario` prints). Throws
/// InputError naming the scenario's source and the key when there is no such single value.
ScenarioValue ResolvedValue(const sim::Scenario& s, const std::string& key);

/// The text of what `tirewear run` runs for `path` (see ReadRunnableScenario), with the source
/// and base folder to parse it with: the file's own text when it has no [sweep] table (so
/// messages name its lines), else the text with [sweep] dropped or the base case composed.
struct RunnableText {
  std::string text, source, base_dir;
};
RunnableText ReadRunnableText(const std::string& path);

/// Parses the [sweep] table of scenario text and builds every case. `source` names the text
/// in messages. Throws InputError.
SweepSpec ParseSweep(std::string_view text, const std::string& source);

/// Reads a scenario file with a [sweep] table. Throws InputError.
SweepSpec ReadSweepFile(const std::string& path);

/// The scenario `tirewear run` runs for file `path`: for a sweep file whose [sweep] names a
/// `base`, the base scenario (with the file's other sections laid over it, as the cases are
/// built; relative paths resolve against the sweep file's folder); for a scenario, with or
/// without a [sweep] table, the scenario itself. Throws InputError.
sim::Scenario ReadRunnableScenario(const std::string& path);

}  // namespace tirewear::io
