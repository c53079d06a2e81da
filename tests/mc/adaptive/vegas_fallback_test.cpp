// The uniform fallback (vegas_fallback.h): the test's χ² quantile, V_plain, and the rule's
// effect where adaptation fails and where it pays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "mc/adaptive/vegas.h"
#include "vegas_test_support.h"

namespace ruleta::mc {
namespace {

using namespace vegas_testing;

// The χ² quantile of the fallback's confidence bound against tabulated values (Abramowitz &
// Stegun, table 26.8): χ²_ν(0.05) = 1.1455, 3.9403, 18.4927, 77.9295 for ν = 5, 10, 30, 100.
TEST(VegasFallback, ChiSquareQuantileMatchesTables) {
  EXPECT_NEAR(vegas_detail::chi2_lower_5_percent(5.0), 1.1455, 0.02 * 1.1455);
  EXPECT_NEAR(vegas_detail::chi2_lower_5_percent(10.0), 3.9403, 0.003 * 3.9403);
  EXPECT_NEAR(vegas_detail::chi2_lower_5_percent(30.0), 18.4927, 0.001 * 18.4927);
  EXPECT_NEAR(vegas_detail::chi2_lower_5_percent(100.0), 77.9295, 0.001 * 77.9295);
  EXPECT_GT(vegas_detail::chi2_lower_5_percent(0.5), 0.0);
}

// IterationEstimate::plain_variance estimates plain Monte Carlo's variance per evaluation from
// any grid's points. f = x₀ + x₁ on [0, 2]²: V_box·∫f² − I² = 4·(56/3) − 8² = 10.667. Each
// iteration's estimate is unbiased for ∫f² (minus I_k², whose bias Var(I_k) is ~1e-6 here); over
// 20 seeds × 4 iterations, |mean − 10.667| < 5 standard errors of the mean (normal, 5.7e-7).
TEST(VegasFallback, PlainVarianceIsEstimatedFromAnyGrid) {
  const Box box({0.0, 0.0}, {2.0, 2.0});
  auto f = [](std::span<const double> x) { return x[0] + x[1]; };
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int r = 0; r < 20; ++r) {
    VegasOptions o = small(40 + r);
    o.evaluations = 4000;
    for (const auto& it : vegas(f, box, o).per_iteration) {
      sum += it.plain_variance;
      sum2 += it.plain_variance * it.plain_variance;
      ++n;
    }
  }
  const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / (n - 1));
  std::printf("plain variance %.4f ± %.4f (exact %.4f)\n", mean, se, 32.0 / 3.0);
  EXPECT_LT(std::abs(mean - 32.0 / 3.0), 5.0 * se);
  EXPECT_GT(se, 0.0);
}

// The fallback's uniform iteration: M^d cubes, M = ⌊(n/16)^{1/d}⌋, and ν within Satterthwaite's
// bounds (n − 1 for one cube).
void expect_uniform_iteration(const IterationEstimate& it, std::size_t d) {
  const auto m = static_cast<std::uint64_t>(
      std::floor(std::pow(it.evaluations / 16.0, 1.0 / static_cast<double>(d)) + 1e-9));
  std::uint64_t cubes = 1;
  for (std::size_t a = 0; a < d; ++a) cubes *= std::max<std::uint64_t>(m, 1);
  EXPECT_EQ(it.hypercubes, cubes);
  if (cubes == 1) {
    EXPECT_NEAR(it.variance_dof, static_cast<double>(it.evaluations - 1),
                1e-9 * static_cast<double>(it.evaluations));
  }
  EXPECT_GE(it.variance_dof, static_cast<double>(it.evaluations / cubes) - 1.0 - 1e-9);
  EXPECT_LE(it.variance_dof, static_cast<double>(it.evaluations - cubes) + 1e-6);
  EXPECT_GT(it.plain_variance, 0.0);
}

// One seed's run with the uniform fallback and without it (N = 10⁴, one thread).
template <class F>
std::pair<AdaptiveResult, AdaptiveResult> with_and_without_fallback(const F& f, const Box& box,
                                                                    std::uint64_t seed) {
  VegasOptions o = small(seed);
  o.evaluations = 10000;
  AdaptiveResult with = vegas(f, box, o);
  o.fallback = false;
  return {std::move(with), vegas(f, box, o)};
}

