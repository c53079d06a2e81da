// Helpers shared by the point samplers: every sampler returns points in [0, 1)^d strictly.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "mc/rng.h"
#include "mc/vector_clones.h"

namespace ruleta::mc {

// The largest double below 1: 1 − 2⁻⁵³.
inline constexpr double kOneMinusEpsilon = 0x1.fffffffffffffp-1;

namespace detail {

// Thrown from hot paths through a cold call so the check costs one compare.
[[noreturn, gnu::cold, gnu::noinline]] inline void throw_invalid(const std::string& message) {
  throw std::invalid_argument(message);
}

inline void check_size(std::size_t got, std::size_t want, const char* who) {
  if (got != want) [[unlikely]]
    throw_invalid(std::string(who) + ": output span has " + std::to_string(got) +
                  " values, expected " + std::to_string(want));
}

// Jittered point in cell k of n equal cells of [0, 1): x = (k + u)/n, u ∈ [0, 1).
// For n ≤ 2²⁰, k + u is exact (k < 2²⁰, u has 32 bits) and the real gap (1 − u)/n ≥ 2⁻⁵²
// keeps the rounded x strictly below the rounded (k + 1)/n. For larger n the sum can round
// up, so x is pulled back below (k + 1)/n: the point is always inside [k/n, (k+1)/n) as
// computed in double, and below 1.
inline double jittered(std::uint64_t k, double u, std::uint64_t n) {
  const double nd = static_cast<double>(n);
  const double x = (static_cast<double>(k) + u) / nd;
  if (n <= (std::uint64_t{1} << 20)) [[likely]]
    return x;
  const double hi = static_cast<double>(k + 1) / nd;
  return x < hi ? x : std::nextafter(hi, 0.0);
}

// out[t] = jittered(cell[t], u[t]·2⁻³², n) for t < count: the loop over a block, compiled for
// AVX-512 and AVX2 beside the portable version (chosen at load time; the same values).
void jitter_block(const std::uint32_t* cell, const std::uint32_t* u, std::uint64_t n, double* out,
                  std::size_t count);

}  // namespace detail

// out[t] = (cell[t] + u_t)/n, u_t = rng.uniform() drawn in order: exactly the values of
// detail::jittered(cell[t], rng.uniform(), n) one at a time, from the same numbers, with the
// numbers drawn in blocks (RandomStream::fill_u32) and the arithmetic vectorised.
inline void jitter_cells(RandomStream& rng, const std::uint32_t* cell, std::uint64_t n, double* out,
                         std::size_t count) {
  constexpr std::size_t block = 256;
  std::uint32_t u[block];
  for (std::size_t t0 = 0; t0 < count; t0 += block) {
    const std::size_t nb = count - t0 < block ? count - t0 : block;
    rng.fill_u32(std::span<std::uint32_t>(u, nb));
    detail::jitter_block(cell + t0, u, n, out + t0, nb);
  }
}

}  // namespace ruleta::mc
