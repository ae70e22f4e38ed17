// tirewear._core: the C++ side of the Python module (pybind11). The package python/tirewear/
// wraps it (docs/python.md); this file only converts between Python and the engine, and holds
// no model. Every long call (a run, a sweep, a sweep case, a fit, a calibration) releases the
// GIL, so that Python threads run scenarios at the same time.
//
// Errors: common::InputError becomes tirewear.InputError (a ValueError) with the attributes
// file, line, key and detail; std::invalid_argument a ValueError; any other std::exception a
// RuntimeError (pybind11's own translation).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <toml++/toml.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "tirewear/default_scenario.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/output_file.h"
#include "tirewear/io/results.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/sweep_file.h"
#include "tirewear/io/tir_file.h"
#include "tirewear/io/toml_text.h"
#include "tirewear/jobs/calibration.h"
#include "tirewear/jobs/report.h"
#include "tirewear/jobs/sweep.h"
#include "tirewear/jobs/tire_fit.h"
#include "tirewear/sim/figures.h"
#include "tirewear/sim/runner.h"

namespace py = pybind11;
using namespace tirewear;

namespace {

/// Seconds on CLOCK_MONOTONIC, the clock of Python's time.monotonic() on Linux.
double MonotonicNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// A Python value as a scenario value: bool, int, float or str (bool before int: in Python a
/// bool is an int).
io::ScenarioValue ToScenarioValue(const py::handle& v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) return v.cast<std::int64_t>();
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  // NumPy scalars and the like: by their float or int value.
  if (py::hasattr(v, "__index__")) return v.attr("__index__")().cast<std::int64_t>();
  if (py::hasattr(v, "__float__")) return v.attr("__float__")().cast<double>();
  throw common::InputError("<python>", 0, key,
                           "expected a number, a string or a boolean, got a " +
                               std::string(py::str(v.get_type().attr("__name__"))));
}

py::object FromScenarioValue(const io::ScenarioValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

/// A Python dict (nested dicts, lists of dicts for [[phase]], scalars, lists of scalars) as a
/// TOML table.
void InsertToml(toml::table& t, const std::string& key, const py::handle& v,
                const std::string& where);

toml::array ToTomlArray(const py::handle& seq, const std::string& where) {
  toml::array arr;
  std::size_t i = 0;
  for (const py::handle item : seq) {
    const std::string at = where + "[" + std::to_string(i++) + "]";
    if (py::isinstance<py::dict>(item)) {
      toml::table sub;
      for (const auto& [k, vv] : item.cast<py::dict>()) {
        InsertToml(sub, py::str(k).cast<std::string>(), vv, at);
      }
      arr.push_back(std::move(sub));
    } else if (py::isinstance<py::list>(item) || py::isinstance<py::tuple>(item)) {
      arr.push_back(ToTomlArray(item, at));
    } else {
      std::visit([&](const auto& x) { arr.push_back(x); }, ToScenarioValue(item, at));
    }
  }
  return arr;
}

void InsertToml(toml::table& t, const std::string& key, const py::handle& v,
                const std::string& where) {
  const std::string at = where.empty() ? key : where + "." + key;
  if (py::isinstance<py::dict>(v)) {
    toml::table sub;
    for (const auto& [k, vv] : v.cast<py::dict>()) {
      InsertToml(sub, py::str(k).cast<std::string>(), vv, at);
    }
    t.insert_or_assign(key, std::move(sub));
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    t.insert_or_assign(key, ToTomlArray(v, at));
  } else {
    std::visit([&](const auto& x) { t.insert_or_assign(key, x); }, ToScenarioValue(v, at));
  }
}

std::string DictToToml(const py::dict& d) {
  toml::table t;
  for (const auto& [k, v] : d) InsertToml(t, py::str(k).cast<std::string>(), v, "");
  std::ostringstream os;
  os << t;
  return os.str() + "\n";
}

/// A scenario as the module holds it: its TOML text, the name of its source in messages and
/// the folder its relative paths resolve against, and the parsed scenario.
struct ScenarioHandle {
  std::string text, source, base_dir;
  sim::Scenario scenario;
};

ScenarioHandle Parse(std::string text, std::string source, std::string base_dir) {
  ScenarioHandle h;
  h.scenario = io::ParseScenario(text, source, base_dir);
  h.text = std::move(text);
  h.source = std::move(source);
  h.base_dir = std::move(base_dir);
  return h;
}

py::array_t<double> Matrix(const std::vector<double>& v, std::size_t rows, std::size_t cols) {
  py::array_t<double> a({rows, cols});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < cols; ++j) m(i, j) = v[i * cols + j];
  }
  return a;
}

