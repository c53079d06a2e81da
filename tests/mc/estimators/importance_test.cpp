#include "mc/estimators/importance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mc/estimators/closed_forms.h"
#include "mc/technique.h"

namespace ruleta::mc {
namespace {
using namespace test;

// p(x) = 2x on [0,1] by its inverse CDF √u.
auto linear_density() {
  return InverseCdfTechnique([](double x) { return (x >= 0 && x <= 1) ? 2.0 * x : 0.0; },
                             [](double u) { return std::sqrt(u); });
}

TEST(Importance, UnbiasedWithAnalyticInverseCdf) {
  // f = x²: I = 1/3;  f = exp(x): I = e − 1;  f = sin(πx)·x: I = 1/π.
  const auto t = linear_density();
  RunOptions opt;
  opt.seed = 5;
  const auto a = importance([](std::span<const double> x) { return x[0] * x[0]; }, t, 100000, opt);
  EXPECT_LT(std::abs(z_score(a, 1.0 / 3.0)), kFiveSigma);
  const auto b =
      importance([](std::span<const double> x) { return std::exp(x[0]); }, t, 100000, opt);
  EXPECT_LT(std::abs(z_score(b, std::exp(1.0) - 1.0)), kFiveSigma);
  const auto c =
      importance([](std::span<const double> x) { return x[0] * std::sin(std::numbers::pi * x[0]); },
                 t, 100000, opt);
  EXPECT_LT(std::abs(z_score(c, 1.0 / std::numbers::pi)), kFiveSigma);
}

TEST(Importance, UniformTechniqueIsCrudeInFiveDimensions) {
  const Box box(std::vector<double>(5, -1.0), std::vector<double>(5, 2.0));
  const auto e = importance(ProductExponential{}, UniformTechnique(box), 200000);
  EXPECT_LT(std::abs(z_score(e, ProductExponential::integral(5, -1, 2))), kFiveSigma);
}

// Var F_N = (∫f²/p − I²)/N. f = x², p = 2x: Y = X/2 with X ~ 2x, E X^k = 2/(k+2), so
// E Y^k = 2/((k+2)2^k). z-test on s² at 5σ (false alarm 5.7e-7).
TEST(Importance, VarianceMatchesClosedForm) {
  const std::uint64_t n = 400000;
  const auto e =
      importance([](std::span<const double> x) { return x[0] * x[0]; }, linear_density(), n);
  auto m = [](int k) { return 2.0 / ((k + 2) * std::pow(2.0, k)); };
  const double sigma2 = central_variance(m(1), m(2));  // 1/8 − 1/9 = 1/72
  EXPECT_NEAR(sigma2, 1.0 / 72.0, 1e-15);
  const double s2 = e.standard_error * e.standard_error * static_cast<double>(n);
  EXPECT_LT(
      std::abs(variance_z_score(s2, sigma2, central_fourth(m(1), m(2), m(3), m(4)), double(n))),
      kFiveSigma);
}

// A density that vanishes where f does not: an error naming the point, not a biased number.
TEST(Importance, DensityNotCoveringIntegrandIsAnError) {
  auto t = InverseCdfTechnique([](double x) { return x < 0.5 ? 0.0 : 2.0; },
                               [](double u) { return u; });  // claims a pdf it does not sample
  try {
    importance([](std::span<const double>) { return 1.0; }, t, 1000);
    FAIL() << "no error";
  } catch (const ImportanceError& e) {
    EXPECT_NE(std::string(e.what()).find("x = "), std::string::npos);
  }
}

}  // namespace
}  // namespace ruleta::mc
