#include "mc/estimators/russian_roulette.h"

#include <gtest/gtest.h>

#include "mc/estimators/closed_forms.h"

namespace ruleta::mc {
namespace {
using namespace test;

TEST(RussianRoulette, UnbiasedInOneTwoFiveDimensions) {
  for (std::size_t d : {1u, 2u, 5u}) {
    RunOptions opt;
    opt.seed = 21 + d;
    const Box box(std::vector<double>(d, -1.0), std::vector<double>(d, 2.0));
    const auto a = russian_roulette(SumOfSquares{}, box, 0.4, 200000, opt);
    EXPECT_LT(std::abs(z_score(a, SumOfSquares::integral(d, -1, 2))), kFiveSigma);
    const auto b = russian_roulette(ProductSine{}, Box(d), 0.7, 200000, opt);
    EXPECT_LT(std::abs(z_score(b, 1.0)), kFiveSigma);
    const auto c = russian_roulette(ProductExponential{}, box, 1.0, 200000, opt);
    EXPECT_LT(std::abs(z_score(c, ProductExponential::integral(d, -1, 2))), kFiveSigma);
  }
}

// f = x² on [0,1], survival P: Y = X²/P w.p. P, so E Y^k = P·E[X^{2k}]/P^k = P^{1−k}/(2k+1);
// Var = 1/(5P) − 1/9. Evaluations ~ Binomial(N, P). 5σ tests (false alarm 5.7e-7 each).
TEST(RussianRoulette, VarianceAndCostMatchTheory) {
  const double p = 0.3;
  const std::uint64_t n = 400000;
  const auto e =
      russian_roulette([](std::span<const double> x) { return x[0] * x[0]; }, Box(1), p, n);
  auto m = [&](int k) { return std::pow(p, 1 - k) / (2 * k + 1); };
  const double sigma2 = central_variance(m(1), m(2));
  EXPECT_NEAR(sigma2, 1.0 / (5 * p) - 1.0 / 9, 1e-12);
  const double s2 = e.variance_of_mean() * double(n);
  EXPECT_LT(
      std::abs(variance_z_score(s2, sigma2, central_fourth(m(1), m(2), m(3), m(4)), double(n))),
      kFiveSigma);
  EXPECT_LT(std::abs(double(e.evaluations) - p * n), 5 * std::sqrt(n * p * (1 - p)));
}

TEST(RussianRoulette, RejectsBadSurvival) {
  for (double p : {0.0, -0.5, 1.5, std::nan("")})
    EXPECT_THROW(russian_roulette(SumOfSquares{}, Box(1), p, 100), std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::mc
