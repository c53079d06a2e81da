// Uniform random permutations: Fisher–Yates (Durstenfeld 1964), inside-out, with Lemire's
// (2019) bounded draws, the random numbers generated in blocks.
//
// Step i draws a position r uniform on [0, i]. With
// a uniform 32-bit word w and bound b = i + 1, m = w·b, r = ⌊m/2³²⌋ is exactly uniform once
// the words with (m mod 2³²) < 2³² mod b are rejected (Lemire 2019). The words come from
// RandomStream::fill_u32 in blocks of 256, so no step waits on the generator's multiply–add
// chain (a draw one at a time costs one chain step, ≈ 4 cycles, more than the move); a
// rejected word — probability < b/2³² — is replaced by the next numbers of the stream, after
// the block, until one is accepted. The stream consumption is thus a function of the stream
// alone: deterministic, and each accepted r is uniform and independent of the others.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

#include "mc/rng.h"

namespace ruleta::mc {
namespace detail {

// ⌊m/2³²⌋ of the first accepted m = w·bound: `m` from the block's word, then fresh words of rng
// while the low word of m is below 2³² mod bound (the residue computed only when needed).
[[gnu::cold, gnu::noinline]] inline std::uint32_t bounded_retry(RandomStream& rng, std::uint64_t m,
                                                                std::uint32_t bound) {
  const std::uint32_t threshold = (0u - bound) % bound;
  while (static_cast<std::uint32_t>(m) < threshold) m = std::uint64_t{rng.next_u32()} * bound;
  return static_cast<std::uint32_t>(m >> 32);
}

}  // namespace detail

// Writes a uniform random permutation of 0, 1, …, n − 1 to p[0], p[stride], …,
// p[(n − 1)·stride], n < 2³²: the "inside-out" Fisher–Yates (Durstenfeld's shuffle run
// forwards, which needs no initialised array): for i = 1, …, n − 1, with r uniform on [0, i],
//   p[i] = p[r], p[r] = i,
// so after step i the first i + 1 entries are a uniform random permutation of 0..i (each of
// the (i + 1)! outcomes comes from exactly one sequence of draws). Draws n − 1 numbers (in
// blocks of 256) plus one per rejection.
template <class T>
void random_permutation(RandomStream& rng, T* p, std::size_t n, std::size_t stride) {
  if (n == 0) return;
  p[0] = T(0);
  constexpr std::size_t block = 256;
  std::uint32_t w[block];
  for (std::size_t i = 1; i < n;) {
    const std::size_t nb = n - i < block ? n - i : block;
    rng.fill_u32(std::span<std::uint32_t>(w, nb));
    for (std::size_t t = 0; t < nb; ++t, ++i) {
      const auto bound = static_cast<std::uint32_t>(i + 1);
      const std::uint64_t m = std::uint64_t{w[t]} * bound;
      std::uint32_t r = static_cast<std::uint32_t>(m >> 32);
      if (static_cast<std::uint32_t>(m) < bound) [[unlikely]]
        r = detail::bounded_retry(rng, m, bound);
      p[i * stride] = p[std::size_t{r} * stride];
      p[std::size_t{r} * stride] = static_cast<T>(i);
    }
  }
}

}  // namespace ruleta::mc
