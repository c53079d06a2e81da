#include "mc/adaptive/vegas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ruleta::mc {
namespace {

// ∫_[0,1]^d Π (1 + ½cos(2π xᵢ)) e^{−(xᵢ−0.3)²/0.02}: a product of 1-D integrals computed by
// a fine midpoint rule (error ~1e-12, far below any Monte Carlo error here).
struct PeakedProduct {
  double operator()(std::span<const double> x) const {
    double p = 1.0;
    for (double v : x) p *= one(v);
    return p;
  }
  static double one(double v) {
    return (1.0 + 0.5 * std::cos(2.0 * std::numbers::pi * v)) * std::exp(-(v - 0.3) * (v - 0.3) / 0.02);
  }
  static double exact(std::size_t d) {
    const int n = 200000;
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += one((i + 0.5) / n);
    return std::pow(s / n, static_cast<double>(d));
  }
};

// Two Gaussians in opposite corners, ½Πφ(xᵢ − 0.2) + ½Πφ(xᵢ − 0.8) with
// φ(t) = e^{−t²/w²}/(w√π): a separable grid cannot isolate both peaks, so most of the variance
// sits in a few hypercubes. TwoCorners (w = 0.05) is bench/genz.h "corners", narrower;
// BroadCorners (w = 0.2) is that integrand at d = 8.
// Width is a type with `static constexpr double value` (clang 14 takes no double template
// arguments).
template <class Width>
struct CornerPair {
  static constexpr double w = Width::value;
  double operator()(std::span<const double> x) const {
    double a = 1.0, b = 1.0;
    const double norm = 1.0 / (w * std::sqrt(std::numbers::pi));
    for (double v : x) {
      a *= norm * std::exp(-(v - 0.2) * (v - 0.2) / (w * w));
      b *= norm * std::exp(-(v - 0.8) * (v - 0.8) / (w * w));
    }
    return 0.5 * (a + b);
  }
  // Each axis of each peak: ½[erf((1 − c)/w) + erf(c/w)], the same for c = 0.2 and 0.8.
  static double exact(std::size_t d) {
    const double one = 0.5 * (std::erf(0.8 / w) + std::erf(0.2 / w));
    return std::pow(one, static_cast<double>(d));
  }
};
template <auto Numerator, auto Denominator>
struct Ratio {
  static constexpr double value = static_cast<double>(Numerator) / static_cast<double>(Denominator);
};
using TwoCorners = CornerPair<Ratio<1, 20>>;
using BroadCorners = CornerPair<Ratio<1, 5>>;

// Four Gaussians along the diagonal, ¼ Σ_k Πφ(xᵢ − c_k), c_k = (k + ½)/4, with φ as in CornerPair
// and w = 0.2: bench/genz.h "diagonal" at d = 8. A separable grid sees 4 peaks per axis, 4^d
// candidate cells, of which 4 hold the integrand.
struct DiagonalRidge {
  static constexpr double w = 0.2;
  double operator()(std::span<const double> x) const {
    const double norm = 1.0 / (w * std::sqrt(std::numbers::pi));
    double total = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double c = (k + 0.5) / 4.0;
      double p = 1.0;
      for (double v : x) p *= norm * std::exp(-(v - c) * (v - c) / (w * w));
      total += p;
    }
    return 0.25 * total;
  }
  static double exact(std::size_t d) {
    double total = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double c = (k + 0.5) / 4.0;
      total += std::pow(0.5 * (std::erf((1.0 - c) / w) + std::erf(c / w)), static_cast<double>(d));
    }
    return 0.25 * total;
  }
};

// e^{x₀ + x₁/2 + x₂/4} for x₀ ≤ 0.37, 0 beyond (the Genz "discontinuous" shape; further axes
// are ignored): ∫ over [0,1]³ = (e^{0.37} − 1)·2(e^{1/2} − 1)·4(e^{1/4} − 1).
struct HalfSupport {
  double operator()(std::span<const double> x) const {
    return x[0] > 0.37 ? 0.0 : std::exp(x[0] + 0.5 * x[1] + 0.25 * x[2]);
  }
};

VegasOptions small(std::uint64_t seed) {
  VegasOptions o;
  o.evaluations = 30000;
  o.seed = seed;
  o.threads = 1;
  return o;
}

// Coverage and unbiasedness over 40 independent seeds.
//  • bias: z = Σ(Î_r − I)/√Σσ̂_r², |z| < 5 (false alarm 5.7e-7 two-sided, normal approx.);
//  • coverage: at least 25 of 40 runs with |Î − I| < 2σ̂. If the true coverage is ≥ 90 % (the
//    issue's bar), P(fewer than 25) = 5.9e-7.
// Together ≤ 1.2e-6 … the two events are positively correlated, each is ≤ 6e-7.
TEST(Vegas, UnbiasedWithHonestErrorBarsOnAPeakedProduct) {
  const std::size_t d = 3;
  const Box box(d);
  const double exact = PeakedProduct::exact(d);
  double sum_err = 0.0, sum_var = 0.0;
  int covered = 0;
  for (int r = 0; r < 40; ++r) {
    const auto res = vegas(PeakedProduct{}, box, small(100 + r));
    const double err = res.estimate.value - exact;
    ASSERT_GT(res.estimate.standard_error, 0.0);
    sum_err += err;
    sum_var += res.estimate.variance_of_mean();
    if (std::abs(err) < 2.0 * res.estimate.standard_error) ++covered;
    EXPECT_EQ(res.estimate.evaluations, 30000u);
    EXPECT_EQ(res.iterations, res.warmup_iterations + 3);  // the automatic schedule
    EXPECT_EQ(res.per_iteration.size(), static_cast<std::size_t>(res.iterations));
  }
  EXPECT_LT(std::abs(sum_err / std::sqrt(sum_var)), 5.0);
  EXPECT_GE(covered, 25);
}

// Classic VEGAS (β = 0) on a box that is not the unit cube: the same z-test (5.7e-7).
TEST(Vegas, ClassicVegasOnAScaledBox) {
  const Box box({-1.0, 0.0}, {1.0, 3.0});
  // ∫ x² y over [-1,1]×[0,3] = (2/3)(9/2) = 3.
  auto f = [](std::span<const double> x) { return x[0] * x[0] * x[1]; };
  VegasOptions o = small(7);
  o.beta = 0.0;
  double sum_err = 0.0, sum_var = 0.0;
  for (int r = 0; r < 10; ++r) {
    o.seed = 50 + r;
    const auto res = vegas(f, box, o);
    sum_err += res.estimate.value - 3.0;
    sum_var += res.estimate.variance_of_mean();
  }
  EXPECT_LT(std::abs(sum_err / std::sqrt(sum_var)), 5.0);
}

// Without grid adaptation a constant integrand is integrated exactly (the box volume and the
// hypercube weights are normalised right), with zero error.
TEST(Vegas, ConstantIntegrandIsExactWithoutAdaptation) {
  const Box box({0.0, 1.0, -2.0}, {2.0, 4.0, 0.0});  // volume 12
  VegasOptions o = small(3);
  o.alpha = 0.0;
  const auto res = vegas([](std::span<const double>) { return 0.5; }, box, o);
  EXPECT_NEAR(res.estimate.value, 6.0, 1e-12);
  EXPECT_NEAR(res.estimate.standard_error, 0.0, 1e-12);
  EXPECT_FALSE(res.suspect);
}

