#pragma once
// The abrasion index of UN Regulation 117, Annex 10 (convoy method): the candidate tyre and
// the reference tyre run the same route with the same driving (in the convoy, vehicles one
// behind the other on public roads); each set is weighed before and after, and the index is the
// candidate's abrasion rate over the reference's.
//
// The rate is the abrasion rate R117 defines, mass loss per km over the tyre's test load in
// tonnes (mg/km/t): R117 normalises by the test load because the candidate and the reference
// tyres need not share a load index (each vehicle is loaded to a share of its tyres' load
// index), so mg/km/t compares tyres of different capacity on the same route. Where a rig gives
// no static loads (sim/abrasion.h) the index falls back to mg/km, and says so.
//
// Here the two runs are simulations of two scenarios; they must describe the same test: the
// same phases (names, kinds, durations, distances, imposed values, traces, profiles and
// routes) -- otherwise the index compares two tests, not two tyres, and is refused.
//
// Per vehicle, per axle (wheels named PREFIX_left / PREFIX_right grouped as PREFIX) and per
// tire (wheels matched by name).

#include <string>
#include <vector>

#include "tirewear/sim/runner.h"
#include "tirewear/sim/scenario.h"

namespace tirewear::jobs {

struct AbrasionIndexEntry {
  std::string name;        ///< "vehicle", an axle prefix, or a wheel name
  double candidate = 0.0;  ///< rate [mg/km/t or mg/km]
  double reference = 0.0;
  double index = 0.0;  ///< candidate / reference
};

struct AbrasionIndexResult {
  bool per_tonne = true;  ///< rates in mg/km/t (R117); false: mg/km (no static loads)
  AbrasionIndexEntry vehicle;
  std::vector<AbrasionIndexEntry> axles;
  std::vector<AbrasionIndexEntry> tires;
};

/// Refuses (io::InputError naming the candidate's file and the first key that differs, e.g.
/// "phase[1].duration_s", "profile.urban.segments", "phase[0].route") two scenarios whose
/// phases, profiles or routes differ, or whose rigs differ in type or wheel count.
void CheckSameTest(const sim::Scenario& candidate, const sim::Scenario& reference);

/// The index of two runs of the same test. Throws io::InputError (naming `candidate_source`)
/// when the reference wore nothing or the wheels do not match.
AbrasionIndexResult AbrasionIndex(const sim::RunResult& candidate, const sim::RunResult& reference,
                                  const std::string& candidate_source);

/// The index as JSON (abrasion_index.json) and as the table printed on stdout.
std::string AbrasionIndexJson(const AbrasionIndexResult& r, const std::string& candidate,
                              const std::string& reference);
std::string AbrasionIndexTable(const AbrasionIndexResult& r);

}  // namespace tirewear::jobs