py::array_t<double> Vector(const std::vector<double>& v) {
  py::array_t<double> a(v.size());
  auto m = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < v.size(); ++i) m(i) = v[i];
  return a;
}

py::list Pairs(const std::vector<std::pair<std::string, std::string>>& v) {
  py::list out;
  for (const auto& [a, b] : v) out.append(py::make_tuple(a, b));
  return out;
}

/// What a run gives, computed with the GIL released: the run, its figures and its files.
struct RunOutput {
  sim::RunResult result;
  std::vector<std::pair<std::string, double>> figures;
  std::vector<std::pair<std::string, std::string>> files;
  double start = 0.0;      ///< the engine's start [s, CLOCK_MONOTONIC]
  double end = 0.0;        ///< the run's end
  double files_end = 0.0;  ///< the result files written (in memory)
};

/// A run's results as a dict (python/tirewear/__init__.py builds tirewear.Result from it).
py::dict RunDict(const RunOutput& o) {
  const sim::RunResult& r = o.result;
  py::dict d;
  d["scenario_name"] = r.scenario_name;
  d["rig_type"] = r.rig_type;
  d["tire_model"] = r.tire_model;
  py::list figures;
  for (const auto& [name, v] : o.figures) figures.append(py::make_tuple(name, v));
  d["figures"] = figures;
  py::dict file_texts;
  for (const auto& [name, text] : o.files) file_texts[py::str(name)] = text;
  d["files"] = file_texts;
  const std::size_t cols = r.timeseries_columns.size();
  const std::size_t rows = cols > 0 ? r.timeseries.size() / cols : 0;
  d["timeseries_columns"] = r.timeseries_columns;
  d["timeseries_phase"] = r.timeseries_phase;
  d["timeseries"] = Matrix(r.timeseries, rows, cols);
  py::list tires;
  for (const sim::TireResult& t : r.tires) {
    py::dict td;
    td["name"] = t.name;
    std::vector<double> y_mm(t.strip_y.size()), depth_mm(t.depth_map.size());
    for (std::size_t i = 0; i < y_mm.size(); ++i) y_mm[i] = t.strip_y[i] * 1e3;
    for (std::size_t i = 0; i < depth_mm.size(); ++i) depth_mm[i] = t.depth_map[i] * 1e3;
    td["strip_y_mm"] = Vector(y_mm);
    td["depth_mm"] = Matrix(depth_mm, static_cast<std::size_t>(t.num_strips),
                            static_cast<std::size_t>(t.num_sectors));
    tires.append(td);
  }
  d["tires"] = tires;
  d["start"] = o.start;
  d["end"] = o.end;
  d["files_end"] = o.files_end;
  return d;
}

py::dict RunHandle(const ScenarioHandle& h, bool timeseries) {
  sim::Scenario s = h.scenario;
  if (!timeseries) s.output.timeseries_rate = 0.0;
  io::ResultOptions files = io::ResultOptionsFor(s);
  files.scenario_text = io::WriteScenario(s);  // scenario.toml, as `tirewear run` writes it
  RunOutput o;
  {
    py::gil_scoped_release release;
    o.start = MonotonicNow();
    sim::RunOptions opt;
    opt.record_timeseries = files.timeseries;
    o.result = sim::RunScenario(s, opt);
    o.end = MonotonicNow();
    o.figures = sim::Figures(o.result);
    o.files = io::ResultFiles(o.result, files);
    o.files_end = MonotonicNow();
  }
  return RunDict(o);
}

io::SweepCase CaseFromDict(const py::dict& d) {
  io::SweepCase c;
  c.index = d["index"].cast<int>();
  c.values = d["values"].cast<std::vector<std::pair<std::string, std::string>>>();
  c.scenario_text = d["scenario_text"].cast<std::string>();
  return c;
}

py::dict SpecDict(const io::SweepSpec& spec) {
  py::dict d;
  d["name"] = spec.name;
  d["mode"] = spec.mode;
  d["figure"] = spec.figure;
  d["goal"] = spec.goal;
  d["keys"] = spec.keys;
  py::list cases;
  for (const io::SweepCase& c : spec.cases) {
    py::dict cd;
    cd["index"] = c.index;
    cd["values"] = Pairs(c.values);
    cd["scenario_text"] = c.scenario_text;
    cases.append(cd);
  }
  d["cases"] = cases;
  return d;
}

