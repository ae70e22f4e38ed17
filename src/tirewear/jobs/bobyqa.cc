#include "tirewear/jobs/bobyqa.h"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

namespace tirewear::jobs {
namespace {

double StageObjective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* stage = static_cast<BobyqaStage*>(data);
  (void)grad;  // derivative-free
  ++stage->evaluations;
  const double v = stage->f(x);
  return std::isfinite(v) ? v : 1e30;
}

}  // namespace

int MinimiseBobyqa(BobyqaStage& stage, std::vector<double>& x, const std::vector<double>& lo,
                   const std::vector<double>& hi, int max_evaluations) {
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(x.size()));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(StageObjective, &stage);
  opt.set_xtol_rel(1e-10);
  opt.set_ftol_abs(1e-14);
  opt.set_maxeval(max_evaluations);
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // The optimum is as good as rounding allows: keep x.
  }
  return stage.evaluations;
}

}  // namespace tirewear::jobs
