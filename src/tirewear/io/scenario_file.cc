#include "tirewear/io/scenario_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "tirewear/common/data_dir.h"
#include "tirewear/common/units.h"
#include "tirewear/io/emissions_section.h"
#include "tirewear/io/errors.h"
#include "tirewear/io/road_file.h"
#include "tirewear/io/route_file.h"
#include "tirewear/io/tir_file.h"
#include "tirewear/io/toml_text.h"
#include "tirewear/io/trace.h"
#include "tirewear/io/value_check.h"
#include "tirewear/io/vehicle_file.h"
#include "tirewear/road/iso8608.h"
#include "tirewear/road/r117.h"
#include "tirewear/road/route_build.h"
#include "tirewear/sim/run_budget.h"

namespace tirewear::io {
namespace {

using common::kDegToRad;

/// A file unit: SI = scale * file + offset.
struct Unit {
  double scale = 1.0;
  double offset = 0.0;
};
constexpr Unit kOne{1.0, 0.0};
constexpr Unit kMm{1e-3, 0.0};
constexpr Unit kKm{1e3, 0.0};
constexpr Unit kKpa{1e3, 0.0};
constexpr Unit kKmh{1.0 / 3.6, 0.0};
constexpr Unit kDeg{kDegToRad, 0.0};
constexpr Unit kCelsius{1.0, common::kKelvinOffset};
constexpr Unit kNPerMm{1e3, 0.0};
constexpr Unit kMpaPerM{1e6, 0.0};
constexpr Unit kMm3{1e-9, 0.0};
constexpr Unit kKn{1e3, 0.0};

const char* RigName(RigType t) {
  switch (t) {
    case RigType::kDrum:
      return "drum";
    case RigType::kFlatTrack:
      return "flat_track";
    case RigType::kRearAxle:
      return "rear_axle";
    case RigType::kMultiAxle:
      return "multi_axle";
    case RigType::kCar:
      return "car";
  }
  return "?";
}

bool OneOf(std::string_view key, std::initializer_list<std::string_view> keys) {
  for (auto k : keys) {
    if (k == key) return true;
  }
  return false;
}

/// Why key `key` of section `section` ("rig", "phase", "road", ...) is not used by the rig and
/// models scenario s chose, or "" when it is used. One rule list serves the reader (such a key
/// is an error) and the writer (--dump-scenario leaves it out). What each rig reads:
/// sim/rigs/*.cc and sim/phase_inputs.cc.
std::string UnusedReason(const Scenario& s, std::string_view section, std::string_view key) {
  const RigType rig = s.rig.type;
  const std::string by_rig = fmt::format("not used by rig.type = \"{}\"", RigName(rig));
  const bool vehicle =
      rig == RigType::kRearAxle || rig == RigType::kMultiAxle || rig == RigType::kCar;
  if (section == "phase" && key.substr(0, 5) == "route" && rig != RigType::kCar) {
    return by_rig + " (only the car drives a route)";
  }
  if (section == "rig" || section == "phase") {
    if (section == "rig" &&
        OneOf(key, {"drum_diameter_mm", "equivalent_mass_kg", "driven_wheels", "road_load_n",
                    "road_load_n_per_ms", "road_load_n_per_ms2", "imposed_speed"}) &&
        rig != RigType::kDrum) {
      return by_rig + " (only the drum rig has a drum and its road-load demand)";
    }
    if (key == "drive_torque_nm" && rig != RigType::kFlatTrack) {
      return by_rig +
             " (only the flat track takes a torque on the wheel; the drum and the vehicles "
             "apply the torque their force demand needs, docs/wheel_dynamics.md)";
    }
    if (OneOf(key, {"slip_ratio", "speed_kmh", "distance_km"}) && rig == RigType::kDrum) {
      return by_rig +
             " (the drum rig takes its speed from the phase's profile or trace and solves the "
             "slip ratio for the drum's force demand)";
    }
    if (OneOf(key, {"load_n", "camber_deg", "slip_angle_deg", "slip_ratio", "speed_kmh",
                    "distance_km"}) &&
        vehicle) {
      return by_rig +
             " (the vehicle's loads, camber and slip come from its suspension and the slip "
             "solve; its speed from the phase's profile or trace)";
    }
    return {};
  }
  if (section == "road") {
    if (rig != RigType::kRearAxle) {
      return by_rig + " (only the rear axle runs on a [road])";
    }
    if (OneOf(key, {"class", "seed", "length_m", "step_mm", "coherence", "num_waves"}) &&
        s.rig.road.type != RoadType::kIso8608) {
      return "not used unless road.type = \"iso8608\"";
    }
    if (key == "file" && s.rig.road.type != RoadType::kCsv) {
      return "not used unless road.type = \"csv\"";
    }
    return {};
  }
  if (section == "tire" &&
      OneOf(key,
            {"rolling_resistance_reference_load_n", "rolling_resistance_reference_pressure_kpa",
             "rolling_resistance_load_exponent", "rolling_resistance_pressure_exponent"}) &&
      s.corner.rolling_resistance != tire::RollingResistanceModel::kLoadPressure) {
    return "not used unless tire.rolling_resistance = \"load_pressure\"";
  }
  if (section == "tire" && key == "tir_file" &&
      s.corner.tire_model != sim::TireModelKind::kMagicFormula) {
    return "not used unless tire.model = \"magic_formula\"";
  }
  if (section == "tire" &&
      OneOf(key, {"contact_length_sqrt_coefficient", "contact_length_linear_coefficient"}) &&
      s.corner.structure.contact_length != tire::ContactLengthModel::kSwift) {
    return "not used unless tire.contact_length = \"swift\"";
  }
  if (section == "friction") {
    const bool constant = s.corner.friction.model == tire::FrictionModel::kConstant;
    if (constant && OneOf(key, {"mu_0", "mu_s", "mu_1", "v_m_ms", "shape_n", "wlf_shift", "wlf_c1",
                                "wlf_c2_k", "glass_temperature_c"})) {
      return "not used by friction.model = \"constant\" (mu and the pressure factor only)";
    }
    if (!constant && key == "mu") {
      return "not used by friction.model = \"unitire\" (mu_0, mu_s, mu_1, v_m_ms, shape_n)";
    }
    return {};
  }
  if (section == "thermal") {
    if (s.corner.temperature_from_trace &&
        OneOf(key, {"surface_heat_capacity_j_per_k", "bulk_heat_capacity_j_per_k",
                    "gas_heat_capacity_j_per_k", "friction_heat_fraction",
                    "tread_effusivity_w_s05_per_m2_k", "road_effusivity_w_s05_per_m2_k",
                    "hysteresis_bulk_fraction", "air_conductance_w_per_k",
                    "air_conductance_speed_w_per_k_per_ms08", "road_conductance_w_per_k",
                    "surface_bulk_conductance_w_per_k", "bulk_gas_conductance_w_per_k",
                    "gas_ambient_conductance_w_per_k"})) {
      return "not used by thermal.model = \"trace\" (the measured temperature replaces the "
             "thermal model)";
    }
    if (!s.corner.temperature_from_trace && key == "trace_file") {
      return "not used by thermal.model = \"lumped\" (a trace_file needs model = \"trace\")";
    }
    return {};
  }
  if (section == "wear") {
    const auto law = s.corner.wear_law.kind;
    const std::string by_law =
        fmt::format("not used by wear.law = \"{}\"", std::string(wear::WearLawName(law)));
    if (key == "archard_k" && law != wear::WearLawKind::kArchard) return by_law;
    if (key == "archard_hardness_k_mm3_shore_per_j" && law != wear::WearLawKind::kArchardHardness)
      return by_law;
    if (key == "energy_coefficient_mm3_per_j" && law != wear::WearLawKind::kEnergy) return by_law;
    // The whole-patch wear (wear/wear_law.h WholePatchWear) is the power law whatever the
    // element law: used with patch_model = "whole_patch", with UniTire (no element outputs)
    // and by the n-axle vehicle's lateral wear.
    const bool whole_patch = s.corner.patch_wear == sim::PatchWearModel::kWholePatch ||
                             s.corner.tire_model == sim::TireModelKind::kUniTire ||
                             s.corner.tire_model == sim::TireModelKind::kMagicFormula ||
                             rig == RigType::kMultiAxle;
    if (OneOf(key, {"power_law_k1_kg_per_m2_s", "power_law_k2"}) &&
        law != wear::WearLawKind::kPowerLaw && !whole_patch) {
      return by_law + " (nor by any whole-patch wear)";
    }
    return {};
  }
  if (section == "projection") {
    if (!(s.projection.target_distance > 0) && key != "target_distance_km") {
      return "not used while projection.target_distance_km = 0 (the projection is off)";
    }
    if (OneOf(key, {"num_seeds", "phase_length_km"}) && s.projection.phase.empty()) {
      return "not used without projection.phase (only a linear projection runs a long phase)";
    }
    return {};
  }
  return {};
}

/// Scenario names (and others that form a path) must be one plain path component.
std::string NameProblemOf(std::string_view name) {
  if (name.empty()) return "expected a non-empty name";
  if (name == "." || name == ".." || name.find("..") != std::string_view::npos)
    return "expected a name without '..' (it forms a path under results/)";
  if (name.front() == '.') return "expected a name that does not start with '.' (a hidden path)";
  for (char ch : name) {
    if (ch == '/' || ch == '\\')
      return "expected a name without '/' or '\\' (it forms one folder under results/)";
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
      return "expected a name without control characters";
  }
  return {};
}

/// Description, unit and source note of each scenario key, written as a comment before the
/// key by --dump-scenario. Defined once, next to the field lists; the words follow the
/// comments beside the fields (sim/scenario.h, tire/*.h, thermal/thermal_model.h,
/// wear/wear_law.h, vehicle/*.h) and docs/model_reference.md. ESTIMATE marks values that no
/// measurement gives (tire/unitire.h).
std::string_view KeyDoc(std::string_view section, std::string_view key) {
  static const std::map<std::string, std::string_view, std::less<>> kDocs = {
      {"scenario.name", "scenario name; names the results folder results/<name>"},
      {"scenario.description", "free text"},
      {"tire.name", "tire name (labels)"},
      {"tire.model",
       "tire force model: brush patch (F_x, F_y, M_z, elements), UniTire (F_y only) or "
       "magic_formula (F_x, F_y, M_z from tire.tir_file)"},
      {"tire.tir_file",
       "Magic Formula tyre property file (.tir, MF 5.2/6.1/6.2), path relative to the scenario"},
      {"tire.unloaded_radius_mm", "R0, unloaded radius [mm]"},
      {"tire.tread_width_mm", "w_t, tread width [mm]"},
      {"tire.tread_depth_mm", "h0, new tread depth [mm]; wear stops at wear.min_tread_depth_mm"},
      {"tire.tread_density_kg_m3", "rho, tread rubber density [kg/m^3]"},
      {"tire.net_to_gross", "eta, net-to-gross ratio [-] in (0, 1] (1 for a slick)"},
      {"tire.vertical_stiffness_base_n_per_mm", "k_z0, vertical stiffness at zero pressure [N/mm]"},
      {"tire.vertical_stiffness_per_pressure_n_per_mm_per_kpa",
       "k_zp, vertical stiffness per inflation pressure [N/mm per kPa]"},
      {"tire.crown_drop_mm", "c, crown drop at the tread edge [mm]"},
      {"tire.crown_exponent", "n, crown shape exponent [-]"},
      {"tire.contact_length",
       "strip half-length from its penetration: \"chord\" of the rigid circle, or \"swift\" "
       "a = R (q_a2 d/R + q_a1 sqrt(d/R)) (MF-Swift; docs/footprint.md)"},
      {"tire.contact_length_sqrt_coefficient", "q_a1 [-] (.tir Q_RA1), contact_length = swift"},
      {"tire.contact_length_linear_coefficient", "q_a2 [-] (.tir Q_RA2), contact_length = swift"},
      {"tire.load_share_exponent", "m, strip load-share exponent [-]"},
      {"tire.num_strips", "N_y, lateral strips of the patch and tread map [-]"},
      {"tire.pressure_kpa", "p_cold, cold inflation pressure [kPa]"},
      {"tire.gas_law", "inflation pressure follows the gas temperature, p = p_cold T_g / T_cold"},
      {"tire.rolling_resistance_coefficient", "RRC constant term [-]"},
      {"tire.rolling_resistance_speed_s_per_m", "RRC speed term [s/m]"},
      {"tire.rolling_resistance_speed2_s2_per_m2", "RRC speed^2 term [s^2/m^2]"},
      {"tire.rolling_resistance",
       "F_rr = RRC(V) F_z (\"polynomial\"), or the SAE J2452 form (p/p_ref)^alpha "
       "(F_z/F_ref)^beta F_ref RRC(V), times sqrt(1 + R0/R_drum) on a drum (\"load_pressure\"; "
       "tire/rolling_resistance.h)"},
      {"tire.rolling_resistance_reference_load_n", "F_ref, load where RRC(V) holds [N]"},
      {"tire.rolling_resistance_reference_pressure_kpa",
       "p_ref, inflation pressure where RRC(V) holds [kPa]"},
      {"tire.rolling_resistance_load_exponent",
       "beta, SAE J2452 load exponent [-] (MF QSY7); RRC ~ F_z^(beta - 1)"},
      {"tire.rolling_resistance_pressure_exponent",
       "alpha, SAE J2452 pressure exponent [-] (MF QSY8); RRC ~ p^alpha"},
      {"tire.relaxation_length_x_mm",
       "sigma_kappa, longitudinal relaxation length [mm] (0 = no lag)"},
      {"tire.relaxation_length_y_mm", "sigma_alpha, lateral relaxation length [mm] (0 = no lag)"},
      {"tire.camber_reduction_factor",
       "epsilon_gamma, camber reduction factor [-] in [0, 1] (Pacejka, Tire and Vehicle Dynamics, "
       "3rd ed., 3.4 and 4.3.3)"},
      {"tire.wheel_inertia_kg_m2",
       "I, polar moment of inertia of wheel and tire [kg m^2] (wheel dynamics where the grip "
       "cannot carry the torque, docs/wheel_dynamics.md)"},
      {"unitire.reference_load_n", "F_z0 [N]. ESTIMATE: rated load of a crane tire"},
      {"unitire.s1", "s1 [-]. ESTIMATE"},
      {"unitire.s2", "s2 [N^(1/2)]. ESTIMATE"},
      {"unitire.s3", "s3 [rad^(1/2)]. ESTIMATE"},
      {"unitire.s4", "s4 [rad^(1/2)]. ESTIMATE"},
      {"unitire.s5", "s5 [rad^(1/2)]. ESTIMATE"},
      {"unitire.mu_0", "mu_0, peak friction coefficient [-]. ESTIMATE"},
      {"unitire.mu_s", "mu_s, high-speed friction coefficient [-]. ESTIMATE"},
      {"unitire.mu_1", "mu_1, friction shape exponent [-]. ESTIMATE"},
      {"unitire.v_m_ms", "v_m, sliding speed scale [m/s]. ESTIMATE"},
      {"contact_patch.num_elements", "N_x, elements along each strip [-]"},
      {"contact_patch.micro_slip", "micro-slip kinematics of the patch (wheel speed, drum radius)"},
      {"contact_patch.carcass_stiffness_mpa_per_m", "c_carcass [MPa/m]; 0 = rigid carcass"},
      {"contact_patch.carcass_stiffness_y_mpa_per_m",
       "c_carcass,y, lateral carcass stiffness per area [MPa/m]; 0 = the same as "
       "carcass_stiffness_mpa_per_m"},
      {"contact_patch.carcass_slip_stiffness_x_kn",
       "K_cx, lumped carcass longitudinal slip stiffness in series with the patch [kN per unit "
       "slip]; 0 = none (tire/brush_tire.h)"},
      {"contact_patch.carcass_slip_stiffness_y_kn_per_rad",
       "K_cy, lumped carcass cornering stiffness in series with the patch [kN/rad]; 0 = none"},
      {"friction.model", "friction law: constant mu, or UniTire's speed-dependent mu"},
      {"friction.mu", "mu, constant friction coefficient [-]"},
      {"friction.mu_0", "mu_0, peak friction coefficient [-]"},
      {"friction.mu_s", "mu_s, high-speed friction coefficient [-]"},
      {"friction.mu_1", "mu_1, shape exponent [-]"},
      {"friction.v_m_ms", "v_m, sliding speed of the peak [m/s]"},
      {"friction.shape_n", "N, shape parameter [-] in (0, 1]"},
      {"friction.wlf_shift", "apply the WLF temperature shift to the sliding speed"},
      {"friction.wlf_c1", "WLF C1 [-]"},
      {"friction.wlf_c2_k", "WLF C2 [K]"},
      {"friction.glass_temperature_c", "T_g, glass temperature [C]; T_ref = T_g + 50 K"},
      {"friction.pressure_exponent", "n_q, pressure exponent of mu [-] (0 = none)"},
      {"friction.reference_pressure_kpa", "q_ref, reference contact pressure [kPa]"},
      {"friction.lateral_ratio",
       "rho = mu_y/mu_x [-]: the patch's friction ellipse (1 = isotropic friction)"},
      {"rubber.hardness_temperature_c", "hardness table abscissa T [C], strictly increasing"},
      {"rubber.hardness_shore_a", "hardness table ordinate H [Shore A]"},
      {"rubber.interpolation", "hardness table interpolation inside its range"},
      {"rubber.extrapolation",
       "beyond the table: \"linear\" (end segment's slope, bounded to [5, 95] Shore A) or "
       "\"hold\" (end value)"},
      {"thermal.model", "lumped three-node thermal model, or a measured temperature trace"},
      {"thermal.trace_file", "CSV time_s,temperature_c driving hardness and friction"},
      {"thermal.initial_temperature_c", "all nodes at start [C]"},
      {"thermal.ambient_temperature_c", "T_amb, ambient air [C]"},
      {"thermal.road_temperature_c", "T_road, road or drum surface [C]"},
      {"thermal.surface_heat_capacity_j_per_k", "C_s, tread surface node [J/K]"},
      {"thermal.bulk_heat_capacity_j_per_k", "C_b, tread bulk node [J/K]"},
      {"thermal.gas_heat_capacity_j_per_k", "C_g, inflation gas node [J/K]"},
      {"thermal.friction_heat_fraction",
       "alpha_f, friction heat into the tire [-] (the rest to the road)"},
      {"thermal.tread_effusivity_w_s05_per_m2_k",
       "e_tread = sqrt(k rho c) of the tread rubber [W s^0.5/(m^2 K)]; with "
       "road_effusivity_w_s05_per_m2_k it sets alpha_f = e_tread / (e_tread + e_road) (Blok, "
       "Charron; docs/thermal.md)"},
      {"thermal.road_effusivity_w_s05_per_m2_k",
       "e_road = sqrt(k rho c) of the road or drum [W s^0.5/(m^2 K)]"},
      {"thermal.hysteresis_bulk_fraction", "f_h, hysteresis heat into the bulk [-]"},
      {"thermal.air_conductance_w_per_k", "h0, surface-air conductance at rest [W/K]"},
      {"thermal.air_conductance_speed_w_per_k_per_ms08", "h1, speed term [W/K per (m/s)^0.8]"},
      {"thermal.road_conductance_w_per_k", "G_road, surface-road conductance [W/K]"},
      {"thermal.surface_bulk_conductance_w_per_k", "G_sb [W/K]"},
      {"thermal.bulk_gas_conductance_w_per_k", "G_bg [W/K]"},
      {"thermal.gas_ambient_conductance_w_per_k", "G_ga [W/K]"},
      {"wear.law", "wear law (wear/wear_law.h)"},
      {"wear.archard_k", "k, Archard coefficient [-] (law = archard)"},
      {"wear.archard_hardness_k_mm3_shore_per_j", "K [mm^3 Shore A / J] (law = archard_hardness)"},
      {"wear.energy_coefficient_mm3_per_j", "e_f, worn volume per friction energy [mm^3/J]"},
      {"wear.power_law_k1_kg_per_m2_s", "k1 [kg/(m^2 s) per (W/m^2)^k2] (power law, whole patch)"},
      {"wear.power_law_k2", "k2, power-law exponent [-]"},
      {"wear.patch_model", "element-wise or whole-patch wear (auto: element-wise where possible)"},
      {"wear.num_sectors", "N_s, circumferential sectors of the tread map [-]"},
      {"wear.step_depth_mm", "wear-step depth trigger [mm]"},
      {"wear.step_distance_km", "wear-step distance trigger [km] (0 = off)"},
      {"wear.min_tread_depth_mm",
       "end of life: the run stops when the remaining depth falls below [mm]"},
      {"rig.type", "the rig: drum, flat track, rear axle on a road, n-axle vehicle or car"},
      {"rig.drum_diameter_mm", "drum diameter [mm]"},
      {"rig.equivalent_mass_kg", "m_eq, vehicle mass the drum simulates [kg]"},
      {"rig.driven_wheels", "wheels sharing the drum's force demand [-]"},
      {"rig.road_load_n", "f0, road-load constant term [N]"},
      {"rig.road_load_n_per_ms", "f1, road-load speed term [N/(m/s)]"},
      {"rig.road_load_n_per_ms2", "f2, road-load speed^2 term [N/(m/s)^2]"},
      {"rig.imposed_speed",
       "what the speed trace imposes: drum surface speed V_x, or wheel rolling speed V_r = "
       "V_x (1 + kappa) (docs/drum_rig.md)"},
      {"rig.load_n", "F_z, wheel load [N]"},
      {"rig.camber_deg", "gamma, camber [deg]"},
      {"rig.slip_angle_deg", "alpha, slip angle [deg] (drum: toe)"},
      {"rig.slip_ratio", "kappa, slip ratio [-]"},
      {"rig.speed_kmh", "V, speed [km/h]"},
      {"rig.drive_torque_nm",
       "flat track: torque on the wheel [N m], > 0 drive, < 0 brake (instead of slip_ratio)"},
      {"vehicle.file", "vehicle file (TOML, io/vehicle_file.h)"},
      {"vehicle.model", "nonlinear or linear vehicle model"},
      {"vehicle.compare_linear", "also run the linear model on the same inputs"},
      {"vehicle.initial_toe_deg", "replaces every wheel's toe offset [deg]"},
      {"vehicle.target_distance_km", "the sample traces' wear scaled to this distance [km]"},
      {"road.type", "flat, ISO 8608 random, or a measured CSV profile"},
      {"road.class", "ISO 8608 road class A ... H"},
      {"road.seed", "random phases (same seed, same road)"},
      {"road.length_m", "generated length [m]; the profile repeats beyond it"},
      {"road.step_mm", "sample spacing [mm]"},
      {"road.coherence", "left/right coherence [-] in [0, 1]"},
      {"road.num_waves", "cap on the number of cosines (0 = every harmonic in the band)"},
      {"road.file", "CSV distance_m,left_mm,right_mm"},
      {"simulation.time_step_s", "dt while rolling [s]"},
      {"simulation.rest_time_step_s", "dt while resting [s]"},
      {"simulation.slip_force_tolerance_n", "|F_x - F_x,demand| tolerance of the slip solve [N]"},
      {"simulation.patch_time_step_s",
       "axle: contact patch evaluated every this [s] (0 = every step)"},
      {"simulation.max_memory_mb",
       "bound on the run's estimated memory [MiB]; a scenario beyond it is refused before "
       "allocating"},
      {"simulation.max_steps", "bound on the run's integration steps [-]"},
      {"output.timeseries_rate_hz", "time-series rows per simulated second [Hz]; 0 = none"},
      {"output.directory", "results folder (default results/<scenario name>)"},
      {"output.progress", "progress line on a terminal"},
      {"projection.target_distance_km", "project the wear to this distance [km] (0 = off)"},
      {"projection.max_update_depth_mm", "largest depth added by one scaled update [mm]"},
      {"projection.phase", "\"\" = fast-forward the reported phases; else that phase, linearly"},
      {"projection.num_seeds",
       "road seeds road.seed, road.seed + 1, ... of the projection runs (0 = off)"},
      {"projection.phase_length_km",
       "least length of the projected phase in the projection runs [km] (0 = off)"},
      {"phase.name", "phase name"},
      {"phase.rest", "stationary (cooling): thermal only"},
      {"phase.report", "appear in the summary and in the total"},
      {"phase.duration_s", "[s]; 0 = the duration of the phase's inputs"},
      {"phase.profile", "a [profile.NAME] giving the speed"},
      {"phase.trace_file", "CSV with any of speed, load, slip_angle, slip_ratio, camber, steer"},
      {"phase.route", "car: where the route comes from: cycle, nedc, route_csv, gps or r117"},
      {"phase.route_file",
       "car: drive cycle, route CSV, GPS CSV or GPX; data:PATH = data directory"},
      {"phase.route_speed", "car, route_csv: the speed column is a limit or the profile"},
      {"phase.route_speed_limit_kmh", "car, GPS track without times: the speed limit [km/h]"},
      {"phase.route_max_acceleration_ms2", "car: largest planned acceleration [m/s^2]"},
      {"phase.route_max_deceleration_ms2", "car: largest planned deceleration [m/s^2]"},
      {"phase.route_max_lateral_ms2", "car: largest planned lateral acceleration [m/s^2]"},
      {"phase.route_r117_section", "car, r117: all, urban, rural or motorway sections"},
      {"phase.route_seed", "car, r117: seed of the route generator"},
      {"phase.route_length_km", "car, r117: length of the whole generated route [km]"},
      {"car.file", "car file (TOML, [car], io/vehicle_file.h)"},
      {"driver.speed_control", "the driver follows the speed trace (false: coasts, no torque)"},
      {"driver.speed_gain_per_s", "speed-error gain k_p [1/s]"},
      {"driver.speed_integral_gain_per_s2", "integral gain on the speed error k_i [1/s^2]"},
      {"driver.speed_integral_limit_ms2", "anti-windup bound on the integral term [m/s^2]"},
      {"driver.rolling_resistance_coefficient", "f_r the speed feed-forward assumes [-]"},
      {"driver.stop_speed_kmh", "below this target and car speed the car is held [km/h]"},
      {"driver.hold_torque_nm", "brake torque holding a stopped car [N m]"},
      {"driver.lateral_frequency_rad_per_s", "natural frequency of the path-offset loop [rad/s]"},
      {"driver.lateral_damping_ratio", "damping ratio of the path-offset loop [-]"},
      {"driver.lateral_integral_gain_per_s", "integral gain of the offset loop [1/s]"},
      {"driver.lateral_min_speed_kmh", "speed below which the offset gains are held [km/h]"},
      {"driver.understeer_gradient_deg_per_ms2", "K_us of the steering feed-forward [deg/(m/s^2)]"},
      {"driver.max_steer_deg", "largest road-wheel steer angle [deg]"},
      {"phase.distance_km", "flat track: run this distance at constant speed [km]"},
      {"phase.load_n", "F_z for this phase [N]"},
      {"phase.speed_kmh", "V for this phase [km/h]"},
      {"phase.slip_angle_deg", "alpha for this phase [deg]"},
      {"phase.slip_ratio", "kappa for this phase [-]"},
      {"phase.camber_deg", "gamma for this phase [deg]"},
      {"phase.drive_torque_nm",
       "flat track: torque on the wheel for this phase [N m], > 0 drive, < 0 brake"},
  };
  const std::string full = std::string(section) + "." + std::string(key);
  const auto it = kDocs.find(full);
  return it == kDocs.end() ? std::string_view{} : it->second;
}

/// Reading direction: takes values out of a TOML table, checks and converts them, and
/// remembers which keys were used so that unknown keys are reported.
class Reader {
 public:
  Reader(std::string file) : file_(std::move(file)) {}

