// Control variates: g with a known integral J = ∫ g over the box.
//
// Fixed coefficient c (default 1, the classic "difference" estimator):
//   F = J·c + (1/N) Σ vol·[f(X) − c g(X)],   Var F = Var[vol(f − c g)]/N.
// Estimated-optimal coefficient (the regression estimator): with Y = vol f(X), Z = vol g(X),
//   ĉ = S_YZ / S_ZZ,   F = Ȳ − ĉ (Z̄ − J),
// whose variance is that of the regression residuals, (1 − ρ²) Var Y / N, estimated with the
// two fitted parameters' degrees of freedom removed:  s²_res = (S_YY − S_YZ²/S_ZZ) / (N − 2).
// Using ĉ from the same samples biases F by O(1/N), negligible beside its O(1/√N) error.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "mc/accumulator.h"
#include "mc/box.h"
#include "mc/estimate.h"
#include "mc/estimators/crude.h"
#include "mc/estimators/require.h"
#include "mc/integrand.h"
#include "mc/parallel.h"
#include "mc/rng.h"

namespace ruleta::mc {

struct ControlVariateEstimate {
  Estimate estimate;
  double coefficient = 1.0;  // c (fixed) or ĉ (estimated)
  double correlation = 0.0;  // sample correlation ρ of f and g
};

namespace detail {
template <Integrand F, Integrand G>
CovarianceAccumulator sample_pairs(const F& f, const G& g, const Box& box, std::uint64_t n,
                                   const RunOptions& options) {
  const double volume = box.volume();
  return reduce_chunks<CovarianceAccumulator>(
      n, options.chunk, options.threads,
      [&](std::uint64_t c, std::uint64_t begin, std::uint64_t end, CovarianceAccumulator& out) {
        RandomStream rng(options.seed, c);
        std::vector<double> x(box.dim());
        for (std::uint64_t i = begin; i < end; ++i) {
          uniform_point(box, rng, x);
          const std::span<const double> cx(x);
          out.add(volume * static_cast<double>(f(cx)), volume * static_cast<double>(g(cx)));
        }
      });
}
inline double correlation(const CovarianceAccumulator& a) {
  const double d = std::sqrt(a.sxx() * a.syy());
  return d > 0.0 ? a.sxy() / d : 0.0;
}
}  // namespace detail

template <Integrand F, Integrand G>
ControlVariateEstimate control_variate(const F& f, const G& g, double integral_g, const Box& box,
                                       std::uint64_t n, const RunOptions& options = {},
                                       double coefficient = 1.0) {
  require_samples(n, 2, "control variate");
  const Stopwatch clock;
  const CovarianceAccumulator a = detail::sample_pairs(f, g, box, n, options);
  const double nn = static_cast<double>(n);
  const double value = a.mean_x() - coefficient * (a.mean_y() - integral_g);
  // Var[Y − cZ] from the centred sums.
  const double s2 =
      (a.sxx() - 2.0 * coefficient * a.sxy() + coefficient * coefficient * a.syy()) / (nn - 1.0);
  return {Estimate{value, std::sqrt(std::max(s2, 0.0) / nn), n, 2 * n, clock.seconds()},
          coefficient, detail::correlation(a)};
}

template <Integrand F, Integrand G>
ControlVariateEstimate control_variate_regression(const F& f, const G& g, double integral_g,
                                                  const Box& box, std::uint64_t n,
                                                  const RunOptions& options = {}) {
  require_samples(n, 3, "control variate (regression)");
  const Stopwatch clock;
  const CovarianceAccumulator a = detail::sample_pairs(f, g, box, n, options);
  const double nn = static_cast<double>(n);
  const double c = a.syy() > 0.0 ? a.sxy() / a.syy() : 0.0;
  const double value = a.mean_x() - c * (a.mean_y() - integral_g);
  const double residual = a.sxx() - (a.syy() > 0.0 ? a.sxy() * a.sxy() / a.syy() : 0.0);
  const double s2 = std::max(residual, 0.0) / (nn - 2.0);
  return {Estimate{value, std::sqrt(s2 / nn), n, 2 * n, clock.seconds()}, c,
          detail::correlation(a)};
}

}  // namespace ruleta::mc
