// Primary and secondary ("crude") Monte Carlo estimates over a box.
//
// Primary estimate: one sample X ~ U(box), F₁ = f(X)/p(X) = vol · f(X),  E[F₁] = I = ∫ f.
// Secondary estimate: the mean of N independent primaries, F_N = (1/N) Σ vol·f(X_j), with
//   Var F_N = σ²/N,  σ² = vol ∫ f² − I²,
// and standard error s/√N from the sample variance s² of the primaries.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "mc/accumulator.h"
#include "mc/box.h"
#include "mc/estimate.h"
#include "mc/estimators/block_sum.h"
#include "mc/estimators/require.h"
#include "mc/integrand.h"
#include "mc/parallel.h"
#include "mc/rng.h"
#include "mc/samplers/independent.h"

namespace ruleta::mc {

// Draws a uniform point of `box` into x from d consecutive numbers of `rng`.
inline void uniform_point(const Box& box, RandomStream& rng, std::span<double> x) {
  for (std::size_t k = 0; k < box.dim(); ++k) x[k] = box.lower(k) + box.width(k) * rng.uniform();
}

// One primary estimate vol·f(X), X ~ U(box); `x` is scratch space of box.dim() doubles.
template <Integrand F>
double primary_estimate(const F& f, const Box& box, RandomStream& rng, std::span<double> x) {
  uniform_point(box, rng, x);
  return box.volume() * static_cast<double>(f(std::span<const double>(x)));
}

namespace detail {

// The nb primaries vol·f(x_j) of a block (row-major points, d coordinates each) added to `sum`
// in order; a batched f evaluates the block in one call into `scratch` first (the same values).
// Out of line on purpose, like add_values() (block_sum.h): inlined into the chunk loop, the
// running sums are kept in memory (a store and a reload per primary, 3/4 of crude's time with
// a vectorised f); here they stay in registers.
template <AnyIntegrand F>
[[gnu::noinline]] ShiftedSum add_primaries(const F& f, const double* points, std::uint64_t nb,
                                           std::size_t d, double volume, ShiftedSum sum,
                                           double* scratch) {
  if constexpr (Integrand<F>) {
    for (std::uint64_t j = 0; j < nb; ++j)
      sum.add(volume * static_cast<double>(f(std::span<const double>(points + j * d, d))));
  } else {
    f(std::span<const double>(points, nb * d), std::span<double>(scratch, nb));
    for (std::uint64_t j = 0; j < nb; ++j) sum.add(volume * scratch[j]);
  }
  return sum;
}

}  // namespace detail

// The secondary estimate from n primaries. Chunk c uses RandomStream(seed, c). f may be
// batched (integrand.h): the same values, hence the same bits.
template <AnyIntegrand F>
Estimate crude(const F& f, const Box& box, std::uint64_t n, const RunOptions& options = {}) {
  require_samples(n, 2, "crude");
  const Stopwatch clock;
  const double volume = box.volume();
  const Accumulator total = reduce_chunks<Accumulator>(
      n, options.chunk, options.threads,
      [&](std::uint64_t c, std::uint64_t begin, std::uint64_t end, Accumulator& out) {
        // Blocks of kPointBlock points: draw them all (the numbers in blocks, uniform_block),
        // then evaluate them all — the same numbers, points (lower + width·u) and sums as one
        // point at a time, but the RNG loop and the f loop each pipeline (f calling exp/cos no
        // longer waits on the generator, nor it on f).
        RandomStream rng(options.seed, c);
        const std::size_t d = box.dim();
        std::vector<double> points(kPointBlock * d);
        std::vector<double> values(batch_scratch<F>(kPointBlock));  // a batched f's values
        ShiftedSum sum;
        for (std::uint64_t i0 = begin; i0 < end; i0 += kPointBlock) {
          const std::uint64_t nb = std::min<std::uint64_t>(kPointBlock, end - i0);
          uniform_block(rng, std::span<double>(points.data(), nb * d));
          if (!box.is_unit_cube())
            for (std::uint64_t j = 0; j < nb; ++j)
              box.map(std::span<double>(points.data() + j * d, d));
          sum = detail::add_primaries(f, points.data(), nb, d, volume, sum, values.data());
        }
        out = sum.to_accumulator();
      });
  return total.estimate(n, clock.seconds());
}

}  // namespace ruleta::mc