  /// Keeps the end-of-line comment of every key read into `notes` (keyed by its dotted name),
  /// taken from the file's `text` (which must outlive the reader).
  void KeepNotes(std::string_view text, std::map<std::string, std::string>* notes) {
    notes_ = notes;
    lines_.clear();
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      lines_.push_back(text.substr(start, end - start));
      start = end + 1;
    }
  }

  static constexpr bool kReading = true;

  /// Enters table `t` whose dotted name is `path` (for messages).
  void Enter(const toml::table* t, std::string path) {
    table_ = t;
    path_ = std::move(path);
    used_.clear();
  }
  /// Reports the first key of the current table that no field consumed.
  void Leave(std::string_view known_hint = {}) {
    if (table_ == nullptr) return;
    for (const auto& [k, v] : *table_) {
      if (!used_.count(std::string(k.str()))) {
        std::string what = "unknown key";
        if (!known_hint.empty()) what += fmt::format(" (known keys: {})", known_hint);
        throw InputError(file_, LineOf(v), Key(k.str()), what);
      }
    }
  }

  std::string Key(std::string_view k) const {
    return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
  }
  int TableLine() const { return table_ ? LineOf(*table_) : 0; }

  const toml::node* Find(std::string_view key, Need need, std::string_view expected) {
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    used_.insert(std::string(key));
    if (n != nullptr && notes_ != nullptr) {
      const std::string note = NoteOn(LineOf(*n));
      if (!note.empty()) (*notes_)[Key(key)] = note;
    }
    if (n == nullptr && need == Need::kRequired) {
      throw InputError(file_, TableLine(), Key(key),
                       fmt::format("missing required key (expected {})", expected));
    }
    return n;
  }

