// Passenger-car tire life (issue 12, speed): scenarios/passenger_car_r117_life.toml, the car on
// the 60 km generated R117 route fast-forwarded to 40,000 km with tread feedback (the route
// driven again on the worn tread after each scaled update), at the scenario's update bound
// max_update_depth_mm = 1.0 and at half of it. Reports wall time per projection and, as
// counters, the projected mass [g], the number of updates, and the relative difference of the
// mass from the half-bound run (the issue asks under 60 s and within 2 %).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "tirewear/io/scenario_file.h"
#include "tirewear/sim/runner.h"

namespace {

tirewear::sim::Scenario Life(double bound_mm) {
  tirewear::sim::Scenario s = tirewear::io::ReadScenarioFile(
      std::string(TIREWEAR_SOURCE_DIR) + "/scenarios/passenger_car_r117_life.toml");
  s.projection.max_update_depth = bound_mm * 1e-3;
  s.output.progress = false;
  s.output.timeseries_rate = 0.0;
  return s;
}

double Mass(const tirewear::sim::Scenario& s, int* updates) {
  tirewear::sim::RunOptions o;
  o.record_timeseries = false;
  const tirewear::sim::RunResult r = tirewear::sim::RunScenario(s, o);
  *updates = r.projection.updates;
  return r.projection.mass_loss;
}

void BM_CarLife40000km(benchmark::State& state) {
  const double bound = 1e-3 * static_cast<double>(state.range(0));  // [mm]
  const tirewear::sim::Scenario s = Life(bound);
  double mass = 0.0;
  int updates = 0;
  for (auto _ : state) mass = Mass(s, &updates);
  state.counters["mass_g"] = mass * 1e3;
  state.counters["updates"] = updates;
  state.counters["bound_mm"] = bound;
  if (state.range(0) == 1000) {
    int half_updates = 0;
    const double half = Mass(Life(0.5 * bound), &half_updates);
    state.counters["rel_diff_to_half_bound"] = std::abs(mass - half) / half;
  }
}
BENCHMARK(BM_CarLife40000km)->Arg(1000)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
