// Combined estimators: multiple importance sampling (Veach & Guibas 1995; Veach 1997 ch. 9).
//
// Multi-sample model: technique i draws n_i samples X_ij ~ p_i and
//   F = Σ_i (1/n_i) Σ_j w_i(X_ij) f(X_ij) / p_i(X_ij),
// unbiased when Σ_i w_i = 1 wherever f ≠ 0. The techniques are sampled independently, so
//   Var F = Σ_i Var[w_i f / p_i]_{p_i} / n_i,
// estimated from each technique's own sample variance (every technique with n_i > 0 needs
// n_i ≥ 2). Weights come from mis::Heuristic on q_k = n_k p_k(x).
//
// One-sample model: pick technique i with probability c_i, draw X ~ p_i, and score
//   F₁ = w_i(X) f(X) / (c_i p_i(X)),   q_k = c_k p_k(X);
// with the balance heuristic this is f / Σ_k c_k p_k, i.e. sampling the mixture density.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "mc/accumulator.h"
#include "mc/estimate.h"
#include "mc/estimators/importance.h"
#include "mc/estimators/require.h"
#include "mc/integrand.h"
#include "mc/mis.h"
#include "mc/parallel.h"
#include "mc/rng.h"

namespace ruleta::mc {

namespace detail {
template <Technique T>
void check_techniques(std::span<const T> techniques, std::size_t counts, const char* what) {
  if (techniques.empty()) throw std::invalid_argument(std::string(what) + ": no techniques");
  if (counts != techniques.size())
    throw std::invalid_argument(std::string(what) +
                                ": one sample count (or probability) per technique");
  for (const T& t : techniques)
    if (t.dim() != techniques[0].dim())
      throw std::invalid_argument(std::string(what) + ": techniques differ in dimension");
}
}  // namespace detail

template <Integrand F, Technique T>
Estimate mis_multi_sample(const F& f, std::span<const T> techniques,
                          std::span<const std::uint64_t> counts, const mis::Heuristic& heuristic,
                          const RunOptions& options = {}) {
  detail::check_techniques(techniques, counts.size(), "multi-sample MIS");
  const std::size_t k = techniques.size(), d = techniques[0].dim();
  std::uint64_t total_n = 0;
  for (std::uint64_t n : counts) {
    if (n == 1)
      throw std::invalid_argument("multi-sample MIS: a technique with samples needs at least 2");
    total_n += n;
  }
  require_samples(total_n, 2, "multi-sample MIS");
  std::vector<double> share(k);
  for (std::size_t i = 0; i < k; ++i)
    share[i] = static_cast<double>(counts[i]) / static_cast<double>(total_n);

  const Stopwatch clock;
  double value = 0.0, variance = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    if (counts[i] == 0) continue;
    const std::uint64_t stream_seed = hash_combine(options.seed, i);
    const Accumulator acc = reduce_chunks<Accumulator>(
        counts[i], options.chunk, options.threads,
        [&](std::uint64_t c, std::uint64_t begin, std::uint64_t end, Accumulator& out) {
          RandomStream rng(stream_seed, c);
          std::vector<double> u(d), x(d), q(k);
          ShiftedSum sum;
          for (std::uint64_t j = begin; j < end; ++j) {
            for (double& v : u) v = rng.uniform();
            const double pi =
                techniques[i].sample(std::span<const double>(u), std::span<double>(x));
            const std::span<const double> cx(x);
            for (std::size_t m = 0; m < k; ++m)
              q[m] = static_cast<double>(counts[m]) * (m == i ? pi : techniques[m].pdf(cx));
            const double w = heuristic.weight(i, q, share);
            sum.add(w == 0.0 ? 0.0 : w * importance_ratio(static_cast<double>(f(cx)), pi, cx));
          }
          out = sum.to_accumulator();
        });
    value += acc.mean();
    variance += acc.variance() / static_cast<double>(counts[i]);
  }
  return Estimate{value, std::sqrt(variance), total_n, total_n, clock.seconds()};
}

template <Integrand F, Technique T>
Estimate mis_one_sample(const F& f, std::span<const T> techniques,
                        std::span<const double> probabilities, const mis::Heuristic& heuristic,
                        std::uint64_t n, const RunOptions& options = {}) {
  detail::check_techniques(techniques, probabilities.size(), "one-sample MIS");
  require_samples(n, 2, "one-sample MIS");
  const std::size_t k = techniques.size(), d = techniques[0].dim();
  double total_p = 0.0;
  for (double c : probabilities) {
    if (!(c >= 0.0))
      throw std::invalid_argument("one-sample MIS: probabilities must be non-negative");
    total_p += c;
  }
  if (!(std::abs(total_p - 1.0) < 1e-9))
    throw std::invalid_argument("one-sample MIS: technique probabilities must sum to 1");
  const std::vector<double> share(probabilities.begin(), probabilities.end());

  const Stopwatch clock;
  const Accumulator total = reduce_chunks<Accumulator>(
      n, options.chunk, options.threads,
      [&](std::uint64_t c, std::uint64_t begin, std::uint64_t end, Accumulator& out) {
        RandomStream rng(options.seed, c);
        std::vector<double> u(d), x(d), q(k);
        ShiftedSum sum;
        for (std::uint64_t j = begin; j < end; ++j) {
          // Select technique i with probability c_i (inverse CDF of the discrete distribution).
          const double s = rng.uniform();
          std::size_t i = 0;
          for (double cdf = share[0]; i + 1 < k && !(s < cdf); cdf += share[++i]) {}
          for (double& v : u) v = rng.uniform();
          const double pi = techniques[i].sample(std::span<const double>(u), std::span<double>(x));
          const std::span<const double> cx(x);
          for (std::size_t m = 0; m < k; ++m)
            q[m] = share[m] * (m == i ? pi : techniques[m].pdf(cx));
          const double w = heuristic.weight(i, q, share);
          sum.add(w == 0.0 ? 0.0
                           : w * importance_ratio(static_cast<double>(f(cx)), share[i] * pi, cx));
        }
        out = sum.to_accumulator();
      });
  return total.estimate(n, clock.seconds());
}

}  // namespace ruleta::mc
