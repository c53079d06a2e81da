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

  // The digits of `count` consecutive strata from k on, each written `repeat` times (rows of
  // dim() digits, `out` holds count·repeat·dim() values); k is stepped past them as next_cell()
  // steps it. For dim() ≤ 8 the digits live in registers (the dimension a template argument),
  // so a row costs dim() stores and a stratum one increment and one compare.
  void cells(std::span<std::uint32_t> k, std::uint32_t repeat, std::uint64_t count,
             std::uint32_t* out) const {
    detail::check_size(k.size(), dim_, "StratifiedSampler::cells");
    switch (dim_) {
      case 1:
        return cells_of<1>(k, repeat, count, out);
      case 2:
        return cells_of<2>(k, repeat, count, out);
      case 3:
        return cells_of<3>(k, repeat, count, out);
      case 4:
        return cells_of<4>(k, repeat, count, out);
      case 5:
        return cells_of<5>(k, repeat, count, out);
      case 6:
        return cells_of<6>(k, repeat, count, out);
      case 7:
        return cells_of<7>(k, repeat, count, out);
      case 8:
        return cells_of<8>(k, repeat, count, out);
      default:
        for (std::uint64_t j = 0; j < count; ++j, next_cell(k))
          for (std::uint32_t i = 0; i < repeat; ++i, out += dim_)
            for (std::size_t a = 0; a < dim_; ++a) out[a] = k[a];
    }
  }

 private:
  template <std::size_t D>
  void cells_of(std::span<std::uint32_t> k, std::uint32_t repeat, std::uint64_t count,
                std::uint32_t* out) const {
    std::uint32_t digit[D];
    for (std::size_t a = 0; a < D; ++a) digit[a] = k[a];
    for (std::uint64_t j = 0; j < count; ++j) {
      for (std::uint32_t i = 0; i < repeat; ++i, out += D)
        for (std::size_t a = 0; a < D; ++a) out[a] = digit[a];
      if (++digit[0] == n_) [[unlikely]] {  // the odometer's carry, once in n strata
        digit[0] = 0;
        for (std::size_t a = 1; a < D && ++digit[a] == n_; ++a) digit[a] = 0;
      }
    }
    for (std::size_t a = 0; a < D; ++a) k[a] = digit[a];
  }

  std::size_t dim_;
  std::uint32_t n_;
  std::uint64_t strata_ = 1;
};

}  // namespace ruleta::mc