  /// The SI value of number node `n`: converted by `u` first, then checked by `c` (finite
  /// after conversion, then the range; io/value_check.h).
  double ToSi(const toml::node& n, std::string_view key, Unit u, Check c) {
    double v = 0.0;
    if (auto f = n.as_floating_point()) {
      v = f->get();
    } else if (auto i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else {
      throw InputError(file_, LineOf(n), Key(key),
                       fmt::format("expected {}, got a {}", CheckText(c), TypeName(n)));
    }
    const double si = u.scale * v + u.offset;
    if (const std::string what = CheckFailure(c, v, si); !what.empty()) {
      throw InputError(file_, LineOf(n), Key(key), what);
    }
    return si;
  }

  void Num(std::string_view key, double& v, Unit u, Check c, Need need = Need::kOptional) {
    const toml::node* n = Find(key, need, CheckText(c));
    if (n == nullptr) return;
    v = ToSi(*n, key, u, c);
  }
  /// A number that may be absent (stays NaN).
  void MaybeNum(std::string_view key, double& v, Unit u, Check c) { Num(key, v, u, c); }

  /// An integer count in [min_value, max_value]: a float (2.5, or 2.0) is refused, and so is
  /// a value outside the bounds (no silent truncation to int). Each count key states its bound.
  void Int(std::string_view key, int& v, int min_value, int max_value,
           Need need = Need::kOptional) {
    const std::string expected = fmt::format("an integer in [{}, {}]", min_value, max_value);
    const toml::node* n = Find(key, need, expected);
    if (n == nullptr) return;
    auto i = n->as_integer();
    if (!i) {
      throw InputError(file_, LineOf(*n), Key(key),
                       fmt::format("expected {}, got {}", expected,
                                   n->is_floating_point()
                                       ? fmt::format("{} (not an integer)", *n->value<double>())
                                       : "a " + TypeName(*n)));
    }
    if (i->get() < min_value || i->get() > max_value) {
      throw InputError(file_, LineOf(*n), Key(key),
                       fmt::format("expected {}, got {}", expected, i->get()));
    }
    v = static_cast<int>(i->get());
  }

  void Flag(std::string_view key, bool& v) {
    const toml::node* n = Find(key, Need::kOptional, "true or false");
    if (n == nullptr) return;
    auto b = n->as_boolean();
    if (!b) {
      throw InputError(file_, LineOf(*n), Key(key),
                       fmt::format("expected true or false, got a {}", TypeName(*n)));
    }
    v = b->get();
  }

  void Str(std::string_view key, std::string& v, Need need = Need::kOptional) {
    const toml::node* n = Find(key, need, "a string");
    if (n == nullptr) return;
    auto s = n->as_string();
    if (!s) {
      throw InputError(file_, LineOf(*n), Key(key),
                       fmt::format("expected a string, got a {}", TypeName(*n)));
    }
    v = s->get();
  }

  template <class E>
  void Enum(std::string_view key, E& v, std::initializer_list<std::pair<const char*, E>> options,
            Need need = Need::kOptional) {
    std::string names;
    for (const auto& [name, e] : options)
      names += (names.empty() ? "" : ", ") + fmt::format("\"{}\"", name);
    const toml::node* n = Find(key, need, "one of " + names);
    if (n == nullptr) return;
    auto s = n->as_string();
    if (s) {
      for (const auto& [name, e] : options) {
        if (s->get() == name) {
          v = e;
          return;
        }
      }
    }
    throw InputError(file_, LineOf(*n), Key(key),
                     fmt::format("expected one of {}, got {}", names,
                                 s ? Quoted(s->get()) : "a " + TypeName(*n)));
  }

  void NumList(std::string_view key, std::vector<double>& v, Unit u, Check c,
               Need need = Need::kOptional) {
    const toml::node* n = Find(key, need, "a list of numbers");
    if (n == nullptr) return;
    auto arr = n->as_array();
    if (!arr || arr->empty()) {
      throw InputError(file_, LineOf(*n), Key(key), "expected a non-empty list of numbers");
    }
    v.clear();
    for (std::size_t i = 0; i < arr->size(); ++i) {
      v.push_back(ToSi(*arr->get(i), fmt::format("{}[{}]", key, i), u, c));
    }
  }

  const std::string& file() const { return file_; }
  /// Whether the current table holds `key` (cross-field checks; does not mark it used).
  bool Has(std::string_view key) const { return table_ != nullptr && table_->get(key) != nullptr; }

  /// Reports a key-level error found after the key was read (cross-field checks).
  [[noreturn]] void Fail(std::string_view key, const std::string& what) const {
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    throw InputError(file_, n ? LineOf(*n) : TableLine(), Key(key), what);
  }

 private:
  std::string file_;
  /// The comment after the value on line `line` (1-based): the text after the first `#`
  /// outside a quoted string, trimmed; control bytes dropped. "" when none.
  std::string NoteOn(int line) const {
    if (line < 1 || static_cast<std::size_t>(line) > lines_.size()) return "";
    const std::string_view l = lines_[static_cast<std::size_t>(line) - 1];
    char quote = 0;
    for (std::size_t i = 0; i < l.size(); ++i) {
      const char ch = l[i];
      if (quote != 0) {
        if (ch == '\\' && quote == '"') {
          ++i;
        } else if (ch == quote) {
          quote = 0;
        }
      } else if (ch == '"' || ch == '\'') {
        quote = ch;
      } else if (ch == '#') {
        std::string note;
        for (char c : l.substr(i + 1)) {
          if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) note += c;
        }
        const std::size_t a = note.find_first_not_of(' ');
        const std::size_t b = note.find_last_not_of(' ');
        return a == std::string::npos ? "" : note.substr(a, b - a + 1);
      }
    }
    return "";
  }

  const toml::table* table_ = nullptr;
  std::string path_;
  std::set<std::string> used_;
  std::map<std::string, std::string>* notes_ = nullptr;
  std::vector<std::string_view> lines_;
};

/// Writing direction: the same calls emit `key = value` lines in file units; a key that the
/// scenario's rig and models do not use (UnusedReason) is left out, and each key written is
/// preceded by its description, unit and source note (KeyDoc).
class Writer {
 public:
  static constexpr bool kReading = false;

  explicit Writer(const Scenario& s) : s_(s) {}

  void Enter(std::string_view header) {
    out_ += fmt::format("\n[{}]\n", header);
    section_ = std::string(header);
    path_ = section_;
  }
  /// The [[phase]] entries: their keys are checked as "phase.KEY", their notes kept as
  /// "phase[INDEX].KEY".
  void EnterPhase(std::size_t index) {
    out_ += "\n[[phase]]\n";
    section_ = "phase";
    path_ = fmt::format("phase[{}]", index);
  }
  void Leave(std::string_view = {}) {}
  [[noreturn]] void Fail(std::string_view, const std::string&) const {
    throw std::logic_error("Writer::Fail");  // the field lists call Fail only when reading
  }

  static std::string Number(double v) {
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) {
      return fmt::format("{:.1f}", v);
    }
    return fmt::format("{}", v);
  }
  static std::string Quote(const std::string& s) {
    std::ostringstream os;
    os << toml::value<std::string>(s);
    return os.str();
  }

