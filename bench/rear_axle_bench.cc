// Rear-axle speed: the 35 s maneuver of scenarios/rear_axle_series.toml (class C road, 1 kHz
// suspension step, 200 Hz contact patch, two 22 x 25 patches) as simulated seconds per wall
// second on one core; and sweep throughput (the 11-case toe sweep) on 1 and 2 threads as cases
// per minute.
#include <benchmark/benchmark.h>

#include "tirewear/io/scenario_file.h"
#include "tirewear/io/sweep_file.h"
#include "tirewear/jobs/sweep.h"
#include "tirewear/sim/runner.h"

namespace {

void BM_RearAxleManeuver(benchmark::State& state) {
  tirewear::sim::Scenario s =
      tirewear::io::ReadScenarioFile(TIREWEAR_SOURCE_DIR "/scenarios/rear_axle_series.toml");
  // The 35 s maneuver alone: the converged multi-seed projection (about a minute) is off.
  s.projection.num_seeds = 0;
  s.projection.phase_length = 0.0;
  // Patch every step when the argument is 0 (the 1 kHz reference), else the scenario's rate.
  if (state.range(0) == 0) s.simulation.patch_time_step = 0.0;
  tirewear::sim::RunOptions opt;
  opt.record_timeseries = false;
  double simulated = 0.0;
  for (const auto& p : s.phases) simulated += p.rest ? p.duration : 0.0;
  const tirewear::sim::RunResult once = tirewear::sim::RunScenario(s, opt);
  for (const auto& p : once.phases) simulated += p.duration;
  for (auto _ : state) {
    tirewear::sim::RunResult r = tirewear::sim::RunScenario(s, opt);
    benchmark::DoNotOptimize(r.tires);
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(simulated, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RearAxleManeuver)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ToeSweep(benchmark::State& state) {
  const std::string path = TIREWEAR_SOURCE_DIR "/scenarios/rear_axle_toe_sweep.toml";
  const tirewear::io::SweepSpec spec = tirewear::io::ReadSweepFile(path);
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    tirewear::jobs::SweepResult r = tirewear::jobs::RunSweep(spec, TIREWEAR_SOURCE_DIR "/scenarios",
                                                             path, threads, /*output_dir=*/"");
    benchmark::DoNotOptimize(r.best);
  }
  state.counters["cases_per_min"] = benchmark::Counter(
      60.0 * static_cast<double>(spec.cases.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ToeSweep)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
