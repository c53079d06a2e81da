// neumann_series: the Neumann series f = Σ_{k≥0} T^k g truncated after L terms,
//   f_L(x₀) = Σ_{k=0}^{L} (T^k g)(x₀),
// estimated by walks of exactly L steps without roulette:
//   ξ_L = Σ_{k=0}^{L} W_k g(X_k),   W₀ = 1,  W_{k+1} = W_k K(X_k, X_{k+1}) / p(X_{k+1} | X_k).
// E[ξ_L] = f_L: the estimator is biased by the missing terms f − f_L = Σ_{k>L} T^k g
// (for ‖T‖ < 1 at most ‖T‖^{L+1} ‖f‖). Russian roulette (random_walk.h) removes the bias.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "mc/integral_equation/problem.h"
#include "mc/integral_equation/walk_estimate.h"
#include "mc/parallel.h"

namespace ruleta::mc::integral_equation {

inline constexpr std::uint64_t max_series_length = 1'000'000;

template <class Problem>
WalkScore neumann_series_score(const Problem& problem, const Point& x0, std::uint64_t length,
                               RandomStream& rng) {
  const std::size_t d = problem.dim;
  Point x = x0, y{};
  double w = 1.0;
  double score = problem.source(coords(x, d));
  for (std::uint64_t k = 0; k < length; ++k) {
    const double q = problem.transition.sample(coords(x, d), rng, coords(y, d));
    if (!(q > 0.0)) return {score, k};
    w *= problem.kernel(coords(x, d), coords(y, d)) / q;
    x = y;
    score += w * problem.source(coords(x, d));
  }
  return {score, length};
}

template <class Problem>
WalkEstimate neumann_series(const Problem& problem, std::span<const double> x0,
                            std::uint64_t length, std::uint64_t walks, const RunOptions& run = {},
                            std::uint64_t point = 0) {
  check_dimension(problem.dim, "neumann_series");
  check_point(x0, problem.dim, "neumann_series");
  if (length > max_series_length)
    throw std::invalid_argument("neumann_series: length " + std::to_string(length) + " exceeds " +
                                std::to_string(max_series_length));
  const Point start = to_point(x0);
  return run_walks(walks, point, run, [&](RandomStream& rng) {
    return neumann_series_score(problem, start, length, rng);
  });
}

}  // namespace ruleta::mc::integral_equation
