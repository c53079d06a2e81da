// The vectorised transposition of latin_hypercube.h (detail::gather_intervals).
#include "mc/samplers/latin_hypercube.h"

#include "mc/vector_clones.h"

namespace ruleta::mc::detail {
namespace {

// With D known, the d interleaved streams become vector permutes (measured ≈ 0.05–0.5 ns per
// value against ≈ 0.8 for the loop with d a variable).
template <std::size_t D>
[[gnu::always_inline]] inline void gather_fixed(const std::uint32_t* perm, std::size_t n,
                                                std::size_t first, std::size_t count,
                                                std::uint32_t* cells) {
  for (std::size_t j = 0; j < count; ++j) {
    cells[j * D] = static_cast<std::uint32_t>(first + j);
    for (std::size_t k = 1; k < D; ++k) cells[j * D + k] = perm[k * n + first + j];
  }
}

}  // namespace

RULETA_VECTOR_CLONES
void gather_intervals(const std::uint32_t* perm, std::size_t n, std::size_t d, std::size_t first,
                      std::size_t count, std::uint32_t* cells) {
  switch (d) {
    case 1:
      return gather_fixed<1>(perm, n, first, count, cells);
    case 2:
      return gather_fixed<2>(perm, n, first, count, cells);
    case 3:
      return gather_fixed<3>(perm, n, first, count, cells);
    case 4:
      return gather_fixed<4>(perm, n, first, count, cells);
    case 5:
      return gather_fixed<5>(perm, n, first, count, cells);
    case 6:
      return gather_fixed<6>(perm, n, first, count, cells);
    case 7:
      return gather_fixed<7>(perm, n, first, count, cells);
    case 8:
      return gather_fixed<8>(perm, n, first, count, cells);
    default:
      for (std::size_t j = 0; j < count; ++j) cells[j * d] = static_cast<std::uint32_t>(first + j);
      for (std::size_t k = 1; k < d; ++k)
        for (std::size_t j = 0; j < count; ++j) cells[j * d + k] = perm[k * n + first + j];
  }
}

}  // namespace ruleta::mc::detail
