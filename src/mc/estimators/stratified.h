// Stratified sampling: [0,1)^d cut into M = k^d equal strata (k per axis), m jittered samples
// in each. With stratum means μ̂_j over volume vol/M,
//   F = (vol/M) Σ_j μ̂_j,   Var F = (vol/M)² Σ_j σ_j² / m ≤ Var of the secondary estimate
// with the same M·m samples (the between-strata variance is removed).
// Honest error: with m ≥ 2, Var̂ F = (vol/M)² Σ_j s_j² / m from each stratum's own sample
// variance; with m = 1 the within-stratum variance cannot be seen, so R ≥ 2 independent
// replicates of the whole pattern are drawn instead (replicates.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "mc/accumulator.h"
#include "mc/box.h"
#include "mc/estimate.h"
#include "mc/estimators/block_sum.h"
#include "mc/estimators/replicates.h"
#include "mc/estimators/require.h"
#include "mc/integrand.h"
#include "mc/parallel.h"
#include "mc/rng.h"
#include "mc/samplers/stratified.h"

namespace ruleta::mc {

struct StratifiedDesign {
  std::uint32_t strata_per_axis = 8;
  std::uint32_t samples_per_stratum = 2;
  std::uint32_t replicates = 0;  // 0: error from within-strata variances (needs m ≥ 2)
};

struct StrataSums {
  double means = 0.0, variances = 0.0;  // Σ_j μ̂_j and Σ_j s_j²/m
};

namespace detail {

// The sums over nb consecutive strata of m evaluated points each (row-major, d coordinates),
// added to `sums` stratum by stratum. Per stratum, about the shift K = its first value:
// μ̂_j = K + S₁/m, M2_j = S₂ − S₁²/m and s_j²/m = M2_j/(m(m − 1)), with the reciprocals
// precomputed — no division per stratum. A batched f evaluates the nb·m points in one call
// into `scratch` first (the same values, the same bits). Out of line on purpose, like
// add_values() (block_sum.h): the sums stay in registers.
template <AnyIntegrand F>
[[gnu::noinline]] StrataSums add_strata(const F& f, const double* x, std::uint64_t nb,
                                        std::uint32_t m, std::size_t d, double inv_m,
                                        double inv_mm1, StrataSums sums, double* scratch) {
  if constexpr (BatchedIntegrand<F>)
    f(std::span<const double>(x, nb * m * d), std::span<double>(scratch, nb * m));
  // The value of point i of the block.
  auto value = [&](std::uint64_t i) -> double {
    if constexpr (Integrand<F>)
      return static_cast<double>(f(std::span<const double>(x + i * d, d)));
    else
      return scratch[i];
  };
  if (m == 2) {
    // The loop below for m = 2 unrolled: with dv = v₁ − v₀ it computes S₁ = 0 + 0 + dv = dv and
    // S₂ = 0 + 0 + dv² = dv² exactly, so these are its values bit for bit, without its branches.
    for (std::uint64_t j = 0; j < nb; ++j) {
      const double v0 = value(2 * j);
      const double v1 = value(2 * j + 1);
      const double dv = v1 - v0;
      sums.means += v0 + dv * inv_m;
      sums.variances += std::max(0.0, dv * dv - dv * dv * inv_m) * inv_mm1;
    }
    return sums;
  }
  for (std::uint64_t j = 0, p = 0; j < nb; ++j) {
    double shift = 0.0, s1 = 0.0, s2 = 0.0;
    for (std::uint32_t i = 0; i < m; ++i, ++p) {
      const double v = value(p);
      if (i == 0) shift = v;
      const double dv = v - shift;
      s1 += dv;
      s2 += dv * dv;
    }
    sums.means += shift + s1 * inv_m;
    sums.variances += std::max(0.0, s2 - s1 * s1 * inv_m) * inv_mm1;
  }
  return sums;
}

}  // namespace detail

// f may be batched (integrand.h).
template <AnyIntegrand F>
Estimate stratified(const F& f, const Box& box, const StratifiedDesign& design,
                    const RunOptions& options = {}) {
  const StratifiedSampler sampler(box.dim(), design.strata_per_axis);
  const std::uint64_t strata = sampler.strata();
  const std::uint32_t m = design.samples_per_stratum;
  if (m == 0) throw std::invalid_argument("stratified: samples per stratum must be at least 1");
  if (design.replicates == 0 && m < 2)
    throw std::invalid_argument(
        "stratified: with one sample per stratum the error needs replicates (at least 2)");
  const Stopwatch clock;
  const double cell = box.volume() / static_cast<double>(strata);
  const std::uint64_t strata_per_chunk = std::max<std::uint64_t>(1, options.chunk / m);

  // Σ_j μ̂_j and Σ_j s_j²/m over one pattern (detail::add_strata); `seed` addresses the
  // pattern's streams.
  struct Partial {
    double sum_means = 0.0, sum_variances = 0.0;
    void merge(const Partial& o) {
      sum_means += o.sum_means;
      sum_variances += o.sum_variances;
    }
  };
  const double inv_m = 1.0 / m;
  const double inv_mm1 = m > 1 ? 1.0 / (static_cast<double>(m) * (m - 1)) : 0.0;
  auto pattern = [&](std::uint64_t seed) {
    return reduce_chunks<Partial>(
        strata, strata_per_chunk, options.threads,
        [&](std::uint64_t c, std::uint64_t begin, std::uint64_t end, Partial& out) {
          // Blocks of whole strata (≈ kPointBlock points) drawn ahead of evaluation, as in
          // crude.h: the same numbers, in the same order, as stratum by stratum.
          RandomStream rng(seed, c);
          const std::size_t d = box.dim();
          const std::uint64_t strata_per_block = std::max<std::uint64_t>(1, kPointBlock / m);
          std::vector<double> points(strata_per_block * m * d);
          std::vector<std::uint32_t> cells(strata_per_block * m * d);  // each point's digits
          std::vector<std::uint32_t> k(d);                             // digits of the next stratum
          std::vector<double> values(
              batch_scratch<F>(strata_per_block * m));  // a batched f's values
          sampler.cell(begin, k);
          double sum_means = 0.0, sum_variances = 0.0;
          for (std::uint64_t j0 = begin; j0 < end; j0 += strata_per_block) {
            const std::uint64_t nb = std::min(strata_per_block, end - j0);
            sampler.cells(k, m, nb, cells.data());  // m rows per stratum, k stepped past them
            // x = (k + u)/n coordinate by coordinate, u drawn in order: point_in_cell()'s
            // values from the same numbers, with the generator and the division vectorised.
            jitter_cells(rng, cells.data(), sampler.strata_per_axis(), points.data(), nb * m * d);
            if (!box.is_unit_cube())
              for (std::uint64_t j = 0; j < nb * m; ++j)
                box.map(std::span<double>(points.data() + j * d, d));
            const StrataSums sums =
                detail::add_strata(f, points.data(), nb, m, d, inv_m, inv_mm1,
                                   StrataSums{sum_means, sum_variances}, values.data());
            sum_means = sums.means;
            sum_variances = sums.variances;
          }
          out.sum_means = sum_means;
          out.sum_variances = sum_variances;
        });
  };

  const std::uint64_t n = strata * m;
  if (design.replicates == 0) {
    const Partial p = pattern(options.seed);
    return Estimate{cell * p.sum_means, cell * std::sqrt(p.sum_variances), n, n, clock.seconds()};
  }
  require_replicates(design.replicates, "stratified");
  std::vector<double> values(design.replicates);
  parallel_for_index(design.replicates, options.threads, [&](std::uint64_t r) {
    values[r] = cell * pattern(hash_combine(options.seed, r)).sum_means;
  });
  return combine_replicates(values, n, n * design.replicates, clock.seconds());
}

}  // namespace ruleta::mc
