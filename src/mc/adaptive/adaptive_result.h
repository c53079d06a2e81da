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
// error bars). With one kept iteration χ² has no degree of freedom and is undefined:
// chi2_degrees_of_freedom = 0, chi2_dof and chi2_q are NaN, and the result is not suspect.
//
// Weights from estimated variances are only as good as those estimates (Cochran 1954, "The
// combination of estimates from different experiments"). When σ_k² rests on few effective
// degrees of freedom — a handful of large values carry both I_k and σ_k, so an iteration that
// missed them is low *and* confident — 1/σ_k² favours exactly the low iterations and the
// combination is biased low with a too-small σ̄. The default (`automatic`) therefore weights an
// iteration whose σ_k² has fewer than `min_variance_dof` Welch–Satterthwaite degrees of freedom
// by the variance *predicted before* it ran, σ_{k−1}²·N_{k−1}/N_k from the iteration before it
// (warm-up included) — a weight independent of its own samples — and the others by 1/σ_k²
// (also an iteration whose predecessor is a kept iteration on another lattice).
// σ̄² = Σ w_k² σ_k² / (Σ w_k)² then. What it buys: docs/adaptive-measurements.md, "What each VEGAS+
// policy buys", row `weighting`.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "mc/estimate.h"

namespace ruleta::mc {

// χ²/dof at or above which the iterations are reported to disagree.
inline constexpr double chi2_dof_warning = 2.0;
// Degrees of freedom of an iteration's variance estimate below which `automatic` weighting
// does not trust 1/σ_k² (t₃₀'s 97.5 % quantile is 2.04 against the normal's 1.96).
inline constexpr double min_variance_dof = 30.0;

struct IterationEstimate {
  double value = 0.0;
  double standard_error = 0.0;
  std::uint64_t evaluations = 0;
  bool warmup = false;           // discarded from the combined estimate
  std::uint64_t hypercubes = 0;  // VEGAS+: hypercubes of the iteration's lattice (M^d)
  // VEGAS+: Ĝ = n·Σσ̃_h²/(Σσ̃_h)² after this iteration (0 when not measured): the factor by
  // which Neyman allocation would beat uniform allocation on this lattice.
  double neyman_gain = 0.0;
  // Welch–Satterthwaite degrees of freedom of σ_k² = Σ_h a_h, a_h = V²s_h²/n_h:
  // ν = (Σ a_h)² / Σ a_h²/(n_h − 1) (Cochran, Sampling Techniques, 3rd ed., §5A.6). Small when a
  // few hypercubes with few samples carry the variance. Infinity when not measured.
  double variance_dof = std::numeric_limits<double>::infinity();
  // VEGAS+: the variance per evaluation of plain Monte Carlo, V_box·∫f² − I², estimated from
  // this iteration's own points (∫f² = E_y[f²J]); 0 when not measured. V_plain/(σ_k²N_k) is
  // the iteration's gain over plain Monte Carlo.
  double plain_variance = 0.0;
};

// One kept iteration and the combination of the kept iterations up to and including it — the
// line Lepage's `vegas` prints per iteration in summary(). The last entry's combination is the
// result's estimate, chi2_dof and chi2_q.
struct IterationSummary {
  std::size_t iteration = 0;  // its index in AdaptiveResult::per_iteration (warm-ups counted)
  double value = 0.0, standard_error = 0.0;  // the iteration's own I_k ± σ_k
  std::uint64_t evaluations = 0;             // the iteration's own N_k
  // The weighted average of the kept iterations so far and its error (Birge ratio included).
  double average = 0.0, average_error = 0.0;
  // χ² of the kept iterations so far about their average: kept − 1 degrees of freedom; with
  // 0 (the first kept iteration) χ²/dof and Q are undefined, NaN.
  int chi2_degrees_of_freedom = 0;
  double chi2_dof = std::numeric_limits<double>::quiet_NaN();
  double chi2_q = std::numeric_limits<double>::quiet_NaN();
};

struct AdaptiveResult {
  Estimate estimate;
  // χ²/dof of the kept iterations about their combined value; NaN when undefined:
  // chi2_degrees_of_freedom = 0 (one kept iteration — also after the uniform fallback — or MISER).
  double chi2_dof = std::numeric_limits<double>::quiet_NaN();
  // Q = P(χ²_{K−1} ≥ χ²): how often K honest iterations scatter at least this much (Lepage's
  // vegas reports it as Q). The χ²/dof ≥ 2 flag is Q ≤ e⁻² = 0.135 at K = 3 and Q ≤ 0.046 at
  // K = 5, so a flagged run with Q near 0.1 may be honest; Q below 10⁻³ is not chance. NaN when
  // chi2_degrees_of_freedom = 0.
  double chi2_q = std::numeric_limits<double>::quiet_NaN();
  // Degrees of freedom of χ²: kept iterations − 1. 0: χ² is undefined, and chi2_dof, chi2_q
  // are NaN — no agreement between iterations was tested.
  int chi2_degrees_of_freedom = 0;
  int iterations = 0;  // iterations run, warm-up included
  int warmup_iterations =
      0;                 // of which the schedule's warm-up (discarded). With uniform_fallback the
                         // adapted iterations after them are discarded too: only the last counts.
  bool suspect = false;  // chi2_dof ≥ chi2_dof_warning: the error bar is not to be trusted
  // VEGAS+: adaptation did not beat plain Monte Carlo with confidence, so the last iteration
  // is uniform stratified sampling and the adapted ones before it are discarded (vegas_fallback.h).
  bool uniform_fallback = false;
  std::vector<IterationEstimate> per_iteration;  // every iteration run, warm-ups included
  std::vector<IterationSummary> summary;         // the kept ones, with the running combination
};

// How the kept iterations are combined into one estimate.
enum class IterationWeighting {
  // Per iteration: predicted_variance's weight where σ_k² has fewer than min_variance_dof
  // degrees of freedom, inverse_variance's elsewhere (the header comment says why).
  automatic,
  // w_k = 1/σ_k² (Lepage 1978); the minimum-variance combination when the σ_k are well known.
  inverse_variance,
  // w_k = N_k / (σ_{k−1}² N_{k−1}): the variance of iteration k predicted from the iteration
  // before it, fixed before iteration k's samples are drawn.
  predicted_variance,
  // w_k ∝ evaluations of iteration k: the plain average of all kept samples. Immune to the
  // correlation between I_k and its own σ_k that biases inverse-variance weights low when σ_k
  // is noisy; its variance is Σ w_k² σ_k² / (Σ w_k)².
  evaluations,
};

// Combines result.per_iteration (warm-up entries skipped) into result.estimate, chi2_dof,
// chi2_q, chi2_degrees_of_freedom and suspect, and fills result.summary.
void combine_iterations(AdaptiveResult& result, IterationWeighting weighting);

}  // namespace ruleta::mc
