#pragma once
// Wear-coefficient calibration: fits the multiplicative coefficient of the scenario's wear law
// (k, K, e_f or k1; wear/wear_law.h) so that one phase's predicted mass loss equals a
// measured one. For the linear laws the mass is proportional to the coefficient except for
// the small feedback of wear on the footprint, so a secant iteration on log(coefficient)
// converges in two or three runs; the power law's k1 is also a plain factor. The run goes up
// to and including the named phase (earlier phases set the thermal state).

#include <string>
#include <vector>

#include "tirewear/sim/scenario.h"

namespace tirewear::jobs {

struct CalibrationResult {
  double coefficient = 0.0;     ///< fitted coefficient (SI, as in WearLawParams)
  double predicted_mass = 0.0;  ///< the phase's mass loss with it [kg]
  int runs = 0;                 ///< simulations used
};

/// What the measured mass refers to.
enum class CalibrationTarget {
  kPhase,       ///< the named phase's mass loss per tire
  kProjection,  ///< the scenario's [projection] mass loss per tire (e.g. over 40,000 km)
};

/// Fits the coefficient; the scenario's wear law is updated in place. target_mass [kg] > 0 is
/// per tire (on an axle: the mean of its tires). Throws io::InputError if the phase is
/// unknown, the projection is not set, or no wear results at all.
CalibrationResult CalibrateWearCoefficient(sim::Scenario* scenario, const std::string& phase,
                                           double target_mass, double relative_tolerance = 1e-6,
                                           CalibrationTarget target = CalibrationTarget::kPhase);

// ---- Calibration against several measurements (docs/calibration.md) ----------------------
//
// A measurement file (TOML) names the parameters to fit and the measured figures:
//   [[parameter]]
//   key = "wear.power_law_k1_kg_per_m2_s"  # a scenario key as sweeps name them
//   initial = 1e-10                         # start value, in the key's file unit
//   min = 1e-12
//   max = 1e-8
//   log = true                              # fit log(value) (optional, default false; min > 0)
//   [[measurement]]
//   scenario = "other.toml"   # optional: relative to the measurement file; default the one given
//   figure = "a.mass_loss_g"  # a figure name (sim/figures.h, as sweeps and summary.json name them)
//   value = 1.23
//   uncertainty = 0.05        # one standard deviation, > 0, in the figure's unit
// Every scenario (the given one and those the measurements name) gets the same parameter values;
// chi^2 = sum ((predicted - value) / uncertainty)^2 is minimised over the box [min, max] (in
// log space for log parameters) by NLopt's BOBYQA (derivative-free, bound-constrained, builds a
// quadratic model: suited to a smooth least-squares objective whose gradient would cost n runs).
// Stopping rule: relative change of the scaled parameters below 1e-8 (xtol_rel), or chi^2 below
// 1e-20 (a perfect fit of exact data), or 400 evaluations.
// At the fit, the Jacobian J_ij = d figure_i / d parameter_j (central differences, step 1e-4 of
// the box in the fitted variable) gives the covariance (J^T W J)^-1, W = diag(1/uncertainty^2),
// and each parameter's standard error.

struct FitParameter {
  std::string key;
  double initial = 0.0, min = 0.0, max = 0.0;
  bool log = false;
  int line = 0;  ///< in the measurement file
};

struct Measurement {
  std::string scenario;  ///< resolved path ("" = the calibrated scenario)
  std::string figure;
  double value = 0.0, uncertainty = 0.0;
  int line = 0;
  // Filled by the fit:
  double predicted = 0.0;
  double residual() const { return predicted - value; }
  double normalised() const { return residual() / uncertainty; }
};

struct MeasurementFile {
  std::string path;
  std::vector<FitParameter> parameters;
  std::vector<Measurement> measurements;
};

/// Reads and checks a measurement file. Throws io::InputError naming the file, the line and
/// the key ("parameter[0].min", "measurement[2].uncertainty").
MeasurementFile ReadMeasurementFile(const std::string& path);

struct MultiCalibrationResult {
  std::vector<double> values;                 ///< fitted parameters, file units
  std::vector<double> standard_error;         ///< from (J^T W J)^-1; NaN where singular
  std::vector<std::vector<double>> jacobian;  ///< [measurement][parameter]: d figure / d param
  std::vector<Measurement> measurements;      ///< with their predictions at the fit
  double chi2 = 0.0;
  int evaluations = 0;        ///< objective evaluations (each runs every scenario once)
  int runs = 0;               ///< simulations in all, the sensitivity's included
  std::string stop;           ///< why NLopt stopped
  std::string scenario_text;  ///< the calibrated scenario, parameters set (TOML)
};

/// Fits the file's parameters. `scenario_path` is the calibrated scenario. Throws io::InputError
/// for a bad key or figure (naming the measurement file's line and key).
MultiCalibrationResult CalibrateMeasurements(const std::string& scenario_path,
                                             const MeasurementFile& m);

/// The report printed on stdout and calibration.json.
std::string CalibrationReport(const MeasurementFile& m, const MultiCalibrationResult& r);
std::string CalibrationJson(const MeasurementFile& m, const MultiCalibrationResult& r);

}  // namespace tirewear::jobs
