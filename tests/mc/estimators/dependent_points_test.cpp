// Estimators whose points are dependent: stratified, Latin hypercube, randomised QMC. Unbiased
// in 1, 2 and 5 dimensions (t-tests at false alarm 5.7e-7 where the error comes from
// replicates), their variance below the secondary estimator's, stratified variance equal to
// its closed form, and bit-identical results for any thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "mc/estimators/closed_forms.h"
#include "mc/estimators/crude.h"
#include "mc/estimators/latin_hypercube.h"
#include "mc/estimators/quasi_monte_carlo.h"
#include "mc/estimators/stratified.h"

namespace ruleta::mc {
namespace {
using namespace test;

template <class Run>
void expect_unbiased_everywhere(Run run, const char* name) {
  for (std::size_t d : {1u, 2u, 5u}) {
    const Box unit(d), wide(std::vector<double>(d, -1.0), std::vector<double>(d, 2.0));
    const auto a = run(SumOfSquares{}, wide, d);
    EXPECT_TRUE(agrees(a, SumOfSquares::integral(d, -1, 2)))
        << name << " d=" << d << " z=" << z_score(a, SumOfSquares::integral(d, -1, 2));
    const auto b = run(ProductExponential{}, wide, d);
    EXPECT_TRUE(agrees(b, ProductExponential::integral(d, -1, 2))) << name << " d=" << d;
    const auto c = run(ProductSine{}, unit, d);
    EXPECT_TRUE(agrees(c, 1.0)) << name << " d=" << d << " z=" << z_score(c, 1.0);
    EXPECT_GT(a.standard_error, 0.0);
  }
}

TEST(Stratified, UnbiasedWithWithinStratumVariance) {
  expect_unbiased_everywhere(
      [](auto f, const Box& box, std::size_t d) {
        const std::uint32_t k = d == 1 ? 5000 : d == 2 ? 70 : 6;
        return stratified(f, box, StratifiedDesign{k, 2, 0});
      },
      "stratified m=2");
}

TEST(Stratified, UnbiasedWithReplicates) {
  expect_unbiased_everywhere(
      [](auto f, const Box& box, std::size_t d) {
        const std::uint32_t k = d == 1 ? 1000 : d == 2 ? 32 : 4;
        RunOptions o;
        o.seed = 4;
        return stratified(f, box, StratifiedDesign{k, 1, 32}, o);
      },
      "stratified replicates");
}

TEST(LatinHypercube, Unbiased) {
  expect_unbiased_everywhere(
      [](auto f, const Box& box, std::size_t) { return latin_hypercube(f, box, 2000, 32); }, "lhs");
}

TEST(QuasiMonteCarlo, HaltonAndSobolUnbiased) {
  expect_unbiased_everywhere(
      [](auto f, const Box& box, std::size_t) {
        return quasi_monte_carlo(f, box, QmcSequence::halton, 2048, 32);
      },
      "halton");
  expect_unbiased_everywhere(
      [](auto f, const Box& box, std::size_t) {
        return quasi_monte_carlo(f, box, QmcSequence::sobol, 2048, 32);
      },
      "sobol");
}

// Stratified sampling removes the between-strata variance: for smooth f in 2-D with 32² strata
// the variance falls by ~100×; a 4× margin on estimated standard errors (each accurate to a few
// per cent) cannot fail by chance. LHS and Sobol beat crude on the same terms.
TEST(DependentPoints, VarianceBelowSecondaryEstimator) {
  const Box box(2);
  const std::uint64_t n = 32 * 32 * 4;
  const auto plain = crude(ProductExponential{}, box, n);
  const auto strat = stratified(ProductExponential{}, box, StratifiedDesign{32, 4, 0});
  EXPECT_LT(strat.standard_error, plain.standard_error / 4);
  const auto lhs = latin_hypercube(ProductExponential{}, box, n / 16, 16);
  EXPECT_LT(lhs.standard_error, plain.standard_error / 4);
  const auto sobol = quasi_monte_carlo(ProductExponential{}, box, QmcSequence::sobol, n / 16, 16);
  EXPECT_LT(sobol.standard_error, plain.standard_error / 4);
}

// The spread of 400 independent stratified estimates of ∫₀¹ x² (M = 64 strata, m = 2) equals the
// closed form Var = (1/M²) Σ_j σ_j²/m with σ_j² = h⁴(… ) the variance of x² over stratum j;
// χ² test on the sample variance, two-sided false alarm 5.7e-7.
TEST(Stratified, VarianceMatchesClosedForm) {
  const int strata = 64, m = 2;
  double sum = 0.0;
  for (int j = 0; j < strata; ++j) {
    const double a = double(j) / strata, b = double(j + 1) / strata, w = b - a;
    const double mean = (b * b * b - a * a * a) / 3 / w,
                 sq = (std::pow(b, 5) - std::pow(a, 5)) / 5 / w;
    sum += sq - mean * mean;
  }
  const double sigma2 = sum / (double(strata) * strata * m);
  Accumulator estimates;
  for (std::uint64_t r = 0; r < 400; ++r) {
    RunOptions o;
    o.seed = 100 + r;
    o.threads = 1;
    estimates.add(stratified([](std::span<const double> x) { return x[0] * x[0]; }, Box(1),
                             StratifiedDesign{strata, m, 0}, o)
                      .value);
  }
  const double cdf = variance_chi_square_cdf(estimates, sigma2);
  EXPECT_GT(cdf, kTail);
  EXPECT_LT(cdf, 1 - kTail);
}

TEST(DependentPoints, BitIdenticalAcrossThreadCounts) {
  const Box box(3);
  for (int method = 0; method < 4; ++method) {
    Estimate e[2];
    for (int t = 0; t < 2; ++t) {
      RunOptions o;
      o.threads = t + 1;
      o.chunk = 512;
      o.seed = 8;
      e[t] = method == 0   ? stratified(ProductSine{}, box, StratifiedDesign{12, 3, 0}, o)
             : method == 1 ? latin_hypercube(ProductSine{}, box, 999, 8, o)
             : method == 2 ? quasi_monte_carlo(ProductSine{}, box, QmcSequence::halton, 5000, 8, o)
                           : quasi_monte_carlo(ProductSine{}, box, QmcSequence::sobol, 5000, 8, o);
    }
    EXPECT_EQ(e[0].value, e[1].value) << method;
    EXPECT_EQ(e[0].standard_error, e[1].standard_error) << method;
  }
}

TEST(DependentPoints, BadDesignsThrow) {
  EXPECT_THROW(stratified(SumOfSquares{}, Box(1), StratifiedDesign{10, 1, 0}),
               std::invalid_argument);
  EXPECT_THROW(stratified(SumOfSquares{}, Box(1), StratifiedDesign{10, 0, 0}),
               std::invalid_argument);
  EXPECT_THROW(latin_hypercube(SumOfSquares{}, Box(1), 10, 1), std::invalid_argument);
  EXPECT_THROW(quasi_monte_carlo(SumOfSquares{}, Box(1), QmcSequence::sobol, 0, 8),
               std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::mc
