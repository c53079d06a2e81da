// AdaptiveResult: what VEGAS/VEGAS+ and MISER return besides the Estimate — the estimates of
// the individual iterations and the χ²/dof of their agreement.
//
// Iterations k = 1..K (after the discarded warm-up) give independent estimates I_k ± σ_k
// (independent given the grid each was drawn with). They are combined by inverse-variance
// weighting (Lepage 1978, eq. 8):
//   w_k = 1/σ_k²,   Ī = Σ w_k I_k / Σ w_k,   σ̄² = 1 / Σ w_k,
//   χ²/dof = Σ (I_k − Ī)² / σ_k² / (K − 1).
// When the σ_k are honest, χ² follows a χ² law with K − 1 degrees of freedom (mean 1); a value
// ≥ 2 means the iterations disagree beyond their error bars — typically because the σ_k are
// underestimated where the grid cannot fit the integrand (discontinuities, narrow peaks) — and
// the result is flagged `suspect`. For χ²/dof > 1 the reported σ̄ is multiplied by √(χ²/dof)
// (the Birge ratio: the external scatter of the iterations, where it exceeds their internal
// error bars).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mc/estimate.h"

namespace ruleta::mc {

// χ²/dof at or above which the iterations are reported to disagree.
inline constexpr double chi2_dof_warning = 2.0;

struct IterationEstimate {
  double value = 0.0;
  double standard_error = 0.0;
  std::uint64_t evaluations = 0;
  bool warmup = false;  // discarded from the combined estimate
  std::uint64_t hypercubes = 0;  // VEGAS+: hypercubes of the iteration's lattice (M^d)
  // VEGAS+: Ĝ = n·Σσ̃_h²/(Σσ̃_h)² after this iteration (0 when not measured): the factor by
  // which Neyman allocation would beat uniform allocation on this lattice.
  double neyman_gain = 0.0;
};

struct AdaptiveResult {
  Estimate estimate;
  // χ²/dof of the kept iterations about their combined value; 0 with one kept iteration
  // (no degrees of freedom), NaN when not applicable (MISER).
  double chi2_dof = 0.0;
  int iterations = 0;          // iterations run, warm-up included
  int warmup_iterations = 0;   // of which discarded
  bool suspect = false;        // chi2_dof ≥ chi2_dof_warning: the error bar is not to be trusted
  std::vector<IterationEstimate> per_iteration;
};

// How the kept iterations are combined into one estimate.
enum class IterationWeighting {
  // w_k = 1/σ_k² (Lepage 1978); the minimum-variance combination.
  inverse_variance,
  // w_k ∝ evaluations of iteration k: the plain average of all kept samples. Immune to the
  // correlation between I_k and its own σ_k that biases inverse-variance weights low when σ_k
  // is noisy; its variance is Σ w_k² σ_k² / (Σ w_k)².
  evaluations,
};

// Combines `iterations` (warm-up entries skipped) into result.estimate / chi2_dof / suspect.
inline void combine_iterations(AdaptiveResult& result, IterationWeighting weighting) {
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
  // With a zero error bar (e.g. a constant integrand) inverse-variance weights are undefined;
  // fall back to evaluation weights, which then give the exact answer with zero error.
  const bool by_variance = weighting == IterationWeighting::inverse_variance && !any_zero_error;
  for (const auto& it : result.per_iteration) {
    if (it.warmup) continue;
    const double var = it.standard_error * it.standard_error;
    const double w = by_variance ? 1.0 / var : static_cast<double>(it.evaluations);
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
    result.suspect = true;
    return;
  }
  e.value = swi / sw;
  e.standard_error = by_variance ? std::sqrt(1.0 / sw) : std::sqrt(sw2v) / sw;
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
  result.suspect = !(result.chi2_dof < chi2_dof_warning);
  // Birge ratio (the Particle Data Group's scale factor): when the iterations scatter more
  // than their error bars allow (χ²/dof > 1), the σ_k are taken to be underestimated by a
  // common factor, which √(χ²/dof) estimates, and σ̄ is scaled by it. Never scaled down.
  if (result.chi2_dof > 1.0 && std::isfinite(result.chi2_dof))
    e.standard_error *= std::sqrt(result.chi2_dof);
}

}  // namespace ruleta::mc
