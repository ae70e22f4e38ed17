#include "tirewear/jobs/calibration.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <optional>
#include <set>
#include <stdexcept>

#include "tirewear/io/errors.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/sweep_file.h"
#include "tirewear/io/toml_text.h"
#include "tirewear/sim/figures.h"
#include "tirewear/sim/runner.h"

namespace tirewear::jobs {

using sim::RunOptions;
using sim::RunResult;
using sim::RunScenario;

CalibrationResult CalibrateWearCoefficient(sim::Scenario* s, const std::string& phase,
                                           double target_mass, double relative_tolerance,
                                           CalibrationTarget target) {
  if (!(target_mass > 0)) {
    throw io::InputError(s->source, 0, "--mass-g", "expected a positive measured mass");
  }
  const bool projected = target == CalibrationTarget::kProjection;
  if (projected && !(s->projection.target_distance > 0)) {
    throw io::InputError(s->source, 0, "projection.target_distance_km",
                         "calibrating a projected mass needs a [projection] target distance");
  }
  RunOptions opt;
  opt.record_timeseries = false;
  if (!projected) opt.stop_after_phase = phase;
  auto mass_at = [&](double coefficient) {
    s->corner.wear_law.set_coefficient(coefficient);
    const RunResult r = RunScenario(*s, opt);
    const double tires = static_cast<double>(r.tires.size());
    return (projected ? r.projection.mass_loss : r.phases.back().mass_loss) / tires;
  };
  CalibrationResult out;
  double c0 = s->corner.wear_law.coefficient();
  if (!(c0 > 0)) c0 = 1e-12;
  double m0 = mass_at(c0);
  ++out.runs;
  if (!(m0 > 0)) {
    throw io::InputError(s->source, 0, "phase '" + phase + "'",
                         "the phase produces no wear, so no coefficient can match the mass");
  }
  // Proportional first guess, then secant in log space.
  double c1 = c0 * target_mass / m0;
  double m1 = mass_at(c1);
  ++out.runs;
  for (int i = 0; i < 20 && std::abs(m1 / target_mass - 1.0) > relative_tolerance; ++i) {
    const double slope = (std::log(m1) - std::log(m0)) / (std::log(c1) - std::log(c0));
    const double c2 =
        std::exp(std::log(c1) + (std::log(target_mass) - std::log(m1)) /
                                    (std::isfinite(slope) && slope > 0.1 ? slope : 1.0));
    c0 = c1;
    m0 = m1;
    c1 = c2;
    m1 = mass_at(c1);
    ++out.runs;
  }
  if (std::abs(m1 / target_mass - 1.0) > relative_tolerance) {
    throw std::runtime_error(fmt::format(
        "calibration did not converge: phase {} gives {} g for coefficient {} (target {} g)", phase,
        m1 * 1e3, c1, target_mass * 1e3));
  }
  s->corner.wear_law.set_coefficient(c1);
  out.coefficient = c1;
  out.predicted_mass = m1;
  return out;
}

}  // namespace tirewear::jobs

// ---- Calibration against several measurements ----------------------------------------------

