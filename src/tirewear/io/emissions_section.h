#pragma once
// The scenario's optional [emissions] section (wear/emissions.h): the airborne share of the
// abrasion, its PM size fractions and the EMEP/EEA Tier 2 category reported beside the
// simulated figures (sim/abrasion.h). Every key is optional; left out, the defaults of
// wear::EmissionParams stand (their sources are there).
//
//   [emissions]
//   airborne_fraction = 0.0973    # [-] in [0, 1], share of the abraded mass that is airborne
//   pm10_fraction = 0.6           # [-] of the airborne mass; pm0_1 <= pm1 <= pm2_5 <= pm10
//   pm2_5_fraction = 0.42
//   pm1_fraction = 0.06
//   pm0_1_fraction = 0.048
//   emep_vehicle = "passenger_car"  # or light_duty_truck, two_wheeler, heavy_duty
//   emep_tsp_mg_per_km = 10.7     # [mg/km] >= 0 (default: the category's)
//   axles = 2                     # heavy_duty only: N_axle in [1, 20]
//   load_factor = 0.5             # heavy_duty only: LF in [0, 1]
//
// Bad input throws InputError naming the file, the line and the key ("emissions.KEY").

#include <toml++/toml.h>

#include <string>

#include "tirewear/wear/emissions.h"

namespace tirewear::io {

/// Reads root's [emissions] (if any) into *p. `source` names the file in messages.
void ReadEmissionsSection(const toml::table& root, const std::string& source,
                          wear::EmissionParams* p);

/// The [emissions] section as the scenario writer emits it (a leading blank line, the header,
/// each key after a comment with its description).
std::string WriteEmissionsSection(const wear::EmissionParams& p);

}  // namespace tirewear::io
