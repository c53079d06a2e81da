// adjoint: the forward ("light tracing") estimator of a functional ⟨w, f⟩ = ∫_D w(x) f(x) dx.
//
// With the adjoint operator (T* φ)(y) = ∫ K(x, y) φ(x) dx, ⟨w, T^k g⟩ = ⟨(T*)^k w, g⟩, so the
// walk may start at the source instead of at the detector w: X₀ ~ h (a density close to |g|,
// source_sampler.h), W₀ = g(X₀)/h(X₀), then X_{k+1} ~ p(· | X_k) with
//   W_{k+1} = W_k K(X_{k+1}, X_k) / (s_k p(X_{k+1} | X_k))      (note the transposed kernel)
// and the score
//   ξ = Σ_{k=0}^{N} W_k w(X_k),       E[ξ] = Σ_k ⟨w, T^k g⟩ = ⟨w, f⟩.
// Particles leave the source and are scored where the detector w sees them: a light tracer
// with w the camera's importance. A subcritical roulette here should use a transition
// tabulated on the transposed kernel (with_subcritical_transition on transpose(problem));
// any transition keeps the estimator unbiased.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>

#include "mc/integral_equation/problem.h"
#include "mc/integral_equation/roulette.h"
#include "mc/integral_equation/source_sampler.h"
#include "mc/integral_equation/step.h"
#include "mc/integral_equation/walk_estimate.h"
#include "mc/parallel.h"

namespace ruleta::mc::integral_equation {

// The problem of the adjoint equation f* = w + T* f* (kernel K(y, x), source w).
template <class Problem, PointFunction Weight>
auto transpose(const Problem& problem, Weight weight) {
  using K = Transposed<decltype(problem.kernel)>;
  return FredholmProblem<K, Weight, decltype(problem.transition)>{
      K{problem.kernel}, std::move(weight), problem.dim, problem.transition};
}

template <class Problem, PointFunction Weight, SourceSampler Sampler>
WalkScore adjoint_score(const Problem& problem, const Weight& weight, const Sampler& sampler,
                        RandomStream& rng, const WalkOptions& options) {
  const std::size_t d = problem.dim;
  Point x{};
  const double h = sampler.sample(rng, coords(x, d));
  if (!(h > 0.0)) return {0.0, 0};
  double w = problem.source(coords(x, d)) / h;
  double score = w * weight(coords(x, d));
  const auto transposed = [&problem](std::span<const double> a, std::span<const double> b) {
    return problem.kernel(b, a);
  };
  std::uint64_t n = 0;
  while (advance(problem, transposed, options.roulette, x, w, rng)) {
    if (!std::isfinite(w)) throw_weight_overflow(n);
    if (++n >= options.max_length) throw_walk_cap(options.max_length);
    score += w * weight(coords(x, d));
  }
  return {score, n};
}

template <class Problem, PointFunction Weight, SourceSampler Sampler>
WalkEstimate adjoint(const Problem& problem, const Weight& weight, const Sampler& sampler,
                     std::uint64_t walks, const WalkOptions& options = {},
                     const RunOptions& run = {}, std::uint64_t point = 0) {
  check_dimension(problem.dim, "adjoint");
  check_roulette(problem, options.roulette);
  return run_walks(walks, point, run, [&](RandomStream& rng) {
    return adjoint_score(problem, weight, sampler, rng, options);
  });
}

}  // namespace ruleta::mc::integral_equation
