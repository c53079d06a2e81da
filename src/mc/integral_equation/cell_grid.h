// CellGrid: the regular grid of n^d cubic cells of width 1/n that tile [0,1]^d, and sampling
// a cell from a tabulated cumulative distribution. The tabulated samplers (source_sampler.h,
// subcritical.h) are piecewise-constant densities on such a grid: cell j drawn with
// probability π_j, then a uniform point in it, so p(y) = π_{cell(y)} · n^d.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

#include "mc/integral_equation/problem.h"
#include "mc/rng.h"

namespace ruleta::mc::integral_equation {

class CellGrid {
 public:
  CellGrid(std::size_t dim, std::size_t cells_per_axis) : dim_(dim), n_(cells_per_axis) {
    check_dimension(dim, "CellGrid");
    if (n_ < 1) throw std::invalid_argument("CellGrid: need at least one cell per axis");
    size_ = 1;
    for (std::size_t k = 0; k < dim_; ++k) size_ *= n_;
  }

  std::size_t dim() const { return dim_; }
  std::size_t cells_per_axis() const { return n_; }
  std::size_t size() const { return size_; }
  double cell_volume() const { return 1.0 / static_cast<double>(size_); }

  // Index of the cell containing x (last coordinate fastest); x_i = 1 goes to the last cell.
  std::size_t cell_of(std::span<const double> x) const {
    std::size_t j = 0;
    for (std::size_t k = 0; k < dim_; ++k) {
      const double c = x[k] * static_cast<double>(n_);
      std::size_t i = c > 0.0 ? static_cast<std::size_t>(c) : 0;
      j = j * n_ + std::min(i, n_ - 1);
    }
    return j;
  }

  // Centre of cell j.
  void center(std::size_t j, std::span<double> x) const {
    point_in(j, std::span<const double>{}, x);
  }

  // The point of cell j at local coordinates u ∈ [0,1)^d (u empty: the centre).
  void point_in(std::size_t j, std::span<const double> u, std::span<double> x) const {
    const double h = 1.0 / static_cast<double>(n_);
    for (std::size_t k = dim_; k-- > 0;) {
      const std::size_t i = j % n_;
      j /= n_;
      x[k] = (static_cast<double>(i) + (u.empty() ? 0.5 : u[k])) * h;
    }
  }

 private:
  std::size_t dim_, n_, size_;
};

// Row x of a kernel tabulated at the cell centres: row[j] = K(x, c_j), j in cell order.
template <KernelFunction Kernel>
void kernel_row(const CellGrid& grid, const Kernel& kernel, std::span<const double> x,
                std::span<double> row) {
  Point y{};
  for (std::size_t j = 0; j < grid.size(); ++j) {
    grid.center(j, coords(y, grid.dim()));
    row[j] = kernel(x, coords(y, grid.dim()));
  }
}

// Inclusive running sums of `weights` normalised to end at 1 (empty if the total is 0).
inline std::vector<double> normalized_cdf(std::span<const double> weights) {
  std::vector<double> cdf(weights.size());
  double sum = 0.0;
  for (std::size_t j = 0; j < weights.size(); ++j) cdf[j] = (sum += weights[j]);
  if (!(sum > 0.0)) return {};
  for (double& c : cdf) c /= sum;
  cdf.back() = 1.0;
  return cdf;
}

// The index j with cdf[j−1] ≤ u < cdf[j], skipping zero-probability cells.
inline std::size_t sample_cdf(std::span<const double> cdf, double u) {
  const auto it = std::upper_bound(cdf.begin(), cdf.end(), u);
  return std::min<std::size_t>(static_cast<std::size_t>(it - cdf.begin()), cdf.size() - 1);
}

inline double cdf_probability(std::span<const double> cdf, std::size_t j) {
  return j == 0 ? cdf[0] : cdf[j] - cdf[j - 1];
}

}  // namespace ruleta::mc::integral_equation
