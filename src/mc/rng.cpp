// RandomStream::fill_u32's block generator (rng.h), vectorised.
#include <cstring>

#include "mc/rng.h"
#include "mc/vector_clones.h"

namespace ruleta::mc::detail {
namespace {

constexpr std::uint64_t kPcgMultiplier = 6364136223846793005ULL;  // pcg32's a

// pcg32's output function (XSH RR) of the state before a step.
inline std::uint32_t pcg32_output(std::uint64_t s) {
  const auto x = static_cast<std::uint32_t>(((s >> 18) ^ s) >> 27);
  const auto r = static_cast<std::uint32_t>(s >> 59);
  return (x >> r) | (x << ((32u - r) & 31u));
}

typedef std::uint64_t Lanes64 __attribute__((vector_size(64)));  // GNU vector extension
typedef std::uint32_t Lanes32 __attribute__((vector_size(32)));

// Jumps of the LCG: s_(i+l) = a^l·s_i + (1 + a + … + a^(l−1))·c; pow[l] = a^l, sum[l] the
// bracket, for l ≤ 16 (mod 2⁶⁴), so that the lanes start with independent multiplies.
struct Jumps {
  std::uint64_t pow[17], sum[17];
};
constexpr Jumps make_jumps() {
  Jumps j{};
  std::uint64_t p = 1, s = 0;
  for (int l = 0; l <= 16; ++l) {
    j.pow[l] = p;
    j.sum[l] = s;
    s += p;
    p *= kPcgMultiplier;
  }
  return j;
}
constexpr Jumps kJumps = make_jumps();

}  // namespace

// Two vectors of 8 lanes, outputs i … i+7 and i+8 … i+15, each stepped by 16: two independent
// multiply–add chains, so the loop is bound by throughput, not by one chain's latency.
RULETA_VECTOR_CLONES
void pcg32_fill(std::uint64_t& state, std::uint64_t increment, std::uint32_t* out, std::size_t n) {
  const auto output = [](const Lanes64& s, std::uint32_t* to) {  // 8 × pcg32_output
    const Lanes32 x = __builtin_convertvector(((s >> 18) ^ s) >> 27, Lanes32);
    const Lanes32 r = __builtin_convertvector(s >> 59, Lanes32);
    const Lanes32 o = (x >> r) | (x << ((32u - r) & 31u));
    std::memcpy(to, &o, sizeof o);
  };
  std::size_t i = 0;
  if (n >= 8) {
    Lanes64 pow_lo, pow_hi, sum_lo, sum_hi;
    for (int l = 0; l < 8; ++l) {
      pow_lo[l] = kJumps.pow[l];
      pow_hi[l] = kJumps.pow[l + 8];
      sum_lo[l] = kJumps.sum[l];
      sum_hi[l] = kJumps.sum[l + 8];
    }
    Lanes64 lo = pow_lo * state + sum_lo * increment;  // the states before outputs i + l
    Lanes64 hi = pow_hi * state + sum_hi * increment;  // … and i + 8 + l
    const std::uint64_t a16 = kJumps.pow[16], c16 = kJumps.sum[16] * increment;
    for (; n - i >= 16; i += 16) {
      output(lo, out + i);
      output(hi, out + i + 8);
      lo = lo * a16 + c16;
      hi = hi * a16 + c16;
    }
    if (n - i >= 8) {
      output(lo, out + i);
      i += 8;
      state = hi[0];
    } else {
      state = lo[0];  // the state before output i
    }
  }
  for (; i < n; ++i) {
    out[i] = pcg32_output(state);
    state = state * kPcgMultiplier + increment;
  }
}

}  // namespace ruleta::mc::detail
