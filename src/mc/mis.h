// Combined estimators: the weighting functions of multiple importance sampling
// (Veach & Guibas 1995; Veach 1997, ch. 9).
//
// With techniques i = 1..k drawing n_i samples from densities p_i, the multi-sample estimator
//   F = Σ_i (1/n_i) Σ_j w_i(X_ij) f(X_ij) / p_i(X_ij)
// is unbiased whenever Σ_i w_i(x) = 1 wherever f(x) ≠ 0. Every weight below is a function of
// the "effective densities" q_i = n_i p_i(x) (or c_i p_i(x) for the one-sample model):
//   average   w_i = n_i / Σ n_k                      (constant; the plain mixture of estimators)
//   maximum   w_i = 1 if q_i is the largest, else 0   (ties go to the lowest index)
//   balance   w_i = q_i / Σ q_k
//   power     w_i = q_i^β / Σ q_k^β                   (β = 2 is Veach's recommendation)
//   cutoff    w_i = q_i / Σ_{q_k ≥ α q_max} q_k  if q_i ≥ α q_max, else 0
// The same functions weigh light against BSDF sampling in the path tracer.
// All return 0, never NaN, when every q is 0, and handle infinite q (delta densities).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ruleta::mc::mis {

enum class Kind { average, maximum, balance, power, cutoff };

struct Heuristic {
  Kind kind = Kind::power;
  double parameter = 2.0;  // β for power, α for cutoff

  // Weight of technique i given all effective densities q (q_k = n_k p_k(x)) and the sample
  // counts' shares (only the average heuristic uses them: share_i = n_i / Σ n_k).
  double weight(std::size_t i, std::span<const double> q, std::span<const double> share) const;
};

inline Heuristic average() { return {Kind::average, 0.0}; }
inline Heuristic maximum() { return {Kind::maximum, 0.0}; }
inline Heuristic balance() { return {Kind::balance, 1.0}; }
inline Heuristic power(double beta = 2.0) { return {Kind::power, beta}; }
inline Heuristic cutoff(double alpha = 0.1) { return {Kind::cutoff, alpha}; }

// Parses "average|maximum|balance|power|cutoff"; throws std::invalid_argument otherwise.
Heuristic parse_heuristic(std::string_view name, double parameter);
std::string_view name(Kind kind);

// Two-technique forms used in the inner loops of the renderer (f: the technique that drew the
// sample, g: the other one), equal to the general ones for k = 2: ∞ against ∞ gives ½, 0 against
// 0 gives 0, and densities whose squares (or sum) over- or underflow are scaled by the larger.
inline double balance_heuristic(double nf, double pf, double ng, double pg) {
  const double f = nf * pf, g = ng * pg;
  if (std::isinf(f)) return std::isinf(g) ? 0.5 : 1.0;
  if (std::isinf(g)) return 0.0;
  const double s = f + g;
  if (s < std::numeric_limits<double>::infinity()) return s > 0.0 ? f / s : 0.0;
  return 1.0 / (1.0 + g / f);  // both near the largest double
}

inline double power_heuristic(double beta, double nf, double pf, double ng, double pg) {
  const double f = nf * pf, g = ng * pg;
  if (std::isinf(f)) return std::isinf(g) ? 0.5 : 1.0;
  if (std::isinf(g)) return 0.0;
  if (beta == 2.0) {
    const double f2 = f * f, s = f2 + g * g;
    if (s > 0.0 && s < std::numeric_limits<double>::infinity()) return f2 / s;
    // f² + g² overflowed, or underflowed to 0 with f or g > 0: the scaled form below.
  }
  // Scale by the larger density first so that q^β neither overflows nor underflows.
  const double m = std::max(f, g);
  if (!(m > 0.0)) return 0.0;
  const double a = std::pow(f / m, beta), b = std::pow(g / m, beta);
  return a / (a + b);
}

}  // namespace ruleta::mc::mis
