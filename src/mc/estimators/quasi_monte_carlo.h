// Randomised quasi-Monte Carlo: F⁽ʳ⁾ = (vol/n) Σ_j f(x_j⁽ʳ⁾) over the first n points of a
// low-discrepancy sequence under randomisation r — Halton with random digit permutations (or
// a random shift), Sobol with Owen's nested uniform scrambling. Each randomised point is
// uniform on [0,1)^d, so E F⁽ʳ⁾ = I; the error ~ O(n^{-1} log^d n) for smooth f (Owen
// scrambling: O(n^{-3/2}) RMSE for smooth f) is measured from R independent randomisations.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <stdexcept>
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
#include "mc/samplers/halton.h"
#include "mc/samplers/sobol.h"

namespace ruleta::mc {

enum class QmcSequence { halton, sobol };

// Replicates run in parallel, and the chunks of each replicate too (nested); each replicate's
// sum is merged in chunk order, so the result does not depend on the thread count. Within a
// chunk the points come from the sampler's Cursor (sequential generation: one XOR per
// coordinate for Sobol, one table look-up for Halton), the same points point(j) gives.
template <AnyIntegrand F>
Estimate quasi_monte_carlo(const F& f, const Box& box, QmcSequence sequence,
                           std::uint64_t points_per_replicate, std::uint32_t replicates,
                           const RunOptions& options = {}) {
  require_samples(points_per_replicate, 1, "quasi-Monte Carlo");
  require_replicates(replicates, "quasi-Monte Carlo");
  const Stopwatch clock;
  const std::size_t d = box.dim();
  const double volume = box.volume();

  auto replicate = [&](const auto& sampler) {
    struct Partial {
      double sum = 0.0;
      void merge(const Partial& o) { sum += o.sum; }
    };
    const Partial p = reduce_chunks<Partial>(
        points_per_replicate, options.chunk, options.threads,
        [&](std::uint64_t, std::uint64_t begin, std::uint64_t end, Partial& out) {
          // Blocks of points generated ahead of evaluation, as in crude.h.
          std::vector<double> points(kPointBlock * d);
          std::vector<double> scratch(batch_scratch<F>(kPointBlock));  // a batched f's values
          auto cursor = sampler.cursor(begin);
          double sum = 0.0;
          for (std::uint64_t j0 = begin; j0 < end; j0 += kPointBlock) {
            const std::uint64_t nb = std::min<std::uint64_t>(kPointBlock, end - j0);
            if constexpr (requires { cursor.points(std::span<double>(points)); }) {
              cursor.points(std::span<double>(points.data(), nb * d));  // block generation
              for (std::uint64_t j = 0; j < nb; ++j)
                box.map(std::span<double>(points.data() + j * d, d));
            } else {
              for (std::uint64_t j = 0; j < nb; ++j, cursor.next()) {
                const std::span<double> x(points.data() + j * d, d);
                cursor.point(x);
                box.map(x);
              }
            }
            sum = add_values(f, points.data(), nb, d, sum, scratch.data());
          }
          out.sum = sum;
        });
    return volume * p.sum / static_cast<double>(points_per_replicate);
  };

  std::vector<double> values(replicates);
  parallel_for_index(replicates, options.threads, [&](std::uint64_t r) {
    const std::uint64_t seed = hash_combine(options.seed, r);
    values[r] = sequence == QmcSequence::halton ? replicate(HaltonSampler(d, seed))
                                                : replicate(SobolSampler(d, seed));
  });
  return combine_replicates(values, points_per_replicate, points_per_replicate * replicates,
                            clock.seconds());
}

}  // namespace ruleta::mc
