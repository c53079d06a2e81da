#include "mc/estimators/crude.h"

#include <gtest/gtest.h>

#include "mc/estimators/closed_forms.h"

namespace ruleta::mc {
namespace {
using namespace test;

// Unbiased on three integrands in 1, 2 and 5 dimensions, on the unit cube and on [−1, 2]^d.
// Each comparison is a 5σ z-test (false alarm 5.7e-7).
TEST(Crude, UnbiasedInOneTwoFiveDimensions) {
  for (std::size_t d : {1u, 2u, 5u}) {
    const Box unit(d);
    const Box wide(std::vector<double>(d, -1.0), std::vector<double>(d, 2.0));
    RunOptions opt;
    opt.seed = 11 + d;
    const auto a = crude(SumOfSquares{}, wide, 200000, opt);
    EXPECT_LT(std::abs(z_score(a, SumOfSquares::integral(d, -1, 2))), kFiveSigma) << d;
    const auto b = crude(ProductExponential{}, wide, 200000, opt);
    EXPECT_LT(std::abs(z_score(b, ProductExponential::integral(d, -1, 2))), kFiveSigma) << d;
    const auto c = crude(ProductSine{}, unit, 200000, opt);
    EXPECT_LT(std::abs(z_score(c, ProductSine::integral(d))), kFiveSigma) << d;
    EXPECT_EQ(a.samples, 200000u);
    EXPECT_EQ(a.evaluations, 200000u);
  }
}

// The measured variance of the secondary estimate equals the closed form (vol∫f² − I²)/N.
// f(x) = x² on [0,1]: Y = X², E Y^k = 1/(2k+1). z-test on s² at 5σ (false alarm 5.7e-7).
TEST(Crude, VarianceMatchesClosedForm) {
  const std::uint64_t n = 400000;
  const auto e = crude([](std::span<const double> x) { return x[0] * x[0]; }, Box(1), n);
  const double m1 = 1.0 / 3, m2 = 1.0 / 5, m3 = 1.0 / 7, m4 = 1.0 / 9;
  const double sigma2 = central_variance(m1, m2);  // 4/45
  const double s2 = e.standard_error * e.standard_error * static_cast<double>(n);
  EXPECT_LT(std::abs(variance_z_score(s2, sigma2, central_fourth(m1, m2, m3, m4), double(n))),
            kFiveSigma);
}

TEST(Crude, PrimaryEstimateIsVolumeTimesF) {
  const Box box({0.0, 0.0}, {2.0, 3.0});
  RandomStream rng(1, 2), same(1, 2);
  std::vector<double> x(2), y(2);
  const double p =
      primary_estimate([](std::span<const double> v) { return v[0] + v[1]; }, box, rng, x);
  uniform_point(box, same, y);
  EXPECT_DOUBLE_EQ(p, 6.0 * (y[0] + y[1]));
}

TEST(Crude, BitIdenticalAcrossThreadCounts) {
  RunOptions one, two, many;
  one.threads = 1;
  two.threads = 2;
  many.threads = 8;
  one.chunk = two.chunk = many.chunk = 1000;
  const Box box(3);
  const auto a = crude(ProductExponential{}, box, 123457, one);
  const auto b = crude(ProductExponential{}, box, 123457, two);
  const auto c = crude(ProductExponential{}, box, 123457, many);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.standard_error, b.standard_error);
  EXPECT_EQ(a.value, c.value);
}

TEST(Crude, RejectsTooFewSamples) {
  EXPECT_THROW(crude(SumOfSquares{}, Box(1), 1), std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::mc

namespace ruleta::mc {
namespace {
using namespace test;

// The blocked generation (uniform_block, box.map) gives exactly the points and the sums of the
// one-point-at-a-time loop: primaries vol·f(X), X = lower + width·u, u = rng.uniform() in order.
TEST(Crude, SameBitsAsOnePointAtATime) {
  const Box box({-1.0, 0.5, 2.0}, {2.0, 0.75, 7.0});
  RunOptions o;
  o.seed = 99;
  o.threads = 1;
  o.chunk = 1 << 20;  // one chunk: stream (seed, 0)
  const std::uint64_t n = 10007;
  const auto blocked = crude(ProductExponential{}, box, n, o);
  RandomStream rng(o.seed, 0);
  std::vector<double> x(3);
  ShiftedSum sum;
  for (std::uint64_t i = 0; i < n; ++i)
    sum.add(primary_estimate(ProductExponential{}, box, rng, x));
  const Estimate reference = sum.to_accumulator().estimate(n, 0.0);
  EXPECT_EQ(blocked.value, reference.value);
  EXPECT_EQ(blocked.standard_error, reference.standard_error);
}

}  // namespace
}  // namespace ruleta::mc
