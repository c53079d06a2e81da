// Test statistics for the sampler tests: chi-square goodness of fit on equal-probability cells,
// and replicate summaries for randomised QMC estimates.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace ruleta::mc::test {

// Regularised upper incomplete gamma Q(a, x) = Γ(a, x)/Γ(a): series for P when x < a + 1,
// Lentz's continued fraction for Q otherwise (Abramowitz & Stegun 6.5.29, 6.5.31).
inline double upper_incomplete_gamma(double a, double x) {
  if (x <= 0) return 1.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 10000 && std::abs(term) > 1e-17 * std::abs(sum); ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return 1.0 - sum * std::exp(log_prefactor);
  }
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int n = 1; n < 10000; ++n) {
    const double an = -n * (n - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < 1e-16) break;
  }
  return std::exp(log_prefactor) * h;
}

// Upper-tail p-value of the chi-square distribution with k degrees of freedom.
inline double chi_square_p_value(double statistic, double dof) {
  return upper_incomplete_gamma(dof / 2, statistic / 2);
}

struct ChiSquare {
  double statistic = 0;
  double dof = 0;
  double p_value = 1;
  std::string histogram;  // for failure messages
};

// Pearson's statistic for counts in equally likely cells (expected = total / cells each).
inline ChiSquare chi_square_uniform(const std::vector<std::uint64_t>& counts) {
  double total = 0;
  for (auto c : counts) total += static_cast<double>(c);
  const double expected = total / static_cast<double>(counts.size());
  ChiSquare r;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double diff = static_cast<double>(counts[i]) - expected;
    r.statistic += diff * diff / expected;
    if (i < 64) r.histogram += std::to_string(counts[i]) + (i + 1 < counts.size() ? " " : "");
  }
  if (counts.size() > 64) r.histogram += " ...";
  r.dof = static_cast<double>(counts.size() - 1);
  r.p_value = chi_square_p_value(r.statistic, r.dof);
  return r;
}

// Per-test significance α_total split over m tests (Šidák): 1 − (1 − α)^(1/m).
inline double sidak(double alpha_total, int m) { return -std::expm1(std::log1p(-alpha_total) / m); }

// Mean and standard error of the mean of replicate estimates, and their sample variance.
struct Replicates {
  double mean = 0, variance = 0, standard_error = 0;
};
inline Replicates summarize(const std::vector<double>& x) {
  Replicates r;
  for (double v : x) r.mean += v;
  r.mean /= static_cast<double>(x.size());
  for (double v : x) r.variance += (v - r.mean) * (v - r.mean);
  r.variance /= static_cast<double>(x.size() - 1);
  r.standard_error = std::sqrt(r.variance / static_cast<double>(x.size()));
  return r;
}

// A smooth 5-D test integrand: f(x) = exp(Σ_j a_j x_j) on [0, 1)^5, with
//   I = Π_j (e^(a_j) − 1)/a_j,   σ² = Π_j (e^(2a_j) − 1)/(2a_j) − I².
struct SmoothExponential {
  static constexpr int dim = 5;
  static constexpr double a[dim] = {1.0, 0.8, 0.6, 0.4, 0.2};
  double operator()(const double* x) const {
    double s = 0;
    for (int j = 0; j < dim; ++j) s += a[j] * x[j];
    return std::exp(s);
  }
  static double integral() {
    double p = 1;
    for (double aj : a) p *= std::expm1(aj) / aj;
    return p;
  }
  static double variance() {
    double p = 1;
    for (double aj : a) p *= std::expm1(2 * aj) / (2 * aj);
    return p - integral() * integral();
  }
};

}  // namespace ruleta::mc::test
