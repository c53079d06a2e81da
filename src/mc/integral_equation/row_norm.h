// The row norm of the integral operator (T f)(x) = ∫_D K(x, y) f(y) dy on D = [0,1]^d,
//
//   ‖T‖∞ = sup_x ∫_D |K(x, y)| dy,
//
// the operator norm of T on bounded functions: ‖Tⁿ g‖∞ ≤ ‖T‖∞ⁿ ‖g‖∞, so ‖T‖∞ < 1 is the
// standard sufficient condition for the Neumann series Σ Tⁿ g to converge (the solution of
// f = g + T f). A walk with a fixed survival probability cannot see a divergent series — its
// walks end, only the weights of their scores grow — so its callers check this up front.
//
// Estimated by the midpoint rule on a CellGrid: x and y run over the cell centres, the row
// integral is the mean of |K| over the centres and the sup is taken over the rows. An
// estimate, not a bound: exact for kernels linear in y on each row, and a kernel that peaks
// between centres is under-read.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "mc/integral_equation/cell_grid.h"
#include "mc/integral_equation/problem.h"

namespace ruleta::mc::integral_equation {

struct RowNorm {
  double value = 0.0;  // max over the rows of the midpoint ∫|K(x, y)| dy
  Point at{};          // the row's x (the first row attaining the max)
};

// Default cells per axis: 64 (d = 1), 16 (d = 2), 8 (d = 3): 4096, 65536 and 262144 kernel
// evaluations.
inline std::size_t row_norm_default_cells(std::size_t dim) {
  return dim == 1 ? 64 : dim == 2 ? 16 : 8;
}

template <KernelFunction Kernel>
RowNorm row_norm(const Kernel& kernel, std::size_t dim, std::size_t cells_per_axis = 0) {
  const CellGrid grid(dim, cells_per_axis ? cells_per_axis : row_norm_default_cells(dim));
  RowNorm norm;
  Point x{};
  std::vector<double> k(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    grid.center(i, coords(x, dim));
    kernel_row(grid, kernel, coords(x, dim), k);
    double row = 0.0;
    for (double v : k) row += std::abs(v);
    row /= static_cast<double>(grid.size());
    if (row > norm.value) norm = {row, x};
  }
  return norm;
}

// ‖T‖∞ < 1 (midpoint estimate): the Neumann series converges.
inline bool neumann_series_converges(const RowNorm& norm) { return norm.value < 1.0; }

}  // namespace ruleta::mc::integral_equation
