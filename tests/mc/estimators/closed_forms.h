// Integrands with closed-form integrals (and, for the variance tests, closed-form moments),
// shared by the estimator tests.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>

#include "mc/accumulator.h"
#include "mc/estimate.h"
#include "mc/statistics.h"

namespace ruleta::mc::test {

// Σ x_k² on [a,b]^d: I = d·(b³ − a³)/3 · (b − a)^{d−1}.
struct SumOfSquares {
  double operator()(std::span<const double> x) const {
    double s = 0.0;
    for (double v : x) s += v * v;
    return s;
  }
  static double integral(std::size_t d, double a, double b) {
    return static_cast<double>(d) * (b * b * b - a * a * a) / 3.0 * std::pow(b - a, double(d - 1));
  }
};

// Π exp(−x_k) on [a,b]^d: I = (e^{−a} − e^{−b})^d.
struct ProductExponential {
  double operator()(std::span<const double> x) const {
    double s = 0.0;
    for (double v : x) s += v;
    return std::exp(-s);
  }
  static double integral(std::size_t d, double a, double b) {
    return std::pow(std::exp(-a) - std::exp(-b), double(d));
  }
};

// Π (1 + cos(π x_k)/2)·… a smooth oscillating product: Π (1 + sin(2π x_k)) on [0,1]^d, I = 1.
struct ProductSine {
  double operator()(std::span<const double> x) const {
    double p = 1.0;
    for (double v : x) p *= 1.0 + std::sin(2.0 * std::numbers::pi * v);
    return p;
  }
  static double integral(std::size_t) { return 1.0; }
};

// z-score of an estimate against the exact value; a 5σ two-sided test has false-alarm rate
// 2·Φ(−5) = 5.7e-7.
inline double z_score(const Estimate& e, double exact) {
  return (e.value - exact) / e.standard_error;
}
inline constexpr double kFiveSigma = 5.0;

// The two-sided threshold with false-alarm rate 5.7e-7 for (estimate − I)/SE: 5 for errors
// from many independent samples (normal), Student's t quantile for errors from R replicates.
inline double threshold(const Estimate& e) {
  const double tail = normal_survival(5.0);  // 2.87e-7 per side
  return e.replicates > 1 ? student_t_quantile(1.0 - tail, double(e.replicates - 1)) : 5.0;
}
inline bool agrees(const Estimate& e, double exact) {
  return std::abs(z_score(e, exact)) < threshold(e);
}

// Test that a measured variance s² of n i.i.d. values equals σ²: under H₀, s² is asymptotically
// normal with variance (μ₄ − σ⁴)/n (μ₄ the fourth central moment, here in closed form).
inline double variance_z_score(double s2, double sigma2, double mu4, double n) {
  return (s2 - sigma2) / std::sqrt((mu4 - sigma2 * sigma2) / n);
}

// Test that R independent (approximately normal) estimates have variance σ²: the statistic
// (R − 1)s²/σ² is χ²_{R−1}; returns its CDF, which must lie in (2.85e-7, 1 − 2.85e-7) for a
// two-sided false-alarm rate of 5.7e-7.
inline double variance_chi_square_cdf(const Accumulator& estimates, double sigma2) {
  const double r = double(estimates.count());
  return chi_square_cdf((r - 1.0) * estimates.variance() / sigma2, r - 1.0);
}
inline constexpr double kTail = 2.85e-7;

// Central moments from raw moments m1..m4 of a random variable.
inline double central_variance(double m1, double m2) { return m2 - m1 * m1; }
inline double central_fourth(double m1, double m2, double m3, double m4) {
  return m4 - 4 * m1 * m3 + 6 * m1 * m1 * m2 - 3 * m1 * m1 * m1 * m1;
}

}  // namespace ruleta::mc::test
