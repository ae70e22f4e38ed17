#pragma once
// The size of a run before it starts: an ESTIMATE of the memory its state and records take and
// the number of integration steps it makes, computed in double arithmetic from the scenario
// alone (no integer overflow is possible: 1e8 elements x 22 strips x 32 bytes is 7e10, a
// double). io/scenario_file.cc compares it with [simulation] max_memory_mb and max_steps after
// reading, so that a scenario beyond them is refused (exit 2) before anything is allocated,
// naming the key that drives the size and the bound.
//
// What is counted (the arrays that grow with the inputs; fixed-size members are left out):
//   patch state per wheel corner (tire/contact_patch.h ContactPatchOutputs: 4 doubles per
//     element of the N_y x N_x grid and 1 per strip; wear/tread_state.h: 3 doubles per cell of
//     the N_y x N_s depth map and 2 per strip; sim/wheel_corner.h: 2 per strip), times the
//     rig's wheels (1 on the drum and flat track, 2 on the rear axle, 2 per axle on the n-axle
//     vehicle; its linear comparison keeps a few whole-patch tallies, not counted);
//   the time series (sim/runner.h RunResult): rolling seconds x timeseries_rate_hz rows of
//     (1 + the rig's channels) doubles, plus the row's phase name (a std::string, 32 bytes);
//   the ISO 8608 road (road/iso8608.h): length / step samples on 2 tracks, 8 bytes each.
// Steps: each rolling phase makes ceil(duration / time_step_s) steps (a distance phase lasts
// distance / speed; a profile its segments times repeat; a trace its end time), each rest
// phase ceil(duration / rest_time_step_s). A projection scales wear and adds no steps.

#include <string>

#include "tirewear/sim/scenario.h"

namespace tirewear::sim {

struct RunBudget {
  double bytes = 0.0;  ///< estimated memory of the run's state and records [bytes]
  double steps = 0.0;  ///< integration steps, rolling and rest [-]
  // The parts (their sum is bytes, resp. steps), to name the key that drives the total.
  double patch_bytes = 0.0;       ///< patch and tread state of every wheel corner [bytes]
  double timeseries_bytes = 0.0;  ///< the recorded time series [bytes]
  double road_bytes = 0.0;        ///< the generated ISO 8608 road [bytes]
  double rolling_steps = 0.0;     ///< steps of the rolling phases [-]
  double rest_steps = 0.0;        ///< steps of the rest phases [-]
  double wheels = 0.0;            ///< wheel corners the rig simulates [-]
};

/// The estimate for scenario s (read, its files loaded). Never throws; a phase whose duration
/// cannot be known here (a distance phase without a positive speed) counts 0 steps and is
/// refused later by the runner.
RunBudget EstimateRunBudget(const Scenario& s);

}  // namespace tirewear::sim