namespace tirewear::jobs {

namespace {

const toml::array* ListOfTables(const toml::table& root, const std::string& src, const char* name) {
  const toml::node* n = root.get(name);
  if (n == nullptr) {
    throw io::InputError(src, 0, name, fmt::format("missing [[{}]] tables", name));
  }
  const toml::array* a = n->as_array();
  if (a == nullptr || !a->is_array_of_tables() || a->empty()) {
    throw io::InputError(src, io::LineOf(*n), name,
                         fmt::format("expected [[{}]] tables, got {}", name, io::TypeName(*n)));
  }
  return a;
}

/// Reads a table's keys: unknown keys refused, numbers and strings checked.
struct TableReader {
  const toml::table& t;
  const std::string& src;
  std::string prefix;  // "parameter[0]"
  int line() const { return io::LineOf(t); }
  std::string Key(std::string_view k) const { return prefix + "." + std::string(k); }
  void Known(std::initializer_list<std::string_view> keys) const {
    for (const auto& [k, v] : t) {
      if (std::find(keys.begin(), keys.end(), k.str()) == keys.end()) {
        std::string list;
        for (auto x : keys) list += (list.empty() ? "" : ", ") + std::string(x);
        throw io::InputError(src, io::LineOf(v), Key(k.str()),
                             fmt::format("unknown key (known keys: {})", list));
      }
    }
  }
  const toml::node* Need(std::string_view k, std::string_view expected) const {
    const toml::node* n = t.get(k);
    if (n == nullptr) {
      throw io::InputError(src, line(), Key(k),
                           fmt::format("missing required key (expected {})", expected));
    }
    return n;
  }
  double Number(std::string_view k, bool required, double fallback = 0.0) const {
    const toml::node* n = required ? Need(k, "a number") : t.get(k);
    if (n == nullptr) return fallback;
    std::optional<double> v = n->value<double>();
    if (!(n->is_number()) || !v || !std::isfinite(*v)) {
      throw io::InputError(
          src, io::LineOf(*n), Key(k),
          fmt::format("expected a finite number, got {}",
                      n->is_number() ? "a non-finite one" : "a " + io::TypeName(*n)));
    }
    return *v;
  }
  std::string String(std::string_view k, bool required) const {
    const toml::node* n = required ? Need(k, "a string") : t.get(k);
    if (n == nullptr) return "";
    const auto* s = n->as_string();
    if (s == nullptr || s->get().empty()) {
      throw io::InputError(src, io::LineOf(*n), Key(k),
                           fmt::format("expected a non-empty string, got {}",
                                       s ? "an empty one" : "a " + io::TypeName(*n)));
    }
    return s->get();
  }
  int LineOf(std::string_view k) const {
    const toml::node* n = t.get(k);
    return n ? io::LineOf(*n) : line();
  }
};

}  // namespace

MeasurementFile ReadMeasurementFile(const std::string& path) {
  MeasurementFile m;
  m.path = path;
  const toml::table root = io::ParseToml(io::ReadScenarioText(path, "--measurements"), path);
  for (const auto& [k, v] : root) {
    if (k.str() != "parameter" && k.str() != "measurement") {
      throw io::InputError(path, io::LineOf(v), std::string(k.str()),
                           "unknown key (known: [[parameter]], [[measurement]])");
    }
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const toml::array* params = ListOfTables(root, path, "parameter");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < params->size(); ++i) {
    const TableReader r{*params->get(i)->as_table(), path, fmt::format("parameter[{}]", i)};
    r.Known({"key", "initial", "min", "max", "log"});
    FitParameter p;
    p.key = r.String("key", true);
    p.line = r.LineOf("key");
    if (!seen.insert(p.key).second) {
      throw io::InputError(path, p.line, r.Key("key"), "'" + p.key + "' is fitted twice");
    }
    p.initial = r.Number("initial", true);
    p.min = r.Number("min", true);
    p.max = r.Number("max", true);
    if (const toml::node* l = r.t.get("log")) {
      if (!l->is_boolean()) {
        throw io::InputError(path, io::LineOf(*l), r.Key("log"),
                             "expected true or false, got a " + io::TypeName(*l));
      }
      p.log = l->as_boolean()->get();
    }
    if (!(p.min < p.max)) {
      throw io::InputError(path, r.LineOf("max"), r.Key("max"),
                           fmt::format("expected max > min = {}, got {}", p.min, p.max));
    }
    if (p.log && !(p.min > 0)) {
      throw io::InputError(path, r.LineOf("min"), r.Key("min"),
                           fmt::format("log = true needs min > 0, got {}", p.min));
    }
    if (!(p.initial >= p.min && p.initial <= p.max)) {
      throw io::InputError(path, r.LineOf("initial"), r.Key("initial"),
                           fmt::format("expected a value in [min, max] = [{}, {}], got {}", p.min,
                                       p.max, p.initial));
    }
    m.parameters.push_back(p);
  }
  const toml::array* meas = ListOfTables(root, path, "measurement");
  for (std::size_t i = 0; i < meas->size(); ++i) {
    const TableReader r{*meas->get(i)->as_table(), path, fmt::format("measurement[{}]", i)};
    r.Known({"scenario", "figure", "value", "uncertainty"});
    Measurement x;
    x.line = r.line();
    const std::string scenario = r.String("scenario", false);
    if (!scenario.empty()) x.scenario = (dir / scenario).lexically_normal().string();
    x.figure = r.String("figure", true);
    x.line = r.LineOf("figure");
    x.value = r.Number("value", true);
    x.uncertainty = r.Number("uncertainty", true);
    if (!(x.uncertainty > 0)) {
      throw io::InputError(
          path, r.LineOf("uncertainty"), r.Key("uncertainty"),
          fmt::format("expected a positive number (one standard deviation), got {}",
                      x.uncertainty));
    }
    m.measurements.push_back(x);
  }
  if (m.measurements.size() < m.parameters.size()) {
    throw io::InputError(path, io::LineOf(*meas), "measurement",
                         fmt::format("{} measurement{} cannot determine {} parameters: expected at "
                                     "least as many measurements as parameters",
                                     m.measurements.size(), m.measurements.size() == 1 ? "" : "s",
                                     m.parameters.size()));
  }
  return m;
}

namespace {

/// Runs every scenario at parameter values p (file units) and returns each measurement's
/// prediction.
class Model {
 public:
  Model(const std::string& scenario_path, const MeasurementFile& m) : m_(m) {
    paths_.push_back(scenario_path);
    for (const Measurement& x : m.measurements) {
      const std::string p = x.scenario.empty() ? scenario_path : x.scenario;
      if (std::find(paths_.begin(), paths_.end(), p) == paths_.end()) paths_.push_back(p);
    }
    for (const std::string& p : paths_) {
      texts_.push_back(io::ReadScenarioText(p, p == scenario_path ? "" : "measurement.scenario"));
    }
    main_ = scenario_path;
  }

