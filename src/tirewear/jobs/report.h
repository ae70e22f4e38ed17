#pragma once
// The HTML report of a result folder (docs/report.md): one self-contained file that opens
// offline. It holds the summary table per tire and phase with the warnings, the lateral wear
// profile and the strip x sector depth map per tire, the time series (grouped: speed, forces,
// slip, temperatures, hardness, wear rate, cumulative mass) with the phases marked, for a
// vehicle its tires on a plan view, for a sweep the ranking figure against each swept key, and
// the scenario, folded.
//
// Plots are Vega-Lite specifications built by the page's own script (web/report.js, compiled
// in) from one JSON object, <script type="application/json" id="tw-data">, and drawn as SVG
// by vega-embed. vega, vega-lite and vega-embed (BSD-3-Clause, the npm registry, the versions of
// package-lock.json) are read at run time from the web-library folder, node_modules/ of the
// source tree by default (CMake cache variable TIREWEAR_WEB_DIR), overridden by the environment
// variable TIREWEAR_WEB_DIR, and inlined: nothing is downloaded, by the build or the page.
//
// Time series are decimated before they are embedded (DecimateMinMax): at most
// kMaxPlotPoints points per channel, each bucket's first, minimum, maximum and last sample kept
// in time order, so the extremes survive and a 40,000 km projection's report stays small.
//
// HTML contract (tests/python/test_report_browser.py relies on it): every plot is
// <div class="tw-plot" id="plot-NAME" data-plot="NAME">; once every plot is drawn the page sets
// document.body.dataset.rendered to their count, on a failure console.error and
// document.body.dataset.renderError; the tables are <table class="tw-summary" data-tire="NAME"
// or "all_tires"> with <td data-key="PHASE.FIELD" data-value="V"> where V is summary.json's own
// number token; the warnings <section id="warnings"> with <li class="tw-warning"
// data-code="CODE">; the scenario <details id="scenario">.
// Determinism: the same folder (and the same library files) gives a byte-identical report.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tirewear::jobs {

/// The most points a time-series channel keeps in the report.
inline constexpr std::size_t kMaxPlotPoints = 2000;

struct ReportOptions {
  /// A sweep's ranking figure (sweep.csv column); empty: "total.mass_loss_g" where sweep.csv
  /// has it, else its first figure column.
  std::string ranking_figure;
  /// More sweep figures to plot against each swept key (sweep.csv columns; one plot each).
  std::vector<std::string> figures;
  /// The web-library folder; empty: $TIREWEAR_WEB_DIR, else the build's default.
  std::string web_dir;
};

/// The indices of the samples kept by min-max bucketing of `values` (in sample order): the
/// samples split into max_points / 4 buckets of equal count, each bucket's first, minimum,
/// maximum and last index kept (each once), in increasing order. All indices when there are
/// at most max_points samples. The result has at most max_points entries (max_points >= 4).
std::vector<std::size_t> DecimateMinMax(const std::vector<double>& values,
                                        std::size_t max_points = kMaxPlotPoints);

/// `s` with &, <, >, " and ' replaced by character references (text and attribute values).
std::string HtmlEscape(std::string_view s);

/// The files of a run's result folder, as read (or as a run is about to write them).
struct ReportFiles {
  std::string dir;  ///< names the files in messages
  std::string summary_json;
  std::string wear_profile_csv;
  std::string timeseries_csv;  ///< empty when the run wrote none
  std::string scenario_toml;   ///< empty when there is none
};

/// The report of one run from its files. Throws common::InputError naming the file, line and
/// key for a broken file, std::runtime_error when a web-library file is missing.
std::string ReportHtmlFromFiles(const ReportFiles& files, const ReportOptions& options = {});

/// The report of a result folder: a run's (summary.json, wear_profile.csv, timeseries.csv if
/// present, scenario.toml if present) or a sweep's (sweep.csv, case_NNN/, the scenario of
/// case_000). Throws common::InputError (a missing or broken file, named with line and key)
/// and std::runtime_error (a web-library file missing: the message names it and
/// scripts/install_deps.sh).
std::string ReportHtml(const std::string& results_dir, const ReportOptions& options = {});

/// Writes ReportHtml(results_dir) to out_path (default <results_dir>/report.html) atomically
/// (io::WriteFileAtomic); returns the path written.
std::string WriteReport(const std::string& results_dir, const std::string& out_path = "",
                        const ReportOptions& options = {});

}  // namespace tirewear::jobs
