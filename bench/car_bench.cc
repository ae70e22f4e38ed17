// Passenger-car speed (issue 12): the car of sim/rigs/car_rig.h with four brush tires
// (PassengerTireEstimate) and its driver on the WLTC class 3b (1800 s, from the data
// directory's cycles/wltc_class3b.csv; where it is absent a WLTC-like 1800 s trace of
// stop-and-go micro-trips to 50, 75, 100 and 130 km/h is synthesised here), as simulated
// seconds per wall second on one core, no time series. Arguments: time step [ms], strips,
// elements per strip (the car's default: 20 ms, 8 x 12).
#include <benchmark/benchmark.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "tirewear/common/data_dir.h"
#include "tirewear/sim/rigs/car_rig.h"
#include "tirewear/sim/runner.h"

namespace {

std::shared_ptr<tirewear::road::Route> Wltc() {
  auto r = std::make_shared<tirewear::road::Route>();
  r->name = "wltc_class3b";
  const std::string path =
      tirewear::common::DataFile("cycles/wltc_class3b.csv", TIREWEAR_DEFAULT_DATA_DIR);
  if (!path.empty()) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::istringstream row(line);
      double t = 0, v = 0;
      char comma = 0;
      if (row >> t >> comma >> v) {
        r->time.push_back(t);
        r->speed.push_back(v / 3.6);
      }
    }
    r->source = path;
    return r;
  }
  // WLTC-like: micro-trips (stand 10 s, accelerate at ~1 m/s^2, cruise, brake at ~1 m/s^2).
  r->source = "synthesised";
  double t = 0.0;
  const double peaks[] = {50, 75, 100, 130, 50, 75};
  r->time.push_back(0.0);
  r->speed.push_back(0.0);
  for (int k = 0; t < 1800.0; ++k) {
    const double v = peaks[k % 6] / 3.6, ramp = v / 1.0, cruise = 120.0;
    for (double dt : {10.0, ramp, cruise, ramp}) {
      t += dt;
      r->time.push_back(t);
    }
    r->speed.insert(r->speed.end(), {0.0, v, v, 0.0});
  }
  return r;
}

void BM_CarWltc(benchmark::State& state) {
  tirewear::sim::Scenario s;
  s.name = "car_bench";
  s.corner = tirewear::sim::PassengerTireEstimate();
  s.corner.wear_law.power_law_k1 = 3.72108e-12;  // wear on, as a real run
  s.corner.structure.num_strips = static_cast<int>(state.range(1));
  s.corner.patch.num_elements = static_cast<int>(state.range(2));
  s.rig.type = tirewear::sim::RigType::kCar;
  s.simulation.time_step = 1e-3 * static_cast<double>(state.range(0));
  s.output.progress = false;
  tirewear::sim::PhaseConfig p;
  p.name = "wltc";
  p.route = Wltc();
  p.duration = std::min(1800.0, p.route->Duration());
  s.phases.push_back(p);
  tirewear::sim::RunOptions opt;
  opt.record_timeseries = false;
  double rms = 0.0;
  for (auto _ : state) {
    tirewear::sim::RunResult r = tirewear::sim::RunScenario(s, opt);
    rms = r.car.speed_rms_error;
    benchmark::DoNotOptimize(r.tires);
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(p.duration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["speed_rms_kmh"] = rms * 3.6;
  state.SetLabel(p.route->source == "synthesised" ? "synthesised WLTC-like" : "WLTC class 3b");
}
BENCHMARK(BM_CarWltc)
    ->Args({20, 8, 12})
    ->Args({10, 8, 12})
    ->Args({20, 16, 25})
    ->Args({20, 22, 50})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