// The grid moves increments toward a peak: on the peaked product the density of axis 0 at the
// peak (x = 0.3) must exceed 2.5× the uniform density 1, and in the far tail (x = 0.9) fall below
// 1/3 (uniform: 1 everywhere). The optimal separable density ∝ √(marginal of f²) is several
// times uniform at the peak and ~0 at 0.9; at this seed the grid reaches 3.6 and 0.025.
// Deterministic (fixed seed): a regression in the refinement or the training weights fails it.
TEST(Vegas, GridDensityGrowsAtThePeak) {
  const Box box(2);
  VegasGrid grid(2, 100);
  VegasOptions o = small(11);
  o.evaluations = 50000;
  o.iterations = 10;  // 9 refinements: enough to approach the optimum at α = 0.5
  vegas(PeakedProduct{}, box, o, &grid);
  for (std::size_t axis = 0; axis < 2; ++axis) {
    EXPECT_GT(grid.density(axis, 0.3), 2.5) << "axis " << axis;  // measured 3.6
    EXPECT_LT(grid.density(axis, 0.9), 1.0 / 3.0) << "axis " << axis;
  }
  // And α = 0 leaves a uniform grid uniform.
  VegasGrid frozen(2, 100);
  o.alpha = 0.0;
  vegas(PeakedProduct{}, box, o, &frozen);
  EXPECT_NEAR(frozen.density(0, 0.3), 1.0, 1e-9);
}

TEST(VegasGrid, RefineConcentratesIncrementsWhereTheTrainingDataIs) {
  VegasGrid grid(1, 10);
  VegasTraining t(1, 10);
  for (std::size_t i = 0; i < 10; ++i) t.add(0, i, i == 7 ? 100.0 : 1.0);
  grid.refine(t, 1.0);
  const auto e = grid.edges(0);
  EXPECT_EQ(e.front(), 0.0);
  EXPECT_EQ(e.back(), 1.0);
  for (std::size_t i = 0; i + 1 < e.size(); ++i) EXPECT_LT(e[i], e[i + 1]);
  EXPECT_GT(grid.density(0, 0.75), 2.0);   // increment 7 = [0.7, 0.8) got denser
  EXPECT_LT(grid.density(0, 0.25), 1.0);   // elsewhere sparser
  // The map stays a bijection of [0,1): y = 0 → 0, y → 1 → 1, Jacobian = n·Δx.
  std::size_t bin;
  double j = 1.0;
  EXPECT_EQ(grid.map(0, 0.0, bin, j), 0.0);
  EXPECT_EQ(bin, 0u);
  EXPECT_DOUBLE_EQ(j, 10.0 * (e[1] - e[0]));
  // inverse() undoes map(): the same y (to rounding), increment and Jacobian.
  for (double y = 0.005; y < 1.0; y += 0.0173) {
    std::size_t b_map, b_inv;
    double j_map = 1.0, j_inv = 1.0;
    const double x = grid.map(0, y, b_map, j_map);
    const double y_inv = grid.inverse(0, x, b_inv, j_inv);
    EXPECT_NEAR(y_inv, y, 1e-12) << y;
    EXPECT_EQ(b_inv, b_map) << y;
    EXPECT_DOUBLE_EQ(j_inv, j_map) << y;
    // inverse_in(), given the increment map() chose, finds the same y without the search.
    EXPECT_EQ(grid.inverse_in(0, x, b_map), y_inv) << y;
  }
}

// Dead runs: increments whose training is exactly zero (no point saw f ≠ 0). Each run of them
// becomes one new increment with its own outer edges, so the grid's last live edge sits on the
// old boundary of the support instead of a single increment straddling it; the live runs
// share the rest in proportion to their damped training.
TEST(VegasGrid, RefineGivesEachDeadRunOneIncrementOnItsOwnEdges) {
  {
    VegasGrid grid(1, 10);
    VegasTraining t(1, 10);
    for (std::size_t i = 0; i < 6; ++i) t.add(0, i, 1.0 + 0.1 * static_cast<double>(i));
    grid.refine(t, 0.5);
    const auto e = grid.edges(0);
    EXPECT_EQ(e[9], 0.6);  // the old edge 6/10, exactly
    EXPECT_EQ(e[10], 1.0);
    for (std::size_t i = 0; i < 9; ++i) EXPECT_LT(e[i], e[i + 1]);
  }
  {
    // Live [0, 0.3) and [0.6, 1), dead [0.3, 0.6): 9 live increments shared by mass.
    VegasGrid grid(1, 10);
    VegasTraining t(1, 10);
    for (std::size_t i = 0; i < 10; ++i)
      if (i < 3 || i >= 6) t.add(0, i, 1.0);
    grid.refine(t, 0.5);
    const auto e = grid.edges(0);
    std::size_t at_03 = 11, at_06 = 11;
    for (std::size_t i = 0; i <= 10; ++i) {
      if (e[i] == 0.3) at_03 = i;
      if (e[i] == 0.6) at_06 = i;
    }
    ASSERT_LT(at_03, 11u);
    ASSERT_LT(at_06, 11u);
    EXPECT_EQ(at_06, at_03 + 1);  // the dead run is one increment
    EXPECT_EQ(at_03, 4u);         // the live runs: 4 and 5 increments (masses ≈ 3 : 4)
    for (std::size_t i = 0; i < 10; ++i) EXPECT_LT(e[i], e[i + 1]);
  }
  {
    // Nothing dead: Lepage's rule unchanged — a constant training leaves the grid uniform.
    VegasGrid grid(1, 8);
    VegasTraining t(1, 8);
    for (std::size_t i = 0; i < 8; ++i) t.add(0, i, 2.0);
    grid.refine(t, 0.5);
    for (std::size_t i = 0; i <= 8; ++i) EXPECT_NEAR(grid.edges(0)[i], i / 8.0, 1e-15);
  }
}

// An integrand that vanishes beyond x₀ = 0.37 (the Genz "discontinuous" shape): after
// training, the grid of axis 0 spends a single increment on the dead side, whose inner edge
// lies just past the support (measured 0.3773–0.3790 over these seeds), and the estimate stays
// unbiased with honest error bars (the z-test and coverage bound of the peaked-product test):
// the low density the dead side gets does not cost the error bars their honesty. At α = 1
// Lepage's rule alone leaves the last increment starting inside the support (e₁₉ < 0.37 for
// all 40 seeds, measured), the straddling increment the rule removes; with it, never (the
// deterministic check below, fixed seeds).
TEST(Vegas, DeadRegionTakesOneIncrementAndStaysUnbiased) {
  const double exact = std::expm1(0.37) * 2.0 * std::expm1(0.5) * 4.0 * std::expm1(0.25);
  const Box box(3);
  double sum_err = 0.0, sum_var = 0.0;
  int covered = 0;
  for (int r = 0; r < 40; ++r) {
    VegasGrid grid(3, 20);
    const auto res = vegas(HalfSupport{}, box, small(700 + r), &grid);
    const double err = res.estimate.value - exact;
    ASSERT_GT(res.estimate.standard_error, 0.0);
    sum_err += err;
    sum_var += res.estimate.variance_of_mean();
    if (std::abs(err) < 2.0 * res.estimate.standard_error) ++covered;
    const auto e = grid.edges(0);
    EXPECT_GE(e[19], 0.37) << "seed " << 700 + r;
    EXPECT_LT(e[19], 0.42) << "seed " << 700 + r;
    EXPECT_EQ(e[20], 1.0);
  }
  EXPECT_LT(std::abs(sum_err / std::sqrt(sum_var)), 5.0);
  EXPECT_GE(covered, 25);
  for (int r = 0; r < 40; ++r) {
    VegasGrid grid(3, 20);
    VegasOptions fast = small(700 + r);
    fast.alpha = 1.0;
    vegas(HalfSupport{}, box, fast, &grid);
    EXPECT_GE(grid.edges(0)[19], 0.37) << "alpha 1, seed " << 700 + r;
  }
}

