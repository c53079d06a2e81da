// The stratification lattice (vegas_lattice.h): the allocation's x^e, coarsening, the lattice
// change after a coarse iteration, the hold, and honest error bars with the coarse lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mc/adaptive/vegas.h"
#include "vegas_test_support.h"

namespace ruleta::mc {
namespace {

using namespace vegas_testing;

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
  auto gentle = [](std::span<const double> x) {
    return (1.0 + 0.2 * x[0]) * (1.0 + 0.1 * x[1]) * (1.0 + 0.3 * x[2]);
  };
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
    VegasOptions o = small(500 + seed, 1'000'000);
    o.iterations = 6;
    o.warmup = 3;
    o.hold_cubes = 0.0;  // the lattice change is what is tested (the hold would keep M = 2)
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
    sweep.ratios.push_back(
        first_main.standard_error * first_main.standard_error * double(first_main.evaluations) /
        (last_warm.standard_error * last_warm.standard_error * double(last_warm.evaluations)));
  }
  EXPECT_LT(sweep.median(), 4.0) << "per-evaluation variance ratios " << sweep.range();
  EXPECT_LT(std::abs(sweep.z()), 5.0);
}

// The lattice hold (VegasOptions::hold_gain, hold_cubes). BroadCorners at d = 8, N = 10⁶ with the
// defaults (3 warm-ups): the warm-ups coarsen to M = 2 with Ĝ ≈ 70 > 32, 256/70 ≈ 3.7 cubes' worth,
// so the main iterations keep the 256 cubes instead of refining to 6561. Over 4 seeds the median σ̂
// with the hold must be below 0.75 of the σ̂ without it (measured 0.38–0.56, median 0.52;
// docs/adaptive.md "Lattice hold"); the runs with the hold are unbiased (|z| < 5 over the 4
// seeds, false alarm 5.7e-7).
TEST(Vegas, ConcentratedVarianceHoldsTheLattice) {
  const Box box(8);
  const double exact = BroadCorners::exact(8);
  SeedSweep sweep;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    VegasOptions o = small(800 + seed, 1'000'000);
    const auto held = vegas(BroadCorners{}, box, o);
    ASSERT_EQ(held.per_iteration.size(), 6u);
    for (std::size_t k = 3; k < 6; ++k)
      EXPECT_EQ(held.per_iteration[k].hypercubes, 256u) << seed << " " << k;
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
  CoverageTally tally;
  for (int r = 0; r < 40; ++r) {
    const auto res = vegas(TwoCorners{}, box, small(300 + r));
    tally.add_run(res, exact);
  }
  EXPECT_LT(std::abs(tally.z()), 5.0);
  EXPECT_GE(tally.covered, 25);
}

}  // namespace
}  // namespace ruleta::mc
