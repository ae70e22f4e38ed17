#pragma once
// Results as named figures, the same for every rig, in the units of summary.json: what sweeps,
// calibration, reports and the Python module read, in memory, without parsing files back.
//
// Names: [<wheel>.]<owner>.<field>
//   <wheel>  a rig wheel's name ("tire", "left", "axle1_left", ...); no prefix = all_tires, the
//            sum over the wheels (masses, energies and counts add; distance and duration are
//            the rig's; temperatures: mean of the wheels' means, extremes over all wheels);
//   <owner>  a reported phase's name, "total" (the reported phases), "projection" (with a
//            [projection]), or, for the n-axle vehicle, "lateral_wear" (the whole-patch wear
//            scaled to the target distance), or "abrasion_figures" (sim/abrasion.h: mg/km, mg/km/t,
//            depth per 10,000 km, life, particles; the vehicle's with the EMEP Tier 2 factor);
//   <field>  PhaseFields / ProjectionFields below, or lateral_wear's mass_g, height_mm,
//            friction_energy_j (per wheel) and total_mass_g (no wheel prefix).

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tirewear/sim/runner.h"

namespace tirewear::sim {

struct Field {
  std::string_view name;  ///< with its unit ("mass_loss_g")
  double value = 0.0;
  bool integer = false;  ///< a count (written as an integer)
  bool flag = false;     ///< a yes/no (1 or 0)
};

/// A phase's (or total's) figures in summary.json order and units.
std::vector<Field> PhaseFields(const PhaseSummary& p);
/// A projection's figures in summary.json order and units (limited_by_tread_depth: flag).
std::vector<Field> ProjectionFields(const ProjectionResult& p);

/// Every figure of a run: all_tires first (phases, total, projection), then each wheel's, then
/// the vehicle's lateral wear, then the abrasion figures (vehicle, then each wheel).
std::vector<std::pair<std::string, double>> Figures(const RunResult& r);

}  // namespace tirewear::sim
