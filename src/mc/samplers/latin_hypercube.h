// LatinHypercube: N-rooks / Latin hypercube sampling of n points in [0, 1)^d (McKay, Beckman
// & Conover 1979). Axis j gets an independent uniform random permutation π_j of {0..n−1}:
//   x_ij = (π_j(i) + u_ij)/n,  u_ij ~ U[0, 1),
// so every 1-D projection has exactly one point in each [k/n, (k+1)/n), and each point is
// marginally uniform on [0, 1)^d: the mean of f over the n points is unbiased, with variance
// σ²/n − (additive part removed)/n + o(1/n) (Stein 1987), i.e. never much worse than crude.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>

#include "mc/rng.h"
#include "mc/samplers/random_permutation.h"
#include "mc/samplers/unit_interval.h"

namespace ruleta::mc {
namespace detail {

// cells[j·d + k] = perm[k·n + first + j] for j < count, k < d, except cells[j·d] = first + j:
// the intervals of points first … first + count − 1 of permutations_for_sum()'s design, point-
// major. A transposition, vectorised for d ≤ 8 (the dimension a template argument,
// RULETA_VECTOR_CLONES; latin_hypercube.cpp).
void gather_intervals(const std::uint32_t* perm, std::size_t n, std::size_t d, std::size_t first,
                      std::size_t count, std::uint32_t* cells);

}  // namespace detail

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
  // hypercube design. Allocation-free. Randomness, in this order: each axis j in turn gets
  // its permutation (random_permutation: inside-out Fisher–Yates, n − 1 bounded draws plus
  // rejections), then the points are jittered (n·dim uniforms, point by point in coordinate
  // order) — the same numbers, in the same order, as permutations() followed by jitter(),
  // which the estimator uses.
  void generate(RandomStream& rng, std::span<double> out) const {
    detail::check_size(out.size(), static_cast<std::size_t>(n_) * dim_, "LatinHypercube::generate");
    const std::size_t n = static_cast<std::size_t>(n_);
    for (std::size_t j = 0; j < dim_; ++j) random_permutation(rng, out.data() + j, n, dim_);
    constexpr std::size_t block = 256;
    std::uint32_t cells[block];
    for (std::size_t t0 = 0; t0 < out.size(); t0 += block) {
      const std::size_t nb = std::min(block, out.size() - t0);
      for (std::size_t t = 0; t < nb; ++t) cells[t] = static_cast<std::uint32_t>(out[t0 + t]);
      jitter_cells(rng, cells, n_, out.data() + t0, nb);
    }
  }

  // The design's permutations, axis-major: perm[j·n + i] = π_j(i) (those of generate(), from
  // the same numbers; each axis's n entries contiguous, so the random moves stay in cache).
  void permutations(RandomStream& rng, std::span<std::uint32_t> perm) const {
    detail::check_size(perm.size(), static_cast<std::size_t>(n_) * dim_,
                       "LatinHypercube::permutations");
    const std::size_t n = static_cast<std::size_t>(n_);
    for (std::size_t j = 0; j < dim_; ++j) random_permutation(rng, perm.data() + j * n, n, 1);
  }

  // For estimators symmetric in the points (a sum of f): axis 0's permutation the identity,
  // axes 1 … dim−1 drawn as permutations() draws them. The point *set* has the distribution of
  // generate()'s: relabel point i as π_0⁻¹(i); the σ_j = π_j∘π_0⁻¹ are again independent
  // uniform permutations, and the jitters stay iid. So a sum over the points has exactly the
  // distribution it has with dim permutations, for one shuffle fewer (half the shuffling at
  // d = 2). The points themselves are not exchangeable (point i lies in interval i of axis 0):
  // never take a subset of them.
  void permutations_for_sum(RandomStream& rng, std::span<std::uint32_t> perm) const {
    detail::check_size(perm.size(), static_cast<std::size_t>(n_) * dim_,
                       "LatinHypercube::permutations_for_sum");
    const std::size_t n = static_cast<std::size_t>(n_);
    for (std::size_t i = 0; i < n; ++i) perm[i] = static_cast<std::uint32_t>(i);
    for (std::size_t j = 1; j < dim_; ++j) random_permutation(rng, perm.data() + j * n, n, 1);
  }

  // Points first … first + count − 1 of the design of permutations_for_sum(`perm`): their
  // intervals, point-major (count·dim() values; axis 0's are first + j, perm's axis 0 unread).
  void intervals_for_sum(std::span<const std::uint32_t> perm, std::uint64_t first,
                         std::uint64_t count, std::span<std::uint32_t> cells) const {
    detail::check_size(perm.size(), static_cast<std::size_t>(n_) * dim_,
                       "LatinHypercube::intervals_for_sum");
    detail::check_size(cells.size(), static_cast<std::size_t>(count) * dim_,
                       "LatinHypercube::intervals_for_sum");
    if (first > n_ || count > n_ - first) [[unlikely]]
      detail::throw_invalid("LatinHypercube::intervals_for_sum: points out of range");
    detail::gather_intervals(perm.data(), static_cast<std::size_t>(n_), dim_,
                             static_cast<std::size_t>(first), static_cast<std::size_t>(count),
                             cells.data());
  }

  // x[t] = (interval[t] + u_t)/n for out.size() uniforms u_t of rng, in order: the jitter of
  // generate(), which gives point i's coordinates intervals π_0(i), …, π_(dim−1)(i); called on
  // consecutive stretches of those, it gives generate()'s points.
  void jitter(RandomStream& rng, std::span<const std::uint32_t> interval,
              std::span<double> out) const {
    detail::check_size(out.size(), interval.size(), "LatinHypercube::jitter");
    jitter_cells(rng, interval.data(), n_, out.data(), out.size());
  }

 private:
  std::size_t dim_;
  std::uint64_t n_;
};

}  // namespace ruleta::mc