// The uniform fallback (vegas_fallback.h) where adaptation cannot be trusted: DiagonalRidge at
// d = 8, N = 10⁴, where adapted iterations have few degrees of freedom and measure a gain over
// plain Monte Carlo of ~1 (docs/adaptive.md, "Uniform fallback"). 200 seeds, each run with the
// fallback and without it (fallback = false):
//  • the rule fires in at least half of the runs (measured 155) and never changes a run it
//    does not fire in (the two runs of that seed are bit-identical);
//  • the fallback runs are unbiased — their plain points are independent of the decision:
//    t = mean error / (sd/√n), |t| < 5.3 (two-sided p < 1e-6 for n ≥ 100); measured −0.65;
//  • their error bars are uniform sampling's: ≥ 70 % of them within 2σ̂. If their true coverage
//    were 85 %, fewer than 70 % has probability < 1e-6 at n ≥ 100 (binomial, 5 sd); measured 141
//    of 155 (91 %);
//  • their last iteration is the uniform one (M^d cubes of ≥ 16 points; ν within its bounds), the
//    iterations before it discarded; the one before it failed the test and no kept iteration
//    before that did.
// What the rule buys: of the runs not flagged by χ²/dof, 153 of 186 are within 2σ̂, against 107
// of 142 without it; counting every run (a flagged run's σ̂ carries the Birge ratio), 165 and 161.
TEST(Vegas, UniformFallbackReplacesUntrustworthyAdaptation) {
  const std::size_t d = 8;
  const Box box(d);
  const double exact = DiagonalRidge::exact(d);
  int fallbacks = 0, fallback_covered = 0, with_unflagged = 0, with_unflagged_covered = 0,
      without_unflagged = 0, without_unflagged_covered = 0, with_covered = 0, without_covered = 0;
  double sum = 0.0, sum2 = 0.0;
  for (int r = 0; r < 200; ++r) {
    const auto [with, without] = with_and_without_fallback(DiagonalRidge{}, box, 3000 + r);
    EXPECT_FALSE(without.uniform_fallback);
    const bool in_with = std::abs(with.estimate.value - exact) < 2.0 * with.estimate.standard_error;
    const bool in_without =
        std::abs(without.estimate.value - exact) < 2.0 * without.estimate.standard_error;
    with_covered += in_with;
    without_covered += in_without;
    with_unflagged += !with.suspect;
    with_unflagged_covered += !with.suspect && in_with;
    without_unflagged += !without.suspect;
    without_unflagged_covered += !without.suspect && in_without;
    EXPECT_EQ(with.estimate.evaluations, 10000u);
    EXPECT_EQ(with.iterations, static_cast<int>(with.per_iteration.size()));
    if (!with.uniform_fallback) {
      EXPECT_EQ(with.estimate.value, without.estimate.value);
      EXPECT_EQ(with.estimate.standard_error, without.estimate.standard_error);
      continue;
    }
    ++fallbacks;
    fallback_covered += in_with;
    const double err = with.estimate.value - exact;
    sum += err;
    sum2 += err * err;
    const auto& last = with.per_iteration.back();
    EXPECT_FALSE(last.warmup);
    expect_uniform_iteration(last, d);
    for (std::size_t k = 0; k + 1 < with.per_iteration.size(); ++k)
      EXPECT_TRUE(with.per_iteration[k].warmup);
    // It fired after an adapted iteration that failed the test, and not before.
    EXPECT_TRUE(vegas_detail::adaptation_fails(with.per_iteration[with.per_iteration.size() - 2]));
    for (std::size_t k = static_cast<std::size_t>(with.warmup_iterations);
         k + 2 < with.per_iteration.size(); ++k)
      EXPECT_FALSE(vegas_detail::adaptation_fails(with.per_iteration[k]));
  }
  const double n = fallbacks, mean = sum / n, sd = std::sqrt((sum2 - n * mean * mean) / (n - 1.0));
  std::printf(
      "%d fallbacks of 200, %d of them within 2 sigma, t = %.2f; unflagged runs within 2 sigma: %d "
      "of %d "
      "with the rule, %d of %d without; all runs: %d and %d\n",
      fallbacks, fallback_covered, mean / (sd / std::sqrt(n)), with_unflagged_covered,
      with_unflagged, without_unflagged_covered, without_unflagged, with_covered, without_covered);
  ASSERT_GE(fallbacks, 100);
  EXPECT_LT(std::abs(mean / (sd / std::sqrt(n))), 5.3);
  EXPECT_GE(fallback_covered, 0.7 * n);
}

