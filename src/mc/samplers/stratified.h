// StratifiedSampler: jittered stratification of [0, 1)^d into n^d congruent cells
// (n = strata_per_axis). Stratum s is read as d base-n digits, axis 0 fastest:
//   s = Σ_i k_i n^i,  cell = Π_i [k_i/n, (k_i+1)/n),  x_i = (k_i + u_i)/n,  u_i ~ U[0, 1).
// One point per stratum (N = n^d points, cell volume 1/N) gives the unbiased estimator
// (1/N) Σ_s f(x_s) with Var = (1/N²) Σ_s σ_s², σ_s² the variance of f within cell s; by the law
// of total variance (1/N) Σ_s σ_s² ≤ σ², so it never does worse than crude sampling.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "mc/rng.h"
#include "mc/samplers/unit_interval.h"

namespace ruleta::mc {

class StratifiedSampler {
 public:
  StratifiedSampler(std::size_t dim, std::uint32_t strata_per_axis)
      : dim_(dim), n_(strata_per_axis) {
    if (dim == 0) throw std::invalid_argument("StratifiedSampler: dimension must be at least 1");
    if (strata_per_axis == 0)
      throw std::invalid_argument("StratifiedSampler: strata_per_axis must be at least 1");
    constexpr std::uint64_t limit = std::uint64_t{1} << 62;
    std::uint64_t strata = 1;
    for (std::size_t i = 0; i < dim; ++i) {
      if (strata > limit / n_)
        throw std::invalid_argument("StratifiedSampler: " + std::to_string(strata_per_axis) + "^" +
                                    std::to_string(dim) + " strata overflow 2^62");
      strata *= n_;
    }
    strata_ = strata;
  }

  std::size_t dim() const { return dim_; }
  std::uint32_t strata_per_axis() const { return n_; }
  std::uint64_t strata() const { return strata_; }

  // The jittered point of stratum `stratum` ∈ [0, strata()); draws dim() numbers from rng.
  void point(std::uint64_t stratum, RandomStream& rng, std::span<double> out) const {
    detail::check_size(out.size(), dim_, "StratifiedSampler::point");
    if (stratum >= strata_) [[unlikely]]
      detail::throw_invalid("StratifiedSampler::point: stratum " + std::to_string(stratum) +
                            " out of range [0, " + std::to_string(strata_) + ")");
    for (std::size_t i = 0; i < dim_; ++i) {
      const std::uint64_t k = stratum % n_;
      stratum /= n_;
      out[i] = detail::jittered(k, rng.uniform(), n_);
    }
  }

  // Walking consecutive strata without division: cell() gives the digits k_i of a stratum
  // (axis 0 fastest), next_cell() steps them to the following stratum like an odometer, and
  // point_in_cell(k, …) is the point point(stratum, …) gives, from the same numbers.
  void cell(std::uint64_t stratum, std::span<std::uint32_t> k) const {
    detail::check_size(k.size(), dim_, "StratifiedSampler::cell");
    if (stratum >= strata_) [[unlikely]]
      detail::throw_invalid("StratifiedSampler::cell: stratum " + std::to_string(stratum) +
                            " out of range [0, " + std::to_string(strata_) + ")");
    for (std::size_t i = 0; i < dim_; ++i) {
      k[i] = static_cast<std::uint32_t>(stratum % n_);
      stratum /= n_;
    }
  }
  void next_cell(std::span<std::uint32_t> k) const {
    for (std::size_t i = 0; i < dim_ && ++k[i] == n_; ++i) k[i] = 0;
  }
  void point_in_cell(std::span<const std::uint32_t> k, RandomStream& rng,
                     std::span<double> out) const {
    detail::check_size(out.size(), dim_, "StratifiedSampler::point_in_cell");
    for (std::size_t i = 0; i < dim_; ++i) out[i] = detail::jittered(k[i], rng.uniform(), n_);
  }

 private:
  std::size_t dim_;
  std::uint32_t n_;
  std::uint64_t strata_ = 1;
};

}  // namespace ruleta::mc
