// The vectorised block loops of unit_interval.h.
#include "mc/samplers/unit_interval.h"

namespace ruleta::mc::detail {

RULETA_VECTOR_CLONES
void jitter_block(const std::uint32_t* cell, const std::uint32_t* u, std::uint64_t n, double* out,
                  std::size_t count) {
  if (n > (std::uint64_t{1} << 20)) {  // the rounding guard of jittered()
    for (std::size_t t = 0; t < count; ++t)
      out[t] = jittered(cell[t], static_cast<double>(u[t]) * 0x1p-32, n);
    return;
  }
  const double nd = static_cast<double>(n);
  if ((n & (n - 1)) == 0) {  // n = 2^j: x/n = x·2^−j exactly, and a multiply is cheaper
    const double inv = 1.0 / nd;
    for (std::size_t t = 0; t < count; ++t)
      out[t] = (static_cast<double>(cell[t]) + static_cast<double>(u[t]) * 0x1p-32) * inv;
    return;
  }
  for (std::size_t t = 0; t < count; ++t)
    out[t] = (static_cast<double>(cell[t]) + static_cast<double>(u[t]) * 0x1p-32) / nd;
}

}  // namespace ruleta::mc::detail
