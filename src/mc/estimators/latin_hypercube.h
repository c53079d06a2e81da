// N-rooks / Latin hypercube sampling (McKay, Beckman & Conover 1979): n points whose every
// 1-D projection has exactly one point in each of the n intervals [k/n, (k+1)/n).
//   F = (vol/n) Σ f(X_j),   Var F = σ²/n − (variance of the additive part)/n + O(1/n²):
// never much worse than crude (Owen 1997: Var ≤ σ²/(n−1)), far better for nearly additive f.
// The points are dependent, so the error comes from R independent replicates (replicates.h).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "mc/box.h"
#include "mc/estimate.h"
#include "mc/estimators/replicates.h"
#include "mc/estimators/require.h"
#include "mc/integrand.h"
#include "mc/parallel.h"
#include "mc/rng.h"
#include "mc/samplers/latin_hypercube.h"

namespace ruleta::mc {

template <Integrand F>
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
    // The permutations (4 bytes per coordinate, axis-major); then blocks of points are
    // jittered and mapped into a small buffer and evaluated: the same numbers, in the same
    // order, as design.generate(), without its n × d doubles. Separating the RNG loop from
    // the f loop lets both pipeline (measured faster than fusing them when f calls exp/cos).
    RandomStream rng(options.seed, r);
    std::vector<std::uint32_t> perm(points_per_replicate * d);
    design.permutations(rng, perm);
    constexpr std::uint64_t block = kPointBlock;
    std::vector<double> points(block * d);
    double sum = 0.0;
    for (std::uint64_t j0 = 0; j0 < points_per_replicate; j0 += block) {
      const std::uint64_t nb = std::min(block, points_per_replicate - j0);
      for (std::uint64_t j = 0; j < nb; ++j) {
        const std::span<double> x(points.data() + j * d, d);
        for (std::size_t k = 0; k < d; ++k)
          x[k] = design.jitter(perm[k * points_per_replicate + j0 + j], rng);
        box.map(x);
      }
      for (std::uint64_t j = 0; j < nb; ++j)
        sum += static_cast<double>(f(std::span<const double>(points.data() + j * d, d)));
    }
    values[r] = volume * sum / static_cast<double>(points_per_replicate);
  });
  return combine_replicates(values, points_per_replicate, points_per_replicate * replicates,
                            clock.seconds());
}

}  // namespace ruleta::mc
