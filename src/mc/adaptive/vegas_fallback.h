// The uniform fallback of VEGAS+ (VegasOptions::fallback): when adaptation does not
// demonstrably beat plain Monte Carlo, the rest of the run samples uniformly.
//
// Where a separable grid cannot fit f (peaks scattered over 2^d or 4^d grid cells, d = 8) and
// the budget leaves a few samples per hypercube, an adapted iteration's σ_k² rests on a few
// hypercubes: its Welch–Satterthwaite ν_k is small (IterationEstimate::variance_dof), its
// distribution is right-skewed, and a run whose iterations all missed the rare large values
// reports a small σ̂ about a low estimate — no statistic of its own samples shows it
// (docs/adaptive.md, "Session 11", "Session 13"). In higher dimensions (d = 10, 12 at N = 10⁴)
// the lattice is one hypercube and the iteration is classic importance sampling, ν_k = n − 1,
// with the same failure. Plain Monte Carlo's σ̂ rests on all N points instead. So after each
// kept iteration but the last, adaptation has to show, with confidence, that it beats the
// uniform sampler:
//   fall back  ⇔  σ_k² N_k · ν_k / χ²_{ν_k}(0.05)  ≥  V_plain,k,
// the left side being the 95 % upper confidence bound of the iteration's variance per
// evaluation (σ_k² ν_k/σ²_true ~ χ²_{ν_k}, approximately; the quantile by Wilson & Hilferty 1931),
// and V_plain,k = V_box·∫f² dx − I_k² plain Monte Carlo's variance per evaluation, estimated from
// the same points (∫f² dx = E_y[f²J], IterationEstimate::plain_variance). Both sides come from the
// same points, so an iteration that missed the large values underestimates both. (V_plain from
// the first, uniform iteration instead misses a narrow peak as plain Monte Carlo does: on a
// product peak at d = 8, N = 10⁴ that rule fell back in 146 of 200 runs and made the error 8×
// worse; this one falls back in 3.)
// On fallback the remaining evaluations are drawn as one plain iteration — i.i.d. uniform
// points, no antithetic pairs (a reflection through the centre of the box maps a symmetric f
// onto itself and doubles the variance per evaluation) — and the adapted iterations are
// discarded. The plain points are independent of everything before them, so their mean is
// unbiased whether or not the rule fired.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "mc/accumulator.h"
#include "mc/adaptive/adaptive_result.h"
#include "mc/box.h"
#include "mc/integrand.h"
#include "mc/rng.h"

namespace ruleta::mc::vegas_detail {

// The lower 5 % quantile of χ² with ν degrees of freedom (Wilson–Hilferty: (χ²/ν)^{1/3} is
// nearly normal with mean 1 − 2/(9ν) and variance 2/(9ν); 0.2 % low at ν = 10, 1.5 % at ν = 5,
// 7 % at ν = 3 — a slightly wider bound). ν below 1 is taken as 1.
inline double chi2_lower_5_percent(double nu) {
  constexpr double z = -1.6448536269514722;  // Φ⁻¹(0.05)
  const double a = 2.0 / (9.0 * std::max(nu, 1.0));
  const double c = 1.0 - a + z * std::sqrt(a);
  return std::max(nu, 1.0) * std::max(c * c * c, 1e-3);
}

// Whether kept iteration `it` fails to beat plain Monte Carlo with confidence (see top). An
// iteration without variance (σ_k = 0) or without V_plain (not measured) never fails.
inline bool adaptation_fails(const IterationEstimate& it) {
  if (!(it.plain_variance > 0.0) || !(it.standard_error > 0.0)) return false;
  const double per_evaluation = it.standard_error * it.standard_error * static_cast<double>(it.evaluations);
  const double nu = it.variance_dof;
  const double bound = std::isfinite(nu) ? nu / chi2_lower_5_percent(nu) : 1.0;
  return per_evaluation * bound >= it.plain_variance;
}

// Points [begin, end) of a plain iteration: f·V_box at i.i.d. uniform points of the box.
template <AnyIntegrand F>
Accumulator plain_points(const F& f, const Box& box, std::uint64_t begin, std::uint64_t end, RandomStream& rng) {
  const std::size_t d = box.dim();
  const double box_volume = box.volume();
  constexpr std::size_t block = 128;
  std::vector<double> xs(block * d), values(block);
  Accumulator acc;
  for (std::uint64_t first = begin; first < end; first += block) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(block, end - first));
    for (std::size_t q = 0; q < n; ++q)
      for (std::size_t a = 0; a < d; ++a) xs[q * d + a] = box.lower(a) + box.width(a) * rng.uniform();
    if constexpr (Integrand<F>) {
      for (std::size_t q = 0; q < n; ++q) values[q] = static_cast<double>(f(std::span<const double>(&xs[q * d], d)));
    } else {
      evaluate_block(f, d, std::span<const double>(xs.data(), n * d), std::span<double>(values.data(), n));
    }
    for (std::size_t q = 0; q < n; ++q) acc.add(values[q] * box_volume);
  }
  return acc;
}

}  // namespace ruleta::mc::vegas_detail
