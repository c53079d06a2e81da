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

}  // namespace

RULETA_VECTOR_CLONES
void pcg32_fill(std::uint64_t& state, std::uint64_t increment, std::uint32_t* out, std::size_t n) {
  constexpr int lanes = 8;
  std::size_t i = 0;
  if (n >= 2 * lanes) {
    std::uint64_t a_l = 1, c_l = 0;  // a^L and (a^(L−1) + … + 1)·c
    for (int l = 0; l < lanes; ++l) {
      c_l = c_l * kPcgMultiplier + increment;
      a_l *= kPcgMultiplier;
    }
    Lanes64 s;
    s[0] = state;
    for (int l = 1; l < lanes; ++l) s[l] = s[l - 1] * kPcgMultiplier + increment;
    const std::size_t whole = n - n % lanes;
    for (; i < whole; i += lanes) {
      const Lanes32 x = __builtin_convertvector(((s >> 18) ^ s) >> 27, Lanes32);
      const Lanes32 r = __builtin_convertvector(s >> 59, Lanes32);
      const Lanes32 o = (x >> r) | (x << ((32u - r) & 31u));
      std::memcpy(out + i, &o, sizeof o);
      s = s * a_l + c_l;
    }
    state = s[0];  // the state before output i
  }
  for (; i < n; ++i) {
    out[i] = pcg32_output(state);
    state = state * kPcgMultiplier + increment;
  }
}

}  // namespace ruleta::mc::detail
