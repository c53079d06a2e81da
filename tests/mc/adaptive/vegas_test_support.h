// Integrands with known integrals and small helpers shared by the VEGAS+ tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "mc/adaptive/vegas.h"

namespace ruleta::mc::vegas_testing {

// ∫_[0,1]^d Π (1 + ½cos(2π xᵢ)) e^{−(xᵢ−0.3)²/0.02}: a product of 1-D integrals computed by
// a fine midpoint rule (error ~1e-12, far below any Monte Carlo error here).
struct PeakedProduct {
  double operator()(std::span<const double> x) const {
    double p = 1.0;
    for (double v : x) p *= one(v);
    return p;
  }
  static double one(double v) {
    return (1.0 + 0.5 * std::cos(2.0 * std::numbers::pi * v)) *
           std::exp(-(v - 0.3) * (v - 0.3) / 0.02);
  }
  static double exact(std::size_t d) {
    const int n = 200000;
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += one((i + 0.5) / n);
    return std::pow(s / n, static_cast<double>(d));
  }
};

// Two Gaussians in opposite corners, ½Πφ(xᵢ − 0.2) + ½Πφ(xᵢ − 0.8) with
// φ(t) = e^{−t²/w²}/(w√π): a separable grid cannot isolate both peaks, so most of the variance
// sits in a few hypercubes. TwoCorners (w = 0.05) is bench/genz.h "corners", narrower;
// BroadCorners (w = 0.2) is that integrand at d = 8.
// Width is a type with `static constexpr double value` (clang 14 takes no double template
// arguments).
template <class Width>
struct CornerPair {
  static constexpr double w = Width::value;
  double operator()(std::span<const double> x) const {
    double a = 1.0, b = 1.0;
    const double norm = 1.0 / (w * std::sqrt(std::numbers::pi));
    for (double v : x) {
      a *= norm * std::exp(-(v - 0.2) * (v - 0.2) / (w * w));
      b *= norm * std::exp(-(v - 0.8) * (v - 0.8) / (w * w));
    }
    return 0.5 * (a + b);
  }
  // Each axis of each peak: ½[erf((1 − c)/w) + erf(c/w)], the same for c = 0.2 and 0.8.
  static double exact(std::size_t d) {
    const double one = 0.5 * (std::erf(0.8 / w) + std::erf(0.2 / w));
    return std::pow(one, static_cast<double>(d));
  }
};
template <auto Numerator, auto Denominator>
struct Ratio {
  static constexpr double value = static_cast<double>(Numerator) / static_cast<double>(Denominator);
};
using TwoCorners = CornerPair<Ratio<1, 20>>;
using BroadCorners = CornerPair<Ratio<1, 5>>;

// Four Gaussians along the diagonal, ¼ Σ_k Πφ(xᵢ − c_k), c_k = (k + ½)/4, with φ as in CornerPair
// and w = 0.2: bench/genz.h "diagonal" at d = 8. A separable grid sees 4 peaks per axis, 4^d
// candidate cells, of which 4 hold the integrand.
struct DiagonalRidge {
  static constexpr double w = 0.2;
  double operator()(std::span<const double> x) const {
    const double norm = 1.0 / (w * std::sqrt(std::numbers::pi));
    double total = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double c = (k + 0.5) / 4.0;
      double p = 1.0;
      for (double v : x) p *= norm * std::exp(-(v - c) * (v - c) / (w * w));
      total += p;
    }
    return 0.25 * total;
  }
  static double exact(std::size_t d) {
    double total = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double c = (k + 0.5) / 4.0;
      total += std::pow(0.5 * (std::erf((1.0 - c) / w) + std::erf(c / w)), static_cast<double>(d));
    }
    return 0.25 * total;
  }
};

// e^{x₀ + x₁/2 + x₂/4} for x₀ ≤ 0.37, 0 beyond (the Genz "discontinuous" shape; further axes
// are ignored): ∫ over [0,1]³ = (e^{0.37} − 1)·2(e^{1/2} − 1)·4(e^{1/4} − 1).
struct HalfSupport {
  double operator()(std::span<const double> x) const {
    return x[0] > 0.37 ? 0.0 : std::exp(x[0] + 0.5 * x[1] + 0.25 * x[2]);
  }
};

// One thread, `evaluations` calls, the given seed, the other options at their defaults.
inline VegasOptions small(std::uint64_t seed, std::uint64_t evaluations = 30000) {
  VegasOptions o;
  o.evaluations = evaluations;
  o.seed = seed;
  o.threads = 1;
  return o;
}

// The bias and coverage checks over independent runs: z = Σ(Î_r − I)/√Σσ̂_r² and the number of
// runs with |Î_r − I| < 2σ̂_r.
struct CoverageTally {
  double sum_err = 0.0, sum_var = 0.0;
  int covered = 0;
  void add_run(const AdaptiveResult& r, double exact) {
    const double err = r.estimate.value - exact;
    sum_err += err;
    sum_var += r.estimate.variance_of_mean();
    if (std::abs(err) < 2.0 * r.estimate.standard_error) ++covered;
  }
  double z() const { return sum_err / std::sqrt(sum_var); }
};

// Bookkeeping of the fixed-seed sweeps: one ratio per seed (its median is the test's statistic)
// and the tally of the runs under test.
struct SeedSweep : CoverageTally {
  std::vector<double> ratios;
  double median() {
    std::sort(ratios.begin(), ratios.end());
    const std::size_t n = ratios.size();
    return n % 2 ? ratios[n / 2] : 0.5 * (ratios[n / 2 - 1] + ratios[n / 2]);
  }
  std::string range() const {
    return std::to_string(ratios.front()) + " … " +
           std::to_string(ratios.back());  // after median()
  }
};

}  // namespace ruleta::mc::vegas_testing
