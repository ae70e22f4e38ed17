#pragma once
// Result files of a run (all written atomically, io/output_file.h):
//   summary.json      per tire and per phase: mass_loss_g, volume_loss_mm3, distance_km,
//                     mg_per_km, friction_energy_j, mean/max_tread_temperature_c,
//                     min_hardness_shore_a, wear_steps; the total; the projection if any
//   timeseries.csv    one row per output interval (columns in RunResult::timeseries_columns)
//                     end_of_life (always; reached = false when the tread lasted) and the
//                     warnings list (always; empty when none)
//   wear_profile.csv  worn depth per strip (mean over sectors) and the strip x sector map
// Numbers are printed with fmt's shortest round-trip form, so the same run gives
// byte-identical files.

#include <nlohmann/json.hpp>
#include <string>

#include "tirewear/sim/runner.h"

namespace tirewear::io {

using sim::RunResult;

std::string SummaryJson(const RunResult& r);
std::string TimeseriesCsv(const RunResult& r);
std::string WearProfileCsv(const RunResult& r);
/// Writes the three files into dir (created if missing).
void WriteResults(const RunResult& r, const std::string& dir);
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
