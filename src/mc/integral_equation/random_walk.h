// random_walk: the collision estimator of f(x₀) with Russian roulette (unbiased).
//
// A walk x₀ = X₀, X₁, X₂, … with weights W₀ = 1, W_{k+1} = W_k K(X_k, X_{k+1}) / (s_k
// p(X_{k+1}|X_k)) (step.h) scores
//   ξ(x₀) = Σ_{k=0}^{N} W_k g(X_k),        E[ξ] = Σ_k (T^k g)(x₀) = f(x₀)
// whenever the Neumann series converges (Spanier & Gelbard 1969; Kalos & Whitlock, ch. 7).
// A path tracer is this estimator on the rendering equation, with the BSDF sampler as the
// transition and emitted radiance as g.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>

#include "mc/integral_equation/problem.h"
#include "mc/integral_equation/roulette.h"
#include "mc/integral_equation/step.h"
#include "mc/integral_equation/walk_estimate.h"
#include "mc/parallel.h"

namespace ruleta::mc::integral_equation {

// One primary estimate ξ(x₀).
template <class Problem>
WalkScore random_walk_score(const Problem& problem, const Point& x0, RandomStream& rng,
                            const WalkOptions& options) {
  const std::size_t d = problem.dim;
  Point x = x0;
  double w = 1.0;
  double score = problem.source(coords(x, d));
  std::uint64_t n = 0;
  while (advance(problem, problem.kernel, options.roulette, x, w, rng)) {
    if (!std::isfinite(w)) throw_weight_overflow(n);
    if (++n >= options.max_length) throw_walk_cap(options.max_length);
    score += w * problem.source(coords(x, d));
  }
  return {score, n};
}

// f(x₀) from `walks` walks; `point` addresses this point's random streams (walk_estimate.h).
template <class Problem>
WalkEstimate random_walk(const Problem& problem, std::span<const double> x0, std::uint64_t walks,
                         const WalkOptions& options = {}, const RunOptions& run = {},
                         std::uint64_t point = 0) {
  check_dimension(problem.dim, "random_walk");
  check_point(x0, problem.dim, "random_walk");
  check_roulette(problem, options.roulette);
  const Point start = to_point(x0);
  return run_walks(walks, point, run, [&](RandomStream& rng) {
    return random_walk_score(problem, start, rng, options);
  });
}

}  // namespace ruleta::mc::integral_equation