TEST(Vegas, BitIdenticalAcrossThreadCounts) {
  const Box box(4);
  // 1 and 2 threads give the same bits; returns the 1-thread result.
  auto across_threads = [&](VegasOptions o, auto f) {
    o.threads = 1;
    const auto one = vegas(f, box, o);
    o.threads = 2;
    const auto two = vegas(f, box, o);
    EXPECT_EQ(one.estimate.value, two.estimate.value);
    EXPECT_EQ(one.estimate.standard_error, two.estimate.standard_error);
    EXPECT_EQ(one.chi2_dof, two.chi2_dof);
    return one;
  };
  VegasOptions o = small(5);
  o.evaluations = 200000;  // several chunks per iteration
  const auto one = across_threads(o, PeakedProduct{});
  VegasOptions other = o;
  other.seed = 6;
  EXPECT_NE(one.estimate.value, vegas(PeakedProduct{}, box, other).estimate.value);
  // The defensive points have addressed streams of their own (several chunks of them here).
  VegasOptions defensive = o;
  defensive.defensive = 0.2;
  EXPECT_NE(across_threads(defensive, PeakedProduct{}).estimate.value, one.estimate.value);
  // Dead runs in the refinement (the grid of x₀ gets one increment beyond 0.37) keep the bits.
  across_threads(o, HalfSupport{});
  // So does the uniform fallback's plain iteration (several chunks of it: 6000 points, 1000 a chunk).
  VegasOptions peaks = o;
  peaks.evaluations = 10000;
  peaks.chunk = 1000;
  peaks.seed = 11;
  const Box box8(8);
  peaks.threads = 1;
  const auto fb1 = vegas(DiagonalRidge{}, box8, peaks);
  peaks.threads = 2;
  const auto fb2 = vegas(DiagonalRidge{}, box8, peaks);
  ASSERT_TRUE(fb1.uniform_fallback);
  EXPECT_EQ(fb1.estimate.value, fb2.estimate.value);
  EXPECT_EQ(fb1.estimate.standard_error, fb2.estimate.standard_error);
}

// The χ² quantile of the fallback's confidence bound against tabulated values (Abramowitz &
// Stegun, table 26.8): χ²_ν(0.05) = 1.1455, 3.9403, 18.4927, 77.9295 for ν = 5, 10, 30, 100.
TEST(VegasFallback, ChiSquareQuantileMatchesTables) {
  EXPECT_NEAR(vegas_detail::chi2_lower_5_percent(5.0), 1.1455, 0.02 * 1.1455);
  EXPECT_NEAR(vegas_detail::chi2_lower_5_percent(10.0), 3.9403, 0.003 * 3.9403);
  EXPECT_NEAR(vegas_detail::chi2_lower_5_percent(30.0), 18.4927, 0.001 * 18.4927);
  EXPECT_NEAR(vegas_detail::chi2_lower_5_percent(100.0), 77.9295, 0.001 * 77.9295);
  EXPECT_GT(vegas_detail::chi2_lower_5_percent(0.5), 0.0);
}

