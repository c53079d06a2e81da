// The uniform fallback of VEGAS+ (VegasOptions::fallback): when adaptation does not
// demonstrably beat plain Monte Carlo, the rest of the run samples uniformly (stratified).
//
// Where a separable grid cannot fit f (peaks scattered over 2^d or 4^d grid cells, d = 8) and
// the budget leaves a few samples per hypercube, an adapted iteration's σ_k² rests on a few
// hypercubes: its Welch–Satterthwaite ν_k is small (IterationEstimate::variance_dof), its
// distribution is right-skewed, and a run whose iterations all missed the rare large values
// reports a small σ̂ about a low estimate — no statistic of its own samples shows it. In
// higher dimensions (d = 10, 12 at N = 10⁴)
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
// a uniform iteration's points would miss a narrow peak as plain Monte Carlo does, and judge a
// grid that found it a failure.)
// On fallback the remaining evaluations are drawn as one uniform iteration — stratified on equal
// cubes of ≥ 16 points with proportional allocation (uniform_iteration, below), no antithetic
// pairs (a reflection through the centre of a cube maps an f symmetric about it onto itself and
// doubles the variance per evaluation) — and the adapted iterations are discarded. Those points
// are independent of everything before them, so their estimate is unbiased whether or not the
// rule fired. What the fallback buys: docs/adaptive-measurements.md, "What each VEGAS+ policy
// buys", row `fallback`.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "mc/accumulator.h"
#include "mc/adaptive/adaptive_result.h"
#include "mc/box.h"
#include "mc/integrand.h"
#include "mc/parallel.h"
#include "mc/rng.h"

namespace ruleta::mc::vegas_detail {

// The lower 5 % quantile of χ² with ν degrees of freedom (Wilson–Hilferty: (χ²/ν)^{1/3} is
// nearly normal with mean 1 − 2/(9ν) and variance 2/(9ν); 0.2 % low at ν = 10, 1.5 % at ν = 5,
// 7 % at ν = 3 — a slightly wider bound). ν below 1 is taken as 1.
double chi2_lower_5_percent(double nu);

// Whether kept iteration `it` fails to beat plain Monte Carlo with confidence (see top). An
// iteration without variance (σ_k = 0) or without V_plain (not measured) never fails.
bool adaptation_fails(const IterationEstimate& it);

// The fallback's uniform iteration of n evaluations, stratified: M^d equal cubes of the box
// (M = `strata`, chosen by the caller as ⌊(n/fallback_points_per_cube)^{1/d}⌋ within the
// hypercube limit; M = 1: plain Monte Carlo), the points split evenly (the first n mod M^d cubes
// one more), i.i.d. uniform within each cube. With V = V_box/M^d,
//   I = Σ_h V·ȳ_h,   σ² = Σ_h V² s_h²/n_h,   ν by Welch–Satterthwaite (as VEGAS+'s iterations),
// unbiased for any f; never worse than plain Monte Carlo for proportional allocation (Cochran
// §5.6). Cubes are grouped into chunks of about `chunk` points with addressed streams
// RandomStream(seed, hash_combine(stream, c)), merged in order.
inline constexpr std::uint64_t fallback_points_per_cube = 16;

template <AnyIntegrand F>
IterationEstimate uniform_iteration(const F& f, const Box& box, std::uint64_t n, std::size_t strata,
                                    std::uint64_t seed, std::uint64_t stream, int threads,
                                    std::uint64_t chunk) {
  const std::size_t d = box.dim();
  const std::uint64_t m = strata;
  std::uint64_t cubes = 1;
  for (std::size_t a = 0; a < d; ++a) cubes *= m;
  const std::uint64_t base = n / cubes, extra = n % cubes;
  const double cube_volume = box.volume() / static_cast<double>(cubes),
               inv_m = 1.0 / static_cast<double>(m);
  const std::uint64_t per_chunk =
      std::max<std::uint64_t>(1, chunk / std::max<std::uint64_t>(base, 1));
  const std::uint64_t chunks = (cubes + per_chunk - 1) / per_chunk;
  std::vector<Accumulator> stat(cubes);
  parallel_for_index(chunks, threads, [&](std::uint64_t c) {
    RandomStream rng(seed, hash_combine(stream, c));
    constexpr std::size_t block = 128;
    std::vector<double> xs(block * d), values(block), corner(d);
    for (std::uint64_t h = c * per_chunk; h < std::min(cubes, (c + 1) * per_chunk); ++h) {
      std::uint64_t code = h;
      for (std::size_t a = 0; a < d; ++a) {
        corner[a] = static_cast<double>(code % m) * inv_m;
        code /= m;
      }
      Accumulator acc;
      const std::uint64_t count = base + (h < extra ? 1 : 0);
      for (std::uint64_t first = 0; first < count; first += block) {
        const auto k = static_cast<std::size_t>(std::min<std::uint64_t>(block, count - first));
        for (std::size_t q = 0; q < k; ++q)
          for (std::size_t a = 0; a < d; ++a)
            xs[q * d + a] = box.lower(a) + box.width(a) * (corner[a] + rng.uniform() * inv_m);
        if constexpr (Integrand<F>) {
          for (std::size_t q = 0; q < k; ++q)
            values[q] = static_cast<double>(f(std::span<const double>(&xs[q * d], d)));
        } else {
          evaluate_block(f, d, std::span<const double>(xs.data(), k * d),
                         std::span<double>(values.data(), k));
        }
        for (std::size_t q = 0; q < k; ++q) acc.add(values[q]);
      }
      stat[h] = acc;
    }
  });
  double value = 0.0, variance = 0.0, a2 = 0.0, second = 0.0;
  for (const Accumulator& s : stat) {
    const double nh = static_cast<double>(s.count());
    value += cube_volume * s.mean();
    const double var = s.count() > 1 ? s.variance() : 0.0;
    const double a = cube_volume * cube_volume * var / nh;
    variance += a;
    if (s.count() > 1) a2 += a * a / (nh - 1.0);
    second += cube_volume * (var * (nh - 1.0) / nh + s.mean() * s.mean());
  }
  IterationEstimate it;
  it.value = value;
  it.standard_error = std::sqrt(variance);
  it.evaluations = n;
  it.hypercubes = cubes;
  it.variance_dof = a2 > 0.0 ? variance * variance / a2 : std::numeric_limits<double>::infinity();
  it.plain_variance = std::max(box.volume() * second - value * value, 0.0);
  return it;
}

}  // namespace ruleta::mc::vegas_detail