  void Num(std::string_view key, const double& v, Unit u, Check, Need = Need::kOptional) {
    if (!Begin(key)) return;
    Line(key, Number((v - u.offset) / u.scale));
  }
  void MaybeNum(std::string_view key, const double& v, Unit u, Check c) {
    if (!std::isnan(v)) Num(key, v, u, c);
  }
  void Int(std::string_view key, const int& v, int, int, Need = Need::kOptional) {
    if (!Begin(key)) return;
    Line(key, fmt::format("{}", v));
  }
  void Flag(std::string_view key, const bool& v) {
    if (!Begin(key)) return;
    Line(key, v ? "true" : "false");
  }
  void Str(std::string_view key, const std::string& v, Need = Need::kOptional) {
    if (!Begin(key)) return;
    if (section_ == "output" && key == "directory") {
      // Left unset: an edited copy of the dump must not write into the original's results.
      out_ += fmt::format("# {} = {}  (unset: the default is results/<scenario name>)\n", key,
                          Quote(v));
      return;
    }
    Line(key, Quote(v));
  }
  template <class E>
  void Enum(std::string_view key, const E& v,
            std::initializer_list<std::pair<const char*, E>> options, Need = Need::kOptional) {
    if (!Begin(key)) return;
    for (const auto& [name, e] : options) {
      if (e == v) {
        Line(key, fmt::format("\"{}\"", name));
        return;
      }
    }
  }
  void NumList(std::string_view key, const std::vector<double>& v, Unit u, Check,
               Need = Need::kOptional) {
    if (!Begin(key)) return;
    std::string items;
    for (double x : v) items += (items.empty() ? "" : ", ") + Number((x - u.offset) / u.scale);
    Line(key, "[" + items + "]");
  }
  /// Writes `key = value`, with the key's note from the scenario file (Scenario::notes) as
  /// an end-of-line comment, as the file had it.
  void Line(std::string_view key, const std::string& value) {
    const auto it = s_.notes.find(path_ + "." + std::string(key));
    if (it == s_.notes.end()) {
      out_ += fmt::format("{} = {}\n", key, value);
    } else {
      out_ += fmt::format("{} = {}  # {}\n", key, value, it->second);
    }
  }
  void Raw(const std::string& s) { out_ += s; }
  std::string& text() { return out_; }
  /// The comment line(s) of `key` in the current section (written before a raw key).
  void Doc(std::string_view key) {
    const std::string_view doc = KeyDoc(section_, key);
    if (!doc.empty()) out_ += fmt::format("# {}\n", doc);
  }

 private:
  /// False when the key is not used by the scenario (left out); else writes its comment.
  bool Begin(std::string_view key) {
    if (!UnusedReason(s_, section_, key).empty()) return false;
    Doc(key);
    return true;
  }

  const Scenario& s_;
  std::string section_;
  std::string path_;  ///< the dotted prefix of the notes: the section, or phase[INDEX]
  std::string out_;
};

// ---- the field lists: one per section, used by both directions -------------------------

/// Upper bound of the grid counts (contact_patch.num_elements, tire.num_strips,
/// wear.num_sectors, road.num_waves): 1e9 keeps every count and product of two in 64-bit
/// range; the real limit on their product is the memory bound [simulation] max_memory_mb,
/// checked before allocating (sim/run_budget.h).
constexpr int kMaxGridCount = 1000000000;
/// rig.driven_wheels: the wheels sharing the drum's road-load demand; a vehicle on a drum has
/// a few driven wheels, 100 is far beyond any.
constexpr int kMaxDrivenWheels = 100;
/// profile.NAME.repeat: the number of the profile's repetitions; the total of integration
/// steps is bounded separately by [simulation] max_steps.
constexpr int kMaxProfileRepeat = 1000000;
/// projection.num_seeds: projection runs, each one a full run of the phases up to the
/// projected one; 1000 is far beyond the 5 that converge the rear axle's figure.
constexpr int kMaxProjectionSeeds = 1000;

template <class A, class S>
void ScenarioFields(A& a, S& s) {
  a.Str("name", s.name, Need::kRequired);
  if constexpr (A::kReading) {
    if (const std::string what = NameProblemOf(s.name); !what.empty()) a.Fail("name", what);
  }
  a.Str("description", s.description);
}

template <class A, class C>
void TireFields(A& a, C& c) {
  auto& t = c.structure;
  a.Str("name", c.tire_name);
  // The tire force model (tire/tire_force_model.h): the brush patch, or UniTire ([unitire]).
  a.Enum("model", c.tire_model,
         {{"brush", sim::TireModelKind::kBrush},
          {"unitire", sim::TireModelKind::kUniTire},
          {"magic_formula", sim::TireModelKind::kMagicFormula}});
  a.Str("tir_file", c.tir_file);
  a.Num("unloaded_radius_mm", t.unloaded_radius, kMm, Check::kPositive, Need::kRequired);
  a.Num("tread_width_mm", t.tread_width, kMm, Check::kPositive, Need::kRequired);
  a.Num("tread_depth_mm", t.tread_depth, kMm, Check::kPositive, Need::kRequired);
  a.Num("tread_density_kg_m3", t.tread_density, kOne, Check::kPositive, Need::kRequired);
  a.Num("net_to_gross", t.net_to_gross, kOne, Check::kFraction);
  a.Num("vertical_stiffness_base_n_per_mm", t.vertical_stiffness_base, kNPerMm, Check::kNonNegative,
        Need::kRequired);
  // N/mm per kPa = 1e3 N/m per 1e3 Pa = 1 N/m per Pa.
  a.Num("vertical_stiffness_per_pressure_n_per_mm_per_kpa", t.vertical_stiffness_per_pressure, kOne,
        Check::kNonNegative);
  a.Num("crown_drop_mm", t.crown_drop, kMm, Check::kNonNegative);
  a.Num("crown_exponent", t.crown_exponent, kOne, Check::kPositive);
  a.Num("load_share_exponent", t.load_share_exponent, kOne, Check::kNonNegative);
  a.Enum(
      "contact_length", t.contact_length,
      {{"chord", tire::ContactLengthModel::kChord}, {"swift", tire::ContactLengthModel::kSwift}});
  a.Num("contact_length_sqrt_coefficient", t.contact_length_sqrt, kOne, Check::kNonNegative);
  a.Num("contact_length_linear_coefficient", t.contact_length_linear, kOne, Check::kNonNegative);
  a.Int("num_strips", t.num_strips, 1, kMaxGridCount);
  a.Num("pressure_kpa", c.inflation_pressure, kKpa, Check::kPositive, Need::kRequired);
  a.Flag("gas_law", c.gas_law);
  a.Num("rolling_resistance_coefficient", c.rrc_0, kOne, Check::kNonNegative);
  a.Num("rolling_resistance_speed_s_per_m", c.rrc_1, kOne, Check::kAny);
  a.Num("rolling_resistance_speed2_s2_per_m2", c.rrc_2, kOne, Check::kAny);
  // How F_rr follows load, pressure and road curvature (tire/rolling_resistance.h).
  a.Enum("rolling_resistance", c.rolling_resistance,
         {{"polynomial", tire::RollingResistanceModel::kPolynomial},
          {"load_pressure", tire::RollingResistanceModel::kLoadPressure}});
  a.MaybeNum("rolling_resistance_reference_load_n", c.rr_reference_load, kOne, Check::kPositive);
  a.MaybeNum("rolling_resistance_reference_pressure_kpa", c.rr_reference_pressure, kKpa,
             Check::kPositive);
  a.MaybeNum("rolling_resistance_load_exponent", c.rr_load_exponent, kOne, Check::kPositive);
  a.MaybeNum("rolling_resistance_pressure_exponent", c.rr_pressure_exponent, kOne, Check::kAny);
  if constexpr (A::kReading) {
    if (c.rolling_resistance == tire::RollingResistanceModel::kLoadPressure) {
      // No silent default: the reference point and both exponents name their source.
      const std::pair<const char*, double> need[] = {
          {"rolling_resistance_reference_load_n", c.rr_reference_load},
          {"rolling_resistance_reference_pressure_kpa", c.rr_reference_pressure},
          {"rolling_resistance_load_exponent", c.rr_load_exponent},
          {"rolling_resistance_pressure_exponent", c.rr_pressure_exponent}};
      for (const auto& [key, value] : need) {
        if (std::isnan(value)) {
          a.Fail(key, "missing key: tire.rolling_resistance = \"load_pressure\" needs it");
        }
      }
    }
  }
  a.Num("relaxation_length_x_mm", c.relaxation_length_x, kMm, Check::kNonNegative);
  a.Num("relaxation_length_y_mm", c.relaxation_length_y, kMm, Check::kNonNegative);
  a.Num("camber_reduction_factor", c.camber_reduction, kOne, Check::kFraction);
  a.Num("wheel_inertia_kg_m2", c.wheel_inertia, kOne, Check::kPositive);
}

template <class A, class C>
void PatchFields(A& a, C& c) {
  a.Int("num_elements", c.patch.num_elements, 2, kMaxGridCount);
  a.Flag("micro_slip", c.patch.micro_slip);
  a.Num("carcass_stiffness_mpa_per_m", c.carcass_stiffness, kMpaPerM, Check::kNonNegative);
  a.Num("carcass_stiffness_y_mpa_per_m", c.carcass_stiffness_y, kMpaPerM, Check::kNonNegative);
  a.Num("carcass_slip_stiffness_x_kn", c.carcass_slip_stiffness_x, kKn, Check::kNonNegative);
  a.Num("carcass_slip_stiffness_y_kn_per_rad", c.carcass_slip_stiffness_y, kKn,
        Check::kNonNegative);
}

template <class A, class F>
void FrictionFields(A& a, F& f) {
  a.Enum(
      "model", f.model,
      {{"constant", tire::FrictionModel::kConstant}, {"unitire", tire::FrictionModel::kUniTire}});
  a.Num("mu", f.mu_constant, kOne, Check::kPositive);
  a.Num("mu_0", f.mu_0, kOne, Check::kPositive);
  a.Num("mu_s", f.mu_s, kOne, Check::kPositive);
  a.Num("mu_1", f.mu_1, kOne, Check::kNonNegative);
  a.Num("v_m_ms", f.v_m, kOne, Check::kPositive);
  a.Num("shape_n", f.shape_n, kOne, Check::kPositive);
  a.Flag("wlf_shift", f.wlf_shift);
  a.Num("wlf_c1", f.wlf_c1, kOne, Check::kAny);
  a.Num("wlf_c2_k", f.wlf_c2, kOne, Check::kPositive);
  a.Num("glass_temperature_c", f.glass_temperature, kCelsius, Check::kTemperature);
  a.Num("pressure_exponent", f.pressure_exponent, kOne, Check::kNonNegative);
  a.Num("reference_pressure_kpa", f.reference_pressure, kKpa, Check::kPositive);
  a.Num("lateral_ratio", f.lateral_ratio, kOne, Check::kPositive);
}

template <class A, class C>
void RubberFields(A& a, C& c) {
  a.NumList("hardness_temperature_c", c.rubber.hardness_temperature, kCelsius, Check::kTemperature,
            Need::kRequired);
  a.NumList("hardness_shore_a", c.rubber.hardness_shore_a, kOne, Check::kPositive, Need::kRequired);
  a.Enum("interpolation", c.rubber.interpolation,
         {{"pchip", common::Interpolation::kPchip}, {"linear", common::Interpolation::kLinear}});
  a.Enum("extrapolation", c.rubber.extrapolation,
         {{"linear", tire::HardnessExtrapolation::kLinear},
          {"hold", tire::HardnessExtrapolation::kHold}});
}