  std::string TextWith(std::size_t s, const std::vector<double>& p) const {
    std::vector<io::ScenarioKeyValue> keys;
    for (std::size_t j = 0; j < p.size(); ++j) {
      keys.push_back({m_.parameters[j].key, p[j], m_.path, m_.parameters[j].line});
    }
    return io::SetScenarioKeys(texts_[s], paths_[s], keys);
  }

  std::vector<double> Predict(const std::vector<double>& p) {
    std::vector<double> out(m_.measurements.size(), 0.0);
    for (std::size_t s = 0; s < paths_.size(); ++s) {
      const std::string dir = std::filesystem::path(paths_[s]).parent_path().string();
      sim::Scenario sc;
      try {
        sc = io::ParseScenario(TextWith(s, p), paths_[s], dir);
      } catch (const io::InputError& e) {
        // A key the scenario reader does not know: named at the measurement file's line.
        const std::string msg = e.what();
        for (const FitParameter& fp : m_.parameters) {
          if (msg.find("key '" + fp.key + "': unknown key") != std::string::npos ||
              msg.find("key '" + fp.key + "': not used") != std::string::npos) {
            const std::size_t at = msg.find("key '" + fp.key + "': ");
            throw io::InputError(m_.path, fp.line, "parameter.key",
                                 fmt::format("'{}' in {}: {}", fp.key, paths_[s],
                                             msg.substr(at + fp.key.size() + 8)));
          }
        }
        throw;
      }
      sim::RunOptions opt;
      opt.record_timeseries = false;
      const sim::RunResult r = sim::RunScenario(sc, opt);
      ++runs;
      const auto figures = sim::Figures(r);
      for (std::size_t i = 0; i < m_.measurements.size(); ++i) {
        const Measurement& x = m_.measurements[i];
        const std::string& want = x.scenario.empty() ? main_ : x.scenario;
        if (want != paths_[s]) continue;
        const auto it = std::find_if(figures.begin(), figures.end(),
                                     [&](const auto& f) { return f.first == x.figure; });
        if (it == figures.end()) {
          throw io::InputError(
              m_.path, x.line, fmt::format("measurement[{}].figure", i),
              fmt::format(
                  "no figure '{}' in the results of {} (figures are named as in "
                  "sweeps: total.mass_loss_g, PHASE.mg_per_km, abrasion_figures.mg_per_km_per_t, "
                  "WHEEL.PHASE.FIELD; docs/calibration.md)",
                  x.figure, paths_[s]));
        }
        out[i] = it->second;
      }
    }
    return out;
  }

  int runs = 0;

 private:
  const MeasurementFile& m_;
  std::vector<std::string> paths_;
  std::vector<std::string> texts_;
  std::string main_;
};

struct Problem {
  Model* model = nullptr;
  const MeasurementFile* m = nullptr;
  int evaluations = 0;
  std::exception_ptr failure;  // an exception inside the objective, rethrown after NLopt returns

