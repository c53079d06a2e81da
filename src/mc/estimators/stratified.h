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

template <Integrand F>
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

  // Σ_j μ̂_j and Σ_j s_j²/m over one pattern; `seed` addresses the pattern's streams.
  struct Partial {
    double sum_means = 0.0, sum_variances = 0.0;
    void merge(const Partial& o) {
      sum_means += o.sum_means;
      sum_variances += o.sum_variances;
    }
  };
  auto pattern = [&](std::uint64_t seed) {
    return reduce_chunks<Partial>(
        strata, strata_per_chunk, options.threads,
        [&](std::uint64_t c, std::uint64_t begin, std::uint64_t end, Partial& out) {
          RandomStream rng(seed, c);
          std::vector<double> x(box.dim());
          std::vector<std::uint32_t> k(box.dim());  // digits of stratum j, stepped per stratum
          sampler.cell(begin, k);
          for (std::uint64_t j = begin; j < end; ++j, sampler.next_cell(k)) {
            ShiftedSum s;
            for (std::uint32_t i = 0; i < m; ++i) {
              sampler.point_in_cell(k, rng, x);
              box.map(x);
              s.add(static_cast<double>(f(std::span<const double>(x))));
            }
            out.sum_means += s.mean();
            if (m > 1) out.sum_variances += s.m2() / (m - 1) / m;
          }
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
