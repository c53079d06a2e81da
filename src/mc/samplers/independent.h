// IndependentSampler: independent uniform points on [0, 1)^d, the crude Monte Carlo baseline.
// Each coordinate is one 32-bit output of the stream: u = k·2⁻³² (RandomStream::uniform).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "mc/rng.h"
#include "mc/samplers/unit_interval.h"

namespace ruleta::mc {

class IndependentSampler {
 public:
  explicit IndependentSampler(std::size_t dim) : dim_(dim) {
    if (dim == 0) throw std::invalid_argument("IndependentSampler: dimension must be at least 1");
  }

  std::size_t dim() const { return dim_; }

  // Draws dim() numbers from rng, in coordinate order.
  void point(RandomStream& rng, std::span<double> out) const {
    detail::check_size(out.size(), dim_, "IndependentSampler::point");
    for (double& x : out) x = rng.uniform();
  }

 private:
  std::size_t dim_;
};

// out[t] = rng.uniform() for t < out.size(), drawn in order: the same numbers and values as one
// at a time, with the numbers drawn in blocks (RandomStream::fill_u32) — what crude() uses.
inline void uniform_block(RandomStream& rng, std::span<double> out) {
  constexpr std::size_t block = 256;
  std::uint32_t u[block];
  for (std::size_t t0 = 0; t0 < out.size(); t0 += block) {
    const std::size_t nb = out.size() - t0 < block ? out.size() - t0 : block;
    rng.fill_u32(std::span<std::uint32_t>(u, nb));
    for (std::size_t t = 0; t < nb; ++t) out[t0 + t] = static_cast<double>(u[t]) * 0x1p-32;
  }
}

}  // namespace ruleta::mc
