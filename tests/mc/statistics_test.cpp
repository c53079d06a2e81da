// Distribution functions against known values, closed forms and independent series.
#include "mc/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace ruleta::mc {
namespace {

double relative_error(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(NormalDistribution, KnownValues) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.995), 2.5758293035489004, 1e-14);
  EXPECT_NEAR(normal_quantile(0.025), -1.959963984540054, 1e-14);
  EXPECT_EQ(normal_quantile(0.5), 0.0);
  EXPECT_NEAR(normal_cdf(1.0), 0.8413447460685429, 1e-15);
  EXPECT_NEAR(normal_cdf(-5.0) / 2.866515718791939e-7, 1.0, 1e-12);
  EXPECT_NEAR(normal_survival(5.0) / 2.866515718791939e-7, 1.0, 1e-12);
  EXPECT_NEAR(normal_quantile(0.8413447460685429), 1.0, 1e-14);
  EXPECT_EQ(normal_quantile(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(normal_quantile(1.0), std::numeric_limits<double>::infinity());
}

TEST(NormalDistribution, QuantileInvertsCdfFromFarTailToCentre) {
  // Φ(Φ⁻¹(p)) = p (Φ via std::erfc is the independent reference). In the lower tail
  // d ln Φ / dx ≈ |x|, so one ulp of x (|x| ε) moves p by a relative x² ε: the tolerance is a
  // few ulps of x, not a fixed relative error in p.
  for (double lg = -300.0; lg <= -0.31; lg += 0.37) {
    const double p = std::pow(10.0, lg);
    const double x = normal_quantile(p);
    EXPECT_LT(relative_error(normal_cdf(x), p), 1e-15 + 8.0 * 2.2e-16 * x * x) << p;
    if (p > 1e-15) {  // otherwise 1 − p rounds to 1
      EXPECT_NEAR(normal_quantile(1.0 - p), -normal_quantile(1.0 - (1.0 - p)), 1e-12 * std::abs(x))
          << p;
    }
  }
  for (double p = 0.01; p < 1.0; p += 0.0137)
    EXPECT_NEAR(normal_cdf(normal_quantile(p)), p, 2e-16 * 8) << p;
}

TEST(NormalDistribution, RejectsInvalidProbability) {
  EXPECT_THROW(normal_quantile(-0.1), std::invalid_argument);
  EXPECT_THROW(normal_quantile(1.5), std::invalid_argument);
  EXPECT_THROW(normal_quantile(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(ChiSquare, ClosedFormsForOneAndTwoDegreesOfFreedom) {
  for (double x : {1e-8, 0.01, 0.5, 1.0, 3.0, 10.0, 50.0, 200.0, 1000.0}) {
    // k = 2: Q = e^{−x/2};  k = 1: Q = erfc(√(x/2)).
    EXPECT_LT(relative_error(chi_square_survival(x, 2.0), std::exp(-0.5 * x)), 1e-13) << x;
    EXPECT_LT(relative_error(chi_square_survival(x, 1.0), std::erfc(std::sqrt(0.5 * x))), 1e-12)
        << x;
    EXPECT_NEAR(chi_square_cdf(x, 3.0) + chi_square_survival(x, 3.0), 1.0, 1e-15);
  }
  EXPECT_EQ(chi_square_survival(0.0, 4.0), 1.0);
  EXPECT_EQ(chi_square_survival(-1.0, 4.0), 1.0);
}

TEST(ChiSquare, CriticalValues) {
  // Upper 5 % points of the chi-square distribution.
  EXPECT_NEAR(chi_square_survival(3.841458820694124, 1.0), 0.05, 1e-13);
  EXPECT_NEAR(chi_square_survival(18.307038053275146, 10.0), 0.05, 1e-12);
  EXPECT_NEAR(chi_square_survival(124.3421134, 100.0), 0.05, 1e-6);  // x known to ~8 digits
}

// For even k = 2m, Q(m, y) = e^{−y} Σ_{j<m} yʲ/j! (a Poisson tail), summed independently here in
// logs: this checks large degrees of freedom, where the prefactor is delicate.
double poisson_lower_tail(int m, double y) {
  double log_term = -y, log_sum = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < m; ++j) {
    if (j > 0) log_term += std::log(y) - std::log(static_cast<double>(j));
    const double hi = std::max(log_sum, log_term), lo = std::min(log_sum, log_term);
    log_sum = hi + std::log1p(std::exp(lo - hi));
  }
  return std::exp(log_sum);
}

TEST(ChiSquare, LargeDegreesOfFreedomMatchPoissonSums) {
  for (int m : {5, 20, 200, 2000, 20000}) {
    const double k = 2.0 * m;
    for (double z : {-4.0, -1.0, 0.0, 1.0, 3.0, 6.0}) {
      const double x = k + z * std::sqrt(2.0 * k);  // mean k, standard deviation √(2k)
      if (x <= 0.0) continue;
      const double expected = poisson_lower_tail(m, 0.5 * x);
      // The reference accumulates m rounded increments ln y − ln j, so its own relative error
      // grows like m·ε·(|ln y| + 1); allow twice that on top of 1e−12.
      const double reference_error = 2.0 * m * 2.2e-16 * (std::abs(std::log(0.5 * x)) + 1.0);
      EXPECT_LT(relative_error(chi_square_survival(x, k), expected), 1e-12 + reference_error)
          << k << " " << z;
    }
  }
}

TEST(ChiSquare, RejectsInvalidArguments) {
  EXPECT_THROW(chi_square_survival(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(chi_square_survival(1.0, -2.0), std::invalid_argument);
  EXPECT_THROW(chi_square_survival(std::numeric_limits<double>::quiet_NaN(), 2.0),
               std::invalid_argument);
  EXPECT_THROW(regularized_gamma_p(-1.0, 1.0), std::invalid_argument);
}

TEST(IncompleteGamma, ExponentialAndSymmetry) {
  // P(1, x) = 1 − e^{−x}.
  for (double x : {0.1, 1.0, 5.0, 30.0})
    EXPECT_NEAR(regularized_gamma_p(1.0, x), -std::expm1(-x), 1e-15) << x;
  EXPECT_NEAR(regularized_gamma_p(3.5, 2.0) + regularized_gamma_q(3.5, 2.0), 1.0, 1e-15);
}

TEST(StudentT, KnownValues) {
  // ν = 1 is Cauchy (tan), ν = 2 has a closed form; ν = 10 from tables; ν → ∞ is normal.
  EXPECT_NEAR(student_t_quantile(0.975, 1.0), std::tan(std::numbers::pi * 0.475), 1e-12);
  EXPECT_NEAR(student_t_quantile(0.975, 2.0), 4.302652729749464, 1e-12);  // 0.95/√0.04875
  EXPECT_NEAR(student_t_quantile(0.975, 10.0), 2.228138852, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.959963984540054, 1e-6);
  EXPECT_NEAR(student_t_cdf(0.0, 5.0), 0.5, 1e-15);
  // Cauchy CDF ½ + atan(t)/π.
  for (double t : {-30.0, -1.0, 0.3, 4.0})
    EXPECT_NEAR(student_t_cdf(t, 1.0), 0.5 + std::atan(t) / std::numbers::pi, 1e-14) << t;
}

TEST(StudentT, QuantileInvertsCdf) {
  for (double nu : {1.5, 3.0, 7.0, 30.0, 1000.0})
    for (double p : {1e-10, 1e-4, 0.01, 0.2, 0.5, 0.8, 0.99, 0.9999}) {
      const double t = student_t_quantile(p, nu);
      EXPECT_LT(relative_error(student_t_cdf(t, nu), p), 1e-11) << nu << " " << p;
    }
}

TEST(Binomial, TailsMatchDirectSums) {
  const std::uint64_t n = 30;
  const double p = 0.27;
  std::vector<double> pmf(n + 1);
  for (std::uint64_t k = 0; k <= n; ++k)
    pmf[k] = std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                      k * std::log(p) + (n - k) * std::log1p(-p));
  for (std::uint64_t k = 0; k <= n + 1; ++k) {
    double upper = 0.0, lower = 0.0;
    for (std::uint64_t j = k; j <= n; ++j) upper += pmf[j];
    for (std::uint64_t j = 0; j <= std::min(k, n); ++j) lower += pmf[j];
    EXPECT_NEAR(binomial_upper_tail(k, n, p), upper, 1e-13) << k;
    EXPECT_NEAR(binomial_lower_tail(k, n, p), lower, 1e-13) << k;
  }
}

TEST(Sidak, CorrectedLevel) {
  EXPECT_DOUBLE_EQ(sidak_alpha(0.05, 1.0), 0.05);
  // (1 − α_test)^m = 1 − α.
  const double a = sidak_alpha(1e-6, 10.0);
  EXPECT_NEAR(std::pow(1.0 - a, 10.0), 1.0 - 1e-6, 1e-15);
  // Šidák lies just above Bonferroni: α/m ≤ α_test ≤ α/m · (1 + α).
  EXPECT_GE(a, 1e-7);
  EXPECT_LE(a, 1e-7 * (1.0 + 1e-6));
}

}  // namespace
}  // namespace ruleta::mc