// approx_pow, the allocation's σ^β (vegas.h): its relative error against std::pow over x from
// 1e-300 to 1e300 is below 0.6 % for the exponents β/2 ∈ [0, ½] the allocation uses (measured
// 0.52 % at the default 0.375) and below 1 % at e = 1 (0.84 %): the 2^r quadratic's 0.37 % plus
// e times the log₂ quadratic's 0.004. 0 for x ≤ 0 and NaN, x itself for +∞, std::pow on
// subnormals.
TEST(Vegas, ApproxPowIsWithinItsStatedError) {
  for (double e : {0.0, 0.125, 0.25, 0.375, 0.5, 1.0}) {
    double worst = 0.0;
    for (double lx = -300.0; lx <= 300.0; lx += 0.0137) {
      const double x = std::pow(10.0, lx);
      worst = std::max(worst, std::abs(vegas_detail::approx_pow(x, e) / std::pow(x, e) - 1.0));
    }
    std::printf("approx_pow: e = %.3f, worst relative error %.2e\n", e, worst);
    EXPECT_LT(worst, e <= 0.5 ? 6e-3 : 1e-2) << "e = " << e;
  }
  EXPECT_EQ(vegas_detail::approx_pow(0.0, 0.375), 0.0);
  EXPECT_EQ(vegas_detail::approx_pow(-1.0, 0.375), 0.0);
  EXPECT_EQ(vegas_detail::approx_pow(std::nan(""), 0.375), 0.0);
  EXPECT_EQ(vegas_detail::approx_pow(std::numeric_limits<double>::infinity(), 0.375),
            std::numeric_limits<double>::infinity());
  const double subnormal = std::numeric_limits<double>::denorm_min() * 12345.0;
  EXPECT_EQ(vegas_detail::approx_pow(subnormal, 0.375), std::pow(subnormal, 0.375));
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

// The schedule: the warm-up takes warmup_share (10 %); the main iterations share the rest
// evenly by default (growth 1), as 1 : 2 : 4 : 8 with growth 2 and 5 iterations.
TEST(Vegas, MainIterationsGrowByTheRatio) {
  auto sizes = [](const VegasOptions& o) {
    std::vector<std::uint64_t> n;
    for (const auto& it : vegas([](std::span<const double> x) { return x[0]; }, Box(2), o).per_iteration)
      n.push_back(it.evaluations);
    return n;
  };
  VegasOptions o = small(1);  // 30000 evaluations
  EXPECT_EQ(sizes(o), (std::vector<std::uint64_t>{3000, 9000, 9000, 9000}));
  o.growth = 2.0;
  o.iterations = 5;
  EXPECT_EQ(sizes(o), (std::vector<std::uint64_t>{3000, 1800, 3600, 7200, 14400}));
}

// Adaptive lattice: after an iteration whose Neyman gain Ĝ = n·Σσ̃²/(Σσ̃)² exceeds
// redistribution_gain (8), the next one uses the coarse lattice (2ν samples per hypercube).
// d = 3, 4 iterations of equal size (growth 1): 9000 evaluations per main iteration = 4500
// pairs: fine lattice ⌊2250^{1/3}⌋³ = 13³ = 2197, coarse ⌊1125^{1/3}⌋³ = 10³ = 1000.
// Deterministic (fixed seed). Measured Ĝ on the two corners: 97, 24, 11 after iterations 1–3
// (all above 8: every main iteration coarse); on the gentle product 1.7, 2.1, 1.5 (never).
TEST(Vegas, CoarsensTheLatticeOnlyWhenRedistributionPays) {
  const Box box(3);
  auto even = [](std::uint64_t seed) {
    VegasOptions o = small(seed);
    o.iterations = 4;
    o.growth = 1.0;
    o.hold_cubes = 0.0;  // the coarsening rule alone (the hold is tested below)
    return o;
  };
  auto rule_holds = [](const AdaptiveResult& r) {
    for (std::size_t k = 1; k < r.per_iteration.size(); ++k) {
      const bool coarse = r.per_iteration[k - 1].neyman_gain > VegasOptions{}.redistribution_gain;
      EXPECT_EQ(r.per_iteration[k].hypercubes, coarse ? 1000u : 2197u) << "iteration " << k;
    }
  };
  const auto peaked = vegas(TwoCorners{}, box, even(21));
  ASSERT_EQ(peaked.per_iteration.size(), 4u);
  rule_holds(peaked);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_EQ(peaked.per_iteration[k].hypercubes, 1000u) << k;
  auto gentle = [](std::span<const double> x) { return (1.0 + 0.2 * x[0]) * (1.0 + 0.1 * x[1]) * (1.0 + 0.3 * x[2]); };
  const auto smooth = vegas(gentle, box, even(21));
  rule_holds(smooth);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_EQ(smooth.per_iteration[k].hypercubes, 2197u) << k;
  // With the hold (hold_gain 32, hold_cubes 8): Ĝ = 97 > 32 after the warm-up on 9³ = 729 cubes,
  // so the variance sits in 729/97 = 7.5 ≤ 8 cubes' worth, and the next iteration keeps that
  // lattice instead of the coarse 10³.
  VegasOptions held = even(21);
  held.hold_cubes = VegasOptions{}.hold_cubes;
  EXPECT_EQ(vegas(TwoCorners{}, box, held).per_iteration[1].hypercubes, 729u);
  VegasOptions never = even(21);
  never.redistribution_gain = 0.0;
  const auto fixed = vegas(TwoCorners{}, box, never);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_EQ(fixed.per_iteration[k].hypercubes, 2197u) << k;
}

// Bookkeeping of the fixed-seed sweeps below: one ratio per seed (its median is the test's
// statistic) and the pooled z = Σ(Î − I)/√Σσ̂² of the runs under test.
struct SeedSweep {
  std::vector<double> ratios;
  double sum_err = 0.0, sum_var = 0.0;
  void add_run(const AdaptiveResult& r, double exact) {
    sum_err += r.estimate.value - exact;
    sum_var += r.estimate.variance_of_mean();
  }
  double median() {
    std::sort(ratios.begin(), ratios.end());
    const std::size_t n = ratios.size();
    return n % 2 ? ratios[n / 2] : 0.5 * (ratios[n / 2 - 1] + ratios[n / 2]);
  }
  double z() const { return sum_err / std::sqrt(sum_var); }
  std::string range() const {
    return std::to_string(ratios.front()) + " … " + std::to_string(ratios.back());  // after median()
  }
};

// A lattice change after a coarse iteration (lattice_samples.h). BroadCorners at d = 8 with
// 10⁶ evaluations and three warm-up iterations: the warm-ups coarsen to M = 2 (256 cubes), the
// main iterations use M = 3 (6561). With the centre rule alone the upper peak's variance went
// to all 2⁸ new cubes whose centre lies in its old cube, each with the old cube's full degrees of
// freedom: the first main iteration had 85–164× the per-evaluation variance of the last warm-up
// (8 seeds); estimated from the recorded samples, 1.9–2.4×. Deterministic (fixed seeds): the
// median of σ₃²N₃ / σ₂²N₂ over 8 seeds must stay below 4. The same runs: unbiased (|z| < 5 over
// the 8 seeds, false alarm 5.7e-7) and bit-identical with 2 threads (seed 500).
TEST(Vegas, LatticeChangeKeepsTheAllocationOnThePeaks) {
  const Box box(8);
  const double exact = BroadCorners::exact(8);
  SeedSweep sweep;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    VegasOptions o;
    o.evaluations = 1'000'000;
    o.iterations = 6;
    o.warmup = 3;
    o.hold_cubes = 0.0;  // the lattice change is what is tested (the hold would keep M = 2)
    o.seed = 500 + seed;
    o.threads = 1;
    const auto r = vegas(BroadCorners{}, box, o);
    sweep.add_run(r, exact);
    if (seed == 0) {
      o.threads = 2;
      const auto r2 = vegas(BroadCorners{}, box, o);
      EXPECT_EQ(r2.estimate.value, r.estimate.value);
      EXPECT_EQ(r2.estimate.standard_error, r.estimate.standard_error);
    }
    ASSERT_EQ(r.per_iteration.size(), 6u);
    const auto &last_warm = r.per_iteration[2], &first_main = r.per_iteration[3];
    EXPECT_EQ(last_warm.hypercubes, 256u) << seed;
    EXPECT_EQ(first_main.hypercubes, 6561u) << seed;
    sweep.ratios.push_back(first_main.standard_error * first_main.standard_error * double(first_main.evaluations) /
                           (last_warm.standard_error * last_warm.standard_error * double(last_warm.evaluations)));
  }
  EXPECT_LT(sweep.median(), 4.0) << "per-evaluation variance ratios " << sweep.range();
  EXPECT_LT(std::abs(sweep.z()), 5.0);
}

