// tirewear: command-line front end.
//   tirewear run [SCENARIO] [--output DIR] [--no-timeseries] [--dump-scenario] [--report]
//   tirewear calibrate SCENARIO (--phase NAME --mass-g M | --projected-mass-g M)
//                      [--write FILE] [--output DIR] [--no-timeseries]
//   tirewear calibrate SCENARIO --measurements FILE [--output DIR]
//   tirewear sweep SCENARIO [--threads N] [--output DIR] [--report]
//   tirewear sweep SCENARIO --dask ADDRESS [--output DIR] [--resume] [--case-timeout S]
//   tirewear abrasion-index CANDIDATE --reference REFERENCE [--output DIR]
//   tirewear report RESULTS_DIR [--output FILE.html] [--figure NAME]...
//   tirewear --version | --help | SUBCOMMAND --help
// `report` (and `run --report`, `sweep --report`) writes the result folder's HTML report
// (jobs/report.h, docs/report.md); `run` also writes the resolved scenario, scenario.toml.
// With no SCENARIO, `run` uses the embedded default (scenarios/r25b_drum.toml).
// Exit codes: 0 success, 1 runtime failure (also: another run holds the output folder's lock,
// or an output path is a symlink), 2 bad input or a usage error (the message names file,
// line and key; a usage error prints the usage line).
// A sweep whose cases ran exits 0 even when some cases failed (their count on stderr).
// `sweep --dask` runs the cases on a Dask cluster: it hands off (execv) to the Python module,
// `python3 -m tirewear sweep ...` (python/tirewear/__main__.py, tirewear.distributed), with the
// build's module folder first on PYTHONPATH; the interpreter is the build's (or $TIREWEAR_PYTHON).

#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "tirewear/default_scenario.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/output_file.h"
#include "tirewear/io/results.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/sweep_file.h"
#include "tirewear/io/tir_file.h"
#include "tirewear/jobs/abrasion_index.h"
#include "tirewear/jobs/calibration.h"
#include "tirewear/jobs/report.h"
#include "tirewear/jobs/sweep.h"
#include "tirewear/jobs/tir_export.h"
#include "tirewear/jobs/tire_fit.h"
#include "tirewear/sim/runner.h"

