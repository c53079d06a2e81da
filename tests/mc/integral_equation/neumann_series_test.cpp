#include "mc/integral_equation/neumann_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "closed_forms.h"
#include "mc/integral_equation/problem.h"

namespace ruleta::mc::integral_equation {
namespace {

using testing::Separable1D;
using testing::within;
using testing::z_threshold;

// On the rank-one kernel the truncated series has the closed form f_L = g + λ b u Σ_{k=1}^{L}
// (λa)^{k−1}. The estimator must agree with f_L (z-test) and, for short series, must miss the
// exact f by far more than its error: the bias f − f_L is ~20σ for L = 1, 2, 3 with these walk
// counts, so "exact f outside ±5σ" holds with probability 1 − 1e-20 while the first check has
// false-alarm rate ≤ 1e-6 (Bonferroni over 4 lengths).
TEST(NeumannSeries, EstimatesTheTruncatedSeriesAndShowsItsBias) {
  const Separable1D c;
  const FredholmProblem problem{c.kernel(), c.source(), 1};
  const double x = 0.3;
  const double p[] = {x};
  const double z = z_threshold(4);
  for (int length : {1, 2, 3, 12}) {
    const auto e = neumann_series(problem, p, length, 100000, {}, length).estimate;
    const double truncated = c.g(x) + c.rank_one().c_truncated(length) * c.u(x);
    EXPECT_TRUE(within(e, truncated, z)) << "L = " << length;
    const double bias = c.f(x) - truncated;
    if (length <= 3) {
      EXPECT_GT(std::abs(bias) / e.standard_error, 20.0) << "test design: bias too small to show";
      EXPECT_GT(std::abs(e.value - c.f(x)), 5.0 * e.standard_error) << "L = " << length;
    }
  }
  // Every walk makes exactly L steps.
  EXPECT_EQ(neumann_series(problem, p, 7, 1000).mean_length, 7.0);
}

// Zero variance: K ≡ λ, g ≡ 1 with uniform transitions gives W_k = λ^k exactly.
TEST(NeumannSeries, ConstantKernelIsExact) {
  const FredholmProblem problem{
      [](std::span<const double>, std::span<const double>) { return 0.5; },
      [](std::span<const double>) { return 1.0; }, 2};
  const double p[] = {0.5, 0.5};
  const auto e = neumann_series(problem, p, 4, 100).estimate;
  EXPECT_DOUBLE_EQ(e.value, 1.0 + 0.5 + 0.25 + 0.125 + 0.0625);
  EXPECT_LT(e.standard_error, 1e-15);
}

}  // namespace
}  // namespace ruleta::mc::integral_equation