// The automatic schedule (vegas_detail::resolve_schedule): 3 main iterations after 1 warm-up,
// or up to 3 warm-ups when the main lattice has ≤ 4 hypercubes per axis, as many as leave 50
// evaluations per grid increment; explicit values are kept, an explicit iteration count caps
// the automatic warm-up.
TEST(Vegas, AutomaticScheduleAddsWarmupsWhereTheLatticeIsCoarse) {
  auto schedule = [](std::size_t d, std::uint64_t n, int iterations = automatic_schedule, int warmup = automatic_schedule) {
    VegasOptions o;
    o.evaluations = n;
    o.iterations = iterations;
    o.warmup = warmup;
    const VegasOptions r = vegas_detail::resolve_schedule(o, d);
    return std::pair{r.iterations, r.warmup};
  };
  using P = std::pair<int, int>;
  // d ≤ 4: fine lattices (M = 5, 9, 16 at d = 4), one warm-up.
  EXPECT_EQ(schedule(2, 10'000), P(4, 1));
  EXPECT_EQ(schedule(4, 10'000), P(4, 1));
  EXPECT_EQ(schedule(4, 100'000), P(4, 1));
  EXPECT_EQ(schedule(4, 1'000'000), P(4, 1));
  // d = 8: M = 2, 2, 3, 4. At N = 10⁴ the warm-up share (1000) affords one refinement of 20
  // increments; at 3·10⁴ two of 29; from 10⁵ on three.
  EXPECT_EQ(schedule(8, 10'000), P(4, 1));
  EXPECT_EQ(schedule(8, 30'000), P(5, 2));
  EXPECT_EQ(schedule(8, 100'000), P(6, 3));
  EXPECT_EQ(schedule(8, 1'000'000), P(6, 3));
  // d = 6: M = 4 at N = 10⁵ (three warm-ups), 6 at 10⁶ (one).
  EXPECT_EQ(schedule(6, 100'000), P(6, 3));
  EXPECT_EQ(schedule(6, 1'000'000), P(4, 1));
  // Explicit values.
  EXPECT_EQ(schedule(8, 100'000, 10), P(10, 3));
  EXPECT_EQ(schedule(8, 100'000, 2), P(2, 1));
  EXPECT_EQ(schedule(8, 100'000, 1), P(1, 0));
  EXPECT_EQ(schedule(8, 100'000, automatic_schedule, 2), P(5, 2));
  EXPECT_EQ(schedule(4, 100'000, 7, 2), P(7, 2));
}

// What the extra warm-ups buy where the lattice is coarse: the Genz `continuous` shape
// Π e^{−a|xᵢ − uᵢ|} at d = 8, N = 10⁵ (a = 2.5, u = 0.3 … 0.65), whose kinks the grid must learn.
// Over 8 seeds, the median σ̂ of the first kept iteration with the automatic schedule (3
// warm-ups) against one warm-up, at equal main iterations (3 of 30 000): measured 0.43–0.52,
// median 0.47
// (docs/adaptive-history.md, "Session 10"); it must be below 0.7. The automatic runs are also unbiased:
// |z| < 5 over the 8 seeds (false alarm 5.7e-7).
struct Kinks {
  static constexpr double a = 2.5;
  static double centre(std::size_t i) { return 0.3 + 0.05 * static_cast<double>(i); }
  double operator()(std::span<const double> x) const {
    double s = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) s += std::abs(x[i] - centre(i));
    return std::exp(-a * s);
  }
  // ∫₀¹ e^{−a|x − u|} dx = (2 − e^{−au} − e^{−a(1−u)})/a per axis.
  static double exact(std::size_t d) {
    double p = 1.0;
    for (std::size_t i = 0; i < d; ++i)
      p *= (2.0 - std::exp(-a * centre(i)) - std::exp(-a * (1.0 - centre(i)))) / a;
    return p;
  }
};

TEST(Vegas, ExtraWarmupsConvergeTheGridOnACoarseLattice) {
  const Box box(8);
  const double exact = Kinks::exact(8);
  SeedSweep sweep;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    VegasOptions o;
    o.evaluations = 100'000;
    o.seed = 700 + seed;
    o.threads = 1;
    const auto automatic = vegas(Kinks{}, box, o);
    ASSERT_EQ(automatic.warmup_iterations, 3);
    sweep.add_run(automatic, exact);
    o.iterations = 4;
    o.warmup = 1;
    const auto one = vegas(Kinks{}, box, o);
    const auto &a = automatic.per_iteration[3], &b = one.per_iteration[1];
    ASSERT_EQ(a.evaluations, b.evaluations);
    sweep.ratios.push_back(a.standard_error / b.standard_error);
  }
  EXPECT_LT(sweep.median(), 0.7) << "σ̂ ratios " << sweep.range();
  EXPECT_LT(std::abs(sweep.z()), 5.0);
}

// The lattice hold (VegasOptions::hold_gain, hold_cubes). BroadCorners at d = 8, N = 10⁶ with the
// defaults (3 warm-ups): the warm-ups coarsen to M = 2 with Ĝ ≈ 70 > 32, 256/70 ≈ 3.7 cubes' worth, so the
// main iterations keep the 256 cubes instead of refining to 6561. Over 4 seeds the median σ̂
// with the hold must be below 0.75 of the σ̂ without it (measured 0.38–0.56, median 0.52;
// docs/adaptive.md "Lattice hold"); the runs with the hold are unbiased (|z| < 5 over the 4
// seeds, false alarm 5.7e-7).
TEST(Vegas, ConcentratedVarianceHoldsTheLattice) {
  const Box box(8);
  const double exact = BroadCorners::exact(8);
  SeedSweep sweep;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    VegasOptions o;
    o.evaluations = 1'000'000;
    o.seed = 800 + seed;
    o.threads = 1;
    const auto held = vegas(BroadCorners{}, box, o);
    ASSERT_EQ(held.per_iteration.size(), 6u);
    for (std::size_t k = 3; k < 6; ++k) EXPECT_EQ(held.per_iteration[k].hypercubes, 256u) << seed << " " << k;
    sweep.add_run(held, exact);
    o.hold_cubes = 0.0;
    const auto refined = vegas(BroadCorners{}, box, o);
    EXPECT_EQ(refined.per_iteration[3].hypercubes, 6561u) << seed;
    sweep.ratios.push_back(held.estimate.standard_error / refined.estimate.standard_error);
  }
  EXPECT_LT(sweep.median(), 0.75) << "σ̂ ratios " << sweep.range();
  EXPECT_LT(std::abs(sweep.z()), 5.0);
}

// With the coarse lattice in use (two corners, d = 3): unbiased with honest error bars, the
// tests of UnbiasedWithHonestErrorBarsOnAPeakedProduct (|z| < 5: 5.7e-7; ≥ 25 of 40 within 2σ̂:
// 5.9e-7 if the true coverage is ≥ 90 %). Measured: z = −1.2, 38 of 40.
TEST(Vegas, UnbiasedWithHonestErrorBarsOnTwoCorners) {
  const std::size_t d = 3;
  const Box box(d);
  const double exact = TwoCorners::exact(d);
  double sum_err = 0.0, sum_var = 0.0;
  int covered = 0;
  for (int r = 0; r < 40; ++r) {
    const auto res = vegas(TwoCorners{}, box, small(300 + r));
    const double err = res.estimate.value - exact;
    sum_err += err;
    sum_var += res.estimate.variance_of_mean();
    if (std::abs(err) < 2.0 * res.estimate.standard_error) ++covered;
  }
  EXPECT_LT(std::abs(sum_err / std::sqrt(sum_var)), 5.0);
  EXPECT_GE(covered, 25);
}

// Defensive sampling (VegasOptions::defensive) where the grid starves part of the integrand.
// A grid trained on a narrow peak at (0.2, 0.2), then frozen (α = 0) and used without
// stratification (one hypercube), integrates that peak plus a broad bump at (0.75, 0.75) it has
// never seen: its density there is 0.029 per axis, 8e-4 of uniform. Grid points find the bump
// rarely and with huge weights, so the iterations are heavy-tailed and their σ̂ usually too
// small. With λ = 0.1 the uniform points own the starved region (maximum heuristic), no point
// weighs more than f·V/(λN), and ≈ 60 of an iteration's 900 uniform points fall within the
// bump's 1/e radius. Over 40 seeds (the same trained grid, so the runs are i.i.d.):
//  • with defensive sampling, the tests of UnbiasedWithHonestErrorBarsOnAPeakedProduct (|z| < 5:
//    5.7e-7; ≥ 25 of 40 within 2σ̂: 5.9e-7 at a true coverage of 90 %). Measured z = −0.96,
//    38 of 40;
//  • the spread of the 40 estimates falls by more than 10× (measured 67×: variance 0.17 without,
//    0.0026 with; without, z = −15 and 12 of 40 covered — the failure defensive sampling
//    removes). At a true ratio of 67, an observed one below 10 needs F(39, 39) < 0.15: p ≈ 1e-8.
struct PeakAndBump {
  static constexpr double w = 0.05, b = 0.15;
  static double gauss(std::span<const double> x, double c, double width) {
    const double r2 = (x[0] - c) * (x[0] - c) + (x[1] - c) * (x[1] - c);
    return std::exp(-r2 / (width * width)) / (std::numbers::pi * width * width);
  }
  double operator()(std::span<const double> x) const { return gauss(x, 0.2, w) + gauss(x, 0.75, b); }
  // Per Gaussian: (½[erf((1 − c)/w) + erf(c/w)])² over the unit square.
  static double exact() {
    auto axis = [](double c, double width) { return 0.5 * (std::erf((1.0 - c) / width) + std::erf(c / width)); };
    return std::pow(axis(0.2, w), 2) + std::pow(axis(0.75, b), 2);
  }
};

TEST(Vegas, DefensiveSamplingKeepsAStarvedGridHonest) {
  const Box box(2);
  VegasGrid trained(2, 50);
  {
    VegasOptions o = small(77);
    o.iterations = 8;
    vegas([](std::span<const double> x) { return PeakAndBump::gauss(x, 0.2, PeakAndBump::w); }, box, o, &trained);
  }
  ASSERT_LT(trained.density(0, 0.75), 0.05);  // the bump is starved (measured 0.029)
  ASSERT_LT(trained.density(1, 0.75), 0.05);
  const double exact = PeakAndBump::exact();
  struct Runs {
    double z, spread;
    int covered;
  };
  auto run = [&](double lambda) {
    const int runs = 40;
    double sum_err = 0.0, sum_var = 0.0, s2 = 0.0;
    int covered = 0;
    for (int r = 0; r < runs; ++r) {
      VegasOptions o = small(400 + r);
      o.alpha = 0.0;
      o.hypercubes_per_axis = 1;
      o.defensive = lambda;
      VegasGrid grid = trained;
      const auto res = vegas(PeakAndBump{}, box, o, &grid);
      const double err = res.estimate.value - exact;
      EXPECT_EQ(res.estimate.evaluations, 30000u);
      sum_err += err;
      sum_var += res.estimate.variance_of_mean();
      s2 += err * err;
      if (std::abs(err) < 2.0 * res.estimate.standard_error) ++covered;
    }
    return Runs{sum_err / std::sqrt(sum_var), (s2 - sum_err * sum_err / runs) / (runs - 1), covered};
  };
  const Runs with = run(0.1), without = run(0.0);
  EXPECT_LT(std::abs(with.z), 5.0);
  EXPECT_GE(with.covered, 25);
  EXPECT_GT(without.spread, 10.0 * with.spread);
}

// The batched form sees the same points and gives the same bits as the point form.
TEST(Vegas, BatchedIntegrandMatchesPointIntegrand) {
  const Box box(3);
  const VegasOptions o = small(9);
  const auto point = vegas(PeakedProduct{}, box, o);
  std::size_t calls = 0;
  auto batched = [&calls](std::span<const double> xs, std::span<double> values) {
    ++calls;
    const std::size_t d = xs.size() / values.size();
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = PeakedProduct{}(xs.subspan(i * d, d));
  };
  const auto batch = vegas(batched, box, o);
  EXPECT_EQ(point.estimate.value, batch.estimate.value);
  EXPECT_EQ(point.estimate.standard_error, batch.estimate.standard_error);
  ASSERT_EQ(point.per_iteration.size(), batch.per_iteration.size());
  for (std::size_t k = 0; k < point.per_iteration.size(); ++k)  // the uniform fallback decides by it
    EXPECT_EQ(point.per_iteration[k].plain_variance, batch.per_iteration[k].plain_variance);
  EXPECT_LT(calls, 30000u / 16);  // points arrive in blocks, not one by one
  VegasOptions d = o;
  d.defensive = 0.1;  // the defensive points too
  const auto point_d = vegas(PeakedProduct{}, box, d);
  const auto batch_d = vegas(batched, box, d);
  EXPECT_EQ(point_d.estimate.value, batch_d.estimate.value);
  EXPECT_EQ(point_d.estimate.standard_error, batch_d.estimate.standard_error);
  // The uniform fallback's iteration too (the d = 8 ridge falls back at this seed).
  VegasOptions r = small(3002);
  r.evaluations = 10000;
  auto ridge = [](std::span<const double> xs, std::span<double> values) {
    const std::size_t d = xs.size() / values.size();
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = DiagonalRidge{}(xs.subspan(i * d, d));
  };
  const auto point_r = vegas(DiagonalRidge{}, Box(8), r);
  const auto batch_r = vegas(ridge, Box(8), r);
  ASSERT_TRUE(point_r.uniform_fallback);
  EXPECT_EQ(point_r.estimate.value, batch_r.estimate.value);
  EXPECT_EQ(point_r.estimate.standard_error, batch_r.estimate.standard_error);
}

TEST(Vegas, RejectsBadParameters) {
  const Box box(2);
  auto f = [](std::span<const double> x) { return x[0]; };
  auto expect_bad = [&](VegasOptions o, const char* needle) {
    try {
      vegas(f, box, o);
      ADD_FAILURE() << "accepted bad options (" << needle << ")";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  VegasOptions o;
  o.evaluations = 10000;
  // Each case: the options with one bad value, and a word the message must contain.
  auto bad = [&](void (*set)(VegasOptions&), const char* needle) {
    VegasOptions b = o;
    set(b);
    expect_bad(b, needle);
  };
  bad([](VegasOptions& b) { b.alpha = -0.1; }, "alpha");
  bad([](VegasOptions& b) { b.iterations = 0; }, "iterations");
  bad([](VegasOptions& b) { b.iterations = 4, b.warmup = 4; }, "warm-up");
  bad([](VegasOptions& b) { b.warmup = -2; }, "warm-up");  // −1 is automatic_schedule
  bad([](VegasOptions& b) { b.beta = 1.5; }, "beta");
  bad([](VegasOptions& b) { b.beta = -0.5; }, "beta");
  bad([](VegasOptions& b) { b.defensive = -0.1; }, "defensive");
  bad([](VegasOptions& b) { b.defensive = 1.0; }, "defensive");
  bad([](VegasOptions& b) { b.redistribution_gain = -1.0; }, "redistribution gain");
  bad([](VegasOptions& b) { b.hold_gain = -1.0; }, "hold gain");
  bad([](VegasOptions& b) { b.hold_cubes = -1.0; }, "hold cubes");
  bad([](VegasOptions& b) { b.evaluations = 5; }, "per iteration");  // below 2 per iteration
  bad([](VegasOptions& b) { b.hypercubes_per_axis = 50; }, "per hypercube");  // 2500 hypercubes, ≤ 4800 evaluations per iteration
  bad([](VegasOptions& b) { b.growth = 0.0; }, "growth");
  bad([](VegasOptions& b) { b.growth = -2.0; }, "growth");
  bad([](VegasOptions& b) { b.growth = std::numeric_limits<double>::infinity(); }, "growth");
  VegasGrid wrong(3, 10);
  EXPECT_THROW(vegas(f, box, o, &wrong), std::invalid_argument);
}

// The Welch–Satterthwaite ν of σ_k²: with one hypercube it is the sample count − 1, and on a
// lattice it lies between the smallest n_h − 1 and Σ(n_h − 1) (Satterthwaite's bounds).
TEST(Vegas, VarianceDegreesOfFreedomObeyTheirBounds) {
  const std::size_t d = 3;
  const Box box(d);
  VegasOptions o = small(5);
  o.hypercubes_per_axis = 1;
  o.iterations = 3;
  o.warmup = 1;
  const auto one = vegas(PeakedProduct{}, box, o);
  for (const auto& it : one.per_iteration) {
    const double pairs = static_cast<double>(it.evaluations / 2);  // antithetic pairs are the samples
    EXPECT_NEAR(it.variance_dof, pairs - 1.0, 1e-9 * pairs);
  }
  o.hypercubes_per_axis = 0;
  const auto many = vegas(PeakedProduct{}, box, o);
  for (const auto& it : many.per_iteration) {
    const double samples = static_cast<double>(it.evaluations / 2);
    EXPECT_GE(it.variance_dof, 1.0);                                         // n_h ≥ 2
    EXPECT_LE(it.variance_dof, samples - static_cast<double>(it.hypercubes) + 1e-6);  // Σ(n_h − 1)
    EXPECT_LT(it.variance_dof, samples - 1.0);
  }
}

// Where an iteration's σ̂ rests on a handful of large values, 1/σ_k² weights favour the
// iterations that missed them (low and confident). BroadCorners at d = 8 with N = 10⁴ is that
// case (median ν ≈ 25; docs/adaptive-history.md, "Session 13"). Each of 200 runs is combined both ways
// from the same iterations, so the comparison is paired: b runs are within 2σ̂ only with the
// automatic weights, c only with 1/σ_k². McNemar's test: if the two were equally often right,
// b would be Binomial(b + c, ½); b ≥ c + 5√(b + c) has probability < 1e-6 then (normal
// approximation, one-sided 3e-7; for b + c ≥ 25, the exact tail is smaller still).
TEST(Vegas, FewDegreesOfFreedomSwitchToPredictedWeights) {
  const std::size_t d = 8;
  const Box box(d);
  const double exact = BroadCorners::exact(d);
  int b = 0, c = 0, auto_covered = 0, iv_covered = 0, auto_unflagged = 0, auto_unflagged_covered = 0;
  for (int r = 0; r < 200; ++r) {
    VegasOptions o = small(2000 + r);
    o.evaluations = 10000;
    o.fallback = false;  // the weights alone (the uniform fallback would discard these iterations)
    o.weighting = IterationWeighting::inverse_variance;
    const auto iv = vegas(BroadCorners{}, box, o);
    AdaptiveResult automatic = iv;
    combine_iterations(automatic, IterationWeighting::automatic);
    const bool in_iv = std::abs(iv.estimate.value - exact) < 2.0 * iv.estimate.standard_error;
    const bool in_auto = std::abs(automatic.estimate.value - exact) < 2.0 * automatic.estimate.standard_error;
    b += in_auto && !in_iv;
    c += in_iv && !in_auto;
    auto_covered += in_auto;
    iv_covered += in_iv;
    if (!automatic.suspect) {
      ++auto_unflagged;
      auto_unflagged_covered += in_auto;
    }
  }
  std::printf("within 2 sigma: automatic %d, inverse_variance %d of 200 (b = %d, c = %d); automatic unflagged %d of %d\n",
              auto_covered, iv_covered, b, c, auto_unflagged_covered, auto_unflagged);
  EXPECT_GE(b + c, 25);  // the rule changed enough runs for the test to decide (measured 40)
  EXPECT_GE(b, c + 5.0 * std::sqrt(static_cast<double>(b + c)));
}

// The fallback's uniform iteration: M^d cubes, M = ⌊(n/16)^{1/d}⌋, and ν within Satterthwaite's
// bounds (n − 1 for one cube).
void expect_uniform_iteration(const IterationEstimate& it, std::size_t d) {
  const auto m = static_cast<std::uint64_t>(std::floor(std::pow(it.evaluations / 16.0, 1.0 / static_cast<double>(d)) + 1e-9));
  std::uint64_t cubes = 1;
  for (std::size_t a = 0; a < d; ++a) cubes *= std::max<std::uint64_t>(m, 1);
  EXPECT_EQ(it.hypercubes, cubes);
  if (cubes == 1) {
    EXPECT_NEAR(it.variance_dof, static_cast<double>(it.evaluations - 1), 1e-9 * static_cast<double>(it.evaluations));
  }
  EXPECT_GE(it.variance_dof, static_cast<double>(it.evaluations / cubes) - 1.0 - 1e-9);
  EXPECT_LE(it.variance_dof, static_cast<double>(it.evaluations - cubes) + 1e-6);
  EXPECT_GT(it.plain_variance, 0.0);
}

// One seed's run with the uniform fallback and without it (N = 10⁴, one thread).
template <class F>
std::pair<AdaptiveResult, AdaptiveResult> with_and_without_fallback(const F& f, const Box& box, std::uint64_t seed) {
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
  int fallbacks = 0, fallback_covered = 0, with_unflagged = 0, with_unflagged_covered = 0, without_unflagged = 0,
      without_unflagged_covered = 0, with_covered = 0, without_covered = 0;
  double sum = 0.0, sum2 = 0.0;
  for (int r = 0; r < 200; ++r) {
    const auto [with, without] = with_and_without_fallback(DiagonalRidge{}, box, 3000 + r);
    EXPECT_FALSE(without.uniform_fallback);
    const bool in_with = std::abs(with.estimate.value - exact) < 2.0 * with.estimate.standard_error;
    const bool in_without = std::abs(without.estimate.value - exact) < 2.0 * without.estimate.standard_error;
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
    for (std::size_t k = 0; k + 1 < with.per_iteration.size(); ++k) EXPECT_TRUE(with.per_iteration[k].warmup);
    // It fired after an adapted iteration that failed the test, and not before.
    EXPECT_TRUE(vegas_detail::adaptation_fails(with.per_iteration[with.per_iteration.size() - 2]));
    for (std::size_t k = static_cast<std::size_t>(with.warmup_iterations); k + 2 < with.per_iteration.size(); ++k)
      EXPECT_FALSE(vegas_detail::adaptation_fails(with.per_iteration[k]));
  }
  const double n = fallbacks, mean = sum / n, sd = std::sqrt((sum2 - n * mean * mean) / (n - 1.0));
  std::printf("%d fallbacks of 200, %d of them within 2 sigma, t = %.2f; unflagged runs within 2 sigma: %d of %d "
              "with the rule, %d of %d without; all runs: %d and %d\n",
              fallbacks, fallback_covered, mean / (sd / std::sqrt(n)), with_unflagged_covered, with_unflagged,
              without_unflagged_covered, without_unflagged, with_covered, without_covered);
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
    const double ew = std::abs(with.estimate.value - exact), eo = std::abs(without.estimate.value - exact);
    const bool in_with = ew < 2.0 * with.estimate.standard_error, in_without = eo < 2.0 * without.estimate.standard_error;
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
  std::printf("%d fallbacks of 200, t = %.2f; smaller error in %d of %d; within 2 sigma %d with, %d without "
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
  for (int r = 0; r < 40; ++r) EXPECT_FALSE(vegas(PeakedProduct{}, Box(3), small(100 + r)).uniform_fallback);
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
  const double ratio = (with_error[99] + with_error[100]) / (without_error[99] + without_error[100]);
  std::printf("%d fallbacks of 200; median error ratio %.3f\n", fallbacks, ratio);
  EXPECT_LE(fallbacks, 10);
  EXPECT_LT(ratio, 1.1);
}

// Inverse-variance combination and χ²/dof on hand-made iterations.
TEST(AdaptiveResult, CombinesIterationsAndFlagsDisagreement) {
  AdaptiveResult r;
  r.per_iteration = {{5.0, 1.0, 10, true}, {1.0, 1.0, 10, false}, {2.0, 2.0, 10, false}};
  combine_iterations(r, IterationWeighting::inverse_variance);
  // w = 1, 1/4: Ī = (1 + 0.5)/1.25 = 1.2, σ̄ = 1/√1.25; χ² = 0.04 + 0.16 = 0.2 (1 dof).
  EXPECT_DOUBLE_EQ(r.estimate.value, 1.2);
  EXPECT_DOUBLE_EQ(r.estimate.standard_error, 1.0 / std::sqrt(1.25));
  EXPECT_NEAR(r.chi2_dof, 0.2, 1e-12);
  EXPECT_NEAR(r.chi2_q, std::erfc(std::sqrt(0.1)), 1e-12);  // P(χ²₁ ≥ 0.2) = P(|Z| ≥ √0.2)
  EXPECT_FALSE(r.suspect);
  EXPECT_EQ(r.estimate.evaluations, 30u);
  EXPECT_EQ(r.estimate.samples, 20u);
  r.per_iteration[2] = {9.0, 1.0, 10, false};  // 8σ apart
  combine_iterations(r, IterationWeighting::inverse_variance);
  EXPECT_DOUBLE_EQ(r.estimate.value, 5.0);
  EXPECT_NEAR(r.chi2_dof, 32.0, 1e-12);
  EXPECT_NEAR(r.chi2_q / std::erfc(4.0), 1.0, 1e-9);  // P(χ²₁ ≥ 32) = P(|Z| ≥ √32) = erfc(√16)
  EXPECT_TRUE(r.suspect);
  // χ²/dof = 32 > 1: σ̄ = (1/√2)·√32 = 4 (Birge ratio).
  EXPECT_NEAR(r.estimate.standard_error, 4.0, 1e-12);
  combine_iterations(r, IterationWeighting::evaluations);
  EXPECT_DOUBLE_EQ(r.estimate.value, 5.0);
  EXPECT_NEAR(r.estimate.standard_error, std::sqrt(2.0) / 2.0 * std::sqrt(32.0), 1e-12);
  // Between 1 and 2 (not flagged) the scale factor applies too: 1 and 2.8 (σ = 1) give
  // Ī = 1.9, χ² = 2·0.9² = 1.62 (1 dof), σ̄ = √(1/2)·√1.62.
  r.per_iteration[1] = {1.0, 1.0, 10, false};
  r.per_iteration[2] = {2.8, 1.0, 10, false};
  combine_iterations(r, IterationWeighting::inverse_variance);
  EXPECT_DOUBLE_EQ(r.estimate.value, 1.9);
  EXPECT_NEAR(r.chi2_dof, 1.62, 1e-12);
  EXPECT_FALSE(r.suspect);
  EXPECT_NEAR(r.estimate.standard_error, std::sqrt(0.5 * 1.62), 1e-12);
  // Three kept iterations 1, 2, 3 ± 1: χ² = 2 on 2 dof, Q = e^{−χ²/2} = e^{−1}.
  r.per_iteration = {{5.0, 1.0, 10, true}, {1.0, 1.0, 10, false}, {2.0, 1.0, 10, false}, {3.0, 1.0, 10, false}};
  combine_iterations(r, IterationWeighting::inverse_variance);
  EXPECT_NEAR(r.chi2_dof, 1.0, 1e-12);
  EXPECT_NEAR(r.chi2_q, std::exp(-1.0), 1e-12);
  r.per_iteration = {{1.0, 1.0, 10, false}};
  combine_iterations(r, IterationWeighting::inverse_variance);
  EXPECT_EQ(r.chi2_q, 1.0);  // one kept iteration: nothing to disagree
}

// The automatic weighting on hand-made iterations: 1/σ_k² while every kept σ_k² has at least
// min_variance_dof degrees of freedom, else the variance predicted from the iteration before.
TEST(AdaptiveResult, AutomaticWeightingPredictsTheVarianceWhenDegreesOfFreedomAreFew) {
  AdaptiveResult r;
  r.per_iteration = {{5.0, 1.0, 10, true}, {1.0, 1.0, 10, false}, {2.0, 2.0, 10, false}};
  for (auto& it : r.per_iteration) it.variance_dof = 100.0;
  combine_iterations(r, IterationWeighting::automatic);
  EXPECT_DOUBLE_EQ(r.estimate.value, 1.2);  // as inverse_variance above
  r.per_iteration[2].variance_dof = 10.0;
  combine_iterations(r, IterationWeighting::automatic);
  // Predicted variances: the warm-up's 1 for iteration 1, iteration 1's 1 for iteration 2, so
  // equal weights: Ī = 1.5, σ̄ = √(1 + 4)/2, χ² = 0.5²/1 + 0.5²/4 = 0.3125 (1 dof).
  EXPECT_DOUBLE_EQ(r.estimate.value, 1.5);
  EXPECT_NEAR(r.estimate.standard_error, std::sqrt(5.0) / 2.0, 1e-12);
  EXPECT_NEAR(r.chi2_dof, 0.3125, 1e-12);
  // The prediction scales by the evaluations: with a warm-up σ of 2, iteration 1 is predicted
  // at 4, and iteration 2 with 40 evaluations at 1·10/40 = ¼, so w = ¼, 4:
  // Ī = (¼ + 8)/4.25 (evaluation weights would give 1.8).
  r.per_iteration[0].standard_error = 2.0;
  r.per_iteration[2].evaluations = 40;
  combine_iterations(r, IterationWeighting::predicted_variance);
  EXPECT_NEAR(r.estimate.value, 8.25 / 4.25, 1e-12);
  // automatic does not predict across a lattice change between kept iterations: with
  // iteration 2 (ν = 10) on another lattice than iteration 1 (ν = 100), both keep 1/σ²
  // (w = 1, ¼) and Ī = 1.2 as under inverse_variance; on one lattice it was 1.5 above.
  r.per_iteration[2].evaluations = 10;
  r.per_iteration[2].hypercubes = 16;
  combine_iterations(r, IterationWeighting::automatic);
  EXPECT_DOUBLE_EQ(r.estimate.value, 1.2);
  r.per_iteration[2].hypercubes = 0;
  r.per_iteration[2].evaluations = 40;
  // A zero predicted variance falls back to evaluation weights: (10·1 + 40·2)/50 = 1.8.
  r.per_iteration[1].standard_error = 0.0;
  combine_iterations(r, IterationWeighting::predicted_variance);
  EXPECT_DOUBLE_EQ(r.estimate.value, 1.8);
}

}  // namespace
}  // namespace ruleta::mc
