#include "mc/adaptive/adaptive_result.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "mc/statistics.h"

namespace ruleta::mc {

void combine_iterations(AdaptiveResult& result, IterationWeighting weighting) {
  double sw = 0.0, swi = 0.0, sw2v = 0.0;
  std::uint64_t evaluations = 0, kept_evaluations = 0;
  int kept = 0;
  bool any_zero_error = false;
  for (const auto& it : result.per_iteration) {
    evaluations += it.evaluations;
    if (it.warmup) continue;
    ++kept;
    kept_evaluations += it.evaluations;
    if (!(it.standard_error > 0.0)) any_zero_error = true;
  }
  // σ_{k−1}²·N_{k−1}/N_k for kept iteration k (the first iteration has no predecessor: its own).
  const auto& its = result.per_iteration;
  const auto predicted = [&](std::size_t k) {
    const IterationEstimate& p = its[k > 0 ? k - 1 : k];
    return p.standard_error * p.standard_error * static_cast<double>(p.evaluations) /
           static_cast<double>(its[k].evaluations);
  };
  // automatic: not across a lattice change between kept iterations (a finer lattice lowers the
  // variance per evaluation — 3× per iteration on `discontinuous` at d = 2 — so the old one
  // predicts nothing); the warm-up's prediction is used for the first kept iteration.
  const auto uses_prediction = [&](std::size_t k) {
    if (weighting == IterationWeighting::predicted_variance) return true;
    if (weighting != IterationWeighting::automatic || !(its[k].variance_dof < min_variance_dof)) return false;
    return k == 0 || its[k - 1].warmup || its[k - 1].hypercubes == its[k].hypercubes;
  };
  bool any_predicted = false;
  for (std::size_t k = 0; k < its.size(); ++k)
    if (!its[k].warmup && uses_prediction(k)) {
      any_predicted = true;
      if (!(predicted(k) > 0.0)) any_zero_error = true;
    }
  // With a zero error bar (e.g. a constant integrand) variance weights are undefined; fall
  // back to evaluation weights, which then give the exact answer with zero error.
  const bool by_evaluations = weighting == IterationWeighting::evaluations || any_zero_error;
  const bool by_own_variance = !by_evaluations && !any_predicted;  // σ̄² = 1/Σw exactly
  for (std::size_t k = 0; k < its.size(); ++k) {
    const IterationEstimate& it = its[k];
    if (it.warmup) continue;
    const double var = it.standard_error * it.standard_error;
    const double w = by_evaluations     ? static_cast<double>(it.evaluations)
                     : uses_prediction(k) ? 1.0 / predicted(k)
                                          : 1.0 / var;
    sw += w;
    swi += w * it.value;
    sw2v += w * w * var;
  }
  Estimate& e = result.estimate;
  e.evaluations = evaluations;
  e.samples = kept_evaluations;
  if (kept == 0 || !(sw > 0.0)) {
    e.value = std::numeric_limits<double>::quiet_NaN();
    e.standard_error = std::numeric_limits<double>::infinity();
    result.chi2_dof = std::numeric_limits<double>::quiet_NaN();
    result.chi2_q = std::numeric_limits<double>::quiet_NaN();
    result.suspect = true;
    return;
  }
  e.value = swi / sw;
  e.standard_error = by_own_variance ? std::sqrt(1.0 / sw) : std::sqrt(sw2v) / sw;
  // Rounding noise is not disagreement: a sum of n terms of one sign is off by at most about
  // n·2⁻⁵³ of its value, and that bound (n = the iteration's evaluations, at least 100) is
  // added to each variance so an integrand integrated exactly is not flagged.
  double chi2 = 0.0;
  for (const auto& it : result.per_iteration) {
    if (it.warmup) continue;
    const double d = it.value - e.value;
    const double rounding = static_cast<double>(std::max<std::uint64_t>(it.evaluations, 100)) * 0x1p-53 * std::abs(e.value);
    const double var = it.standard_error * it.standard_error + rounding * rounding;
    if (var > 0.0) chi2 += d * d / var;
    else if (d != 0.0) chi2 = std::numeric_limits<double>::infinity();
  }
  result.chi2_dof = kept > 1 ? chi2 / (kept - 1) : 0.0;
  if (kept < 2) result.chi2_q = 1.0;
  else if (std::isnan(chi2)) result.chi2_q = std::numeric_limits<double>::quiet_NaN();
  else result.chi2_q = std::isinf(chi2) ? 0.0 : chi_square_survival(chi2, kept - 1);
  result.suspect = !(result.chi2_dof < chi2_dof_warning);
  // Birge ratio (the Particle Data Group's scale factor): when the iterations scatter more
  // than their error bars allow (χ²/dof > 1), the σ_k are taken to be underestimated by a
  // common factor, which √(χ²/dof) estimates, and σ̄ is scaled by it. Never scaled down.
  if (result.chi2_dof > 1.0 && std::isfinite(result.chi2_dof))
    e.standard_error *= std::sqrt(result.chi2_dof);
}

}  // namespace ruleta::mc
