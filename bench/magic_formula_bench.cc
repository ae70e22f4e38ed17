// One Magic Formula 6.1 combined-slip evaluation (tire/magic_formula.h): F_x, F_y, M_z (and the
// pure-slip values they are built from) on a .tir the benchmark writes itself (coefficients of
// passenger-car size, chosen). Issue 9 asks for under 1 microsecond. Never gates CI.
//
// Operating point: F_z = 4000 N (FNOMIN), kappa = 0.03, alpha = 0.05 rad, gamma = 0.02 rad,
// V_x = 20 m/s, the file's inflation pressure.

#include <benchmark/benchmark.h>

#include "tirewear/io/tir_file.h"
#include "tirewear/tire/magic_formula.h"

namespace tirewear::tire {
namespace {

constexpr const char* kTir =
    "[MODEL]\nFITTYP = 61\nVXLOW = 1\n[DIMENSION]\nUNLOADED_RADIUS = 0.31\n"
    "[OPERATING_CONDITIONS]\nINFLPRES = 240000\nNOMPRES = 220000\n[VERTICAL]\nFNOMIN = 4000\n"
    "[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6\nPDX1 = 1.2\nPDX2 = -0.1\nPDX3 = 1\nPEX1 = 0.3\n"
    "PKX1 = 25\nPKX2 = 8\nPKX3 = -0.2\nPHX1 = 0.001\nPVX1 = 0.01\nPPX1 = -0.4\nPPX2 = 0.5\n"
    "RBX1 = 13\nRBX2 = 10\nRBX3 = 100\nRCX1 = 1.0\nREX1 = -0.5\nRHX1 = 0.002\n"
    "[LATERAL_COEFFICIENTS]\nPCY1 = 1.4\nPDY1 = 1.0\nPDY2 = -0.1\nPDY3 = 2\nPEY1 = -0.5\n"
    "PEY3 = 0.1\nPKY1 = -20\nPKY2 = 1.8\nPKY3 = 0.3\nPKY4 = 2\nPKY6 = -0.9\nPHY1 = 0.001\n"
    "PVY1 = 0.01\nPVY3 = -1\nPPY1 = -0.5\nRBY1 = 10\nRBY2 = 7\nRCY1 = 1.0\nREY1 = -0.3\n"
    "RVY1 = 0.05\nRVY5 = 1.9\nRVY6 = 10\n";

void BM_MagicFormulaCombined(benchmark::State& state) {
  const MagicFormula mf(io::ParseTir(kTir, "bench.tir"));
  MfInput in;
  in.fz_n = 4000.0;
  in.kappa = 0.03;
  in.alpha_rad = 0.05;
  in.gamma_rad = 0.02;
  in.vx_mps = 20.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    const MfOutput o = mf.Evaluate(in);
    benchmark::DoNotOptimize(o);
  }
}
BENCHMARK(BM_MagicFormulaCombined)->UseRealTime();

}  // namespace
}  // namespace tirewear::tire

BENCHMARK_MAIN();
