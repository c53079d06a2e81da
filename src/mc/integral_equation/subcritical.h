// The subcritical kernel-proportional transition, for kernels K ≥ 0 with
//   P(x) = ∫_D K(x, y) dy < 1   for all x
// ("subcritical": every collision absorbs the fraction 1 − P(x)). The walk survives at x with
// probability P(x) and moves to y ~ K(x, ·)/P(x); the weight factor K / (P · p) is then 1, and
// the walk is the analog simulation of the physical process (Spanier & Gelbard 1969, §3.2).
//
// K is tabulated on a CellGrid: row r (the cell of x) holds K(c_r, c_j) at the cell centres;
// y is drawn from the row's piecewise-constant density mixed with the uniform one,
//   p(y | x) = (1 − ε) · K(c_r, c_{cell(y)}) / Σ_j K(c_r, c_j) · n^d + ε,
// and the survival is P̂(x) = the user's ∫K at x, or the midpoint sum Σ_j K(c_r, c_j) / n^d.
// The walk's weight factor K(x, y) / (P̂(x) p(y|x)) keeps it unbiased whatever the table's
// error; a good table only makes the factor close to 1.
//
// If P̂ ≥ 1 at any tabulation point the series may diverge (‖T‖∞ = sup_x ∫|K| ≥ 1): the
// constructor throws DivergenceError. K < 0 at a tabulation point is std::invalid_argument.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "mc/integral_equation/cell_grid.h"
#include "mc/integral_equation/problem.h"
#include "mc/integral_equation/roulette.h"
#include "mc/rng.h"

namespace ruleta::mc::integral_equation {

class KernelProportionalTransition {
 public:
  // ∫_D K(x, y) dy as a function of x, when known in closed form.
  using KernelIntegral = std::function<double(std::span<const double>)>;

  // Default cells per axis: 128 (d = 1), 24 (d = 2), 8 (d = 3): at most 331 776 table entries.
  static std::size_t default_cells(std::size_t dim) { return dim == 1 ? 128 : dim == 2 ? 24 : 8; }

  template <KernelFunction Kernel>
  KernelProportionalTransition(const Kernel& kernel, std::size_t dim,
                               KernelIntegral kernel_integral = {}, std::size_t cells_per_axis = 0,
                               double defensive = 0.05)
      : grid_(dim, cells_per_axis ? cells_per_axis : default_cells(dim)),
        defensive_(defensive),
        integral_(std::move(kernel_integral)) {
    if (!(defensive > 0.0 && defensive <= 1.0))
      throw std::invalid_argument("subcritical transition: defensive fraction must be in (0, 1]");
    const std::size_t m = grid_.size();
    cdf_.resize(m * m);
    survival_.resize(m);
    std::vector<double> row(m);
    Point x{}, y{};
    for (std::size_t r = 0; r < m; ++r) {
      grid_.center(r, coords(x, dim));
      kernel_row(grid_, kernel, coords(x, dim), row);
      double sum = 0.0;
      for (std::size_t j = 0; j < m; ++j) {
        const double k = row[j];
        if (!(k >= 0.0) || !std::isfinite(k)) {
          grid_.center(j, coords(y, dim));
          throw std::invalid_argument("subcritical transition needs a finite kernel K >= 0; K(" +
                                      describe(x, dim) + ", " + describe(y, dim) +
                                      ") = " + std::to_string(k));
        }
        sum += k;
      }
      const double p = integral_ ? integral_(coords(x, dim)) : sum * grid_.cell_volume();
      if (!(p < 1.0)) {
        std::ostringstream msg;
        msg << "kernel is not subcritical: survival P(x) = integral of K(x,y) dy = " << p
            << " >= 1 at x = " << describe(x, dim) << (integral_ ? "" : " (tabulated)")
            << "; the Neumann series may diverge (||T|| >= 1)";
        throw DivergenceError(msg.str());
      }
      if (!(p >= 0.0)) throw std::invalid_argument("subcritical transition: integral of K < 0");
      survival_[r] = p;
      const std::vector<double> c = normalized_cdf(row);
      if (c.empty())
        std::fill(cdf_.begin() + static_cast<std::ptrdiff_t>(r * m),
                  cdf_.begin() + static_cast<std::ptrdiff_t>((r + 1) * m), -1.0);  // K(c_r, ·) ≡ 0
      else
        std::copy(c.begin(), c.end(), cdf_.begin() + static_cast<std::ptrdiff_t>(r * m));
    }
  }

  // P̂(x): the probability that a walk at x goes on.
  double survival(std::span<const double> x) const {
    return integral_ ? std::clamp(integral_(x), 0.0, 1.0) : survival_[grid_.cell_of(x)];
  }

  // Largest survival at the tabulation points: an estimate of ‖T‖∞.
  double max_survival() const { return *std::max_element(survival_.begin(), survival_.end()); }

  double sample(std::span<const double> x, RandomStream& rng, std::span<double> y) const {
    const std::size_t d = grid_.dim();
    const std::span<const double> row = row_cdf(grid_.cell_of(x));
    if (row[0] < 0.0 || rng.uniform() < defensive_) {
      for (std::size_t k = 0; k < d; ++k) y[k] = rng.uniform();
    } else {
      Point u{};
      const std::size_t j = sample_cdf(row, rng.uniform());
      for (std::size_t k = 0; k < d; ++k) u[k] = rng.uniform();
      grid_.point_in(j, coords(u, d), y);
    }
    return pdf(x, y);
  }

  double pdf(std::span<const double> x, std::span<const double> y) const {
    const std::span<const double> row = row_cdf(grid_.cell_of(x));
    if (row[0] < 0.0) return 1.0;
    const double cell = cdf_probability(row, grid_.cell_of(y)) * static_cast<double>(grid_.size());
    return (1.0 - defensive_) * cell + defensive_;
  }

  const CellGrid& grid() const { return grid_; }

 private:
  std::span<const double> row_cdf(std::size_t r) const {
    return {cdf_.data() + r * grid_.size(), grid_.size()};
  }
  static std::string describe(const Point& p, std::size_t dim) {
    std::ostringstream s;
    s << '(';
    for (std::size_t k = 0; k < dim; ++k) s << (k ? ", " : "") << p[k];
    s << ')';
    return s.str();
  }

  CellGrid grid_;
  double defensive_;
  KernelIntegral integral_;
  std::vector<double> cdf_;       // m rows of m cumulative probabilities (−1: empty row)
  std::vector<double> survival_;  // P̂ at the row centres
};

// The problem with its kernel-proportional transition, ready for Roulette::subcritical().
template <class Problem>
auto with_subcritical_transition(const Problem& problem,
                                 KernelProportionalTransition::KernelIntegral kernel_integral = {},
                                 std::size_t cells_per_axis = 0) {
  check_dimension(problem.dim, "with_subcritical_transition");
  return with_transition(
      problem, KernelProportionalTransition(problem.kernel, problem.dim, std::move(kernel_integral),
                                            cells_per_axis));
}

}  // namespace ruleta::mc::integral_equation
