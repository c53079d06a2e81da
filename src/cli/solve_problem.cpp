#include "cli/solve_problem.h"

#include <cmath>
#include <cstdio>

#include "cli/command.h"
#include "cli/number_parsing.h"
#include "mc/integral_equation/cell_grid.h"
#include "mc/integral_equation/row_norm.h"

namespace ruleta::cli {

namespace ie = mc::integral_equation;

std::vector<ie::Point> parse_points(const std::string& text, std::size_t dim) {
  std::vector<double> numbers;
  std::vector<ie::Point> points;
  const bool colons = text.find(':') != std::string::npos;
  for (const std::string& item : split(text, ',')) {
    if (colons) {
      const auto coords = split(item, ':');
      if (coords.size() != dim)
        throw UsageError("--at: point '" + trim(item) + "' has " + std::to_string(coords.size()) +
                         " coordinates, --dim is " + std::to_string(dim));
      ie::Point p{};
      for (std::size_t k = 0; k < dim; ++k) p[k] = parse_finite(trim(coords[k]), "--at");
      points.push_back(p);
    } else {
      numbers.push_back(parse_finite(trim(item), "--at"));
    }
  }
  if (!colons) {
    if (numbers.size() % dim != 0)
      throw UsageError("--at: " + std::to_string(numbers.size()) +
                       " numbers do not make points of dimension " + std::to_string(dim) +
                       " (give D numbers per point, or join coordinates with ':')");
    for (std::size_t i = 0; i < numbers.size(); i += dim) {
      ie::Point p{};
      for (std::size_t k = 0; k < dim; ++k) p[k] = numbers[i + k];
      points.push_back(p);
    }
  }
  if (points.empty()) throw UsageError("--at: no points given");
  for (const ie::Point& p : points)
    for (std::size_t k = 0; k < dim; ++k)
      if (!(p[k] >= 0.0 && p[k] <= 1.0))
        throw UsageError("--at: coordinate " + std::to_string(p[k]) +
                         " is outside the domain [0, 1]");
  return points;
}

double ExpressionKernel::operator()(std::span<const double> x, std::span<const double> y) const {
  double v[2 * ie::max_dim];
  for (std::size_t k = 0; k < dim; ++k) v[k] = x[k], v[dim + k] = y[k];
  return expr->local()(std::span<const double>(v, 2 * dim));
}

void check_finite(const ExpressionKernel& k, const ExpressionFunction& g, std::size_t dim) {
  const ie::CellGrid grid(dim, dim == 1 ? 9 : dim == 2 ? 5 : 3);
  ie::Point x{}, y{};
  std::vector<double> row(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    grid.center(i, ie::coords(x, dim));
    const double gx = g(ie::coords(x, dim));
    if (!std::isfinite(gx))
      throw UsageError("--source is not finite (" + std::to_string(gx) +
                       ") at x1 = " + std::to_string(x[0]));
    ie::kernel_row(grid, k, ie::coords(x, dim), row);
    for (std::size_t j = 0; j < grid.size(); ++j) {
      if (std::isfinite(row[j])) continue;
      grid.center(j, ie::coords(y, dim));
      throw UsageError("--kernel is not finite (" + std::to_string(row[j]) +
                       ") at x1 = " + std::to_string(x[0]) + ", y1 = " + std::to_string(y[0]));
    }
  }
}

void check_row_norm_for_fixed_survival(const ExpressionKernel& k, std::size_t dim) {
  const ie::RowNorm norm = ie::row_norm(k, dim);
  if (!ie::neumann_series_converges(norm))
    throw UsageError(
        "with a fixed --survival a divergent walk cannot be detected, and sup_x ∫|K(x,y)| dy ≈ " +
        std::to_string(norm.value) + " ≥ 1 (at x1 = " + std::to_string(norm.at[0]) +
        "): the Neumann series may diverge; omit --survival (weight roulette), or use --method "
        "subcritical or nystrom");
}

std::string describe_point(const ie::Point& p, std::size_t dim) {
  std::string s = "f(";
  char buf[64];
  for (std::size_t k = 0; k < dim; ++k) {
    std::snprintf(buf, sizeof buf, "%s%g", k ? ", " : "", p[k]);
    s += buf;
  }
  return s + ")";
}

}  // namespace ruleta::cli
