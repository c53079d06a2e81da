// N-rooks / Latin hypercube sampling (McKay, Beckman & Conover 1979): n points whose every
// 1-D projection has exactly one point in each of the n intervals [k/n, (k+1)/n).
//   F = (vol/n) Σ f(X_j),   Var F = σ²/n − (variance of the additive part)/n + O(1/n²):
// never much worse than crude (Owen 1997: Var ≤ σ²/(n−1)), far better for nearly additive f.
// The points are dependent, so the error comes from R independent replicates (replicates.h).
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "mc/box.h"
#include "mc/estimate.h"
#include "mc/estimators/block_sum.h"
#include "mc/estimators/replicates.h"
#include "mc/estimators/require.h"
#include "mc/integrand.h"
#include "mc/parallel.h"
#include "mc/rng.h"
#include "mc/samplers/latin_hypercube.h"

namespace ruleta::mc {

template <AnyIntegrand F>
Estimate latin_hypercube(const F& f, const Box& box, std::uint64_t points_per_replicate,
                         std::uint32_t replicates, const RunOptions& options = {}) {
  require_samples(points_per_replicate, 1, "latin hypercube");
  require_replicates(replicates, "latin hypercube");
  const Stopwatch clock;
  const std::size_t d = box.dim();
  const LatinHypercube design(d, points_per_replicate);
  const double volume = box.volume();
  std::vector<double> values(replicates);
  parallel_for_index(replicates, options.threads, [&](std::uint64_t r) {
    // The permutations (4 bytes per coordinate, axis-major; axis 0 the identity, which leaves
    // the distribution of the sum unchanged: LatinHypercube::permutations_for_sum); then
    // blocks of points get their intervals gathered, are jittered (vectorised, numbers drawn in
    // blocks), mapped and evaluated, without generate()'s n × d doubles. Separating the RNG
    // loop from the f loop lets both pipeline.
    RandomStream rng(options.seed, r);
    const std::uint64_t n = points_per_replicate;
    const std::unique_ptr<std::uint32_t[]> perm_storage(new std::uint32_t[n * d]);  // no zeroing
    const std::span<std::uint32_t> perm(perm_storage.get(), n * d);
    design.permutations_for_sum(rng, perm);
    constexpr std::uint64_t block = kPointBlock;
    std::vector<double> points(block * d);
    std::vector<std::uint32_t> cells(block * d);           // the block's intervals, point-major
    std::vector<double> scratch(batch_scratch<F>(block));  // a batched f's values
    double sum = 0.0;
    for (std::uint64_t j0 = 0; j0 < n; j0 += block) {
      const std::uint64_t nb = std::min(block, n - j0);
      design.intervals_for_sum(perm, j0, nb, std::span<std::uint32_t>(cells.data(), nb * d));
      design.jitter(rng, std::span<const std::uint32_t>(cells.data(), nb * d),
                    std::span<double>(points.data(), nb * d));
      if (!box.is_unit_cube())
        for (std::uint64_t j = 0; j < nb; ++j) box.map(std::span<double>(points.data() + j * d, d));
      sum = add_values(f, points.data(), nb, d, sum, scratch.data());
    }
    values[r] = volume * sum / static_cast<double>(n);
  });
  return combine_replicates(values, points_per_replicate, points_per_replicate * replicates,
                            clock.seconds());
}

}  // namespace ruleta::mc