namespace {

using namespace tirewear;

sim::Scenario LoadScenario(const std::string& path) {
  if (path.empty()) {
    return io::ParseScenario(kDefaultScenarioText,
                             std::string("<embedded ") + std::string(kDefaultScenarioName) + ">",
                             std::filesystem::current_path().string());
  }
  // A sweep file runs its base case (io/sweep_file.h); a scenario runs itself.
  return io::ReadRunnableScenario(path);
}

/// A progress line on stderr, only on a terminal and only once a run has taken 2 s: a bar, the
/// phase being simulated and the wall time left (extrapolated from the fraction done). Clear()
/// wipes it before anything else is printed.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO)) {}
  ~ProgressLine() { Clear(); }
  void Clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }
  void operator()(double fraction, std::string_view phase = {}) {
    if (!enabled_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < 2.0) return;
    shown_ = true;
    const int width = 30;
    fraction = std::clamp(fraction, 0.0, 1.0);
    const int filled = static_cast<int>(fraction * width);
    std::string left = "";
    if (fraction > 0.01)
      left = fmt::format(", about {:.0f} s left", elapsed * (1.0 / fraction - 1.0));
    const std::string where = phase.empty() ? std::string() : fmt::format(" {}", phase);
    std::fprintf(stderr, "\r\033[K[%-*.*s] %3.0f%%%s%s", width, filled,
                 "##############################", fraction * 100.0, where.c_str(), left.c_str());
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Runs the scenario with a progress line and publishes its result files as one set, with
/// scenario.toml (the resolved scenario) and, when `report` is set, report.html.
sim::RunResult RunWithProgress(const sim::Scenario& s, io::ResultSet& set, bool report = false) {
  io::ResultOptions files = io::ResultOptionsFor(s);
  files.scenario_text = io::WriteScenario(s);
  ProgressLine progress(s.output.progress);
  sim::RunOptions opt;
  opt.record_timeseries = files.timeseries;
  opt.progress = [&](double f, const std::string& where) { progress(f, where); };
  sim::RunResult r = sim::RunScenario(s, opt);
  progress.Clear();
  const auto list = io::ResultFiles(r, files);
  for (const auto& [name, text] : list) set.Add(name, text);
  if (report) {
    // The report of the files just added, into the same set (so the set stays whole); when it
    // fails (the plotting libraries missing) the run's files are still published.
    jobs::ReportFiles rf;
    rf.dir = set.target();
    for (const auto& [name, text] : list) {
      if (name == "summary.json") rf.summary_json = text;
      if (name == "wear_profile.csv") rf.wear_profile_csv = text;
      if (name == "timeseries.csv") rf.timeseries_csv = text;
      if (name == "scenario.toml") rf.scenario_toml = text;
    }
    std::string html;
    try {
      html = jobs::ReportHtmlFromFiles(rf);
    } catch (...) {
      set.Publish();
      throw;
    }
    set.Add("report.html", html);
  }
  set.Publish();
  return r;
}

int RunCommand(const std::string& scenario_path, std::string output, bool dump, bool no_timeseries,
               bool report) {
  sim::Scenario s = LoadScenario(scenario_path);
  if (no_timeseries) s.output.timeseries_rate = 0.0;
  if (dump) {
    std::cout << io::WriteScenario(s);
    return 0;
  }
  if (output.empty()) output = s.output.directory;
  io::ResultSet set(output);  // the lock, taken now: a second run into `output` fails at once
  const sim::RunResult r = RunWithProgress(s, set, report);
  std::cout << io::SummaryTable(r) << io::WarningSummary(r) << "results: " << output << "\n";
  if (report) std::cout << "report: " << output << "/report.html\n";
  return 0;
}

int CalibrateCommand(const std::string& scenario_path, const std::string& phase, double mass_g,
                     bool projected, std::string write_path, std::string output,
                     bool no_timeseries) {
  sim::Scenario s = LoadScenario(scenario_path);
  if (no_timeseries) s.output.timeseries_rate = 0.0;
  if (output.empty()) output = s.output.directory;
  io::ResultSet set(output);  // the lock, taken before the calibration runs
  const jobs::CalibrationResult c = jobs::CalibrateWearCoefficient(
      &s, phase, mass_g * 1e-3, 1e-6,
      projected ? jobs::CalibrationTarget::kProjection : jobs::CalibrationTarget::kPhase);
  // The calibrated scenario goes into the result set when it lies in the output folder (the
  // default), else it is written on its own.
  const bool in_set = write_path.empty();
  if (in_set) write_path = output + "/" + s.name + "_calibrated.toml";
  if (in_set) {
    set.Add(s.name + "_calibrated.toml", io::WriteScenario(s));
  } else {
    io::WriteFileAtomic(write_path, io::WriteScenario(s));
  }
  std::cout << "calibrated " << wear::WearLawName(s.corner.wear_law.kind)
            << " coefficient: " << fmt::format("{:.6g}", c.coefficient) << " (SI) after " << c.runs
            << " runs; " << (projected ? std::string("projection") : phase)
            << " predicted per tire " << fmt::format("{:.4f}", c.predicted_mass * 1e3)
            << " g (measured " << mass_g << " g)\n";
  std::cout << "calibrated scenario: " << write_path << "\n";
  const sim::RunResult r = RunWithProgress(s, set);
  std::cout << io::SummaryTable(r) << io::WarningSummary(r) << "results: " << output << "\n";
  return 0;
}

/// tirewear calibrate --measurements: several parameters fitted to several measured figures
/// by weighted least squares (jobs/calibration.h, docs/calibration.md); the report on stdout,
/// calibration.json and the calibrated scenario in the output folder.
int CalibrateMeasurementsCommand(const std::string& scenario_path, const std::string& file,
                                 std::string output) {
  const jobs::MeasurementFile m = jobs::ReadMeasurementFile(file);
  const sim::Scenario s = LoadScenario(scenario_path);
  if (output.empty()) output = "results/" + s.name + "_calibration";
  io::ResultSet set(output);
  const jobs::MultiCalibrationResult r = jobs::CalibrateMeasurements(scenario_path, m);
  set.Add("calibration.json", jobs::CalibrationJson(m, r));
  set.Add(s.name + "_calibrated.toml", r.scenario_text);
  set.Publish();
  std::cout << jobs::CalibrationReport(m, r) << "results: " << output << "\n";
  return 0;
}

int SweepCommand(const std::string& scenario_path, int threads, std::string output, bool report) {
  const io::SweepSpec spec = io::ReadSweepFile(scenario_path);
  // The cases' own names end in _caseNNN; the sweep is named after the file's scenario.
  if (output.empty()) output = "results/" + spec.name + "_sweep";
  const std::string base_dir = std::filesystem::path(scenario_path).parent_path().string();
  ProgressLine progress(true);
  const int n = static_cast<int>(spec.cases.size());
  const jobs::SweepResult r =
      jobs::RunSweep(spec, base_dir, scenario_path, threads, output, [&](int done, int total) {
        progress(static_cast<double>(done) / total, fmt::format("case {} of {}", done, total));
      });
  progress.Clear();
  std::cout << spec.name << ": " << n << " case" << (n == 1 ? "" : "s") << " (" << spec.mode
            << "), " << threads << " thread" << (threads == 1 ? "" : "s") << "\n"
            << jobs::SweepTable(r) << "results: " << output << "/sweep.csv and " << output
            << "/case_NNN/\n";
  if (r.failed > 0) {
    for (const auto& c : r.cases) {
      if (!c.ok) std::cerr << fmt::format("tirewear: case {:03d} failed: {}\n", c.index, c.error);
    }
    std::cerr << "tirewear: " << r.failed << " of " << n << " cases failed\n";
  }
  if (report) {
    // Written beside sweep.csv once the sweep's set is published (jobs::RunSweep publishes).
    jobs::ReportOptions options;
    options.ranking_figure = spec.figure;
    options.figures = spec.report_figures;
    const std::string written = jobs::WriteReport(output, "", options);
    std::cout << "report: " << written << "\n";
  }
  return 0;
}

/// tirewear report: the HTML report of a result folder (jobs/report.h).
int ReportCommand(const std::string& dir, const std::string& output,
                  const std::vector<std::string>& figures) {
  jobs::ReportOptions options;
  options.figures = figures;
  const std::string written = jobs::WriteReport(dir, output, options);
  std::cout << "report: " << written << "\n";
  return 0;
}

/// tirewear sweep --dask: replaces this process with the Python module's command line,
/// `python3 -m tirewear sweep SCENARIO --dask ADDRESS ...` (the output default, the table and
/// the exit codes are the same as the local sweep's). Returns only when the interpreter cannot
/// be started.
int DaskSweepCommand(const std::string& scenario_path, const std::string& address,
                     const std::string& output, bool resume, double case_timeout) {
#if defined(TIREWEAR_PYTHON_EXECUTABLE) && defined(TIREWEAR_PYTHON_PATH)
  const char* override_python = std::getenv("TIREWEAR_PYTHON");
  const std::string python = (override_python != nullptr && *override_python != '\0')
                                 ? override_python
                                 : TIREWEAR_PYTHON_EXECUTABLE;
  const char* old_path = std::getenv("PYTHONPATH");
  std::string path = TIREWEAR_PYTHON_PATH;
  if (old_path != nullptr && *old_path != '\0') path += std::string(":") + old_path;
  ::setenv("PYTHONPATH", path.c_str(), 1);
  std::vector<std::string> args = {python,        "-m",     "tirewear", "sweep",
                                   scenario_path, "--dask", address};
  if (!output.empty()) args.insert(args.end(), {"--output", output});
  if (resume) args.emplace_back("--resume");
  if (case_timeout > 0.0)
    args.insert(args.end(), {"--case-timeout", fmt::format("{}", case_timeout)});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execv(python.c_str(), argv.data());
  std::cerr << "tirewear: error: cannot start the Python interpreter " << python
            << " for --dask: " << std::strerror(errno) << "\n";
  return 1;
#else
  (void)scenario_path;
  (void)address;
  (void)output;
  (void)resume;
  (void)case_timeout;
  std::cerr << "tirewear: error: --dask needs the Python module, and this tirewear was built "
               "without it (TIREWEAR_PYTHON=OFF)\n";
  return 2;
#endif
}

/// tirewear abrasion-index: the candidate and the reference scenario (the same test with two
/// tires, jobs/abrasion_index.h) run one after the other; their results go to candidate/ and
/// reference/ of the output folder, the index to abrasion_index.json and stdout.
int AbrasionIndexCommand(const std::string& candidate_path, const std::string& reference_path,
                         std::string output) {
  const sim::Scenario c = LoadScenario(candidate_path);
  const sim::Scenario ref = LoadScenario(reference_path);
  jobs::CheckSameTest(c, ref);
  if (output.empty()) output = "results/" + c.name + "_abrasion_index";
  io::ResultSet set(output);
  ProgressLine progress(c.output.progress);
  const auto run = [&](const sim::Scenario& s, const std::string& prefix, double start) {
    sim::RunOptions opt;
    const io::ResultOptions files = io::ResultOptionsFor(s);
    opt.record_timeseries = files.timeseries;
    opt.progress = [&](double f, const std::string& where) {
      progress(start + 0.5 * f, prefix + where);
    };
    sim::RunResult r = sim::RunScenario(s, opt);
    io::AddResults(r, set, files, prefix);
    return r;
  };
  const sim::RunResult rc = run(c, "candidate/", 0.0);
  const sim::RunResult rr = run(ref, "reference/", 0.5);
  progress.Clear();
  const jobs::AbrasionIndexResult index = jobs::AbrasionIndex(rc, rr, c.source);
  set.Add("abrasion_index.json", jobs::AbrasionIndexJson(index, c.name, ref.name));
  set.Publish();
  std::cout << c.name << " (candidate) against " << ref.name << " (reference)\n"
            << jobs::AbrasionIndexTable(index) << io::WarningSummary(rc) << io::WarningSummary(rr)
            << "results: " << output << "\n";
  return 0;
}

/// tirewear fit-tire: a brush tire fitted to a Magic Formula file (jobs/tire_fit.h).
int FitTireCommand(const std::string& tir_path, double pressure_kpa, double tread_depth_mm,
                   double shore_a, const std::string& write_path, const std::string& carcass_of,
                   double load_n) {
  const tire::TirParameters tir = io::ReadTirFile(tir_path);
  if (!carcass_of.empty()) {
    // The carcass of the scenario's brush tire at its pressure and initial temperature.
    const sim::Scenario s = io::ReadScenarioFile(carcass_of);
    if (!(load_n > 0.0)) {
      throw common::InputError(carcass_of, 0, "--load-n",
                               "--carcass-of needs the tire's nominal load: --load-n F [N] > 0");
    }
    const double pressure = pressure_kpa > 0.0 ? pressure_kpa * 1e3 : s.corner.inflation_pressure;
    const jobs::TireFitResult r = jobs::FitCarcass(tir, sim::BrushParamsOf(s.corner), pressure,
                                                   load_n, s.corner.initial_temperature);
    const std::string text = jobs::CarcassFitToml(r, tir_path);
    io::WriteFileAtomic(write_path, text);
    std::cout << text << "written: " << write_path << "\n";
    return 0;
  }
  jobs::TireFitOptions options;
  options.pressure = pressure_kpa * 1e3;
  options.tread_depth = tread_depth_mm * 1e-3;
  options.shore_a = shore_a;
  const jobs::TireFitResult r = jobs::FitBrushTire(tir, options);
  io::WriteFileAtomic(write_path, jobs::TireFitToml(r, tir_path));
  std::cout << fmt::format(
      "{}: brush tire fitted at {:.6g} kPa, FNOMIN {:.6g} N ({} "
      "evaluations)\n",
      tir_path, r.pressure * 1e-3, r.nominal_load, r.evaluations);
  std::cout << "  F_z [N]   K_x MF [kN]  brush   err %   K_y MF [kN/rad]  brush   err %   "
               "F_x,pk MF [N]  err %   F_y,pk MF [N]  err %\n";
  const auto pct = [](double brush, double mf) { return 100.0 * (brush / mf - 1.0); };
  for (const jobs::TireFitPoint& p : r.points) {
    std::cout << fmt::format(
        "  {:7.1f}  {:10.3f}  {:7.3f}  {:+6.2f}  {:15.3f}  {:7.3f}  {:+6.2f}  {:13.1f}  "
        "{:+6.2f}  {:13.1f}  {:+6.2f}\n",
        p.load, p.kx_mf * 1e-3, p.kx_brush * 1e-3, pct(p.kx_brush, p.kx_mf), p.ky_mf * 1e-3,
        p.ky_brush * 1e-3, pct(p.ky_brush, p.ky_mf), p.fx_peak_mf,
        pct(p.fx_peak_brush, p.fx_peak_mf), p.fy_peak_mf, pct(p.fy_peak_brush, p.fy_peak_mf));
  }
  std::cout << fmt::format(
      "load exponent (K ~ F_z^n): K_x {:.3f} (MF {:.3f}), K_y {:.3f} (MF "
      "{:.3f})\n",
      r.kx_exponent_brush, r.kx_exponent_mf, r.ky_exponent_brush, r.ky_exponent_mf);
  for (const std::string& n : r.notes) std::cout << "note: " << n << "\n";
  std::cout << "written: " << write_path << "\n";
  return 0;
}

/// tirewear export-tir: a Magic Formula 6.1 .tir fitted to a scenario's brush tire
/// (jobs/tir_export.h).
int ExportTirCommand(const std::string& scenario_path, const std::string& output_path,
                     double load_n, double pressure_kpa, double temperature_c, double speed_kmh) {
  // A folder as --output is refused before the fit runs (the write would fail after it).
  if (std::filesystem::is_directory(output_path)) {
    throw common::InputError(output_path, 0, "--output",
                             "is a folder; expected the path of the .tir file to write");
  }
  const sim::Scenario s = io::ReadScenarioFile(scenario_path);
  jobs::TirExportOptions options;
  options.nominal_load = load_n;
  options.pressure = pressure_kpa * 1e3;
  if (!std::isnan(temperature_c)) options.temperature = temperature_c + 273.15;
  if (speed_kmh > 0.0) options.speed = speed_kmh / 3.6;
  const auto start = std::chrono::steady_clock::now();
  const jobs::TirExportResult r = jobs::ExportTir(s, options);
  const std::string text = jobs::TirExportText(r, scenario_path);
  io::WriteFileAtomic(output_path, text);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The header of the file (its `$` lines before [MDI_HEADER]) is the report.
  for (std::size_t pos = 0; pos < text.size() && text[pos] == '$';) {
    const std::size_t nl = text.find('\n', pos);
    const std::string line = text.substr(pos, nl - pos);
    if (line.rfind("$---", 0) == 0) break;
    std::cout << line.substr(std::min<std::size_t>(line.size(), 2)) << "\n";
    pos = nl + 1;
  }
  std::cout << fmt::format("{} objective evaluations, {:.2f} s\nwritten: {}\n", r.evaluations, wall,
                           output_path);
  return 0;
}

/// The usage lines printed with a usage error (CLI11's own message comes first).
constexpr const char* kUsage =
    "usage: tirewear run [SCENARIO] [--output DIR] [--no-timeseries] [--dump-scenario]\n"
    "                    [--report]\n"
    "       tirewear calibrate SCENARIO (--phase NAME --mass-g G | --projected-mass-g G)\n"
    "                          [--write FILE] [--output DIR] [--no-timeseries]\n"
    "       tirewear calibrate SCENARIO --measurements FILE [--output DIR]\n"
    "       tirewear sweep SCENARIO [--threads N] [--output DIR] [--report]\n"
    "       tirewear sweep SCENARIO --dask ADDRESS [--output DIR] [--resume] [--case-timeout S]\n"
    "       tirewear abrasion-index CANDIDATE --reference REFERENCE [--output DIR]\n"
    "       tirewear fit-tire FILE.tir [--pressure-kpa P] [--tread-depth-mm H] [--shore-a S]\n"
    "                         [--carcass-of SCENARIO --load-n F] --write TIRE.toml\n"
    "       tirewear export-tir SCENARIO --output FILE.tir [--load-n FNOMIN] [--pressure-kpa P]\n"
    "                           [--temperature-c T] [--speed-kmh V]\n"
    "       tirewear report RESULTS_DIR [--output FILE.html] [--figure NAME]...\n"
    "       tirewear --version | --help | SUBCOMMAND --help\n";

int UsageError(const std::string& what) {
  std::cerr << "tirewear: usage error: " << what << "\n" << kUsage;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tirewear: tire wear simulation (brush contact patch, thermal model, wear laws)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("tirewear ") + std::string(tirewear::kVersion));
  app.footer("Exit codes: 0 success, 1 runtime failure, 2 bad input or usage error.");

  std::string run_scenario, run_output;
  bool dump = false, run_no_ts = false, run_report = false;
  CLI::App* run =
      app.add_subcommand("run", "run a scenario (default: the embedded R25B drum test)");
  run->add_option("scenario", run_scenario,
                  "scenario TOML file; a sweep file runs its base case (default: the embedded "
                  "r25b_drum.toml)");
  run->add_option("--output,-o", run_output,
                  "result directory (default: [output] directory, else results/<scenario name>)");
  run->add_flag("--no-timeseries", run_no_ts,
                "write no timeseries.csv (same as [output] timeseries_rate_hz = 0)");
  run->add_flag("--dump-scenario", dump,
                "print the fully resolved scenario (SI values in the keys' file units, with "
                "each key's description) and exit");
  run->add_flag("--report", run_report,
                "also write report.html, the HTML report of the results (docs/report.md)");

  std::string cal_scenario, cal_phase, cal_write, cal_output;
  double cal_mass = 0.0, cal_projected = 0.0;
  bool cal_no_ts = false;
  CLI::App* cal = app.add_subcommand("calibrate", "fit the wear coefficient to a measured mass");
  cal->add_option("scenario", cal_scenario, "scenario TOML file")->required();
  CLI::Option* cal_phase_opt =
      cal->add_option("--phase", cal_phase, "phase whose mass loss was measured (phase name)");
  CLI::Option* cal_mass_opt =
      cal->add_option("--mass-g", cal_mass, "measured mass loss of that phase, per tire [g], > 0")
          ->check(CLI::PositiveNumber);
  CLI::Option* cal_proj_opt =
      cal->add_option("--projected-mass-g", cal_projected,
                      "target mass loss per tire of the scenario's [projection] (e.g. 470 over "
                      "40,000 km) [g], > 0")
          ->check(CLI::PositiveNumber);
  cal_phase_opt->needs(cal_mass_opt);
  cal_mass_opt->needs(cal_phase_opt);
  cal_proj_opt->excludes(cal_phase_opt)->excludes(cal_mass_opt);
  std::string cal_measurements;
  CLI::Option* cal_meas_opt = cal->add_option(
      "--measurements", cal_measurements,
      "TOML file of [[parameter]] and [[measurement]] tables: fit the parameters to the "
      "measured figures by weighted least squares (docs/calibration.md)");
  cal_meas_opt->excludes(cal_phase_opt)->excludes(cal_mass_opt)->excludes(cal_proj_opt);
  cal->add_option("--write", cal_write,
                  "calibrated scenario file (default: <output>/<scenario name>_calibrated.toml)");
  cal->add_option("--output,-o", cal_output,
                  "result directory (default: [output] directory, else results/<scenario name>)");
  cal->add_flag("--no-timeseries", cal_no_ts, "write no timeseries.csv for the calibrated run");

  std::string sweep_scenario, sweep_output;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int sweep_threads = cores;
  CLI::App* sweep =
      app.add_subcommand("sweep", "run every case of the scenario's [sweep] table in parallel");
  sweep->add_option("scenario", sweep_scenario, "scenario TOML file with a [sweep] table")
      ->required();
  CLI::Option* sweep_threads_opt =
      sweep
          ->add_option("--threads,-j", sweep_threads,
                       fmt::format("cases run at once, >= 1 (default: the cores, {})", cores))
          ->check(CLI::PositiveNumber);
  sweep->add_option("--output,-o", sweep_output,
                    "result directory (default: results/<scenario name>_sweep)");
  bool sweep_report = false;
  CLI::Option* sweep_report_opt = sweep->add_flag(
      "--report", sweep_report, "also write report.html, the sweep's HTML report (docs/report.md)");
  std::string sweep_dask;
  bool sweep_resume = false;
  double sweep_case_timeout = 0.0;
  CLI::Option* sweep_dask_opt = sweep->add_option(
      "--dask", sweep_dask,
      "run the cases on the Dask cluster of this scheduler (e.g. tcp://10.0.0.5:8786), one task "
      "per case, each in its own process on a worker (docs/tutorials/sweep_on_a_cluster.md)");
  CLI::Option* sweep_resume_opt =
      sweep->add_flag("--resume", sweep_resume,
                      "with --dask: skip the cases that an interrupted sweep into the same output "
                      "already finished (its journal <output>.journal)");
  CLI::Option* sweep_timeout_opt =
      sweep
          ->add_option("--case-timeout", sweep_case_timeout,
                       "with --dask: seconds a case may run before it is stopped and failed, > 0")
          ->check(CLI::PositiveNumber);

  std::string ai_candidate, ai_reference, ai_output;
  CLI::App* ai = app.add_subcommand(
      "abrasion-index",
      "UN R117 abrasion index: candidate over reference abrasion rate on the same test");
  ai->add_option("candidate", ai_candidate, "scenario TOML file with the candidate tire")
      ->required();
  ai->add_option("--reference", ai_reference,
                 "scenario TOML file with the reference tire, the same phases and route")
      ->required();
  ai->add_option("--output,-o", ai_output,
                 "result directory (default: results/<candidate name>_abrasion_index)");

  std::string fit_tir, fit_write, fit_carcass_of;
  double fit_pressure = 0.0, fit_depth = 8.0, fit_shore = 65.0, fit_load = 0.0;
  CLI::App* fit = app.add_subcommand(
      "fit-tire", "fit the brush tire to a Magic Formula .tir file (MF 6.1/6.2)");
  fit->add_option("tir", fit_tir, "Magic Formula tyre property file (.tir)")->required();
  fit->add_option("--pressure-kpa", fit_pressure,
                  "inflation pressure of the fit [kPa], > 0 (default: the file's INFLPRES, "
                  "else NOMPRES)")
      ->check(CLI::PositiveNumber);
  fit->add_option("--tread-depth-mm", fit_depth,
                  "new tread depth [mm], > 0 (a .tir has none; default 8, an ESTIMATE)")
      ->check(CLI::PositiveNumber);
  fit->add_option("--shore-a", fit_shore,
                  "tread hardness [Shore A] in (0, 100) (default 65, an ESTIMATE)")
      ->check(CLI::Range(1.0, 99.0));
  fit->add_option("--carcass-of", fit_carcass_of,
                  "fit only the carcass of this scenario's brush tire (its geometry, footprint "
                  "and friction kept) to the file's K_x, K_y; writes [contact_patch] lines");
  fit->add_option("--load-n", fit_load,
                  "with --carcass-of: the tire's nominal load [N] > 0; the fit uses 0.5-1.5 x")
      ->check(CLI::PositiveNumber);
  fit->add_option("--write", fit_write,
                  "file for the fitted [tire], [contact_patch], [friction], [rubber] sections")
      ->required();

  std::string report_dir, report_output;
  CLI::App* rep = app.add_subcommand(
      "report", "write the HTML report of a result folder (of run or sweep; docs/report.md)");
  rep->add_option("results_dir", report_dir, "result folder (of tirewear run or sweep)")
      ->required();
  rep->add_option("--output,-o", report_output,
                  "the HTML file to write (default: RESULTS_DIR/report.html)");
  std::vector<std::string> report_figures;
  rep->add_option("--figure", report_figures,
                  "for a sweep folder: also plot this sweep.csv figure against each swept key "
                  "(repeatable; the ranking figure is always plotted)");

  std::string exp_scenario, exp_output;
  double exp_load = 0.0, exp_pressure = 0.0, exp_temperature = std::nan(""), exp_speed = 0.0;
  CLI::App* exp = app.add_subcommand(
      "export-tir", "fit a Magic Formula 6.1 .tir file to a scenario's brush tire");
  exp->add_option("scenario", exp_scenario, "scenario TOML file with a brush tire")->required();
  exp->add_option("--output,-o", exp_output, "the .tir file to write")->required();
  exp->add_option("--load-n", exp_load,
                  "FNOMIN [N] > 0; the fit uses 0.5-1.5 x (default: the scenario's [rig] load)")
      ->check(CLI::PositiveNumber);
  exp->add_option("--pressure-kpa", exp_pressure,
                  "inflation pressure [kPa] > 0 (default: the scenario's tire pressure)")
      ->check(CLI::PositiveNumber);
  exp->add_option("--temperature-c", exp_temperature,
                  "tread temperature [C] (default: the scenario's initial temperature)")
      ->check(CLI::Range(-60.0, 200.0));
  exp->add_option("--speed-kmh", exp_speed, "speed of the fit and LONGVL [km/h] (default 60.12)")
      ->check(CLI::Range(4.0, 400.0));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return UsageError(e.what());
  }
  try {
    if (run->parsed()) return RunCommand(run_scenario, run_output, dump, run_no_ts, run_report);
    if (rep->parsed()) return ReportCommand(report_dir, report_output, report_figures);
    if (cal->parsed()) {
      if (cal_meas_opt->count() > 0) {
        return CalibrateMeasurementsCommand(cal_scenario, cal_measurements, cal_output);
      }
      if (cal_proj_opt->count() == 0 && cal_mass_opt->count() == 0) {
        return UsageError(
            "calibrate needs --phase and --mass-g, or --projected-mass-g, or --measurements");
      }
      const bool projected = cal_proj_opt->count() > 0;
      return CalibrateCommand(cal_scenario, cal_phase, projected ? cal_projected : cal_mass,
                              projected, cal_write, cal_output, cal_no_ts);
    }
    if (sweep->parsed()) {
      if (sweep_dask_opt->count() > 0) {
        if (sweep_threads_opt->count() > 0) {
          return UsageError(
              "--threads and --dask exclude each other (on a cluster each worker "
              "runs its cases; start workers with --nthreads)");
        }
        if (sweep_report_opt->count() > 0) {
          return UsageError(
              "--report and --dask exclude each other (run tirewear report on "
              "the sweep's folder afterwards)");
        }
        return DaskSweepCommand(sweep_scenario, sweep_dask, sweep_output, sweep_resume,
                                sweep_case_timeout);
      }
      if (sweep_resume_opt->count() > 0 || sweep_timeout_opt->count() > 0) {
        return UsageError("--resume and --case-timeout need --dask");
      }
      return SweepCommand(sweep_scenario, sweep_threads, sweep_output, sweep_report);
    }
    if (ai->parsed()) return AbrasionIndexCommand(ai_candidate, ai_reference, ai_output);
    if (fit->parsed()) {
      return FitTireCommand(fit_tir, fit_pressure, fit_depth, fit_shore, fit_write, fit_carcass_of,
                            fit_load);
    }
    if (exp->parsed()) {
      return ExportTirCommand(exp_scenario, exp_output, exp_load, exp_pressure, exp_temperature,
                              exp_speed);
    }
  } catch (const io::InputError& e) {
    std::cerr << "tirewear: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "tirewear: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tirewear: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