template <class A, class C>
void ThermalFields(A& a, C& c) {
  auto& t = c.thermal;
  a.Enum("model", c.temperature_from_trace, {{"lumped", false}, {"trace", true}});
  a.Str("trace_file", c.temperature_trace_file);
  a.Num("initial_temperature_c", c.initial_temperature, kCelsius, Check::kTemperature);
  a.Num("ambient_temperature_c", c.ambient_temperature, kCelsius, Check::kTemperature);
  a.Num("road_temperature_c", c.road_temperature, kCelsius, Check::kTemperature);
  const Need need = c.temperature_from_trace ? Need::kOptional : Need::kRequired;
  a.Num("surface_heat_capacity_j_per_k", t.surface_heat_capacity, kOne, Check::kPositive, need);
  a.Num("bulk_heat_capacity_j_per_k", t.bulk_heat_capacity, kOne, Check::kPositive, need);
  a.Num("gas_heat_capacity_j_per_k", t.gas_heat_capacity, kOne, Check::kPositive, need);
  if constexpr (A::kReading) {
    // alpha_f given, or computed from the thermal effusivities e = sqrt(k rho c) of tread and
    // road by the Blok/Charron partition alpha_f = e_tread / (e_tread + e_road) (two bodies
    // under the same source for the same time; docs/thermal.md). Only alpha_f is kept: a
    // dumped scenario carries the computed friction_heat_fraction.
    const double unset = std::numeric_limits<double>::quiet_NaN();
    double alpha = unset, e_tread = unset, e_road = unset;
    a.MaybeNum("friction_heat_fraction", alpha, kOne, Check::kFraction);
    a.MaybeNum("tread_effusivity_w_s05_per_m2_k", e_tread, kOne, Check::kPositive);
    a.MaybeNum("road_effusivity_w_s05_per_m2_k", e_road, kOne, Check::kPositive);
    if (std::isnan(e_tread) != std::isnan(e_road)) {
      a.Fail(std::isnan(e_tread) ? "tread_effusivity_w_s05_per_m2_k"
                                 : "road_effusivity_w_s05_per_m2_k",
             "missing key: the friction heat partition needs both tread_effusivity_w_s05_per_m2_k "
             "and road_effusivity_w_s05_per_m2_k");
    }
    if (!std::isnan(e_tread)) {
      if (!std::isnan(alpha)) {
        a.Fail("friction_heat_fraction",
               "give either friction_heat_fraction or the two effusivities (alpha_f = e_tread / "
               "(e_tread + e_road)), not both");
      }
      alpha = e_tread / (e_tread + e_road);
    }
    if (!std::isnan(alpha)) t.friction_heat_fraction = alpha;
  } else {
    a.Num("friction_heat_fraction", t.friction_heat_fraction, kOne, Check::kFraction);
  }
  a.Num("hysteresis_bulk_fraction", t.hysteresis_bulk_fraction, kOne, Check::kFraction);
  a.Num("air_conductance_w_per_k", t.air_conductance_static, kOne, Check::kNonNegative, need);
  a.Num("air_conductance_speed_w_per_k_per_ms08", t.air_conductance_speed, kOne,
        Check::kNonNegative);
  a.Num("road_conductance_w_per_k", t.road_conductance, kOne, Check::kNonNegative);
  a.Num("surface_bulk_conductance_w_per_k", t.surface_bulk_conductance, kOne, Check::kPositive,
        need);
  a.Num("bulk_gas_conductance_w_per_k", t.bulk_gas_conductance, kOne, Check::kPositive, need);
  a.Num("gas_ambient_conductance_w_per_k", t.gas_ambient_conductance, kOne, Check::kNonNegative);
}

template <class A, class C>
void WearFields(A& a, C& c) {
  auto& w = c.wear_law;
  a.Enum("law", w.kind,
         {{"archard", wear::WearLawKind::kArchard},
          {"archard_hardness", wear::WearLawKind::kArchardHardness},
          {"energy", wear::WearLawKind::kEnergy},
          {"power_law", wear::WearLawKind::kPowerLaw}},
         Need::kRequired);
  a.Num("archard_k", w.archard_k, kOne, Check::kNonNegative);
  a.Num("archard_hardness_k_mm3_shore_per_j", w.archard_hardness_k, kMm3, Check::kNonNegative);
  a.Num("energy_coefficient_mm3_per_j", w.energy_coefficient, kMm3, Check::kNonNegative);
  a.Num("power_law_k1_kg_per_m2_s", w.power_law_k1, kOne, Check::kNonNegative);
  a.Num("power_law_k2", w.power_law_k2, kOne, Check::kPositive);
  // Element-wise or whole-patch (sim/wheel_corner.h); auto: element-wise where the tire model
  // has element outputs.
  a.Enum("patch_model", c.patch_wear,
         {{"auto", sim::PatchWearModel::kAuto},
          {"elements", sim::PatchWearModel::kElements},
          {"whole_patch", sim::PatchWearModel::kWholePatch}});
  a.Int("num_sectors", c.num_sectors, 1, kMaxGridCount);
  a.Num("step_depth_mm", c.step_depth, kMm, Check::kPositive);
  a.Num("step_distance_km", c.step_distance, kKm, Check::kNonNegative);
  a.Num("min_tread_depth_mm", c.min_tread_depth, kMm, Check::kNonNegative);
}

template <class A, class R>
void RigFields(A& a, R& r) {
  a.Enum("type", r.type,
         {{"drum", RigType::kDrum},
          {"flat_track", RigType::kFlatTrack},
          {"rear_axle", RigType::kRearAxle},
          {"multi_axle", RigType::kMultiAxle},
          {"car", RigType::kCar}},
         Need::kRequired);
  // Drum diameter in the file, radius inside.
  double diameter = 2.0 * r.drum.drum_radius;
  a.Num("drum_diameter_mm", diameter, kMm, Check::kPositive);
  if constexpr (A::kReading) r.drum.drum_radius = 0.5 * diameter;
  a.Num("equivalent_mass_kg", r.drum.equivalent_mass, kOne, Check::kNonNegative);
  a.Int("driven_wheels", r.drum.driven_wheels, 1, kMaxDrivenWheels);
  a.Num("road_load_n", r.drum.road_load_f0, kOne, Check::kNonNegative);
  a.Num("road_load_n_per_ms", r.drum.road_load_f1, kOne, Check::kNonNegative);
  a.Num("road_load_n_per_ms2", r.drum.road_load_f2, kOne, Check::kNonNegative);
  a.Enum(
      "imposed_speed", r.drum.imposed_speed,
      {{"drum", vehicle::DrumImposedSpeed::kDrum}, {"wheel", vehicle::DrumImposedSpeed::kWheel}});
  // The axle's loads come from its suspension; the other rigs need a load.
  // The vehicles' loads come from their suspension; the rigs need a load.
  const bool vehicle =
      r.type == RigType::kRearAxle || r.type == RigType::kMultiAxle || r.type == RigType::kCar;
  if (A::kReading || !vehicle) {
    a.Num("load_n", r.load, kOne, Check::kPositive, vehicle ? Need::kOptional : Need::kRequired);
  }
  a.Num("camber_deg", r.camber, kDeg, Check::kCamber);
  a.Num("slip_angle_deg", r.slip_angle, kDeg, Check::kSlipAngle);
  // Written back only where no drive torque replaces it (the reader refuses both).
  if (A::kReading || std::isnan(r.drive_torque)) {
    a.Num("slip_ratio", r.slip_ratio, kOne, Check::kSlipRatio);
  }
  a.Num("speed_kmh", r.speed, kKmh, Check::kNonNegative);
  // Flat track: a torque on the wheel instead of an imposed slip (docs/wheel_dynamics.md).
  a.MaybeNum("drive_torque_nm", r.drive_torque, kOne, Check::kAny);
  if constexpr (A::kReading) {
    if (!std::isnan(r.drive_torque) && a.Has("slip_ratio")) {
      a.Fail("drive_torque_nm",
             "give either slip_ratio (imposed slip) or drive_torque_nm (torque on the wheel), "
             "not both");
    }
  }
}

constexpr Unit kArcmin{common::kArcminToRad, 0.0};
constexpr Unit kArcminPerKn{common::kArcminToRad * 1e-3, 0.0};
constexpr Unit kArcminPerMm{common::kArcminToRad * 1e3, 0.0};

template <class A, class X>
void AxleFields(A& a, X& x) {
  auto& p = x.params;
  a.Num("body_mass_kg", p.body_mass, kOne, Check::kPositive, Need::kRequired);
  a.Num("roll_inertia_kg_m2", p.roll_inertia, kOne, Check::kPositive);
  a.Num("unsprung_mass_kg", p.unsprung_mass, kOne, Check::kPositive, Need::kRequired);
  double track = 2.0 * p.half_track;
  a.Num("track_mm", track, kMm, Check::kPositive, Need::kRequired);
  if constexpr (A::kReading) p.half_track = 0.5 * track;
  a.NumList("spring_travel_mm", p.spring_travel, kMm, Check::kAny, Need::kRequired);
  a.NumList("spring_force_n", p.spring_force, kOne, Check::kAny, Need::kRequired);
  a.NumList("damper_velocity_m_per_s", p.damper_velocity, kOne, Check::kAny, Need::kRequired);
  a.NumList("damper_force_n", p.damper_force, kOne, Check::kAny, Need::kRequired);
  a.Flag("damping", p.damping);
  a.Num("bump_stop_travel_mm", p.bump_stop_travel, kMm, Check::kAny);
  a.Num("bump_stop_stiffness_n_per_mm", p.bump_stop_stiffness, kNPerMm, Check::kNonNegative);
  a.Num("rebound_stop_travel_mm", p.rebound_stop_travel, kMm, Check::kAny);
  a.Num("rebound_stop_stiffness_n_per_mm", p.rebound_stop_stiffness, kNPerMm, Check::kNonNegative);
  a.Num("anti_roll_stiffness_n_per_mm", p.anti_roll_stiffness, kNPerMm, Check::kNonNegative);
  a.Num("tire_damping_n_s_per_m", p.tire_damping, kOne, Check::kNonNegative);
  a.Num("toe_arcmin", p.toe0, kArcmin, Check::kSlipAngle);
  a.Num("camber_arcmin", p.camber0, kArcmin, Check::kCamber);
  a.NumList("kinematics_travel_mm", p.kinematics_travel, kMm, Check::kAny);
  a.NumList("toe_change_arcmin", p.toe_change, kArcmin, Check::kAny);
  a.NumList("camber_change_arcmin", p.camber_change, kArcmin, Check::kAny);
  a.Num("toe_gradient_arcmin_per_mm", p.toe_gradient, kArcminPerMm, Check::kAny);
  a.Num("camber_gradient_arcmin_per_mm", p.camber_gradient, kArcminPerMm, Check::kAny);
  a.Num("toe_per_fx_arcmin_per_kn", p.toe_per_fx, kArcminPerKn, Check::kAny);
  a.Num("toe_per_fy_arcmin_per_kn", p.toe_per_fy, kArcminPerKn, Check::kAny);
  a.Num("camber_per_fx_arcmin_per_kn", p.camber_per_fx, kArcminPerKn, Check::kAny);
  a.Num("camber_per_fy_arcmin_per_kn", p.camber_per_fy, kArcminPerKn, Check::kAny);
  a.Num("inertia_mass_kg", x.inertia_mass, kOne, Check::kNonNegative);
  a.Num("drag_area_m2", x.drag_area, kOne, Check::kNonNegative);
  a.Num("air_density_kg_m3", x.air_density, kOne, Check::kNonNegative);
  a.Num("resistance_n", x.resistance, kOne, Check::kNonNegative);
  a.MaybeNum("static_travel_mm", p.static_travel, kMm, Check::kAny);
  a.Enum(
      "drive", x.drive,
      {{"force_demand", sim::AxleDrive::kForceDemand}, {"half_shaft", sim::AxleDrive::kHalfShaft}});
  a.Num("half_shaft_stiffness_nm_per_rad", x.half_shaft_stiffness, kOne, Check::kPositive);
  a.Num("half_shaft_damping_nm_s_per_rad", x.half_shaft_damping, kOne, Check::kNonNegative);
  if constexpr (A::kReading) {
    // The half-shaft drive integrates the axle's forward speed from its own mass.
    if (x.drive == sim::AxleDrive::kHalfShaft && !(x.inertia_mass > 0)) {
      a.Fail("inertia_mass_kg",
             "expected a mass > 0 with drive = \"half_shaft\" (the axle's "
             "speed follows from m dV/dt = F_x,L + F_x,R - drag)");
    }
  }
}

template <class A, class M>
void MultiAxleFields(A& a, M& m) {
  // The vehicle itself is a data file (io/vehicle_file.h), read at load time.
  a.Str("file", m.file, Need::kRequired);
  a.Enum("model", m.model,
         {{"nonlinear", vehicle::MultiAxleModel::kNonlinear},
          {"linear", vehicle::MultiAxleModel::kLinear}});
  a.Flag("compare_linear", m.compare_linear);
  a.MaybeNum("initial_toe_deg", m.initial_toe, kDeg, Check::kSlipAngle);
  a.Num("target_distance_km", m.target_distance, kKm, Check::kPositive);
}

template <class A, class C>
void CarFields(A& a, C& c) {
  // The car itself is a data file (io/vehicle_file.h ParseCarFile), read at load time.
  a.Str("file", c.file, Need::kRequired);
}

