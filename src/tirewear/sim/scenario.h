#pragma once
// Scenario: the whole configuration of one run, as plain structs in SI units with in-class
// defaults (Drake's habit: one struct, one serialize function in io/scenario_file.cc). The
// TOML file uses the same sections with the unit in every key name; io/scenario_file.h reads
// and writes it. A scenario is data, not paths: every file it names (traces, road profiles,
// vehicle files) is read once by io/ when the scenario is loaded, into the fields below; the
// simulation never opens a file. The path strings are kept only to name the source in
// messages and to write the scenario back (--dump-scenario). A scenario can as well be built
// in code (tests, the Python module). Package order (docs/architecture.md): common < road,
// tire, thermal, wear < vehicle < sim < io < jobs < apps.

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tirewear/common/trace.h"
#include "tirewear/road/road_profile.h"
#include "tirewear/road/route.h"
#include "tirewear/thermal/thermal_model.h"
#include "tirewear/tire/contact_patch.h"
#include "tirewear/tire/friction.h"
#include "tirewear/tire/rolling_resistance.h"
#include "tirewear/tire/rubber.h"
#include "tirewear/tire/structure.h"
#include "tirewear/tire/tir_parameters.h"
#include "tirewear/tire/unitire.h"
#include "tirewear/vehicle/driver.h"
#include "tirewear/vehicle/drum_rig.h"
#include "tirewear/vehicle/multi_axle.h"
#include "tirewear/vehicle/passenger_car.h"
#include "tirewear/vehicle/rear_axle.h"
#include "tirewear/vehicle/vehicle_spec.h"
#include "tirewear/wear/emissions.h"
#include "tirewear/wear/wear_law.h"

