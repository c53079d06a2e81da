// Every technique's sample() against its pdf(): chi-square goodness of fit (the harness in
// support/chi_square.h, false alarm ≤ 1e-6 per test) and the pdf integrating to 1.
#include "mc/technique.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mc/estimators/closed_forms.h"
#include "mc/estimators/importance.h"
#include "support/chi_square.h"

namespace ruleta::mc {
namespace {

TEST(Technique, InverseCdfSamplesItsPdf) {
  const auto t =
      InverseCdfTechnique([](double x) { return 2.0 * x; }, [](double u) { return std::sqrt(u); });
  const auto r = ruleta::test::chi_square_test(
      ruleta::test::IntervalDomain(0.0, 1.0, 40),
      [&](Vec2 u) {
        const double us[] = {u.x};
        double x[1] = {};
        t.sample(us, x);
        return x[0];
      },
      [&](double x) {
        const double xs[] = {x};
        return t.pdf(xs);
      });
  EXPECT_TRUE(r.passed()) << r.report();
}

TEST(Technique, TabulatedSamplesItsPiecewiseConstantPdf) {
  const TabulatedTechnique t([](double x) { return std::exp(-3.0 * x) + 0.1; }, -1.0, 2.0, 17);
  const auto r = ruleta::test::chi_square_test(
      ruleta::test::IntervalDomain(-1.0, 2.0, 51),
      [&](Vec2 u) {
        const double us[] = {u.x};
        double x[1] = {};
        t.sample(us, x);
        return x[0];
      },
      [&](double x) {
        const double xs[] = {x};
        return t.pdf(xs);
      });
  EXPECT_TRUE(r.passed()) << r.report();
}

TEST(Technique, ProductSamplesItsPdfInTwoDimensions) {
  using Lin = InverseCdfTechnique<double (*)(double), double (*)(double)>;
  const ProductTechnique<Lin> t(
      {Lin([](double x) { return 2.0 * x; }, [](double u) { return std::sqrt(u); }),
       Lin([](double) { return 1.0; }, [](double u) { return u; })});
  const auto r = ruleta::test::chi_square_test(
      ruleta::test::SquareDomain({0.0, 0.0}, {1.0, 1.0}, 16, 16),
      [&](Vec2 u) {
        const double us[] = {u.x, u.y};
        double x[2] = {};
        t.sample(us, x);
        return Vec2{x[0], x[1]};
      },
      [&](Vec2 p) {
        const double xs[] = {p.x, p.y};
        return t.pdf(xs);
      });
  EXPECT_TRUE(r.passed()) << r.report();
}

// Importance sampling with a tabulated density is unbiased: 5σ z-test (false alarm 5.7e-7).
TEST(Technique, TabulatedImportanceIsUnbiased) {
  const TabulatedTechnique t([](double x) { return std::exp(x); }, 0.0, 1.0, 32);
  const auto e = importance([](std::span<const double> x) { return std::exp(x[0]); }, t, 200000);
  EXPECT_LT(std::abs(test::z_score(e, std::exp(1.0) - 1.0)), test::kFiveSigma);
  // The table is close to f, so the variance is far below crude's (∫e^{2x} − I² ≈ 0.242).
  EXPECT_LT(e.variance_of_mean() * 200000, 0.01);
}

}  // namespace
}  // namespace ruleta::mc