/// The driver (vehicle/driver.h); defaults there.
template <class A, class D>
void DriverFields(A& a, D& d) {
  a.Flag("speed_control", d.speed_control);  // false: no torque at all (a coast-down)
  a.Num("speed_gain_per_s", d.speed_gain, kOne, Check::kNonNegative);
  a.Num("speed_integral_gain_per_s2", d.speed_integral_gain, kOne, Check::kNonNegative);
  a.Num("speed_integral_limit_ms2", d.speed_integral_limit, kOne, Check::kNonNegative);
  a.Num("rolling_resistance_coefficient", d.rolling_resistance, kOne, Check::kNonNegative);
  a.Num("stop_speed_kmh", d.stop_speed, kKmh, Check::kNonNegative);
  a.Num("hold_torque_nm", d.hold_torque, kOne, Check::kNonNegative);
  a.Num("lateral_frequency_rad_per_s", d.lateral_frequency, kOne, Check::kPositive);
  a.Num("lateral_damping_ratio", d.lateral_damping, kOne, Check::kPositive);
  a.Num("lateral_integral_gain_per_s", d.lateral_integral_gain, kOne, Check::kNonNegative);
  a.Num("lateral_min_speed_kmh", d.lateral_min_speed, kKmh, Check::kPositive);
  a.MaybeNum("understeer_gradient_deg_per_ms2", d.understeer_gradient, kDeg, Check::kAny);
  a.Num("max_steer_deg", d.max_steer, kDeg, Check::kPositive);
}

/// UniTire lateral force (tire/unitire.h). Defaults: the crane ESTIMATE.
template <class A, class U>
void UniTireFields(A& a, U& u) {
  a.Num("reference_load_n", u.reference_load, kOne, Check::kPositive);
  a.Num("s1", u.s1, kOne, Check::kAny);
  a.Num("s2", u.s2, kOne, Check::kAny);
  a.Num("s3", u.s3, kOne, Check::kAny);
  a.Num("s4", u.s4, kOne, Check::kAny);
  a.Num("s5", u.s5, kOne, Check::kAny);
  a.Num("mu_0", u.mu_0, kOne, Check::kPositive);
  a.Num("mu_s", u.mu_s, kOne, Check::kPositive);
  a.Num("mu_1", u.mu_1, kOne, Check::kNonNegative);
  a.Num("v_m_ms", u.v_m, kOne, Check::kPositive);
}

template <class A, class R>
void RoadFields(A& a, R& r) {
  a.Enum("type", r.type,
         {{"flat", RoadType::kFlat}, {"iso8608", RoadType::kIso8608}, {"csv", RoadType::kCsv}});
  a.Enum("class", r.road_class,
         {{"A", 0}, {"B", 1}, {"C", 2}, {"D", 3}, {"E", 4}, {"F", 5}, {"G", 6}, {"H", 7}});
  a.Int("seed", r.seed, 0, std::numeric_limits<int>::max());
  a.Num("length_m", r.length, kOne, Check::kPositive);
  a.Num("step_mm", r.step, kMm, Check::kPositive);
  a.Num("coherence", r.coherence, kOne, Check::kFraction);
  a.Int("num_waves", r.num_waves, 0, kMaxGridCount);
  a.Str("file", r.file);
}

template <class A, class S>
void SimulationFields(A& a, S& s) {
  a.Num("time_step_s", s.time_step, kOne, Check::kPositive);
  a.Num("rest_time_step_s", s.rest_time_step, kOne, Check::kPositive);
  a.Num("slip_force_tolerance_n", s.slip_force_tolerance, kOne, Check::kPositive);
  a.Num("patch_time_step_s", s.patch_time_step, kOne, Check::kNonNegative);
  // The run's bounds, checked before anything is allocated (sim/run_budget.h).
  a.Num("max_memory_mb", s.max_memory_mb, kOne, Check::kPositive);
  a.Num("max_steps", s.max_steps, kOne, Check::kPositive);
}

template <class A, class O>
void OutputFields(A& a, O& o) {
  a.Str("directory", o.directory);
  a.Num("timeseries_rate_hz", o.timeseries_rate, kOne, Check::kNonNegative);  // 0 = none
  a.Flag("progress", o.progress);
}

template <class A, class P>
void ProjectionFields(A& a, P& p) {
  a.Num("target_distance_km", p.target_distance, kKm, Check::kNonNegative);
  a.Num("max_update_depth_mm", p.max_update_depth, kMm, Check::kPositive);
  a.Str("phase", p.phase);
  a.Int("num_seeds", p.num_seeds, 0, kMaxProjectionSeeds);
  a.Num("phase_length_km", p.phase_length, kKm, Check::kNonNegative);
}

template <class A, class P>
void PhaseFields(A& a, P& p) {
  a.Str("name", p.name, Need::kRequired);
  if constexpr (A::kReading) {
    if (const std::string what = NameProblemOf(p.name); !what.empty()) a.Fail("name", what);
  }
  a.Flag("rest", p.rest);
  a.Flag("report", p.report);
  a.Num("duration_s", p.duration, kOne, Check::kNonNegative);
  a.Str("profile", p.profile);
  a.Str("trace_file", p.trace_file);
  a.Num("distance_km", p.distance, kKm, Check::kNonNegative);
  a.MaybeNum("load_n", p.load, kOne, Check::kPositive);
  a.MaybeNum("speed_kmh", p.speed, kKmh, Check::kNonNegative);
  a.MaybeNum("slip_angle_deg", p.slip_angle, kDeg, Check::kSlipAngle);
  a.MaybeNum("slip_ratio", p.slip_ratio, kOne, Check::kSlipRatio);
  a.MaybeNum("camber_deg", p.camber, kDeg, Check::kCamber);
  a.MaybeNum("drive_torque_nm", p.drive_torque, kOne, Check::kAny);
  // The car's route (docs/routes.md); written back only where the phase has one.
  auto& rs = p.route_spec;
  if (A::kReading || !rs.kind.empty()) {
    a.Str("route", rs.kind);
    if constexpr (A::kReading) {
      if (!rs.kind.empty() && !OneOf(rs.kind, {"cycle", "nedc", "route_csv", "gps", "r117"})) {
        a.Fail("route",
               "expected one of \"cycle\", \"nedc\", \"route_csv\", \"gps\", "
               "\"r117\", got \"" +
                   rs.kind + "\"");
      }
    }
    const bool file = OneOf(rs.kind, {"cycle", "route_csv", "gps"});
    const bool planned = OneOf(rs.kind, {"route_csv", "gps"});
    if (A::kReading || file) a.Str("route_file", rs.file);
    if (A::kReading || rs.kind == "route_csv") a.Str("route_speed", rs.speed_mode);
    if (A::kReading || rs.kind == "gps") {
      a.MaybeNum("route_speed_limit_kmh", rs.speed_limit, kKmh, Check::kPositive);
    }
    if (A::kReading || planned) {
      a.Num("route_max_acceleration_ms2", rs.max_acceleration, kOne, Check::kPositive);
      a.Num("route_max_deceleration_ms2", rs.max_deceleration, kOne, Check::kPositive);
      a.Num("route_max_lateral_ms2", rs.max_lateral, kOne, Check::kPositive);
    }
    if (A::kReading || rs.kind == "r117") {
      a.Str("route_r117_section", rs.r117_section);
      a.Int("route_seed", rs.seed, 0, std::numeric_limits<int>::max());
      a.Num("route_length_km", rs.length, kKm, Check::kPositive);
    }
    if constexpr (A::kReading) {
      // A route key that the phase's route kind does not read is refused, not ignored.
      const auto refuse_unless = [&](std::initializer_list<std::string_view> keys, bool reads,
                                     const char* readers) {
        for (std::string_view k : keys) {
          if (!reads && a.Has(k)) {
            a.Fail(k, fmt::format("not read by route = \"{}\" (only by {}; docs/routes.md)",
                                  rs.kind, readers));
          }
        }
      };
      refuse_unless({"route_speed"}, rs.kind == "route_csv", "route_csv");
      refuse_unless({"route_speed_limit_kmh"}, rs.kind == "gps", "gps");
      refuse_unless(
          {"route_max_acceleration_ms2", "route_max_deceleration_ms2", "route_max_lateral_ms2"},
          planned, "route_csv and gps");
      refuse_unless({"route_r117_section", "route_seed", "route_length_km"}, rs.kind == "r117",
                    "r117");
      if (file && rs.file.empty())
        a.Fail("route_file", "route = \"" + rs.kind + "\" needs a route_file");
      if (!file && !rs.file.empty()) {
        a.Fail("route_file", rs.kind.empty() ? "a route_file needs route = \"cycle\", "
                                               "\"route_csv\" or \"gps\""
                                             : "route = \"" + rs.kind + "\" reads no file");
      }
      if (rs.speed_mode != "limit" && rs.speed_mode != "profile") {
        a.Fail("route_speed", "expected \"limit\" or \"profile\", got \"" + rs.speed_mode + "\"");
      }
      if (!OneOf(rs.r117_section, {"all", "urban", "rural", "motorway"})) {
        a.Fail("route_r117_section",
               "expected one of \"all\", \"urban\", \"rural\", "
               "\"motorway\", got \"" +
                   rs.r117_section + "\"");
      }
    }
  }
  if constexpr (A::kReading) {
    if (!std::isnan(p.drive_torque) && !std::isnan(p.slip_ratio)) {
      a.Fail("drive_torque_nm",
             "give either slip_ratio (imposed slip) or drive_torque_nm (torque on the wheel), "
             "not both");
    }
  }
}

constexpr std::string_view kSections =
    "scenario, tire, unitire, contact_patch, friction, rubber, thermal, wear, rig, axle, vehicle, "
    "car, driver, road, "
    "simulation, output, projection, profile, phase, sweep, emissions";

// ---- reading ------------------------------------------------------------------------------

const toml::table* SubTable(Reader& r, const toml::table& root, std::string_view name,
                            bool required) {
  const toml::node* n = root.get(name);
  if (n == nullptr) {
    if (required) {
      throw InputError(r.file(), 0, std::string(name),
                       fmt::format("missing required section [{}]", name));
    }
    return nullptr;
  }
  const toml::table* t = n->as_table();
  if (t == nullptr) {
    throw InputError(r.file(), LineOf(*n), std::string(name),
                     fmt::format("expected a section [{}], got a {}", name, TypeName(*n)));
  }
  return t;
}

template <class Fn>
void ReadSection(Reader& r, const toml::table& root, std::string_view name, bool required,
                 Fn&& fields) {
  const toml::table* t = SubTable(r, root, name, required);
  if (t == nullptr) return;  // an optional section left out: its defaults stand
  r.Enter(t, std::string(name));
  fields();
  r.Leave();
}

std::string ResolvePath(const std::string& base_dir, const std::string& p) {
  if (p.empty()) return p;
  std::filesystem::path path(p);
  if (path.is_absolute() || base_dir.empty()) return path.lexically_normal().string();
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

/// The data-directory prefix of a route file: "data:cycles/wltc_class3b.csv" names a file in the
/// external data directory (common/data_dir.h: $TIREWEAR_DATA_DIR, else the build's default),
/// whose files come from other projects and are never copied into the repository.
constexpr std::string_view kDataPrefix = "data:";

std::string ResolveDataPath(const std::string& base_dir, const std::string& p) {
  if (p.rfind(kDataPrefix, 0) == 0) {
    const std::string dir = common::DataDir(TIREWEAR_DEFAULT_DATA_DIR);
    return (std::filesystem::path(dir) / p.substr(kDataPrefix.size())).lexically_normal().string();
  }
  return ResolvePath(base_dir, p);
}

void ReadProfiles(Reader& r, const toml::table& root, Scenario& s) {
  const toml::table* profiles = SubTable(r, root, "profile", false);
  if (profiles == nullptr) return;
  for (const auto& [k, v] : *profiles) {
    const std::string path = "profile." + std::string(k.str());
    const toml::table* t = v.as_table();
    if (t == nullptr) {
      throw InputError(r.file(), LineOf(v), path, "expected a table [profile.NAME]");
    }
    ProfileConfig p;
    p.name = std::string(k.str());
    r.Enter(t, path);
    r.Str("channel", p.channel);
    ChannelUnit unit;
    try {
      unit = ParseChannelUnit(p.channel);
    } catch (const std::invalid_argument& e) {
      throw InputError(r.file(), LineOf(*t), path + ".channel", e.what());
    }
    const Unit u{unit.scale, unit.offset};
    // The channel's physical range (io/value_check.h), as for the [rig] and [[phase]] keys.
    Check range = unit.non_negative ? Check::kNonNegative : Check::kAny;
    if (unit.si_name == "slip_angle") range = Check::kSlipAngle;
    if (unit.si_name == "camber") range = Check::kCamber;
    if (unit.si_name == "slip_ratio") range = Check::kSlipRatio;
    if (unit.si_name == "temperature") range = Check::kTemperature;
    r.Num("initial", p.initial, u, range, Need::kRequired);
    r.Int("repeat", p.repeat, 1, kMaxProfileRepeat);
    r.Str("note", p.note);
    const toml::node* segs = r.Find("segments", Need::kRequired, "a list of segments");
    r.Leave();
    const toml::array* arr = segs->as_array();
    if (arr == nullptr || arr->empty()) {
      throw InputError(r.file(), LineOf(*segs), path + ".segments",
                       "expected a non-empty list of { ramp_to = X, duration_s = T } or "
                       "{ hold_s = T }");
    }
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::table* st = arr->get(i)->as_table();
      const std::string spath = fmt::format("{}.segments[{}]", path, i);
      if (st == nullptr) {
        throw InputError(r.file(), LineOf(*arr->get(i)), spath, "expected an inline table");
      }
      r.Enter(st, spath);
      ProfileSegment seg;
      if (st->contains("hold_s")) {
        seg.kind = ProfileSegment::Kind::kHold;
        r.Num("hold_s", seg.duration, kOne, Check::kPositive, Need::kRequired);
      } else {
        seg.kind = ProfileSegment::Kind::kRamp;
        r.Num("ramp_to", seg.target, u, range, Need::kRequired);
        r.Num("duration_s", seg.duration, kOne, Check::kPositive, Need::kRequired);
      }
      r.Leave("ramp_to, duration_s, hold_s");
      p.segments.push_back(seg);
    }
    s.profiles.push_back(std::move(p));
  }
}

