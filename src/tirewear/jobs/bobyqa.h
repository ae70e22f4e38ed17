#pragma once
// One bound-constrained least-squares stage by NLopt's BOBYQA (Powell's derivative-free
// quadratic-model method), shared by the tire fits (jobs/tire_fit.h: a brush tire to a Magic
// Formula file; jobs/tir_export.h: a Magic Formula file to a brush tire).

#include <functional>
#include <vector>

namespace tirewear::jobs {

/// The objective of one stage (a residual sum of squares of x) and its evaluation count.
struct BobyqaStage {
  std::function<double(const std::vector<double>&)> f;
  int evaluations = 0;
};

/// Minimises stage.f with BOBYQA inside [lo, hi] from x (clamped into the bounds first; the
/// result returned in x), stopping at a relative step of 1e-10, an absolute objective change of
/// 1e-14 or max_evaluations; a non-finite objective counts as 1e30; NLopt's roundoff limit keeps
/// x as it is. Deterministic. Returns the evaluations used.
int MinimiseBobyqa(BobyqaStage& stage, std::vector<double>& x, const std::vector<double>& lo,
                   const std::vector<double>& hi, int max_evaluations);

}  // namespace tirewear::jobs