  /// The fitted variable u_j in [0, 1] -> the parameter in file units.
  std::vector<double> Params(const std::vector<double>& z) const {
    std::vector<double> p(z.size());
    for (std::size_t j = 0; j < z.size(); ++j) {
      const FitParameter& f = m->parameters[j];
      const double zj = std::clamp(z[j], 0.0, 1.0);
      p[j] = f.log ? std::exp(std::log(f.min) + zj * (std::log(f.max) - std::log(f.min)))
                   : f.min + zj * (f.max - f.min);
    }
    return p;
  }
  std::vector<double> Scaled(const std::vector<double>& p) const {
    std::vector<double> z(p.size());
    for (std::size_t j = 0; j < p.size(); ++j) {
      const FitParameter& f = m->parameters[j];
      z[j] = f.log ? (std::log(p[j]) - std::log(f.min)) / (std::log(f.max) - std::log(f.min))
                   : (p[j] - f.min) / (f.max - f.min);
    }
    return z;
  }
  double Chi2(const std::vector<double>& predicted) const {
    double c = 0.0;
    for (std::size_t i = 0; i < predicted.size(); ++i) {
      const Measurement& x = m->measurements[i];
      const double r = (predicted[i] - x.value) / x.uncertainty;
      c += r * r;
    }
    return c;
  }
};

double Objective(const std::vector<double>& z, std::vector<double>& grad, void* data) {
  (void)grad;  // derivative-free
  auto* p = static_cast<Problem*>(data);
  ++p->evaluations;
  try {
    const double c = p->Chi2(p->model->Predict(p->Params(z)));
    return std::isfinite(c) ? c : 1e300;
  } catch (...) {
    p->failure = std::current_exception();
    throw nlopt::forced_stop();
  }
}

std::string StopReason(nlopt::result r) {
  switch (r) {
    case nlopt::STOPVAL_REACHED:
      return "chi^2 below 1e-20";
    case nlopt::FTOL_REACHED:
      return "chi^2 change below tolerance";
    case nlopt::XTOL_REACHED:
      return "parameter change below xtol_rel 1e-8";
    case nlopt::MAXEVAL_REACHED:
      return "400 evaluations reached";
    case nlopt::ROUNDOFF_LIMITED:
      return "round-off limited";
    default:
      return "converged";
  }
}

}  // namespace

MultiCalibrationResult CalibrateMeasurements(const std::string& scenario_path,
                                             const MeasurementFile& m) {
  Model model(scenario_path, m);
  Problem problem;
  problem.model = &model;
  problem.m = &m;
  const std::size_t n = m.parameters.size();
  std::vector<double> p0;
  for (const FitParameter& f : m.parameters) p0.push_back(f.initial);
  // The first evaluation checks the keys and figures, outside NLopt (its errors as they are).
  model.Predict(p0);
  std::vector<double> z = problem.Scaled(p0);
  MultiCalibrationResult out;
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(Objective, &problem);
  opt.set_xtol_rel(1e-8);
  opt.set_stopval(1e-20);
  opt.set_maxeval(400);
  opt.set_initial_step(std::vector<double>(n, 0.05));
  double chi2 = 0.0;
  nlopt::result res = nlopt::FAILURE;
  try {
    res = opt.optimize(z, chi2);
  } catch (const nlopt::roundoff_limited&) {
    res = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    if (problem.failure) std::rethrow_exception(problem.failure);
    throw;
  } catch (const std::exception&) {
    if (problem.failure) std::rethrow_exception(problem.failure);
    throw;
  }
  if (problem.failure) std::rethrow_exception(problem.failure);
  out.values = problem.Params(z);
  out.evaluations = problem.evaluations;
  out.stop = StopReason(res);
  const std::vector<double> predicted = model.Predict(out.values);
  out.chi2 = problem.Chi2(predicted);
  out.measurements = m.measurements;
  for (std::size_t i = 0; i < predicted.size(); ++i) out.measurements[i].predicted = predicted[i];
  // Sensitivity: central differences in the fitted variable (one-sided at a bound).
  const std::size_t nm = m.measurements.size();
  out.jacobian.assign(nm, std::vector<double>(n, 0.0));
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-4;
    std::vector<double> za = z, zb = z;
    za[j] = std::min(1.0, z[j] + h);
    zb[j] = std::max(0.0, z[j] - h);
    const std::vector<double> pa = problem.Params(za), pb = problem.Params(zb);
    const std::vector<double> fa = model.Predict(pa), fb = model.Predict(pb);
    for (std::size_t i = 0; i < nm; ++i) {
      out.jacobian[i][j] = (fa[i] - fb[i]) / (pa[j] - pb[j]);
    }
  }
  Eigen::MatrixXd J(nm, n);
  Eigen::VectorXd w(nm);
  for (std::size_t i = 0; i < nm; ++i) {
    w(i) = 1.0 / (m.measurements[i].uncertainty * m.measurements[i].uncertainty);
    for (std::size_t j = 0; j < n; ++j) J(i, j) = out.jacobian[i][j];
  }
  const Eigen::MatrixXd F = J.transpose() * w.asDiagonal() * J;
  // (J^T W J)^-1 through the unit-diagonal form D F D, D = diag(F_jj^-1/2): the parameters'
  // scales differ by many orders (k1 ~ 1e-10, k2 ~ 1), which would make F look singular.
  out.standard_error.assign(n, std::numeric_limits<double>::quiet_NaN());
  Eigen::VectorXd d(n);
  bool positive = true;
  for (std::size_t j = 0; j < n; ++j) {
    positive = positive && F(j, j) > 0;
    d(j) = F(j, j) > 0 ? 1.0 / std::sqrt(F(j, j)) : 0.0;
  }
  if (positive) {
    const Eigen::MatrixXd G = d.asDiagonal() * F * d.asDiagonal();
    Eigen::FullPivLU<Eigen::MatrixXd> lu(G);
    lu.setThreshold(1e-12);
    if (lu.isInvertible()) {
      const Eigen::MatrixXd cov = d.asDiagonal() * lu.inverse() * d.asDiagonal();
      for (std::size_t j = 0; j < n; ++j) {
        if (cov(j, j) >= 0) out.standard_error[j] = std::sqrt(cov(j, j));
      }
    }
  }
  out.runs = model.runs;
  out.scenario_text = model.TextWith(0, out.values);
  return out;
}