void ReadPhases(Reader& r, const toml::table& root, Scenario& s) {
  const toml::node* n = root.get("phase");
  if (n == nullptr) {
    throw InputError(r.file(), 0, "phase", "missing required [[phase]] list (at least one phase)");
  }
  const toml::array* arr = n->as_array();
  if (arr == nullptr || arr->empty() || !arr->is_array_of_tables()) {
    throw InputError(r.file(), LineOf(*n), "phase", "expected a list of [[phase]] tables");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table* t = arr->get(i)->as_table();
    PhaseConfig p;
    r.Enter(t, fmt::format("phase[{}]", i));
    PhaseFields(r, p);
    r.Leave();
    const int line = LineOf(*t);
    const std::string key = fmt::format("phase[{}]", i);
    if (!names.insert(p.name).second) {
      throw InputError(r.file(), line, key + ".name", "duplicate phase name '" + p.name + "'");
    }
    if (!p.profile.empty() && !p.trace_file.empty()) {
      throw InputError(r.file(), line, key,
                       "give either 'profile' or 'trace_file' for a phase, not both");
    }
    const bool car = s.rig.type == RigType::kCar;
    if (car && !p.rest && p.route_spec.kind.empty()) {
      throw InputError(r.file(), line, key + ".route",
                       "a rolling phase of the car needs a route (\"cycle\", \"nedc\", "
                       "\"route_csv\", \"gps\" or \"r117\"; docs/routes.md)");
    }
    if (car && (!p.profile.empty() || !p.trace_file.empty())) {
      throw InputError(r.file(), line, key + (p.profile.empty() ? ".trace_file" : ".profile"),
                       "the car takes its speed from the phase's route, not a profile or trace");
    }
    p.route_spec.file = ResolveDataPath(s.base_dir, p.route_spec.file);
    if (!p.profile.empty()) {
      bool found = false;
      for (const auto& pr : s.profiles) found = found || pr.name == p.profile;
      if (!found) {
        throw InputError(r.file(), line, key + ".profile",
                         "no [profile." + p.profile + "] in the scenario");
      }
    }
    if (p.rest && p.duration <= 0) {
      throw InputError(r.file(), line, key + ".duration_s",
                       "a rest phase needs a positive duration_s");
    }
    if (!p.rest && p.profile.empty() && p.trace_file.empty() && p.duration <= 0 &&
        p.distance <= 0 && p.route_spec.kind.empty()) {
      throw InputError(r.file(), line, key,
                       "a rolling phase needs a profile, a trace_file, a duration_s or a "
                       "distance_km");
    }
    p.trace_file = ResolvePath(s.base_dir, p.trace_file);
    s.phases.push_back(std::move(p));
  }
}

void ValidateModels(const Scenario& s) {
  auto check = [&](const char* section, auto&& fn) {
    try {
      fn();
    } catch (const std::invalid_argument& e) {
      throw InputError(s.source, 0, section, e.what());
    }
  };
  const auto& c = s.corner;
  check("tire", [&] { c.structure.Validate(); });
  check("contact_patch", [&] { c.patch.Validate(); });
  check("friction", [&] { c.friction.Validate(); });
  check("rubber", [&] { c.rubber.Validate(); });
  if (!c.temperature_from_trace) check("thermal", [&] { c.thermal.Validate(); });
  check("wear", [&] {
    wear::WearLawParams w = c.wear_law;
    w.density = c.structure.tread_density;
    w.Validate();
  });
  check("rig", [&] { s.rig.drum.Validate(); });
  if (s.rig.type == RigType::kRearAxle) check("axle", [&] { s.rig.axle.params.Validate(); });
  if (c.tire_model == sim::TireModelKind::kUniTire) check("unitire", [&] { c.unitire.Validate(); });
  if (s.rig.road.type == RoadType::kIso8608) {
    check("road", [&] {
      road::Iso8608Params p;
      p.road_class = static_cast<road::RoadClass>(s.rig.road.road_class);
      p.length = s.rig.road.length;
      p.step = s.rig.road.step;
      p.coherence = s.rig.road.coherence;
      p.num_waves = s.rig.road.num_waves;
      p.Validate();
    });
  }
  if (s.rig.road.type == RoadType::kCsv && s.rig.road.file.empty()) {
    throw InputError(s.source, 0, "road.file", "road.type = \"csv\" needs a file");
  }
  if (!s.projection.phase.empty()) {
    bool found = false;
    for (const auto& p : s.phases) found = found || p.name == s.projection.phase;
    if (!found) {
      throw InputError(s.source, 0, "projection.phase",
                       "no phase named '" + s.projection.phase + "'");
    }
  }
  if (c.structure.VerticalStiffness(c.inflation_pressure) <= 0) {
    throw InputError(s.source, 0, "tire.vertical_stiffness_base_n_per_mm",
                     "the vertical stiffness at the inflation pressure must be > 0");
  }
  if (c.tire_model == sim::TireModelKind::kMagicFormula && c.tir_file.empty()) {
    throw InputError(s.source, 0, "tire.tir_file",
                     "tire.model = \"magic_formula\" needs a tir_file (a Magic Formula .tir)");
  }
  if (c.temperature_from_trace && c.temperature_trace_file.empty()) {
    throw InputError(s.source, 0, "thermal.trace_file",
                     "thermal.model = \"trace\" needs a trace_file (time_s,temperature_c)");
  }
}

/// A key present in the file that the scenario's rig or models do not use is an error that
/// says why (UnusedReason): silently ignoring it would let a user believe it acts.
void RefuseUnusedKeys(const toml::table& root, const Scenario& s) {
  const auto check_table = [&](const toml::table& t, std::string_view section,
                               const std::string& path) {
    for (const auto& [k, v] : t) {
      const std::string why = UnusedReason(s, section, k.str());
      if (!why.empty()) {
        throw InputError(s.source, LineOf(v), path + "." + std::string(k.str()), why);
      }
    }
  };
  if (const toml::node* road = root.get("road"); road != nullptr && road->as_table()) {
    // The whole section, when the rig runs on no road.
    const std::string why = UnusedReason(s, "road", "type");
    if (!why.empty()) throw InputError(s.source, LineOf(*road), "road", why);
  }
  for (std::string_view section :
       {"tire", "rig", "road", "friction", "thermal", "wear", "projection"}) {
    if (const toml::table* t = root.get_as<toml::table>(section)) {
      check_table(*t, section, std::string(section));
    }
  }
  if (const toml::array* phases = root.get_as<toml::array>("phase")) {
    for (std::size_t i = 0; i < phases->size(); ++i) {
      if (const toml::table* t = phases->get(i)->as_table()) {
        check_table(*t, "phase", fmt::format("phase[{}]", i));
      }
    }
  }
}

/// Depths within the tread: the end-of-life depth below the new tread, one wear step and one
/// projection update no deeper than the tread.
void CheckDepths(const toml::table& root, const Scenario& s) {
  const double tread = s.corner.structure.tread_depth;
  const auto line = [&](std::string_view section, std::string_view key) {
    const toml::table* t = root.get_as<toml::table>(section);
    const toml::node* n = t ? t->get(key) : nullptr;
    return n ? LineOf(*n) : (t ? LineOf(*t) : 0);
  };
  const auto fail = [&](std::string_view section, std::string_view key, double v_mm,
                        const char* relation) {
    throw InputError(s.source, line(section, key), fmt::format("{}.{}", section, key),
                     fmt::format("expected {} tire.tread_depth_mm = {:.6g} mm, got {:.6g} mm",
                                 relation, tread * 1e3, v_mm));
  };
  if (s.corner.min_tread_depth >= tread) {
    fail("wear", "min_tread_depth_mm", s.corner.min_tread_depth * 1e3, "a depth below");
  }
  if (s.corner.step_depth > tread) {
    fail("wear", "step_depth_mm", s.corner.step_depth * 1e3, "a depth at most");
  }
  if (s.projection.target_distance > 0 && s.projection.max_update_depth > tread) {
    fail("projection", "max_update_depth_mm", s.projection.max_update_depth * 1e3,
         "a depth at most");
  }
}

/// Refuses a run that would need more memory or steps than [simulation] max_memory_mb and
/// max_steps allow (sim/run_budget.h), naming the key that drives the size.
void CheckRunBudget(const toml::table& root, const Scenario& s) {
  const sim::RunBudget b = sim::EstimateRunBudget(s);
  const auto line = [&](const std::string& dotted) {
    const std::size_t dot = dotted.find('.');
    const toml::table* t = root.get_as<toml::table>(dotted.substr(0, dot));
    const toml::node* n = t ? t->get(dotted.substr(dot + 1)) : nullptr;
    return n ? LineOf(*n) : (t ? LineOf(*t) : 0);
  };
  const double limit_bytes = s.simulation.max_memory_mb * 1024.0 * 1024.0;
  if (b.bytes > limit_bytes) {
    std::string key = "contact_patch.num_elements";
    if (b.timeseries_bytes >= b.patch_bytes && b.timeseries_bytes >= b.road_bytes) {
      key = "output.timeseries_rate_hz";
    } else if (b.road_bytes >= b.patch_bytes) {
      key = "road.step_mm";
    } else if (s.corner.structure.num_strips >
               std::max(s.corner.patch.num_elements, s.corner.num_sectors)) {
      key = "tire.num_strips";  // it multiplies both grids
    } else if (s.corner.num_sectors > s.corner.patch.num_elements) {
      key = "wear.num_sectors";
    }
    throw InputError(
        s.source, line(key), key,
        fmt::format("the run needs about {:.1f} GB (an estimate of its state and records), above "
                    "simulation.max_memory_mb = {}",
                    b.bytes / 1e9, s.simulation.max_memory_mb));
  }
  if (b.steps > s.simulation.max_steps) {
    const std::string key =
        b.rolling_steps >= b.rest_steps ? "simulation.time_step_s" : "simulation.rest_time_step_s";
    throw InputError(s.source, line(key), key,
                     fmt::format("the run needs about {:.3g} integration steps, above "
                                 "simulation.max_steps = {:.3g}",
                                 b.steps, s.simulation.max_steps));
  }
}

