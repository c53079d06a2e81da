// RandomStream: PCG32 (O'Neill 2014, libpcg-cpp) addressed by (seed, stream index).
//
// Randomness in Ruleta is addressed, not consumed: chunk c of an estimator, replicate r of
// an integral, or sample i of pixel p asks for RandomStream(seed, index(c|r|p,i)) and always
// sees the same numbers, whatever the thread count or scheduling order.
//
// PCG streams that differ only in their increment are correlated when the increments are
// related (e.g. consecutive), so both the initial state and the stream selector are derived
// from (seed, index) through the SplitMix64 finaliser (Steele et al. 2014).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <pcg_random.hpp>

namespace ruleta::mc {

// SplitMix64 finaliser: a bijective 64-bit mixer with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Combines a seed and an address into one 64-bit key (order-sensitive).
constexpr std::uint64_t hash_combine(std::uint64_t seed, std::uint64_t index) {
  return mix64(seed ^ mix64(index + 0x9e3779b97f4a7c15ULL));
}

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t index)
      : engine_(hash_combine(seed, index), mix64(hash_combine(index, seed) + 1)) {}

  // PCG32's own initial state and stream selector, already hashed by the caller (who must
  // derive both through a mixer such as mix64, for the reason above).
  struct Keys {
    std::uint64_t state, stream;
  };
  explicit RandomStream(Keys keys) : engine_(keys.state, keys.stream) {}

  std::uint32_t next_u32() { return engine_(); }

  // The next out.size() numbers of next_u32(), in order: the same numbers and the same final
  // state as calling it out.size() times, several times
  // faster. PCG32's state is an LCG,
  // s' = a·s + c (mod 2⁶⁴), whose chain (multiply + add) bounds the one-at-a-time rate;
  // independent lanes step s_(i+L) = a^L·s_i + (a^(L−1) + … + a + 1)·c (detail::pcg32_fill).
  void fill_u32(std::span<std::uint32_t> out);

  // Uniform in [0, 1) from one 32-bit output: u = k · 2⁻³² (the resolution GSL's generators
  // give too). One PCG32 step per dimension keeps the cost floor of an estimator low.
  double uniform() { return static_cast<double>(engine_()) * 0x1p-32; }

  // Uniform in [0, 1) with 53 random bits (two outputs), for far tails of inverse CDFs.
  double uniform53() {
    const std::uint64_t hi = engine_() >> 5;  // 27 bits
    const std::uint64_t lo = engine_() >> 6;  // 26 bits
    return static_cast<double>((hi << 26) | lo) * 0x1p-53;
  }

  // Single precision uniform in [0, 1) (rendering).
  float uniform_float() {
    constexpr float one_minus_eps = 0x1.fffffep-1f;
    const float u = static_cast<float>(engine_()) * 0x1p-32f;
    return u < one_minus_eps ? u : one_minus_eps;
  }

  // Uniform integer in [0, bound), unbiased, bound > 0: Lemire's (2019) multiply-and-reject.
  // m = r·bound for a 32-bit r; ⌊m/2³²⌋ is accepted unless the low word of m is below
  // 2³² mod bound — a residue computed (one division) only when the low word is < bound, so
  // the common case has no division (pcg's engine(bound) takes two).
  std::uint32_t bounded(std::uint32_t bound) {
    std::uint64_t m = std::uint64_t{engine_()} * bound;
    auto low = static_cast<std::uint32_t>(m);
    if (low < bound) [[unlikely]] {
      const std::uint32_t threshold = (0u - bound) % bound;
      while (low < threshold) {
        m = std::uint64_t{engine_()} * bound;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

  void advance(std::uint64_t delta) { engine_.advance(delta); }

 private:
  pcg32 engine_;
};

namespace detail {
// pcg32's state and increment are protected members of its base; a derived class may name
// them, and the pointers to members it forms apply to any pcg32.
struct Pcg32State : pcg32 {
  static std::uint64_t& state(pcg32& e) { return e.*(&Pcg32State::state_); }
  static std::uint64_t increment(const pcg32& e) { return e.*(&Pcg32State::inc_); }
};

// Steps pcg32's state n times, writing the n outputs: 16 interleaved lanes (two AVX-512
// vectors, started from constant jumps), s_(i+16) = a¹⁶·s_i + (a¹⁵ + … + a + 1)·c; the
// remainder one at a time (rng.cpp).
void pcg32_fill(std::uint64_t& state, std::uint64_t increment, std::uint32_t* out, std::size_t n);
}  // namespace detail

inline void RandomStream::fill_u32(std::span<std::uint32_t> out) {
  detail::pcg32_fill(detail::Pcg32State::state(engine_), detail::Pcg32State::increment(engine_),
                     out.data(), out.size());
}

}  // namespace ruleta::mc
