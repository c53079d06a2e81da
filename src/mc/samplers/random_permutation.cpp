// The vectorised draw loop of random_permutation.h.
#include "mc/samplers/random_permutation.h"

#include "mc/vector_clones.h"

namespace ruleta::mc::detail {

RULETA_VECTOR_CLONES
bool bounded_block(const std::uint32_t* w, std::uint32_t first_bound, std::uint32_t* r,
                   std::size_t count) {
  std::uint32_t candidate = 0;
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t bound = first_bound + static_cast<std::uint32_t>(t);
    const std::uint64_t m = std::uint64_t{w[t]} * bound;
    r[t] = static_cast<std::uint32_t>(m >> 32);
    candidate |= static_cast<std::uint32_t>(static_cast<std::uint32_t>(m) < bound);
  }
  return candidate != 0;
}

}  // namespace ruleta::mc::detail
