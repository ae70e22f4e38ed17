#pragma once
// Vehicle files: an n-axle vehicle (vehicle/vehicle_spec.h, vehicle/multi_axle.h) as TOML.
// The unit is in every key and is converted to SI once, here; every value is range-checked
// after conversion (non-finite values rejected), unknown keys and sections, missing required
// keys and bad combinations are InputErrors naming the file, the line and the key, and the
// result is checked once more by MultiAxleParams::Validate(), whose message is reported
// against the [[axle]] (or [vehicle]) table and the key it came from. Full reference, with
// every key, unit and default: docs/vehicle_file.md. In brief:
//
//   [vehicle]                                # required
//   name = "crane"                           # optional; default: the file name's stem
//   mass_kg = 72000.0                        # m, required, > 0
//   sprung_mass_kg = 65100.0                 # m_b, optional; default: m - sum unsprung_mass_kg
//   yaw_inertia_kg_m2 = 1.05e6               # I_z, whole vehicle about the CG, required, > 0
//   pitch_inertia_kg_m2 = 9.5e5              # I_22, sprung body, required, >= 0
//   roll_inertia_kg_m2 = 8.0e4               # I_11, sprung body about its CG, required, > 0
//   inertia_xz_kg_m2 = 1.0e4                 # I_13, optional; default 0
//   sprung_cg_height_mm = 1050.0             # h, sprung CG over the roll axis, required, >= 0
//   roll_axis_height_mm = 750.0              # h_a0, required, >= 0
//   steering_centre_mm = -200.0              # x_s from the CG, + forward; required when an
//                                            # axle steers follow, low_speed or mid_speed;
//                                            # default 0
//   steering_ratio = 1.0                     # steering-wheel / axle-1 angle, optional, > 0
//   toe_force_convention = "mirrored"        # how toe_per_fy reads F: "mirrored" (each
//                                            # wheel's outward force, default) or
//                                            # "vehicle_axes" (F_Y, y left, on both wheels)
//   low_speed_fade_kmh = [10.0, 30.0]        # [u_a, u_b], optional (default: these)
//   mid_speed_fade_kmh = [40.0, 60.0]        # [u_c, u_d], optional (default: these)
//   cg_from_front_mm = 4875.0                # only with distance_from_front_mm; default:
//                                            # the axles' mean distance
//   roll_stiffness_n_m_per_rad = 1.2e6       # K_phi >= 0 } both, or a [vehicle.roll]
//   roll_damping_n_m_s_per_rad = 1.0e5       # C_phi >= 0 } section, never both
//
//   [vehicle.roll]                           # K_phi, C_phi from springs (eqs. 13, 20-23)
//   spring = "hydro_pneumatic"               # the only law so far
//   spring_spacing_mm = 1700.0               # B_K > 0
//   damper_spacing_mm = 1700.0               # B_C > 0
//
//   [[axle]]                                 # 2 to 10 tables, front to rear
//   x_mm = 4875.0                            # X_i from the CG, + forward; or
//                                            # distance_from_front_mm on every axle
//   track_mm = 2500.0                        # B_w,i, required, > 0
//   steer_mode = "front"                     # front | follow | low_speed | mid_speed | fixed
//   roll_steer = 0.0                         # E_i [rad/rad], optional; default 0
//   unsprung_mass_kg = 1150.0                # m_i, required, >= 0
//   unsprung_yaw_inertia_kg_m2 = 1000.0      # I_zz,i, required, >= 0
//   unsprung_cg_height_mm = 700.0            # R_i, required, >= 0
//   roll_center_height_mm = 750.0            # h_a,i, required, >= 0
//   roll_share = 0.5                         # w_i in [0, 1], on every axle or none (1/n)
//   static_load_n = 117679.8                 # F_z0,i > 0, on every axle or none (default:
//                                            # StaticAxleLoads, equal springs)
//   toe_deg = 0.208                          # g_i, + toe-in; number or [left, right];
//                                            # or toe_arcmin (not both); default 0
//   toe_per_fy_deg_per_n = [1.458e-5, 1.933e-5]   # t_iL, t_iR per wheel force (as
//                                            # toe_force_convention reads it);
//                                            # or toe_per_fy_arcmin_per_kn; default 0
//   drive_share = 0.5                        # optional, in [0, 1]; sum 1 when given
//   brake_share = 0.5                        # optional, in [0, 1]; sum 1 when given
//   spring_travel_mm, spring_force_n, damper_velocity_m_per_s, damper_force_n,
//   kinematics_travel_mm, toe_change_arcmin, camber_change_arcmin, camber_arcmin,
//   toe_per_fx_arcmin_per_kn, camber_per_fx_arcmin_per_kn, camber_per_fy_arcmin_per_kn
//                                            # optional, as the rear axle's [axle] keys
//
// Keys in messages are "vehicle.mass_kg", "vehicle.roll.spring", "axle[2].track_mm" (the
// [[axle]] tables counted from 0, as TOML indexes them) and "axle[].static_load_n" for a
// condition on all axles together. Reference files: scenarios/vehicles/*.toml.

#include <string>
#include <string_view>

#include "tirewear/vehicle/passenger_car.h"
#include "tirewear/vehicle/vehicle_spec.h"

namespace tirewear::io {

/// Reads a vehicle from TOML `text`; `source` names it in messages (a file path) and becomes
/// VehicleSpec::source. The result has passed MultiAxleParams::Validate(). Throws InputError
/// "<source>:<line>: key '<key>': <what was expected>, got <what was found>".
vehicle::VehicleSpec ParseVehicle(std::string_view text, const std::string& source);

/// Reads the vehicle file at `path` (ParseVehicle with source = path) by io::ReadInputFile (a
/// regular file of at most kTomlFileLimitBytes); `key` is the scenario key that named it
/// ("vehicle.file"), "" when none. Throws InputError "<path>: cannot open vehicle file" when
/// there is no such file, and ReadInputFile's errors otherwise.
vehicle::VehicleSpec ReadVehicleFile(const std::string& path, const std::string& key = "");

/// A two-axle passenger car (vehicle/passenger_car.h) from a car file: one [car] table with the
/// unit in every key (docs/passenger_car.md lists them; scenarios/vehicles/c_segment_car.toml is
/// the reference). Unknown keys and sections, missing required keys and values out of range are
/// InputErrors naming the file, the line and the key ("car.mass_kg"); the result has passed
/// CarParams::Validate().
vehicle::CarParams ParseCarFile(std::string_view text, const std::string& source);
/// ParseCarFile of the file at `path`, read by io::ReadInputFile; `key` names the scenario key.
vehicle::CarParams ReadCarFile(const std::string& path, const std::string& key = "");

}  // namespace tirewear::io
