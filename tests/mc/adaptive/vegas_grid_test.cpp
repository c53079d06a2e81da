// The adaptive map (vegas_grid.h): refinement toward the training data, dead runs, the grid a
// run trains.
#include <gtest/gtest.h>

#include <cmath>

#include "mc/adaptive/vegas.h"
#include "vegas_test_support.h"

namespace ruleta::mc {
namespace {

using namespace vegas_testing;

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
  EXPECT_GT(grid.density(0, 0.75), 2.0);  // increment 7 = [0.7, 0.8) got denser
  EXPECT_LT(grid.density(0, 0.25), 1.0);  // elsewhere sparser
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
  CoverageTally tally;
  for (int r = 0; r < 40; ++r) {
    VegasGrid grid(3, 20);
    const auto res = vegas(HalfSupport{}, box, small(700 + r), &grid);
    ASSERT_GT(res.estimate.standard_error, 0.0);
    tally.add_run(res, exact);
    const auto e = grid.edges(0);
    EXPECT_GE(e[19], 0.37) << "seed " << 700 + r;
    EXPECT_LT(e[19], 0.42) << "seed " << 700 + r;
    EXPECT_EQ(e[20], 1.0);
  }
  EXPECT_LT(std::abs(tally.z()), 5.0);
  EXPECT_GE(tally.covered, 25);
  for (int r = 0; r < 40; ++r) {
    VegasGrid grid(3, 20);
    VegasOptions fast = small(700 + r);
    fast.alpha = 1.0;
    vegas(HalfSupport{}, box, fast, &grid);
    EXPECT_GE(grid.edges(0)[19], 0.37) << "alpha 1, seed " << 700 + r;
  }
}

}  // namespace
}  // namespace ruleta::mc
