#include "mc/adaptive/miser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ruleta::mc {
namespace {

// f = Π 2xᵢ on [0,1]^d (integral 1) plus a step 3·[x₀ < 0.37] (integral 1.11): smooth part
// for the bisection to exploit and a discontinuity for the error bar to survive.
struct StepAndProduct {
  double operator()(std::span<const double> x) const {
    double p = 1.0;
    for (double v : x) p *= 2.0 * v;
    return p + (x[0] < 0.37 ? 3.0 : 0.0);
  }
};
constexpr double step_and_product_exact = 1.0 + 3.0 * 0.37;

MiserOptions small(std::uint64_t seed) {
  MiserOptions o;
  o.evaluations = 40000;
  o.seed = seed;
  o.threads = 1;
  return o;
}

// Same two statistics as the VEGAS test: pooled z over 40 seeds, |z| < 5 (5.7e-7 two-sided),
// and at least 25 of 40 runs within 2σ̂ (P = 5.9e-7 if the true coverage is ≥ 90 %).
TEST(Miser, UnbiasedWithHonestErrorBars) {
  const Box box(3);
  double sum_err = 0.0, sum_var = 0.0;
  int covered = 0;
  for (int r = 0; r < 40; ++r) {
    const auto res = miser(StepAndProduct{}, box, small(200 + r));
    const double err = res.estimate.value - step_and_product_exact;
    ASSERT_GT(res.estimate.standard_error, 0.0);
    sum_err += err;
    sum_var += res.estimate.variance_of_mean();
    if (std::abs(err) < 2.0 * res.estimate.standard_error) ++covered;
    EXPECT_EQ(res.estimate.evaluations, 40000u);  // exactly the budget, pre-samples included
    EXPECT_LT(res.estimate.samples, 40000u);
  }
  EXPECT_LT(std::abs(sum_err / std::sqrt(sum_var)), 5.0);
  EXPECT_GE(covered, 25);
}

// Recursive stratification must beat plain Monte Carlo on a smooth integrand: the plain
// variance of Π 2xᵢ in d = 2 is (4/3)² − 1 = 7/9 per point, so plain σ at N = 40000 is 4.4e-3.
// MISER's reported σ must be below half of that (it is ~10× below; the reported σ itself is
// checked for honesty above).
TEST(Miser, StratificationBeatsPlainMonteCarlo) {
  const Box box(2);
  auto f = [](std::span<const double> x) { return 4.0 * x[0] * x[1]; };
  const auto res = miser(f, box, small(3));
  EXPECT_LT(res.estimate.standard_error, 0.5 * std::sqrt(7.0 / 9.0 / 40000.0));
  EXPECT_LT(std::abs(res.estimate.value - 1.0), 5.0 * res.estimate.standard_error);  // 5.7e-7
}

TEST(Miser, BitIdenticalAcrossThreadCounts) {
  const Box box(4);
  MiserOptions o = small(8);
  o.evaluations = 300000;  // several parallel subtrees
  const auto one = miser(StepAndProduct{}, box, o);
  o.threads = 2;
  const auto two = miser(StepAndProduct{}, box, o);
  EXPECT_EQ(one.estimate.value, two.estimate.value);
  EXPECT_EQ(one.estimate.standard_error, two.estimate.standard_error);
  o.seed = 9;
  EXPECT_NE(miser(StepAndProduct{}, box, o).estimate.value, one.estimate.value);
}

TEST(Miser, BatchedIntegrandMatchesPointIntegrand) {
  const Box box({0.0, 0.0}, {2.0, 1.0});
  const auto point = miser(StepAndProduct{}, box, small(4));
  auto batched = [](std::span<const double> xs, std::span<double> values) {
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = StepAndProduct{}(xs.subspan(i * 2, 2));
  };
  const auto batch = miser(batched, box, small(4));
  EXPECT_EQ(point.estimate.value, batch.estimate.value);
  EXPECT_EQ(point.estimate.standard_error, batch.estimate.standard_error);
}

TEST(Miser, RejectsBadParameters) {
  const Box box(2);
  auto f = [](std::span<const double> x) { return x[0]; };
  MiserOptions o = small(1);
  MiserOptions b = o;
  b.evaluations = 1;
  EXPECT_THROW(miser(f, box, b), std::invalid_argument);
  b = o;
  b.estimate_fraction = 1.0;
  EXPECT_THROW(miser(f, box, b), std::invalid_argument);
  b = o;
  b.alpha = -1.0;
  EXPECT_THROW(miser(f, box, b), std::invalid_argument);
  b = o;
  b.min_calls = 100;
  b.min_calls_per_bisection = 150;
  EXPECT_THROW(miser(f, box, b), std::invalid_argument);
  b = o;
  b.dither = 1.0;
  EXPECT_THROW(miser(f, box, b), std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::mc
