#include "tirewear/jobs/sweep.h"

#include <fmt/format.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <toml++/toml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tirewear/io/output_file.h"
#include "tirewear/io/results.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/sim/figures.h"
#include "tirewear/sim/runner.h"

namespace tirewear::jobs {

using sim::RunOptions;
using sim::RunResult;
using sim::RunScenario;
namespace {

std::string CaseName(int index) { return fmt::format("case_{:03d}", index); }

std::string CaseDir(const std::string& output_dir, int index) {
  return output_dir + "/" + CaseName(index);
}

/// `p` made absolute against base_dir (itself made absolute against the working directory).
void MakeAbsolute(toml::node* n, const std::string& base_dir) {
  auto* v = n ? n->as_string() : nullptr;
  if (v == nullptr || v->get().empty()) return;
  // "data:PATH" names a file of the data directory (a route file), wherever the case runs.
  if (v->get().rfind("data:", 0) == 0) return;
  const std::filesystem::path p(v->get());
  if (p.is_absolute()) return;
  *v = std::filesystem::absolute(std::filesystem::path(base_dir) / p).lexically_normal().string();
}

/// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break, or
/// always when `force`.
std::string CsvField(const std::string& s, bool force = false) {
  if (!force && s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

std::string CaseScenarioText(const std::string& text, const std::string& base_dir) {
  // The leading comment lines (the case header) are kept; the rest is the TOML the sweep
  // reader serialised, so re-serialising it keeps every line where it was.
  std::size_t body = 0;
  while (body < text.size() && text[body] == '#') {
    const std::size_t eol = text.find('\n', body);
    body = eol == std::string::npos ? text.size() : eol + 1;
  }
  toml::table t = toml::parse(std::string_view(text).substr(body));
  MakeAbsolute(t.at_path("thermal.trace_file").node(), base_dir);
  MakeAbsolute(t.at_path("road.file").node(), base_dir);
  MakeAbsolute(t.at_path("vehicle.file").node(), base_dir);
  MakeAbsolute(t.at_path("car.file").node(), base_dir);
  MakeAbsolute(t.at_path("tire.tir_file").node(), base_dir);
  if (toml::array* phases = t.get_as<toml::array>("phase")) {
    for (toml::node& p : *phases) {
      if (toml::table* pt = p.as_table()) {
        MakeAbsolute(pt->get("trace_file"), base_dir);
        MakeAbsolute(pt->get("route_file"), base_dir);
      }
    }
  }
  std::ostringstream os;
  os << t;
  return text.substr(0, body) + os.str() + "\n";
}

void RunSweepCase(const io::SweepCase& c, const std::string& base_dir, const std::string& source,
                  const std::string& output_dir, const CaseFileSink& add, SweepCaseResult& out) {
  out.index = c.index;
  out.values = c.values;
  try {
    std::string case_source = fmt::format("{} (case {:03d})", source, c.index);
    const std::string text = CaseScenarioText(c.scenario_text, base_dir);
    if (add) {
      case_source = CaseDir(output_dir, c.index) + "/scenario.toml";
      add(CaseName(c.index) + "/scenario.toml", text);
    }
    const sim::Scenario s = io::ParseScenario(text, case_source, base_dir);
    const io::ResultOptions files = io::ResultOptionsFor(s);
    RunOptions opt;
    opt.record_timeseries = add && files.timeseries;
    const RunResult r = RunScenario(s, opt);
    if (add) {
      for (const auto& [name, content] : io::ResultFiles(r, files)) {
        add(CaseName(c.index) + "/" + name, content);
      }
    }
    out.figures = sim::Figures(r);
    out.ok = true;
  } catch (const std::exception& e) {
    out.ok = false;
    out.error = e.what();
    out.figures.clear();
  } catch (...) {
    out.ok = false;
    out.error = "unknown error";
    out.figures.clear();
  }
}

const double* SweepCaseResult::Figure(const std::string& name) const {
  for (const auto& [n, v] : figures) {
    if (n == name) return &v;
  }
  return nullptr;
}

SweepResult RunSweep(const io::SweepSpec& spec, const std::string& base_dir,
                     const std::string& source, int threads, const std::string& output_dir,
                     const SweepProgress& progress) {
  SweepResult result;
  result.mode = spec.mode;
  result.figure = spec.figure;
  result.goal = spec.goal;
  result.keys = spec.keys;
  const int n = static_cast<int>(spec.cases.size());
  result.cases.resize(spec.cases.size());

  // The whole folder is one result set (io/output_file.h): locked now, so that a second sweep
  // into it fails at once; published after the last case, so that case folders of an older,
  // larger sweep vanish with it.
  std::unique_ptr<io::ResultSet> set;
  if (!output_dir.empty()) set = std::make_unique<io::ResultSet>(output_dir);

  std::atomic<int> done{0};
  std::mutex progress_mutex;
  // More threads than cores were asked for: lift oneTBB's worker limit for this sweep (it
  // would otherwise cap the arena, with a warning, at the core count).
  std::unique_ptr<tbb::global_control> allow;
  if (threads > tbb::info::default_concurrency()) {
    allow = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(threads));
  }
  tbb::task_arena arena(threads >= 1 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(0, n, [&](int i) {
      CaseFileSink add;
      if (set) add = [&](const std::string& name, std::string_view text) { set->Add(name, text); };
      RunSweepCase(spec.cases[i], base_dir, source, output_dir, add, result.cases[i]);
      const int finished = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(finished, n);
      }
    });
  });

