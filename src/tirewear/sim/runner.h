#pragma once
// The simulation loop: drives the wheel corners of any Rig (sim/rig.h) through the
// scenario's phases, collects per-phase figures for every wheel and their sum, a time series
// (time_s and the rig's channels), the wear profile, and optionally a projection to a target
// distance (docs/model_reference.md, wear progression). It contains no rig type: the drum,
// flat track, rear axle and n-axle vehicle are rigs in sim/rigs/, MakeRig picks one.
//
// Per rolling phase: n = ceil(duration / time_step) steps of dt = duration / n (64-bit count);
// each step runs the rig's three stages (Kinematics, TireForces, Integrate), then samples every
// corner for the phase figures, and records a row every 1/timeseries_rate s. A rest phase
// cools every corner with the rest time step (no thermal model under a temperature trace).
// A temperature trace, where given, is imposed on every corner at the step's midpoint.
// Fast-forward: the whole phase list forms a representative cycle (its distance counts every
// rolling phase, reported or not); its depth-map increment is scaled by a factor that keeps
// each update below projection.max_update_depth, committed, and the cycle re-simulated on the
// worn tread, until the target distance or the tread-depth limit is reached. Linear
// projection (projection.phase): that phase's wear scaled to the target distance.
// Before the first step the loop checks that every corner's tire model gives the outputs the
// rig needs, and refuses the scenario with a message naming tire.model otherwise.
// Step counts are computed in double and checked against kMaxStepsPerPhase before the cast to
// std::int64_t. End of tread life: the run stops at the step where a tire's deepest point reaches
// the tread depth less min_tread_depth (EndOfLife below). Warnings (docs/warnings.md) are counted
// per corner in the step loop and added to RunResult::warnings once per phase. A model's
// std::invalid_argument during the run becomes a common::InputError naming the scenario source
// and the phase.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "tirewear/common/warnings.h"
#include "tirewear/sim/rig.h"
#include "tirewear/sim/scenario.h"
#include "tirewear/wear/emissions.h"