/// The route of phase i of a car scenario (docs/routes.md) from its route keys.
road::Route BuildRoute(const Scenario& s, const PhaseConfig& p, std::size_t i) {
  const auto& rs = p.route_spec;
  const std::string key = fmt::format("phase[{}].route", i);
  road::DrivingLimits limits;
  limits.max_acceleration = rs.max_acceleration;
  limits.max_deceleration = rs.max_deceleration;
  limits.max_lateral = rs.max_lateral;
  road::Route route;
  try {
    if (rs.kind == "cycle") {
      route = ReadDriveCycleCsv(rs.file, key + "_file", p.name);
    } else if (rs.kind == "nedc") {
      route = road::NedcRoute();
    } else if (rs.kind == "route_csv") {
      route = ReadRouteCsvAsRoute(
          rs.file, rs.speed_mode == "profile" ? road::SpeedMode::kProfile : road::SpeedMode::kLimit,
          limits, key + "_file", p.name);
    } else if (rs.kind == "gps") {
      const bool gpx = std::filesystem::path(rs.file).extension() == ".gpx";
      const std::vector<road::GpsSample> samples =
          gpx ? ReadGpx(rs.file, key + "_file") : ReadGpsCsv(rs.file, key + "_file");
      const bool timed = !samples.empty() && samples.front().time_s.has_value();
      if (!timed && std::isnan(rs.speed_limit)) {
        throw InputError(s.source, 0, fmt::format("phase[{}].route_speed_limit_kmh", i),
                         "the GPS track " + rs.file +
                             " has no times: give route_speed_limit_kmh (the speed is then "
                             "planned under it)");
      }
      road::DistanceProfile limit;
      if (!timed) {
        limit.distance = {0.0, 1e9};
        limit.speed = {rs.speed_limit, rs.speed_limit};
        limit.curvature = {0.0, 0.0};
        limit.grade = {0.0, 0.0};
      }
      route = road::RouteFromGps(p.name, samples, {}, timed ? nullptr : &limit,
                                 road::SpeedMode::kLimit, limits, rs.file);
    } else if (rs.kind == "r117") {
      // The section sequence: 30 % urban-like, 30 % rural-like, 40 % motorway-like by distance
      // (UN R117 Annex 10: motorway-like more than 35 %, urban-like more than 25 %).
      road::R117Options o;
      o.seed = static_cast<std::uint64_t>(rs.seed);
      using K = road::R117SectionKind;
      o.kinds = {K::kUrban, K::kRural, K::kMotorway, K::kRural, K::kUrban, K::kMotorway};
      o.lengths_m.clear();
      for (double share : {0.15, 0.15, 0.20, 0.15, 0.15, 0.20})
        o.lengths_m.push_back(share * rs.length);
      const road::R117Route r117 = road::GenerateR117Route(o);
      if (rs.r117_section == "all") {
        route = r117.whole;
      } else {
        std::vector<road::Route> parts;
        for (const auto& sec : r117.sections) {
          if (rs.r117_section == road::R117SectionKindName(sec.kind)) parts.push_back(sec.route);
        }
        route = road::JoinRoutes(parts);
      }
      route.name = p.name;
      route.source = fmt::format("UN R117 Annex 10 route generator, seed {}, {} km, {}", rs.seed,
                                 rs.length / 1e3, rs.r117_section);
    }
    route.Validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(s.source, 0, key, e.what());
  }
  return route;
}

/// Reads every file the scenario names, once, into the scenario (the simulation opens none).
void LoadFiles(Scenario& s) {
  for (auto& p : s.phases) {
    if (!p.trace_file.empty()) {
      p.trace =
          ReadTraceCsv(p.trace_file, fmt::format("phase[{}].trace_file", &p - s.phases.data()));
    }
  }
  if (s.corner.temperature_from_trace) {
    s.corner.temperature_trace =
        ReadTraceCsv(s.corner.temperature_trace_file, "thermal.trace_file");
    if (!s.corner.temperature_trace.HasChannel("temperature")) {
      throw InputError(s.corner.temperature_trace_file, 0, "thermal.trace_file",
                       "expected a column temperature_c (or temperature_k) in the trace");
    }
  }
  if (s.corner.tire_model == sim::TireModelKind::kMagicFormula) {
    s.corner.tir = ReadTirFile(s.corner.tir_file, "tire.tir_file");
  }
  if (s.rig.type == RigType::kMultiAxle) {
    const vehicle::VehicleSpec v = ReadVehicleFile(s.rig.multi_axle.file, "vehicle.file");
    s.rig.multi_axle.vehicle = v.params;
    s.rig.multi_axle.steering_ratio = v.steering_ratio;
  }
  if (s.rig.type == RigType::kCar) {
    const std::string car_key = s.rig.car.file.empty() ? "car" : "car.file";
    s.rig.car.vehicle = ReadCarFile(s.rig.car.file, car_key);
    try {
      s.rig.car.driver.Validate();
    } catch (const std::invalid_argument& e) {
      throw InputError(s.source, 0, "driver", e.what());
    }
    for (std::size_t i = 0; i < s.phases.size(); ++i) {
      PhaseConfig& p = s.phases[i];
      if (p.rest || p.route_spec.kind.empty()) continue;
      p.route = std::make_shared<const road::Route>(BuildRoute(s, p, i));
    }
  }
  if (s.rig.road.type == RoadType::kCsv) {
    s.rig.road.measured =
        std::make_shared<const road::RoadProfile>(ReadRoadCsv(s.rig.road.file, "road.file"));
  }
}

}  // namespace

Scenario ParseScenario(std::string_view text, const std::string& source,
                       const std::string& base_dir) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(source, 0, "", "empty scenario file: expected TOML sections");
  }
  const toml::table root = ParseToml(text, source);
  Scenario s;
  s.source = source;
  s.base_dir = base_dir;
  Reader r(source);
  r.KeepNotes(text, &s.notes);

  // [sweep] is read by io/sweep_file.h.
  static const std::set<std::string> known = {
      "scenario",   "tire",    "unitire", "contact_patch", "friction", "rubber",     "thermal",
      "wear",       "rig",     "axle",    "vehicle",       "road",     "simulation", "output",
      "projection", "profile", "phase",   "sweep",         "car",      "driver",     "emissions"};
  for (const auto& [k, v] : root) {
    if (!known.count(std::string(k.str()))) {
      throw InputError(source, LineOf(v), std::string(k.str()),
                       fmt::format("unknown section (known: {})", kSections));
    }
  }

  ReadSection(r, root, "scenario", true, [&] { ScenarioFields(r, s); });
  ReadSection(r, root, "tire", true, [&] { TireFields(r, s.corner); });
  ReadSection(r, root, "unitire", false, [&] { UniTireFields(r, s.corner.unitire); });
  if (s.corner.tire_model != sim::TireModelKind::kUniTire && root.contains("unitire")) {
    throw InputError(source, LineOf(*root.get("unitire")), "unitire",
                     "a [unitire] section needs tire.model = \"unitire\"");
  }
  ReadSection(r, root, "contact_patch", false, [&] { PatchFields(r, s.corner); });
  ReadSection(r, root, "friction", false, [&] { FrictionFields(r, s.corner.friction); });
  ReadSection(r, root, "rubber", true, [&] { RubberFields(r, s.corner); });
  ReadSection(r, root, "thermal", true, [&] { ThermalFields(r, s.corner); });
  ReadSection(r, root, "wear", true, [&] { WearFields(r, s.corner); });
  ReadSection(r, root, "rig", true, [&] { RigFields(r, s.rig); });
  const bool multi = s.rig.type == RigType::kMultiAxle;
  ReadSection(r, root, "vehicle", multi, [&] { MultiAxleFields(r, s.rig.multi_axle); });
  if (!multi && root.contains("vehicle")) {
    throw InputError(source, LineOf(*root.get("vehicle")), "vehicle",
                     "a [vehicle] section needs rig.type = \"multi_axle\"");
  }
  const bool car = s.rig.type == RigType::kCar;
  ReadSection(r, root, "car", car, [&] { CarFields(r, s.rig.car); });
  ReadSection(r, root, "driver", false, [&] { DriverFields(r, s.rig.car.driver); });
  for (const char* section : {"car", "driver"}) {
    if (!car && root.contains(section)) {
      throw InputError(source, LineOf(*root.get(section)), section,
                       fmt::format("a [{}] section needs rig.type = \"car\"", section));
    }
  }
  const bool axle = s.rig.type == RigType::kRearAxle;
  ReadSection(r, root, "axle", axle, [&] { AxleFields(r, s.rig.axle); });
  ReadSection(r, root, "road", false, [&] { RoadFields(r, s.rig.road); });
  if (!axle && root.contains("axle")) {
    throw InputError(source, LineOf(*root.get("axle")), "axle",
                     "an [axle] section needs rig.type = \"rear_axle\"");
  }
  ReadSection(r, root, "simulation", false, [&] { SimulationFields(r, s.simulation); });
  ReadSection(r, root, "output", false, [&] { OutputFields(r, s.output); });
  ReadSection(r, root, "projection", false, [&] { ProjectionFields(r, s.projection); });
  ReadEmissionsSection(root, source, &s.emissions);  // io/emissions_section.h
  ReadProfiles(r, root, s);
  ReadPhases(r, root, s);

  s.corner.wear_law.density = s.corner.structure.tread_density;
  s.corner.temperature_trace_file = ResolvePath(base_dir, s.corner.temperature_trace_file);
  s.corner.tir_file = ResolvePath(base_dir, s.corner.tir_file);
  s.rig.road.file = ResolvePath(base_dir, s.rig.road.file);
  s.rig.multi_axle.file = ResolvePath(base_dir, s.rig.multi_axle.file);
  s.rig.car.file = ResolvePath(base_dir, s.rig.car.file);
  if (s.output.directory.empty()) s.output.directory = "results/" + s.name;
  RefuseUnusedKeys(root, s);
  CheckDepths(root, s);
  ValidateModels(s);
  LoadFiles(s);
  CheckRunBudget(root, s);
  return s;
}

std::string PathNameProblem(std::string_view name) { return NameProblemOf(name); }

Scenario ReadScenarioFile(const std::string& path) {
  const std::string base = std::filesystem::path(path).parent_path().string();
  return ParseScenario(ReadScenarioText(path), path, base);
}

std::string WriteScenario(const Scenario& s_in) {
  Scenario s = s_in;  // the field lists take non-const references
  Writer w(s);
  w.Raw(
      "# Fully resolved tirewear scenario: every default filled in, only the keys that the\n"
      "# scenario's rig and models use, each after a comment with its description and unit.\n"
      "# SI values converted back to the units named in each key. The output directory is\n"
      "# left unset (commented out).\n");
  w.Enter("scenario");
  ScenarioFields(w, s);
  w.Enter("tire");
  TireFields(w, s.corner);
  if (s.corner.tire_model == sim::TireModelKind::kUniTire) {
    w.Enter("unitire");
    UniTireFields(w, s.corner.unitire);
  }
  w.Enter("contact_patch");
  PatchFields(w, s.corner);
  w.Enter("friction");
  FrictionFields(w, s.corner.friction);
  w.Enter("rubber");
  RubberFields(w, s.corner);
  w.Enter("thermal");
  ThermalFields(w, s.corner);
  w.Enter("wear");
  WearFields(w, s.corner);
  w.Enter("rig");
  RigFields(w, s.rig);
  if (s.rig.type == RigType::kRearAxle) {
    w.Enter("axle");
    AxleFields(w, s.rig.axle);
  }
  if (s.rig.type == RigType::kMultiAxle) {
    w.Enter("vehicle");
    MultiAxleFields(w, s.rig.multi_axle);
  }
  if (s.rig.type == RigType::kCar) {
    w.Enter("car");
    CarFields(w, s.rig.car);
    w.Enter("driver");
    DriverFields(w, s.rig.car.driver);
  }
  if (s.rig.type == RigType::kRearAxle) {  // only the rear axle runs on a road
    w.Enter("road");
    RoadFields(w, s.rig.road);
  }
  w.Enter("simulation");
  SimulationFields(w, s.simulation);
  w.Enter("output");
  OutputFields(w, s.output);
  w.Enter("projection");
  ProjectionFields(w, s.projection);
  w.Raw(WriteEmissionsSection(s.emissions));
  for (auto& p : s.profiles) {
    w.Enter("profile." + p.name);
    ChannelUnit unit = ParseChannelUnit(p.channel);
    const Unit u{unit.scale, unit.offset};
    w.Str("channel", p.channel);
    w.Num("initial", p.initial, u, Check::kAny);
    w.Int("repeat", p.repeat, 1, kMaxProfileRepeat);
    w.Str("note", p.note);
    std::string segs = "segments = [\n";
    for (const auto& seg : p.segments) {
      if (seg.kind == ProfileSegment::Kind::kHold) {
        segs += fmt::format("  {{ hold_s = {} }},\n", Writer::Number(seg.duration));
      } else {
        segs += fmt::format("  {{ ramp_to = {}, duration_s = {} }},\n",
                            Writer::Number((seg.target - u.offset) / u.scale),
                            Writer::Number(seg.duration));
      }
    }
    w.Raw(segs + "]\n");
  }
  for (std::size_t i = 0; i < s.phases.size(); ++i) {
    w.EnterPhase(i);
    PhaseFields(w, s.phases[i]);
  }
  return w.text();
}

}  // namespace tirewear::io
