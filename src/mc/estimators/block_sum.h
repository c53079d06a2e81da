// The evaluation loop of the blocked estimators (kPointBlock points drawn, then evaluated).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "mc/integrand.h"

namespace ruleta::mc {

// sum + f(x_0) + f(x_1) + … + f(x_(nb−1)), added in that order, for the nb points of a block
// (row-major, d coordinates each). A batched f evaluates the block in one call into
// `scratch` (nb doubles; unused for the point form), summed in the same order — the same bits.
// Kept out of line on purpose: inlined into an estimator's loop, whose running sum lives across
// the sampler's calls, the compiler keeps the sum in memory — a store-to-load forward on every
// addition, up to 2× on cheap integrands. Here the sum is a register; one call per block costs
// nothing.
template <AnyIntegrand F>
[[gnu::noinline]] double add_values(const F& f, const double* points, std::uint64_t nb,
                                    std::size_t d, double sum, double* scratch) {
  if constexpr (Integrand<F>) {
    for (std::uint64_t j = 0; j < nb; ++j)
      sum += static_cast<double>(f(std::span<const double>(points + j * d, d)));
  } else {
    f(std::span<const double>(points, nb * d), std::span<double>(scratch, nb));
    for (std::uint64_t j = 0; j < nb; ++j) sum += scratch[j];
  }
  return sum;
}

// Scratch space for add_values(): n doubles for a batched integrand, none for the point form.
template <AnyIntegrand F>
constexpr std::size_t batch_scratch(std::size_t n) {
  return BatchedIntegrand<F> ? n : 0;
}

}  // namespace ruleta::mc
