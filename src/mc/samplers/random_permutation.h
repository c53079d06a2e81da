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
// The draws of a block are computed first, in one vectorised loop (detail::bounded_block,
// random_permutation.cpp), the rare candidates for rejection redone in order afterwards; the
// moves then run on their own (≈ 1 ns per element, bound by their two stores).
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

// r[t] = ⌊w[t]·(first_bound + t)/2³²⌋ for t < count; true if some low word w[t]·b mod 2³² is
// below its bound b (a candidate for rejection, to be checked by bounded_retry()). Vectorised
// (RULETA_VECTOR_CLONES); first_bound + count − 1 < 2³².
bool bounded_block(const std::uint32_t* w, std::uint32_t first_bound, std::uint32_t* r,
                   std::size_t count);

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
  std::uint32_t w[block], r[block];
  for (std::size_t i = 1; i < n;) {
    const std::size_t nb = n - i < block ? n - i : block;
    rng.fill_u32(std::span<std::uint32_t>(w, nb));
    const auto first_bound = static_cast<std::uint32_t>(i + 1);
    if (detail::bounded_block(w, first_bound, r, nb)) [[unlikely]]
      for (std::size_t t = 0; t < nb; ++t) {  // in order: retries draw from the stream
        const std::uint32_t bound = first_bound + static_cast<std::uint32_t>(t);
        const std::uint64_t m = std::uint64_t{w[t]} * bound;
        if (static_cast<std::uint32_t>(m) < bound) r[t] = detail::bounded_retry(rng, m, bound);
      }
    for (std::size_t t = 0; t < nb; ++t, ++i) {
      const std::size_t rt = r[t];
      p[i * stride] = p[rt * stride];
      p[rt * stride] = static_cast<T>(i);
    }
  }
}

}  // namespace ruleta::mc
