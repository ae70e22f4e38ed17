#pragma once
// Scenario files in TOML (toml++). One list of fields per section (scenario_file.cc) serves
// both directions: reading (checks, unit conversion to SI, unknown-key detection) and writing
// (the fully resolved scenario with every default filled in, `tirewear run --dump-scenario`).
// Every error is an io::InputError naming the file, the line, the key and what was expected.

#include <string>
#include <string_view>

#include "tirewear/sim/scenario.h"

namespace tirewear::io {

using sim::AxleConfig;
using sim::CornerConfig;
using sim::kUnset;
using sim::MultiAxleConfig;
using sim::OutputConfig;
using sim::PhaseConfig;
using sim::ProfileConfig;
using sim::ProjectionConfig;
using sim::RigConfig;
using sim::RigType;
using sim::RoadConfig;
using sim::RoadType;
using sim::Scenario;
using sim::SimulationConfig;

/// Parses scenario text. `source` names it in messages; relative paths in it resolve against
/// `base_dir`. Throws InputError.
Scenario ParseScenario(std::string_view text, const std::string& source,
                       const std::string& base_dir);
/// Reads a scenario file (base_dir = the file's directory). Throws InputError.
Scenario ReadScenarioFile(const std::string& path);
/// Why `name` cannot be a scenario, sweep, case or phase name that forms a path (empty, a '/'
/// or '\\', "..", a leading '.', a control character), or "" when it can.
std::string PathNameProblem(std::string_view name);
/// Writes the resolved scenario as TOML (file units, every field present). Parsing the
/// result gives back the same scenario.
std::string WriteScenario(const Scenario& scenario);

}  // namespace tirewear::io