namespace tirewear::sim {

struct PhaseSummary {
  std::string name;
  bool report = true;
  double duration = 0.0;                ///< [s]
  double distance = 0.0;                ///< [m]
  double mass_loss = 0.0;               ///< [kg]
  double volume_loss = 0.0;             ///< [m^3]
  double friction_energy = 0.0;         ///< [J]
  double mean_tread_temperature = 0.0;  ///< time mean of T_s [K]
  double max_tread_temperature = 0.0;   ///< [K]
  double min_hardness = 0.0;            ///< [Shore A]
  std::int64_t wear_steps = 0;          ///< wear steps committed during the phase
  std::int64_t saturated_steps = 0;     ///< steps whose force demand exceeded the grip
};

struct ProjectionResult {
  bool enabled = false;
  bool linear = false;             ///< one phase scaled linearly (projection.phase)
  double target_distance = 0.0;    ///< [m]
  double distance = 0.0;           ///< distance reached [m]
  double mass_loss = 0.0;          ///< total tread mass lost at that distance [kg]
  double max_depth = 0.0;          ///< deepest worn point [m]
  int updates = 0;                 ///< scaled updates applied
  bool limited_by_tread = false;   ///< stopped at the minimum tread depth
  std::vector<double> strip_mass;  ///< linear projection: mass lost per strip (N_y) [kg]
  /// Dedicated projection runs (ProjectionConfig::Dedicated): the figures above are the means
  /// over the runs, one per road seed; empty otherwise.
  std::vector<int> seeds;         ///< the road seed of each run
  std::vector<double> seed_mass;  ///< mass_loss of each run [kg]
  double mass_sd = 0.0;           ///< sample standard deviation of seed_mass (n - 1) [kg]
  double phase_distance = 0.0;    ///< distance the projected phase rolled in each run [m]
  /// mass_sd / mass_loss, the coefficient of variation over the seeds (0 with one seed).
  double MassCv() const { return mass_loss > 0 ? mass_sd / mass_loss : 0.0; }
};

/// The end of tread life: the first tire whose deepest worn point reached the tread depth less
/// wear.min_tread_depth (issue 8 item 3). The run stops there: the phase ends at that step, no
/// later phase rolls (those are kept in the results with zero duration and distance, so that
/// every phase name still has its figures), and no projection goes beyond it.
struct EndOfLife {
  bool reached = false;
  std::string tire;       ///< the wheel's name
  std::string phase;      ///< the phase it happened in, or "projection"
  double distance = 0.0;  ///< distance rolled until then, the projection's included [m]
  /// Simulated time until then [s] (rests included); NaN when reached in a projection, whose
  /// scaled cycles have no time of their own.
  double time = std::numeric_limits<double>::quiet_NaN();
  double worn_depth = 0.0;  ///< the deepest worn point [m]
};

/// A phase needing more steps than this is refused (std::int64_t arithmetic is exact far
/// beyond it, and a run of 1e10 steps would take days): the step count is computed in double,
/// checked finite and within this bound, then cast. The scenario reader refuses such inputs
/// first; this guards a scenario built in code.
inline constexpr double kMaxStepsPerPhase = 1e10;

/// Everything about one tire of the rig or vehicle.
struct TireResult {
  std::string name;                  ///< the rig's wheel name: "tire", "left", "axle1_left", ...
  std::vector<PhaseSummary> phases;  ///< in scenario order (rest phases included)
  PhaseSummary total;                ///< sum over the reported phases
  int num_strips = 0;
  int num_sectors = 0;
  std::vector<double> strip_y;    ///< strip centres in the wheel frame (N_y) [m]
  std::vector<double> depth_map;  ///< worn depth (N_y x N_s) [m] after the run
  double strip_width = 0.0;       ///< [m]
  double density = 0.0;           ///< [kg/m^3]
  ProjectionResult projection;
};

/// Lateral wear of one wheel by the multi-axle steering study's whole-patch formula (eqs. 37-43):
///   P_f = F_y |V_s| / A_patch, V_s = u tan(alpha), A_patch = 2 eta D sqrt(R0^2 - R_l^2),
///   dm/dt = a P_f^b A_patch, dh/dt = (dm/dt) / (2 pi R_l rho D), R_l = R0 - F_z/k_z,
/// with a, b the [wear] power law's k1, k2 and D the tread width.
struct LateralWear {
  std::string name;  ///< "axle1_left", ...
  int axle = 0;      ///< 1 = front
  bool left = true;
  double mass = 0.0;             ///< over the simulated traces [kg]
  double height = 0.0;           ///< wear height over the traces [m]
  double friction_energy = 0.0;  ///< integral of F_y |V_s| dt [J]
  double mass_linear = 0.0;      ///< the linear model's, same inputs [kg]
  double height_linear = 0.0;    ///< [m]
  double element_mass = 0.0;     ///< brush path: element-wise wear of the patch [kg]
};

/// The multi-axle vehicle's lateral wear, and its scaling to the target distance.
struct MultiAxleResult {
  bool enabled = false;
  bool brush = false;  ///< the brush patch gave the tire forces
  bool linear_compared = false;
  double distance = 0.0;            ///< distance of the reported phases [m]
  double target_distance = 0.0;     ///< [m]
  double scale = 0.0;               ///< target / distance
  std::vector<LateralWear> wheels;  ///< axle by axle, left then right
};

/// A road vehicle's own results (rig.type = "car"), filled by the rig's Finish.
struct CarResult {
  bool enabled = false;
  double mass = 0.0;                ///< vehicle test mass [kg]
  std::vector<double> static_load;  ///< static wheel load per wheel, rig order [N]
  double speed_rms_error = 0.0;     ///< driver: RMS of V - V_target over the rolling steps [m/s]
  double max_speed_error = 0.0;     ///< largest |V - V_target| [m/s]
  double lateral_rms_error = 0.0;   ///< RMS lateral offset from the path [m]
  double max_lateral_error = 0.0;   ///< largest |offset| [m]
};

/// What the abrasion figures (sim/abrasion.h) need from the scenario, copied by the runner.
struct AbrasionSetup {
  wear::EmissionParams emissions;  ///< [emissions]
  double new_tread_depth = 0.0;    ///< h0 [m]
  double min_tread_depth = 0.0;    ///< wear.min_tread_depth [m]
  /// The wheel load of a single-wheel rig (drum, flat track: rig.load_n) [N]; 0 where the rig
  /// has no single imposed load (the car's static loads are in CarResult).
  double rig_load = 0.0;
};

struct RunResult {
  std::string scenario_name;
  std::string rig_type;  ///< the rig's type() ("drum", "rear_axle", ...)
  std::string tire_name;
  std::string tire_model;         ///< the tire force model's name() ("brush", "unitire")
  std::vector<TireResult> tires;  ///< one per rig wheel, in the rig's order
  /// Per phase, summed over the tires (masses, energies, steps; distance and duration are the
  /// vehicle's; temperatures: mean of the tires' means, extremes over all tires). With one
  /// tire these equal tires[0].
  std::vector<PhaseSummary> phases;
  PhaseSummary total;
  std::vector<std::string> timeseries_columns;
  std::vector<std::string> timeseries_phase;  ///< phase name of each row
  std::vector<double> timeseries;             ///< rows x columns, row-major
  ProjectionResult projection;                ///< summed over the tires
  MultiAxleResult multi_axle;                 ///< rig.type = "multi_axle" only
  CarResult car;                              ///< rig.type = "car" only
  EndOfLife end_of_life;                      ///< where the tread reached its minimum depth
  AbrasionSetup abrasion_setup;               ///< for sim/abrasion.h
  /// What the run noticed (common/warnings.h; the codes are documented in docs/warnings.md),
  /// per (code, where), in order of first occurrence.
  common::WarningList warnings;
};

struct RunOptions {
  bool record_timeseries = true;
  /// Stop after this phase (inclusive); empty = all phases. Used by calibration.
  std::string stop_after_phase;
  /// Called now and then with the fraction of simulated time done.
  std::function<void(double fraction, const std::string& where)> progress;
};

/// Runs the scenario on the rig it names (MakeRig, sim/rigs/make_rig.h). Throws
/// common::InputError for bad input, std::runtime_error otherwise.
RunResult RunScenario(const Scenario& scenario, const RunOptions& options = {});

/// Runs the scenario on the given rig (the scenario's [rig] section is not consulted): one
/// wheel corner per rig wheel, all configured by scenario.corner.
RunResult Simulate(const Scenario& scenario, Rig& rig, const RunOptions& options = {});

}  // namespace tirewear::sim