py::dict CaseResultDict(const jobs::SweepCaseResult& c) {
  py::dict d;
  d["index"] = c.index;
  d["values"] = Pairs(c.values);
  d["ok"] = c.ok;
  d["error"] = c.error;
  py::list figures;
  for (const auto& [name, v] : c.figures) figures.append(py::make_tuple(name, v));
  d["figures"] = figures;
  return d;
}

jobs::SweepCaseResult CaseResultFromDict(const py::handle& h) {
  const py::dict d = h.cast<py::dict>();
  jobs::SweepCaseResult c;
  c.index = d["index"].cast<int>();
  c.values = d["values"].cast<std::vector<std::pair<std::string, std::string>>>();
  c.ok = d["ok"].cast<bool>();
  c.error = d["error"].cast<std::string>();
  c.figures = d["figures"].cast<std::vector<std::pair<std::string, double>>>();
  return c;
}

/// The assembled sweep (figure names, best case, failures, sweep.csv and the table).
py::dict SweepDict(const jobs::SweepResult& r) {
  py::dict d;
  d["mode"] = r.mode;
  d["figure"] = r.figure;
  d["goal"] = r.goal;
  d["keys"] = r.keys;
  py::list cases;
  for (const jobs::SweepCaseResult& c : r.cases) cases.append(CaseResultDict(c));
  d["cases"] = cases;
  d["figure_names"] = r.figure_names;
  d["best"] = r.best;
  d["best_value"] = r.best_value;
  d["failed"] = r.failed;
  d["csv"] = jobs::SweepCsv(r);
  d["table"] = jobs::SweepTable(r);
  return d;
}

