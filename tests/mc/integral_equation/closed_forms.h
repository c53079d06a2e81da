// Integral equations with closed-form solutions, and the statistical checks shared by the
// integral-equation tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "mc/estimate.h"

namespace ruleta::mc::integral_equation::testing {

// Two-sided z threshold for m simultaneous checks at a family false-alarm rate alpha
// (Bonferroni), never below 5σ (5.7e-7 per check): solves erfc(z/√2) = alpha/m by bisection.
inline double z_threshold(int m, double alpha = 1e-6) {
  double lo = 0.0, hi = 40.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > alpha / m ? lo : hi) = mid;
  }
  return std::max(5.0, hi);
}

inline ::testing::AssertionResult within(const Estimate& e, double exact, double z) {
  const double score = (e.value - exact) / e.standard_error;
  if (std::isfinite(score) && std::abs(score) <= z) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "estimate " << e.value << " ± " << e.standard_error << " vs exact " << exact
         << ": z = " << score << " (threshold " << z << ")";
}

// K = λ u(x) v(y) (rank one): T^k g = λ^k a^{k−1} b u for k ≥ 1, a = ⟨v, u⟩, b = ⟨v, g⟩, so
//   f = g + c u,  c = λ b / (1 − λ a),        f_L = g + λ b u Σ_{k=1}^{L} (λ a)^{k−1}.
struct RankOne {
  double lambda, a, b;
  double c() const { return lambda * b / (1.0 - lambda * a); }
  double c_truncated(int length) const {
    double s = 0.0, t = 1.0;
    for (int k = 1; k <= length; ++k, t *= lambda * a) s += t;
    return lambda * b * s;
  }
};

// 1-D: K = λ (1 + x) e^{−y}, g = cos(πx/2); P(x) = λ (1 + x)(1 − 1/e) ≤ 0.76 for λ = 0.6.
struct Separable1D {
  double lambda = 0.6;
  static double u(double x) { return 1.0 + x; }
  static double v(double y) { return std::exp(-y); }
  static double g(double x) { return std::cos(M_PI * x / 2.0); }
  RankOne rank_one() const {
    const double k = M_PI / 2.0;
    const double a = 2.0 - 3.0 / std::exp(1.0);  // ∫(1+y)e^{−y}
    const double b =
        (std::exp(-1.0) * (k * std::sin(k) - std::cos(k)) + 1.0) / (1.0 + k * k);  // ∫e^{−y}cos ky
    return {lambda, a, b};
  }
  double f(double x) const { return g(x) + rank_one().c() * u(x); }
  // ⟨1, u⟩ = 3/2, ⟨1, g⟩ = 2/π.
  double integral_f() const { return 2.0 / M_PI + rank_one().c() * 1.5; }
  double kernel_integral(double x) const { return lambda * u(x) * (1.0 - std::exp(-1.0)); }
  auto kernel() const {
    return [l = lambda](std::span<const double> x, std::span<const double> y) {
      return l * u(x[0]) * v(y[0]);
    };
  }
  static auto source() {
    return [](std::span<const double> x) { return g(x[0]); };
  }
};

// 2-D product: K = λ (1 + x₁)(1 + x₂) y₁ y₂, g = 1: a = (5/6)², b = 1/4, P(x) ≤ λ.
struct Separable2D {
  double lambda = 0.8;
  RankOne rank_one() const { return {lambda, 25.0 / 36.0, 0.25}; }
  double f(double x1, double x2) const { return 1.0 + rank_one().c() * (1 + x1) * (1 + x2); }
  double integral_f() const { return 1.0 + rank_one().c() * 2.25; }
  auto kernel() const {
    return [l = lambda](std::span<const double> x, std::span<const double> y) {
      return l * (1 + x[0]) * (1 + x[1]) * y[0] * y[1];
    };
  }
  static auto source() {
    return [](std::span<const double>) { return 1.0; };
  }
};

// K = λ e^{−|x−y|}, g = 1, λ < 1/2. With u = ∫ e^{−|x−y|} f(y) dy one has u'' = u − 2f and
// u'(0) = u(0), u'(1) = −u(1); f = 1 + λu then solves f'' = (1 − 2λ) f − 1, f'(0) = f(0) − 1:
//   f(x) = 1/k² + A cosh(k(x − 1/2)),  k² = 1 − 2λ,  A = −(2λ/k²) / (cosh(k/2) + k sinh(k/2)).
struct Exponential1D {
  double lambda = 0.3;
  double k() const { return std::sqrt(1.0 - 2.0 * lambda); }
  double amplitude() const {
    const double kk = k();
    return -(2.0 * lambda / (kk * kk)) / (std::cosh(kk / 2) + kk * std::sinh(kk / 2));
  }
  double f(double x) const { return 1.0 / (k() * k()) + amplitude() * std::cosh(k() * (x - 0.5)); }
  double integral_f() const {
    return 1.0 / (k() * k()) + amplitude() * 2.0 / k() * std::sinh(k() / 2);
  }
  auto kernel() const {
    return [l = lambda](std::span<const double> x, std::span<const double> y) {
      return l * std::exp(-std::abs(x[0] - y[0]));
    };
  }
  static auto source() {
    return [](std::span<const double>) { return 1.0; };
  }
};

}  // namespace ruleta::mc::integral_equation::testing