// In higher dimensions the lattice is a single hypercube at N = 10⁴ (d = 12: 2¹² cubes would
// need 8192 pairs per iteration) and an iteration is classic importance sampling: ν = n − 1, yet
// on two corner Gaussians (bench/genz.h "corners" at d = 12, w = 0.1√6) the grid's weights are
// heavy-tailed and σ̂ far too small (GSL VEGAS covers none of 200 runs). 200 seeds, with the
// fallback and without:
//  • it fires in at least half of the runs;
//  • the runs that fell back are unbiased: |t| < 5.3 as above;
//  • it makes the error smaller: among the seeds whose two runs differ, the fallback's |error| is
//    the smaller in b of n; under no difference b ~ Binomial(n, ½), and b ≥ n/2 + 2.5√n has
//    probability < 1e-6 (normal approximation, 5 sd one-sided: 3e-7);
//  • its error bars cover more often: covered-only-with b₂, covered-only-without c₂, McNemar
//    b₂ ≥ c₂ + 5√(b₂ + c₂) (< 1e-6 as in FewDegreesOfFreedomSwitchToPredictedWeights).
// Measured: 189 fallbacks, t = −0.12, the smaller error in 156 of 189, 143 against 25 runs within
// 2σ̂ (b₂ = 121, c₂ = 3).
struct SqrtOfSixHundredths {  // w = √0.06
  static constexpr double value = 0.24494897427831781;
};
using WideCorners = CornerPair<SqrtOfSixHundredths>;
TEST(Vegas, UniformFallbackRescuesImportanceSamplingInHighDimensions) {
  const std::size_t d = 12;
  const Box box(d);
  const double exact = WideCorners::exact(d);
  int fallbacks = 0, differ = 0, smaller = 0, b = 0, c = 0, with_covered = 0, without_covered = 0;
  double sum = 0.0, sum2 = 0.0;
  for (int r = 0; r < 200; ++r) {
    const auto [with, without] = with_and_without_fallback(WideCorners{}, box, 4000 + r);
    const double ew = std::abs(with.estimate.value - exact),
                 eo = std::abs(without.estimate.value - exact);
    const bool in_with = ew < 2.0 * with.estimate.standard_error,
               in_without = eo < 2.0 * without.estimate.standard_error;
    b += in_with && !in_without;
    c += in_without && !in_with;
    with_covered += in_with;
    without_covered += in_without;
    if (ew != eo) {
      ++differ;
      smaller += ew < eo;
    }
    if (with.uniform_fallback) {
      ++fallbacks;
      expect_uniform_iteration(with.per_iteration.back(), d);
      sum += with.estimate.value - exact;
      sum2 += (with.estimate.value - exact) * (with.estimate.value - exact);
    }
  }
  const double n = fallbacks, mean = sum / n, sd = std::sqrt((sum2 - n * mean * mean) / (n - 1.0));
  std::printf(
      "%d fallbacks of 200, t = %.2f; smaller error in %d of %d; within 2 sigma %d with, %d "
      "without "
      "(b = %d, c = %d)\n",
      fallbacks, mean / (sd / std::sqrt(n)), smaller, differ, with_covered, without_covered, b, c);
  ASSERT_GE(fallbacks, 100);
  EXPECT_LT(std::abs(mean / (sd / std::sqrt(n))), 5.3);
  EXPECT_GE(smaller, 0.5 * differ + 2.5 * std::sqrt(static_cast<double>(differ)));
  EXPECT_GE(b, c + 5.0 * std::sqrt(static_cast<double>(b + c)));
  EXPECT_GE(b + c, 25);
}

// Where adaptation pays, the fallback (almost) never fires. PeakedProduct at d = 3, N = 3·10⁴ gains
// ~10³ over plain Monte Carlo: no run of 40 falls back. At d = 8, N = 10⁴ the first kept
// iterations have few degrees of freedom too (ν = 4–30 in most runs), but their own points
// measure a gain V_plain/(σ_k²N_k) of 10–100: 3 of 200 runs fall back (bound: 10), and the median
// error moves by less than 10 % (measured 3 %).
TEST(Vegas, UniformFallbackStaysOffWhereAdaptationPays) {
  for (int r = 0; r < 40; ++r)
    EXPECT_FALSE(vegas(PeakedProduct{}, Box(3), small(100 + r)).uniform_fallback);
  const double exact = PeakedProduct::exact(8);
  int fallbacks = 0;
  std::vector<double> with_error, without_error;
  for (int r = 0; r < 200; ++r) {
    const auto [with, without] = with_and_without_fallback(PeakedProduct{}, Box(8), 500 + r);
    fallbacks += with.uniform_fallback;
    with_error.push_back(std::abs(with.estimate.value - exact));
    without_error.push_back(std::abs(without.estimate.value - exact));
  }
  std::sort(with_error.begin(), with_error.end());
  std::sort(without_error.begin(), without_error.end());
  const double ratio =
      (with_error[99] + with_error[100]) / (without_error[99] + without_error[100]);
  std::printf("%d fallbacks of 200; median error ratio %.3f\n", fallbacks, ratio);
  EXPECT_LE(fallbacks, 10);
  EXPECT_LT(ratio, 1.1);
}

}  // namespace
}  // namespace ruleta::mc