std::string CalibrationReport(const MeasurementFile& m, const MultiCalibrationResult& r) {
  std::string out = fmt::format(
      "weighted least squares (NLopt BOBYQA): chi^2 = {:.6g} over {} measurement{}, {} "
      "evaluations, {} runs ({})\n",
      r.chi2, m.measurements.size(), m.measurements.size() == 1 ? "" : "s", r.evaluations, r.runs,
      r.stop);
  out += "parameter                                  fitted  standard error\n";
  for (std::size_t j = 0; j < m.parameters.size(); ++j) {
    out += fmt::format("  {:<38} {:>12.6g} {:>12.4g}\n", m.parameters[j].key, r.values[j],
                       r.standard_error[j]);
  }
  out += "measurement                        measured    predicted   residual/sigma\n";
  for (const Measurement& x : r.measurements) {
    out += fmt::format("  {:<30} {:>12.6g} {:>12.6g} {:>+12.4f}\n", x.figure, x.value, x.predicted,
                       x.normalised());
  }
  out += "sensitivity d figure / d parameter:\n";
  for (std::size_t i = 0; i < r.measurements.size(); ++i) {
    out += fmt::format("  {:<30}", r.measurements[i].figure);
    for (std::size_t j = 0; j < m.parameters.size(); ++j) {
      out += fmt::format(" {}: {:.6g}", m.parameters[j].key, r.jacobian[i][j]);
    }
    out += "\n";
  }
  return out;
}

std::string CalibrationJson(const MeasurementFile& m, const MultiCalibrationResult& r) {
  nlohmann::ordered_json j;
  j["method"] =
      "weighted least squares, chi^2 = sum ((predicted - value) / uncertainty)^2, NLopt "
      "BOBYQA in the scaled box (log space for log parameters); stop: xtol_rel 1e-8, chi^2 < "
      "1e-20 or 400 evaluations";
  j["measurement_file"] = m.path;
  j["chi2"] = r.chi2;
  j["evaluations"] = r.evaluations;
  j["runs"] = r.runs;
  j["stop"] = r.stop;
  const auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  };
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < m.parameters.size(); ++k) {
    nlohmann::ordered_json p;
    p["key"] = m.parameters[k].key;
    p["initial"] = m.parameters[k].initial;
    p["min"] = m.parameters[k].min;
    p["max"] = m.parameters[k].max;
    p["log"] = m.parameters[k].log;
    p["value"] = r.values[k];
    p["standard_error"] = num(r.standard_error[k]);
    params.push_back(p);
  }
  j["parameters"] = params;
  nlohmann::ordered_json meas = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.measurements.size(); ++i) {
    const Measurement& x = r.measurements[i];
    nlohmann::ordered_json e;
    e["scenario"] = x.scenario;
    e["figure"] = x.figure;
    e["value"] = x.value;
    e["uncertainty"] = x.uncertainty;
    e["predicted"] = x.predicted;
    e["residual"] = x.residual();
    e["normalised_residual"] = x.normalised();
    nlohmann::ordered_json s;
    for (std::size_t k = 0; k < m.parameters.size(); ++k) {
      s[m.parameters[k].key] = num(r.jacobian[i][k]);
    }
    e["sensitivity"] = s;
    meas.push_back(e);
  }
  j["measurements"] = meas;
  return j.dump(2) + "\n";
}

}  // namespace tirewear::jobs
