// LatinHypercube: N-rooks / Latin hypercube sampling of n points in [0, 1)^d (McKay, Beckman
// & Conover 1979). Axis j gets an independent uniform random permutation π_j of {0..n−1}:
//   x_ij = (π_j(i) + u_ij)/n,  u_ij ~ U[0, 1),
// so every 1-D projection has exactly one point in each [k/n, (k+1)/n), and each point is
// marginally uniform on [0, 1)^d: the mean of f over the n points is unbiased, with variance
// σ²/n − (additive part removed)/n + o(1/n) (Stein 1987), i.e. never much worse than crude.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>

#include "mc/rng.h"
#include "mc/samplers/unit_interval.h"

namespace ruleta::mc {

class LatinHypercube {
 public:
  LatinHypercube(std::size_t dim, std::uint64_t n) : dim_(dim), n_(n) {
    if (dim == 0) throw std::invalid_argument("LatinHypercube: dimension must be at least 1");
    if (n == 0) throw std::invalid_argument("LatinHypercube: needs at least one point");
    if (n > std::numeric_limits<std::uint32_t>::max())
      throw std::invalid_argument("LatinHypercube: at most 2^32 - 1 points");
    if (n > std::numeric_limits<std::size_t>::max() / dim)
      throw std::invalid_argument("LatinHypercube: n * dim overflows");
  }

  std::size_t dim() const { return dim_; }
  std::uint64_t size() const { return n_; }

  // Fills out (row-major, n × dim: point i is out[i·dim .. i·dim + dim)) with one Latin
  // hypercube design. Allocation-free. Randomness, in this order: each axis j in turn is
  // shuffled (Fisher–Yates from the top, n − 1 bounded draws), then the points are jittered
  // point by point (n·dim uniforms, coordinate order) — the same numbers, in the same order,
  // as permutations() followed by jitter(), which the estimator uses.
  void generate(RandomStream& rng, std::span<double> out) const {
    detail::check_size(out.size(), static_cast<std::size_t>(n_) * dim_, "LatinHypercube::generate");
    const std::size_t n = static_cast<std::size_t>(n_);
    for (std::size_t j = 0; j < dim_; ++j) {
      for (std::size_t i = 0; i < n; ++i) out[i * dim_ + j] = static_cast<double>(i);
      for (std::size_t i = n - 1; i > 0; --i) {
        const std::size_t r = rng.bounded(static_cast<std::uint32_t>(i + 1));
        std::swap(out[i * dim_ + j], out[r * dim_ + j]);
      }
    }
    for (double& x : out) x = jitter(static_cast<std::uint32_t>(x), rng);
  }

  // The design's permutations, axis-major: perm[j·n + i] = π_j(i) (the shuffles of generate()).
  void permutations(RandomStream& rng, std::span<std::uint32_t> perm) const {
    detail::check_size(perm.size(), static_cast<std::size_t>(n_) * dim_,
                       "LatinHypercube::permutations");
    const std::size_t n = static_cast<std::size_t>(n_);
    for (std::size_t j = 0; j < dim_; ++j) {
      std::uint32_t* p = perm.data() + j * n;
      for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint32_t>(i);
      for (std::size_t i = n - 1; i > 0; --i)
        std::swap(p[i], p[rng.bounded(static_cast<std::uint32_t>(i + 1))]);
    }
  }

  // x = (π + u)/n for interval π, u one uniform of rng.
  double jitter(std::uint32_t interval, RandomStream& rng) const {
    return detail::jittered(interval, rng.uniform(), n_);
  }

 private:
  std::size_t dim_;
  std::uint64_t n_;
};

}  // namespace ruleta::mc
