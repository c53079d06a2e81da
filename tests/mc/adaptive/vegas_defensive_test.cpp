// Defensive sampling (vegas_defensive.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mc/adaptive/vegas.h"
#include "vegas_test_support.h"

namespace ruleta::mc {
namespace {

using namespace vegas_testing;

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
  double operator()(std::span<const double> x) const {
    return gauss(x, 0.2, w) + gauss(x, 0.75, b);
  }
  // Per Gaussian: (½[erf((1 − c)/w) + erf(c/w)])² over the unit square.
  static double exact() {
    auto axis = [](double c, double width) {
      return 0.5 * (std::erf((1.0 - c) / width) + std::erf(c / width));
    };
    return std::pow(axis(0.2, w), 2) + std::pow(axis(0.75, b), 2);
  }
};

TEST(Vegas, DefensiveSamplingKeepsAStarvedGridHonest) {
  const Box box(2);
  VegasGrid trained(2, 50);
  {
    VegasOptions o = small(77);
    o.iterations = 8;
    vegas([](std::span<const double> x) { return PeakAndBump::gauss(x, 0.2, PeakAndBump::w); }, box,
          o, &trained);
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
    return Runs{sum_err / std::sqrt(sum_var), (s2 - sum_err * sum_err / runs) / (runs - 1),
                covered};
  };
  const Runs with = run(0.1), without = run(0.0);
  EXPECT_LT(std::abs(with.z), 5.0);
  EXPECT_GE(with.covered, 25);
  EXPECT_GT(without.spread, 10.0 * with.spread);
}

}  // namespace
}  // namespace ruleta::mc
