#pragma once
// Result files of a run, published as one set (io/output_file.h: a reader sees all of them from
// one run, never a mix of two):
//   summary.json      per tire and per phase: mass_loss_g, volume_loss_mm3, distance_km,
//                     mg_per_km, friction_energy_j, mean/max_tread_temperature_c,
//                     min_hardness_shore_a, wear_steps; the total; the projection if any;
//                     end_of_life (always; reached = false when the tread lasted), the
//                     warnings list (always; empty when none) and "files": what each CSV
//                     holds and its columns (ResultFilesJson)
//   timeseries.csv    one row per output interval: phase, time_s, then the rig's channels
//                     (RunResult::timeseries_columns); not written when
//                     output.timeseries_rate_hz = 0 (ResultOptions::timeseries)
//   wear_profile.csv  one row per tire and strip: tire, strip, y_mm, worn_depth_mm,
//                     projected_wear_g_per_mm, sector_0_mm ... sector_<n-1>_mm
//   scenario.toml     the resolved scenario (io::WriteScenario), when
//                     ResultOptions::scenario_text is set (tirewear run and the Python module
//                     set it; a sweep's case_NNN/scenario.toml is the case's own text)
//   report.html       with `run --report` only: the HTML report (jobs/report.h)
// Both CSV files are plain: one header row, then data (no comment lines), so that pandas'
// read_csv and Python's csv.DictReader read them with default options; a text field holding a
// comma, a quote or a line break is quoted (RFC 4180). Numbers are printed with "{:.9g}", so
// the same run gives byte-identical files.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "tirewear/io/output_file.h"
#include "tirewear/sim/runner.h"

namespace tirewear::io {

using sim::RunResult;

std::string SummaryJson(const RunResult& r);
std::string TimeseriesCsv(const RunResult& r);
std::string WearProfileCsv(const RunResult& r);
/// The header of timeseries.csv: "phase", then RunResult::timeseries_columns.
std::vector<std::string> TimeseriesColumns(const RunResult& r);
/// The header of wear_profile.csv (see above; one sector column per sector of the first tire).
std::vector<std::string> WearProfileColumns(const RunResult& r);
/// summary.json's "files" key: for each CSV file, what a row is and its columns (the metadata
/// that wear_profile.csv once carried in a '#' line).
nlohmann::ordered_json ResultFilesJson(const RunResult& r);

struct ResultOptions {
  /// Write timeseries.csv; false when output.timeseries_rate_hz = 0 (the run then records no
  /// rows either: sim::RunOptions::record_timeseries = false).
  bool timeseries = true;
  /// The run's resolved scenario (WriteScenario); when non-empty it is written as
  /// scenario.toml, so that the folder's report (jobs/report.h) shows what ran.
  std::string scenario_text;
};
/// What the run's [output] asks for: timeseries only when output.timeseries_rate_hz > 0.
ResultOptions ResultOptionsFor(const sim::Scenario& s);
/// The result files of a run as (name, contents): timeseries.csv (if asked), wear_profile.csv,
/// summary.json, scenario.toml (if options.scenario_text is set). AddResults adds these; the Python
/// module returns them.
std::vector<std::pair<std::string, std::string>> ResultFiles(const RunResult& r,
                                                             const ResultOptions& options = {});
/// Adds summary.json, wear_profile.csv and (if asked) timeseries.csv to the set, under
/// `prefix` (e.g. "case_003/"; "" for the set's top level).
void AddResults(const RunResult& r, ResultSet& set, const ResultOptions& options = {},
                const std::string& prefix = "");
/// Publishes the files of AddResults as one set into dir (io/output_file.h: lock, temporary
/// folder, exchange). Throws std::runtime_error (lock held, symlink, I/O error).
void WriteResults(const RunResult& r, const std::string& dir, const ResultOptions& options = {});
/// A short fixed-width table of the phases for stdout.
std::string SummaryTable(const RunResult& r);
/// The run's warnings for stdout, one line each ("warning: slip_saturated: phase 'run1', tire
/// 'tire': 12 steps, force shortfall up to 35.2 N"); empty when there are none. The codes are
/// documented in docs/warnings.md.
std::string WarningSummary(const RunResult& r);
/// The `warnings` array of summary.json: {code, where, message, count, worst} each, worst
/// omitted where it is NaN (the code has no magnitude).
nlohmann::ordered_json WarningsJson(const common::WarningList& warnings);

}  // namespace tirewear::io