  FinishSweep(result);
  if (set) {
    set->Add("sweep.csv", SweepCsv(result));
    set->Publish();
  }
  return result;
}

void FinishSweep(SweepResult& result) {
  // Everything below runs in case order: independent of the thread count.
  result.figure_names.clear();
  result.best = -1;
  result.best_value = 0.0;
  result.failed = 0;
  for (const SweepCaseResult& c : result.cases) {
    if (!c.ok) {
      ++result.failed;
      continue;
    }
    for (const auto& [name, v] : c.figures) {
      if (std::find(result.figure_names.begin(), result.figure_names.end(), name) ==
          result.figure_names.end()) {
        result.figure_names.push_back(name);
      }
    }
    const double* f = c.Figure(result.figure);
    if (f == nullptr || !std::isfinite(*f)) continue;
    const bool better =
        result.best < 0 || (result.goal == "max" ? *f > result.best_value : *f < result.best_value);
    if (better) {
      result.best = c.index;
      result.best_value = *f;
    }
  }
}

std::string SweepCsv(const SweepResult& r) {
  // Appends only: GCC 12 at -O3 warns falsely (-Wrestrict) on "," + std::string.
  std::string out = "case";
  for (const auto& k : r.keys) out.append(",").append(CsvField(k));
  out += ",status,error";
  for (const auto& f : r.figure_names) out.append(",").append(CsvField(f));
  // Friction work normalised by the largest of the sweep (Schuette and Sextro's figures 15-21).
  std::vector<std::pair<std::string, double>> normalised;
  for (const auto& f : r.figure_names) {
    const std::string suffix = "friction_energy_j";
    if (f.size() < suffix.size() || f.compare(f.size() - suffix.size(), suffix.size(), suffix)) {
      continue;
    }
    double max = 0.0;
    for (const SweepCaseResult& c : r.cases) {
      if (const double* v = c.Figure(f)) max = std::max(max, *v);
    }
    normalised.emplace_back(f, max);
    out.append(",").append(CsvField(f + "_normalised"));
  }
  out += "\n";
  for (const SweepCaseResult& c : r.cases) {
    out += fmt::format("{}", c.index);
    for (const auto& [k, v] : c.values) out.append(",").append(CsvField(v));
    out += c.ok ? ",ok," : ",error,";
    out += CsvField(c.error, true);
    for (const auto& f : r.figure_names) {
      const double* v = c.Figure(f);
      out += v ? fmt::format(",{:.9g}", *v) : std::string(",");
    }
    for (const auto& [f, max] : normalised) {
      const double* v = c.Figure(f);
      out += v && max > 0 ? fmt::format(",{:.9g}", *v / max) : std::string(",");
    }
    out += "\n";
  }
  return out;
}

std::string SweepTable(const SweepResult& r) {
  std::vector<std::size_t> widths;
  for (std::size_t k = 0; k < r.keys.size(); ++k) {
    std::size_t w = r.keys[k].size();
    for (const auto& c : r.cases) w = std::max(w, c.values[k].second.size());
    widths.push_back(w);
  }
  const std::size_t fw = std::max<std::size_t>(r.figure.size(), 12);
  std::string out = fmt::format("{:<5}", "case");
  for (std::size_t k = 0; k < r.keys.size(); ++k) {
    out += fmt::format("  {:<{}}", r.keys[k], widths[k]);
  }
  out += fmt::format("  {:<6}  {:>{}}\n", "status", r.figure, fw);
  for (const SweepCaseResult& c : r.cases) {
    out += fmt::format("{:<5}", fmt::format("{:03d}", c.index));
    for (std::size_t k = 0; k < c.values.size(); ++k) {
      out += fmt::format("  {:<{}}", c.values[k].second, widths[k]);
    }
    const double* f = c.Figure(r.figure);
    const std::string shown = f ? fmt::format("{:.6g}", *f) : std::string("-");
    out += fmt::format("  {:<6}  {:>{}}{}\n", c.ok ? "ok" : "error", shown, fw,
                       c.index == r.best ? "  <- best" : "");
  }
  if (r.best >= 0) {
    const SweepCaseResult& b = r.cases[static_cast<std::size_t>(r.best)];
    std::string values;
    for (const auto& [k, v] : b.values)
      values += fmt::format("{}{} = {}", values.empty() ? "" : ", ", k, v);
    out += fmt::format("best ({} {}): case {:03d} ({}): {:.9g}\n", r.goal, r.figure, b.index,
                       values, r.best_value);
  } else {
    out += fmt::format("best ({} {}): no case has this figure\n", r.goal, r.figure);
  }
  return out;
}

}  // namespace tirewear::jobs