py::dict FitDict(const jobs::TireFitResult& r, const std::string& toml) {
  py::dict d;
  d["pressure_kpa"] = r.pressure * 1e-3;
  d["nominal_load_n"] = r.nominal_load;
  py::list points;
  for (const jobs::TireFitPoint& p : r.points) {
    py::dict pd;
    pd["load_n"] = p.load;
    pd["kx_mf"] = p.kx_mf;
    pd["kx_brush"] = p.kx_brush;
    pd["ky_mf"] = p.ky_mf;
    pd["ky_brush"] = p.ky_brush;
    pd["fx_peak_mf"] = p.fx_peak_mf;
    pd["fx_peak_brush"] = p.fx_peak_brush;
    pd["fy_peak_mf"] = p.fy_peak_mf;
    pd["fy_peak_brush"] = p.fy_peak_brush;
    points.append(pd);
  }
  d["points"] = points;
  d["kx_exponent_mf"] = r.kx_exponent_mf;
  d["kx_exponent_brush"] = r.kx_exponent_brush;
  d["ky_exponent_mf"] = r.ky_exponent_mf;
  d["ky_exponent_brush"] = r.ky_exponent_brush;
  d["notes"] = r.notes;
  d["evaluations"] = r.evaluations;
  d["toml"] = toml;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "tirewear engine bindings; use the tirewear package (docs/python.md)";
  m.attr("__version__") = std::string(kVersion);
  m.attr("default_scenario_text") = std::string(kDefaultScenarioText);
  m.attr("default_scenario_name") = std::string(kDefaultScenarioName);

  // tirewear.InputError is defined in Python (python/tirewear/_errors.py) and registered here,
  // so that it is a plain Python class with file, line, key and detail.
  static py::object input_error = py::module_::import("tirewear._errors").attr("InputError");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const common::InputError& e) {
      py::object err = input_error(std::string(e.what()), e.file(), e.line(), e.key(), e.detail());
      PyErr_SetObject(input_error.ptr(), err.ptr());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<ScenarioHandle, std::shared_ptr<ScenarioHandle>>(m, "ScenarioHandle")
      .def_readonly("text", &ScenarioHandle::text)
      .def_readonly("source", &ScenarioHandle::source)
      .def_readonly("base_dir", &ScenarioHandle::base_dir)
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.scenario.name; })
      .def("dump", [](const ScenarioHandle& h) { return io::WriteScenario(h.scenario); })
      .def("get", [](const ScenarioHandle& h, const std::string& key) {
        return FromScenarioValue(io::ResolvedValue(h.scenario, key));
      });

  m.def(
      "parse",
      [](std::string text, std::string source, std::string base_dir) {
        return std::make_shared<ScenarioHandle>(
            Parse(std::move(text), std::move(source), std::move(base_dir)));
      },
      py::arg("text"), py::arg("source"), py::arg("base_dir"));
  m.def(
      "read_runnable",
      [](const std::string& path) {
        io::RunnableText t = io::ReadRunnableText(path);
        return std::make_shared<ScenarioHandle>(
            Parse(std::move(t.text), std::move(t.source), std::move(t.base_dir)));
      },
      py::arg("path"));
  m.def(
      "read_scenario_text", [](const std::string& path) { return io::ReadScenarioText(path); },
      py::arg("path"));
  m.def(
      "dict_to_toml", [](const py::dict& d) { return DictToToml(d); }, py::arg("d"));
  m.def(
      "set_values",
      [](const std::string& text, const std::string& source, const py::dict& values) {
        std::vector<io::ScenarioKeySetting> keys;
        for (const auto& [k, v] : values) {
          const std::string key = py::str(k).cast<std::string>();
          keys.push_back({key, ToScenarioValue(v, key), source, 0});
        }
        return io::SetScenarioValues(text, source, keys);
      },
      py::arg("text"), py::arg("source"), py::arg("values"));
  m.def(
      "sweep_text",
      [](const std::string& text, const std::string& source, const py::dict& values,
         const std::string& mode, const std::string& figure, const std::string& goal) {
        std::vector<std::pair<std::string, std::vector<io::ScenarioValue>>> v;
        for (const auto& [k, list] : values) {
          const std::string key = py::str(k).cast<std::string>();
          std::vector<io::ScenarioValue> items;
          for (const py::handle item : list) items.push_back(ToScenarioValue(item, key));
          v.emplace_back(key, std::move(items));
        }
        return io::SweepText(text, source, v, mode, figure, goal);
      },
      py::arg("text"), py::arg("source"), py::arg("values"), py::arg("mode"), py::arg("figure"),
      py::arg("goal"));
  m.def("run", &RunHandle, py::arg("scenario"), py::arg("timeseries") = true);
  // The HTML report of a result folder (jobs/report.h): the page as text.
  m.def(
      "report_html",
      [](const std::string& results_dir) {
        py::gil_scoped_release release;
        return jobs::ReportHtml(results_dir);
      },
      py::arg("results_dir"));

  m.def(
      "parse_sweep",
      [](const std::string& text, const std::string& source) {
        return SpecDict(io::ParseSweep(text, source));
      },
      py::arg("text"), py::arg("source"));
  m.def(
      "run_sweep",
      [](const std::string& text, const std::string& source, const std::string& base_dir,
         int threads, const std::string& output_dir) {
        const io::SweepSpec spec = io::ParseSweep(text, source);
        jobs::SweepResult r;
        {
          py::gil_scoped_release release;
          r = jobs::RunSweep(spec, base_dir, source, threads, output_dir);
        }
        return SweepDict(r);
      },
      py::arg("text"), py::arg("source"), py::arg("base_dir"), py::arg("threads"),
      py::arg("output_dir"));
  m.def(
      "run_sweep_case",
      [](const py::dict& case_dict, const std::string& base_dir, const std::string& source,
         const std::string& output_dir, bool with_files) {
        const io::SweepCase c = CaseFromDict(case_dict);
        jobs::SweepCaseResult out;
        std::vector<std::pair<std::string, std::string>> files;
        {
          py::gil_scoped_release release;
          jobs::CaseFileSink add;
          if (with_files) {
            add = [&](const std::string& name, std::string_view text) {
              files.emplace_back(name, std::string(text));
            };
          }
          jobs::RunSweepCase(c, base_dir, source, output_dir, add, out);
        }
        py::dict d = CaseResultDict(out);
        d["files"] = Pairs(files);
        return d;
      },
      py::arg("case"), py::arg("base_dir"), py::arg("source"), py::arg("output_dir"),
      py::arg("with_files"));
  m.def(
      "finish_sweep",
      [](const std::string& mode, const std::string& figure, const std::string& goal,
         const std::vector<std::string>& keys, const py::list& cases) {
        jobs::SweepResult r;
        r.mode = mode;
        r.figure = figure;
        r.goal = goal;
        r.keys = keys;
        for (const py::handle c : cases) r.cases.push_back(CaseResultFromDict(c));
        jobs::FinishSweep(r);
        return SweepDict(r);
      },
      py::arg("mode"), py::arg("figure"), py::arg("goal"), py::arg("keys"), py::arg("cases"));
  m.def(
      "case_scenario_text",
      [](const std::string& text, const std::string& base_dir) {
        return jobs::CaseScenarioText(text, base_dir);
      },
      py::arg("text"), py::arg("base_dir"));

  // A result folder published as one set (io/output_file.h): the lock at construction, the
  // files added, then swapped into place whole by publish(); abandoned when never published.
  py::class_<io::ResultSet, std::unique_ptr<io::ResultSet>>(m, "ResultSet")
      .def(py::init(
               [](const std::string& target) { return std::make_unique<io::ResultSet>(target); }),
           py::arg("target"))
      .def(
          "add",
          [](io::ResultSet& set, const std::string& name, const py::bytes& content) {
            const std::string text = content;
            set.Add(name, text);
          },
          py::arg("name"), py::arg("content"))
      .def(
          "add",
          [](io::ResultSet& set, const std::string& name, const std::string& content) {
            set.Add(name, content);
          },
          py::arg("name"), py::arg("content"))
      .def("publish", [](io::ResultSet& set) {
        py::gil_scoped_release release;
        set.Publish();
      });

  m.def(
      "calibrate",
      [](const ScenarioHandle& h, const std::string& phase, double mass_g, bool projected) {
        sim::Scenario s = h.scenario;
        jobs::CalibrationResult c;
        {
          py::gil_scoped_release release;
          c = jobs::CalibrateWearCoefficient(
              &s, phase, mass_g * 1e-3, 1e-6,
              projected ? jobs::CalibrationTarget::kProjection : jobs::CalibrationTarget::kPhase);
        }
        py::dict d;
        d["coefficient"] = c.coefficient;
        d["wear_law"] = std::string(wear::WearLawName(s.corner.wear_law.kind));
        d["predicted_mass_g"] = c.predicted_mass * 1e3;
        d["runs"] = c.runs;
        d["scenario_text"] = io::WriteScenario(s);
        return d;
      },
      py::arg("scenario"), py::arg("phase"), py::arg("mass_g"), py::arg("projected"));
  m.def(
      "calibrate_measurements",
      [](const std::string& scenario_path, const std::string& measurements_path) {
        const jobs::MeasurementFile mf = jobs::ReadMeasurementFile(measurements_path);
        jobs::MultiCalibrationResult r;
        {
          py::gil_scoped_release release;
          r = jobs::CalibrateMeasurements(scenario_path, mf);
        }
        py::dict d;
        py::list params;
        for (std::size_t i = 0; i < mf.parameters.size(); ++i) {
          py::dict p;
          p["key"] = mf.parameters[i].key;
          p["value"] = r.values[i];
          p["standard_error"] = r.standard_error[i];
          params.append(p);
        }
        d["parameters"] = params;
        py::list meas;
        for (const jobs::Measurement& x : r.measurements) {
          py::dict md;
          md["scenario"] = x.scenario;
          md["figure"] = x.figure;
          md["value"] = x.value;
          md["uncertainty"] = x.uncertainty;
          md["predicted"] = x.predicted;
          meas.append(md);
        }
        d["measurements"] = meas;
        d["jacobian"] = r.jacobian;
        d["chi2"] = r.chi2;
        d["evaluations"] = r.evaluations;
        d["runs"] = r.runs;
        d["stop"] = r.stop;
        d["scenario_text"] = r.scenario_text;
        d["report"] = jobs::CalibrationReport(mf, r);
        d["json"] = jobs::CalibrationJson(mf, r);
        return d;
      },
      py::arg("scenario_path"), py::arg("measurements_path"));
  m.def(
      "fit_tire",
      [](const std::string& tir_path, double pressure_kpa, double tread_depth_mm, double shore_a) {
        const tire::TirParameters tir = io::ReadTirFile(tir_path);
        jobs::TireFitOptions options;
        options.pressure = pressure_kpa * 1e3;
        options.tread_depth = tread_depth_mm * 1e-3;
        options.shore_a = shore_a;
        jobs::TireFitResult r;
        {
          py::gil_scoped_release release;
          r = jobs::FitBrushTire(tir, options);
        }
        return FitDict(r, jobs::TireFitToml(r, tir_path));
      },
      py::arg("tir_path"), py::arg("pressure_kpa"), py::arg("tread_depth_mm"), py::arg("shore_a"));
}
