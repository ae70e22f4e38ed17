#pragma once
// Parameter sweeps (io/sweep_file.h builds the cases): every case is parsed, run and written
// like `tirewear run`, in parallel with oneTBB, and its figures collected for one table.
//
// Output in output_dir (nothing written when it is empty), published as one result set
// (io/output_file.h): locked while the sweep runs, swapped in whole after the last case, so the
// case folders of an older sweep into the same folder vanish:
//   case_NNN/scenario.toml   the case's scenario, every file key (phase trace_file and
//                            route_file, thermal.trace_file, road.file, vehicle.file, car.file,
//                            tire.tir_file; a route's "data:" name kept) an absolute path, so
//                            that `tirewear run` runs it from anywhere (messages about the case
//                            name this file)
//   case_NNN/summary.json, wear_profile.csv, timeseries.csv (unless the case's
//                            output.timeseries_rate_hz = 0)   (io/results.h)
//   sweep.csv                one row per case (SweepCsv)
// Determinism: results are stored by case index and every case is independent, so the files
// and SweepCsv are byte-identical for any thread count.
// A case that throws (an out-of-range swept value, a bad trace, ...) is recorded with its
// message and status "error"; the other cases still run.
//
// Figures per ok case: sim::Figures of the run, in memory (sim/figures.h): the sums over the
// wheels ("total.mass_loss_g", "<phase>.<field>", "projection.<field>"), then each wheel's
// prefixed by its name ("left.total.mass_loss_g", "axle1_left.total.mass_loss_g"), then the
// n-axle vehicle's lateral wear.

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tirewear/io/output_file.h"
#include "tirewear/io/sweep_file.h"

namespace tirewear::jobs {

struct SweepCaseResult {
  int index = 0;
  std::vector<std::pair<std::string, std::string>> values;  ///< (key, printed value)
  bool ok = false;
  std::string error;                                    ///< the exception's message when !ok
  std::vector<std::pair<std::string, double>> figures;  ///< (name, value) when ok
  /// The named figure, or nullptr when this case has none.
  const double* Figure(const std::string& name) const;
};

struct SweepResult {
  std::string mode, figure, goal;      ///< from the spec
  std::vector<std::string> keys;       ///< swept keys, in file order
  std::vector<SweepCaseResult> cases;  ///< in case-index order
  /// Figure columns: the union over the ok cases, in the order of first appearance by case
  /// index (so the same for any thread count).
  std::vector<std::string> figure_names;
  int best = -1;            ///< index of the best ok case by figure and goal; -1 if none
  double best_value = 0.0;  ///< its figure
  int failed = 0;           ///< number of cases with status "error"
};

/// Called after each case with (cases done, total); from worker threads, one call at a time.
using SweepProgress = std::function<void(int, int)>;

/// Runs every case of the sweep. Relative paths in the cases resolve against base_dir;
/// `source` names the sweep file in messages when output_dir is empty. threads >= 1 runs that
/// many cases at once; threads <= 0 uses oneTBB's default (the hardware concurrency).
/// Throws only for errors outside the cases (e.g. sweep.csv cannot be written).
SweepResult RunSweep(const io::SweepSpec& spec, const std::string& base_dir,
                     const std::string& source, int threads, const std::string& output_dir,
                     const SweepProgress& progress = {});

/// Receives a result file of a case: its name in the sweep's folder ("case_003/summary.json")
/// and its contents.
using CaseFileSink = std::function<void(const std::string&, std::string_view)>;

/// Runs one case as RunSweep does (its messages name output_dir's case_NNN/scenario.toml when
/// `add` is set, else "source (case NNN)"), handing its files to `add` (scenario.toml,
/// summary.json, wear_profile.csv, and timeseries.csv unless the case turns it off); no files
/// and no time series when `add` is empty. Never throws: a failed case is out.ok = false with
/// the message. This is what a distributed sweep (the Python module's tirewear.sweep with a
/// Dask client) runs on a worker, so that its files and figures equal a local sweep's.
void RunSweepCase(const io::SweepCase& c, const std::string& base_dir, const std::string& source,
                  const std::string& output_dir, const CaseFileSink& add, SweepCaseResult& out);

/// Fills figure_names, best, best_value and failed from result.cases (in case order) and
/// result.figure and goal: what RunSweep does after the last case.
void FinishSweep(SweepResult& result);

/// The case's scenario text with every relative file key made absolute against base_dir (and
/// the working directory); its leading comment lines kept, every line where it was.
std::string CaseScenarioText(const std::string& text, const std::string& base_dir);

/// One row per case: case, each swept key's value, status ("ok"/"error"), error (always
/// quoted), then every figure of figure_names ("{:.9g}"; blank when the case lacks it).
std::string SweepCsv(const SweepResult& r);
/// A fixed-width table of the cases and the ranking figure, and the best case, for stdout.
std::string SweepTable(const SweepResult& r);

}  // namespace tirewear::jobs
