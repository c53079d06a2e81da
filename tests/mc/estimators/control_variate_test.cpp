#include "mc/estimators/control_variate.h"

#include <gtest/gtest.h>

#include "mc/estimators/closed_forms.h"
#include "mc/estimators/crude.h"

namespace ruleta::mc {
namespace {
using namespace test;

// f = Π e^{−x_k}, control g = Π (1 − x_k + x_k²/2) (its Taylor polynomial), J = (2/3)^d on
// [0,1]^d... ∫₀¹ (1 − x + x²/2) dx = 1 − 1/2 + 1/6 = 2/3.
double control(std::span<const double> x) {
  double p = 1.0;
  for (double v : x) p *= 1.0 - v + 0.5 * v * v;
  return p;
}

TEST(ControlVariate, UnbiasedAndBetterThanCrude) {
  for (std::size_t d : {1u, 2u, 5u}) {
    const Box box(d);
    const double exact = ProductExponential::integral(d, 0, 1), j = std::pow(2.0 / 3.0, double(d));
    RunOptions opt;
    opt.seed = 3 + d;
    const auto fixed = control_variate(ProductExponential{}, control, j, box, 100000, opt);
    const auto fitted =
        control_variate_regression(ProductExponential{}, control, j, box, 100000, opt);
    const auto plain = crude(ProductExponential{}, box, 100000, opt);
    EXPECT_LT(std::abs(z_score(fixed.estimate, exact)), kFiveSigma) << d;
    EXPECT_LT(std::abs(z_score(fitted.estimate, exact)), kFiveSigma) << d;
    // ρ ≈ 0.99+: the variance falls by far more than sampling noise (σ̂ ratios of 10⁵ samples
    // are accurate to ~1 %), so these comparisons cannot fail by chance.
    EXPECT_LT(fixed.estimate.standard_error, 0.5 * plain.standard_error) << d;
    EXPECT_LE(fitted.estimate.standard_error, fixed.estimate.standard_error * 1.01) << d;
    EXPECT_GT(fitted.correlation, 0.9);
  }
}

// A 1-D case with the optimal coefficient known in closed form: f = x², g = x (J = 1/2) on
// [0,1]: c* = Cov(x², x)/Var x = (1/4 − 1/6)/(1/12) = 1; residual variance
// Var(x² − x) = 1/5 − 2/4 + 1/3 − (1/3 − 1/2)² = 1/30 − 1/36 = 1/180.
TEST(ControlVariate, RegressionCoefficientAndVariance) {
  const std::uint64_t n = 400000;
  const auto r =
      control_variate_regression([](std::span<const double> x) { return x[0] * x[0]; },
                                 [](std::span<const double> x) { return x[0]; }, 0.5, Box(1), n);
  // ĉ has standard error ≈ σ_res/(σ_x √n) = √(1/180)/√(1/12)/√n ≈ 4e-4; 5σ bound.
  EXPECT_NEAR(r.coefficient, 1.0, 5 * std::sqrt((1.0 / 180) / (1.0 / 12) / n));
  EXPECT_LT(std::abs(z_score(r.estimate, 1.0 / 3.0)), kFiveSigma);
  // Residual e = x² − x − (−1/6): raw moments of x² − x about its mean by quadrature-free
  // algebra would be long; use the z-test on s² with μ₄ of the residual computed on a grid.
  const int m = 100000;
  double mu4 = 0.0;
  for (int j = 0; j < m; ++j) {
    const double x = (j + 0.5) / m, e = x * x - x + 1.0 / 6.0;
    mu4 += e * e * e * e / m;
  }
  const double s2 = r.estimate.variance_of_mean() * double(n);
  EXPECT_LT(std::abs(variance_z_score(s2, 1.0 / 180.0, mu4, double(n))), kFiveSigma);
}

}  // namespace
}  // namespace ruleta::mc