namespace tirewear::sim {

inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

/// Which model gives the tire forces (tire/tire_force_model.h).
enum class TireModelKind {
  kBrush,         ///< brush contact patch (tire/brush_tire.h): F_x, F_y, M_z, element outputs
  kUniTire,       ///< UniTire lateral force (tire/unitire.h): F_y only
  kMagicFormula,  ///< Magic Formula from a .tir file (tire/magic_formula_tire.h): F_x, F_y, M_z
};

/// How the wear law meets the patch (wear/wear_law.h).
enum class PatchWearModel {
  kAuto,        ///< element-wise where the tire model has element outputs, else whole patch
  kElements,    ///< the law applied to every contact element (needs element outputs)
  kWholePatch,  ///< the power law applied to the patch as a whole (WholePatchWear)
};

/// Everything one wheel corner needs: tire, patch, friction, rubber, thermal, wear.
struct CornerConfig {
  TireModelKind tire_model = TireModelKind::kBrush;
  /// UniTire parameters (tire_model = kUniTire; [unitire] in the file). Defaults: the crane
  /// ESTIMATE of tire/unitire.h.
  tire::UniTireParams unitire = tire::CraneUniTireEstimate();
  /// The .tir file (tire_model = kMagicFormula; resolved path, for provenance) and its
  /// parameters, read when the scenario is loaded.
  std::string tir_file;
  tire::TirParameters tir;
  PatchWearModel patch_wear = PatchWearModel::kAuto;
  std::string tire_name = "tire";
  tire::TireStructureParams structure;
  double inflation_pressure = 200e3;  ///< cold inflation pressure p_cold [Pa], > 0
  bool gas_law = true;                ///< p = p_cold T_g / T_cold
  double rrc_0 = 0.01;                ///< rolling-resistance coefficient, constant term [-]
  double rrc_1 = 0.0;                 ///< RRC speed term [s/m]
  double rrc_2 = 0.0;                 ///< RRC speed^2 term [s^2/m^2]
  /// How F_rr follows load, pressure and road curvature (tire/rolling_resistance.h): the
  /// polynomial RRC(V) F_z alone, or the SAE J2452 load-pressure form with the drum factor.
  tire::RollingResistanceModel rolling_resistance = tire::RollingResistanceModel::kPolynomial;
  double rr_reference_load = kUnset;      ///< F_z,ref [N] (load_pressure)
  double rr_reference_pressure = kUnset;  ///< p_ref [Pa] (load_pressure)
  double rr_load_exponent = kUnset;       ///< beta [-] (load_pressure)
  double rr_pressure_exponent = kUnset;   ///< alpha [-] (load_pressure)
  double relaxation_length_x = 0.0;       ///< sigma_kappa [m], >= 0 (0 = no lag)
  double relaxation_length_y = 0.0;       ///< sigma_alpha [m], >= 0 (0 = no lag)
  /// epsilon_gamma, camber reduction factor [-] in [0, 1]: the spin from camber is
  /// (1 - epsilon_gamma) Omega sin(gamma), as the carcass's lateral deflection takes up part of
  /// it (Pacejka, "Tire and Vehicle Dynamics", 3rd ed., sections 3.4 and 4.3.3). 0 = full spin.
  double camber_reduction = 0.0;
  /// I, polar moment of inertia of the wheel (tire, rim, hub) about its axle [kg m^2], > 0
  /// (sim/wheel_spin.h). Default: about a passenger-car wheel's, an ESTIMATE (a 9 kg tire as
  /// a ring of radius 0.28 m, 0.7 kg m^2, plus rim and hub, docs/wheel_dynamics.md).
  double wheel_inertia = 1.0;
  tire::ContactPatchParams patch;
  double carcass_stiffness = 0.0;         ///< c_carcass [N/m^3]; 0 = rigid carcass
  double carcass_stiffness_y = 0.0;       ///< c_carcass,y [N/m^3]; 0 = carcass_stiffness
  double carcass_slip_stiffness_x = 0.0;  ///< K_cx [N per unit slip]; 0 = none (brush_tire.h)
  double carcass_slip_stiffness_y = 0.0;  ///< K_cy [N/rad]; 0 = none
  tire::FrictionParams friction;
  tire::RubberParams rubber;
  bool temperature_from_trace = false;  ///< drive hardness/friction by a measured temperature
  std::string temperature_trace_file;   ///< CSV time_s,temperature_c (resolved path; provenance)
  common::Trace temperature_trace;      ///< its content (channel "temperature" [K]), read at load
  thermal::ThermalParams thermal;
  double initial_temperature = 293.15;  ///< all nodes at start [K]
  double ambient_temperature = 293.15;  ///< T_amb [K]
  double road_temperature = 293.15;     ///< T_road [K]
  wear::WearLawParams wear_law;
  int num_sectors = 88;             ///< N_s circumferential sectors
  double step_depth = 1.0e-6;       ///< wear-step depth trigger [m]
  double step_distance = 0.0;       ///< wear-step distance trigger [m] (0 = off)
  double min_tread_depth = 1.6e-3;  ///< stop when the remaining depth falls below [m]
};

enum class RigType { kDrum, kFlatTrack, kRearAxle, kMultiAxle, kCar };

/// An n-axle steered vehicle with lateral, yaw and roll dynamics (docs/multi_axle.md): the
/// vehicle from its file ([vehicle] file, io/vehicle_file.h), the model variant, per-axle toe
/// override and the distance the sample traces are scaled to. The tires are [tire]'s.
struct MultiAxleConfig {
  std::string file;                  ///< vehicle file (resolved path; provenance)
  vehicle::MultiAxleParams vehicle;  ///< read from the file at load time
  double steering_ratio = 1.0;       ///< steer channel / axle-1 road-wheel angle [-] (file)
  vehicle::MultiAxleModel model = vehicle::MultiAxleModel::kNonlinear;
  /// Also run the linear comparison of the multi-axle study on the same inputs: linearised
  /// vehicle (small angles, no nonlinear terms) on linear tires F_y = -C alpha,
  /// C the [unitire] cornering stiffness at each wheel's static load (sim/rigs/vehicle_rig.h).
  bool compare_linear = true;
  double initial_toe = kUnset;      ///< replaces every wheel's toe offset [rad] when set
  double target_distance = 5000e3;  ///< the sample traces' wear scaled to this [m]
};

/// A two-axle passenger car with its driver on the phases' routes (rig.type = "car",
/// sim/rigs/car_rig.h; docs/passenger_car.md): the car (vehicle/passenger_car.h) and the driver
/// (vehicle/driver.h). The four tires are [tire]'s.
struct CarConfig {
  std::string file;              ///< vehicle file (resolved path; provenance), "" = in code
  vehicle::CarParams vehicle;    ///< the car, SI
  vehicle::DriverParams driver;  ///< the driver, SI
};

enum class RoadType { kFlat, kIso8608, kCsv };

/// The road under a vehicle (docs/model_reference.md, rigs and roads): flat, ISO 8608 random, or a
/// CSV profile.
struct RoadConfig {
  RoadType type = RoadType::kFlat;
  int road_class = 2;      ///< ISO 8608 class index, 0 = A ... 7 = H
  int seed = 1;            ///< random phases (explicit: same seed, same road)
  double length = 2000.0;  ///< generated length [m]; the profile repeats beyond it
  double step = 0.05;      ///< sample spacing [m]
  double coherence = 0.0;  ///< left/right coherence in [0, 1]
  int num_waves = 0;       ///< cap on the number of cosines (0 = every harmonic in the band)
  std::string file;        ///< CSV distance_m,left_mm,right_mm (resolved path; provenance)
  /// type = kCsv: the measured profile, read at load time (shared: sweeps copy scenarios).
  std::shared_ptr<const road::RoadProfile> measured;
};

/// A two-wheel rear axle on a road (docs/model_reference.md, rear-axle wear study).
/// How the rear axle is driven (docs/rear_axle.md, longitudinal load).
enum class AxleDrive {
  /// The axle's speed follows the profile; each tire's slip is solved for half of
  /// F_d = m a + drag + resistance (the demand model before issue 11).
  kForceDemand,
  /// As Schuette and Sextro (section 5, figure 14): a rotational motion Omega_d = V_profile /
  /// R_e,0 imposed on the differential side of both half shafts; each half shaft a torsional
  /// spring-damper to its wheel, the wheel's rotation dynamic, and the axle's forward speed
  /// from m dV/dt = F_x,L + F_x,R - drag - resistance.
  kHalfShaft,
};

struct AxleConfig {
  vehicle::RearAxleParams params;  ///< tire_stiffness is taken from [tire] at load time
  double inertia_mass = 800.0;     ///< the axle's share of vehicle mass for F_x = m a [kg]
  double drag_area = 0.3;          ///< the axle's share of C_d A [m^2]
  double air_density = 1.2;        ///< rho_air [kg/m^3]
  double resistance = 0.0;         ///< other constant resistance of the axle's share [N]
  AxleDrive drive = AxleDrive::kForceDemand;
  double half_shaft_stiffness = 6000.0;  ///< k_hs, torsional [N m/rad], > 0 (half-shaft drive)
  double half_shaft_damping = 10.0;      ///< c_hs, torsional [N m s/rad], >= 0
};

struct RigConfig {
  RigType type = RigType::kDrum;
  vehicle::DrumRigParams drum;
  AxleConfig axle;
  RoadConfig road;
  MultiAxleConfig multi_axle;
  CarConfig car;
  double load = 0.0;        ///< F_z [N], > 0
  double camber = 0.0;      ///< gamma [rad]
  double slip_angle = 0.0;  ///< alpha [rad] (flat track; drum: toe)
  double slip_ratio = 0.0;  ///< kappa [-] (flat track)
  double speed = 0.0;       ///< V [m/s] (flat track default)
  /// Flat track: torque on the wheel [N m] (> 0 drive, < 0 brake) instead of the slip ratio;
  /// NaN = slip ratio imposed (sim/rigs/flat_track_rig.h).
  double drive_torque = kUnset;
};

struct ProfileConfig {
  std::string name;
  std::string channel = "speed_kmh";             ///< channel name with its unit, as in a CSV header
  double initial = 0.0;                          ///< value at t = 0 (SI)
  std::vector<common::ProfileSegment> segments;  ///< targets in SI
  int repeat = 1;
  std::string note;  ///< provenance, e.g. "reconstructed from figure 6"
};

struct PhaseConfig {
  std::string name;
  bool rest = false;       ///< stationary (cooling): no contact evaluation, thermal only
  bool report = true;      ///< appear in the summary and in the total
  double duration = 0.0;   ///< [s]; 0 = the duration of the phase's inputs
  std::string profile;     ///< name of a [profile.NAME] (speed channel)
  std::string trace_file;  ///< CSV with any of speed, load, slip_angle, slip_ratio, camber, steer
                           ///< (resolved path; provenance)
  common::Trace trace;     ///< the trace's content, read at load time (empty without one)
  double distance = 0.0;   ///< flat track: run this distance at constant speed [m]
  double load = kUnset;    ///< per-phase constants (SI); NaN = from [rig]
  double speed = kUnset;
  double slip_angle = kUnset;
  double slip_ratio = kUnset;
  double camber = kUnset;
  double drive_torque = kUnset;  ///< flat track: torque on the wheel [N m] (NaN = from [rig])
  /// Road vehicle (rig.type = "car"): where the phase's route comes from (the [[phase]] route
  /// keys, docs/routes.md), kept to write the scenario back.
  struct RouteSpec {
    std::string kind;                  ///< "" (none), "cycle", "nedc", "route_csv", "gps", "r117"
    std::string file;                  ///< cycle / route CSV / GPS CSV or GPX (resolved path)
    std::string speed_mode = "limit";  ///< route CSV speed column: "limit" or "profile"
    double speed_limit = kUnset;       ///< GPS without times: constant speed limit [m/s]
    double max_acceleration = 1.5;     ///< planned speed (limit mode) [m/s^2]
    double max_deceleration = 2.0;     ///< [m/s^2]
    double max_lateral = 2.5;          ///< [m/s^2]
    std::string r117_section = "all";  ///< "all", "urban", "rural", "motorway"
    int seed = 1;                      ///< R117 generator seed
    double length = 60e3;              ///< R117 route length [m]
  } route_spec;
  /// Road vehicle (rig.type = "car"): the phase's route (speed target and path, road/route.h),
  /// built at load time from a drive cycle, route CSV, GPS track or generator; shared because
  /// sweeps copy scenarios. nullptr for the other rigs.
  std::shared_ptr<const road::Route> route;
};

struct SimulationConfig {
  double time_step = 0.1;              ///< dt while rolling [s], > 0
  double rest_time_step = 10.0;        ///< dt while resting [s], > 0
  double slip_force_tolerance = 1e-3;  ///< |F_x - F_x,demand| tolerance [N]
  /// Axle: the contact patch (slip solve) is evaluated every patch_time_step [s] and held in
  /// between, while the suspension runs at time_step; 0 = every step.
  double patch_time_step = 0.0;
  /// Bound on the memory a run may allocate for its state and records [MiB]; the estimate is
  /// made before allocating and a scenario beyond it is refused naming this key
  /// ([simulation] max_memory_mb).
  double max_memory_mb = 4096.0;
  /// Bound on the integration steps of a run (rolling and rest, sim/run_budget.h), checked
  /// before it starts ([simulation] max_steps). 1e10 admits a 40,000 km projection and a 20 km
  /// road at the default time steps, and refuses time_step_s = 1e-12 (6e13 steps a minute).
  double max_steps = 1e10;
};

struct OutputConfig {
  std::string directory;         ///< "" = results/<scenario name>
  double timeseries_rate = 1.0;  ///< rows per simulated second [Hz]; 0 = no timeseries.csv
  bool progress = true;          ///< progress line on a terminal
};

/// Fast-forward: repeat the reported phases as a representative cycle until a target
/// distance or the tread-depth limit (docs/model_reference.md, wear laws and tread state). Off when
/// target_distance = 0. With `phase` set, the projection is linear instead: that phase's wear
/// scaled to target_distance, as Schuette and Sextro project the constant-speed phase to 40,000 km.
///
/// Converged linear projection (docs/projection.md): with num_seeds > 0 or phase_length > 0 the
/// projected figure no longer comes from the scenario's own (short) phase. For each road seed
/// road.seed, road.seed + 1, ..., road.seed + num_seeds - 1 (one seed, road.seed, when
/// num_seeds = 0), a projection run repeats the phases up to the projected one, the projected
/// phase's profile repeated until it rolls at least phase_length (0 = once), on a road of
/// road.length + that distance (so that the long phase never rolls the same road twice), and
/// drops the later phases; each run's linear projection is taken, and the projection reported
/// is their mean, with the spread over the seeds. The scenario's own phases and figures are
/// unchanged (the 10 s phases of the friction-work figures stay as they are).
struct ProjectionConfig {
  double target_distance = 0.0;      ///< [m]
  double max_update_depth = 0.1e-3;  ///< largest depth added by one scaled update [m]
  std::string phase;                 ///< "" = fast-forward the reported phases; else linear
  int num_seeds = 0;                 ///< road seeds of the projection runs (0 = off)
  double phase_length = 0.0;         ///< least length of the projected phase [m] (0 = off)
  /// True when the projection comes from dedicated projection runs (above).
  bool Dedicated() const { return !phase.empty() && (num_seeds > 0 || phase_length > 0); }
};

struct Scenario {
  std::string name;  ///< from [scenario] name
  std::string description;
  std::string source;    ///< file the scenario came from (for messages)
  std::string base_dir;  ///< relative paths resolve against this
  CornerConfig corner;
  RigConfig rig;
  std::vector<ProfileConfig> profiles;
  std::vector<PhaseConfig> phases;
  SimulationConfig simulation;
  OutputConfig output;
  ProjectionConfig projection;
  /// [emissions]: the airborne share, PM fractions and EMEP Tier 2 category (wear/emissions.h).
  wear::EmissionParams emissions;
  /// The comment at the end of each key's line in the scenario file ("tire.tread_width_mm" ->
  /// "ESTIMATE: 6.0 in nominal tread width"), kept so that --dump-scenario writes the source
  /// notes and ESTIMATE labels back beside their keys.
  std::map<std::string, std::string> notes;
};

}  // namespace tirewear::sim
