// The checkerboard's antialiasing: its closed-form box filter against the mean of point samples
// over the same footprint (a z-test), and point sampling inside one square.
#include "render/textures/checkerboard.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mc/rng.h"

namespace ruleta::render {
namespace {

TEST(Checkerboard, InsideOneSquareItIsPointSampled) {
  EXPECT_EQ(checkerboard_tex2_fraction({0.5, 0.5}, 0.1, 0.1), 0.0);
  EXPECT_EQ(checkerboard_tex2_fraction({1.5, 0.5}, 0.1, 0.1), 1.0);
  EXPECT_EQ(checkerboard_tex2_fraction({-0.5, 0.5}, 0.1, 0.1), 1.0);  // ⌊−0.5⌋ = −1 is odd
  EXPECT_EQ(checkerboard_tex2_fraction({-0.5, -0.5}, 0.0, 0.0), 0.0);
}

// The box filter is the mean of tex2's indicator over [s ± Δs] × [t ± Δt]. With n = 2·10⁵
// uniform points the sample mean has standard error ≤ ½/√n; |z| > 5.3 has probability
// < 1.2·10⁻⁷ per footprint (eight footprints: a false alarm below 10⁻⁶).
TEST(Checkerboard, BoxFilterIsTheMeanOverTheFootprint) {
  const struct {
    double s, t, ds, dt;
  } cases[] = {{0.9, 0.2, 0.3, 0.05}, {3.7, -1.2, 1.4, 0.8},   {0.0, 0.0, 0.5, 0.5},
               {-2.3, 5.1, 0.2, 2.7}, {10.25, 0.75, 3.0, 3.0}, {0.95, 0.95, 0.1, 0.1},
               {1.0, 1.0, 0.01, 0.6}, {7.5, 7.5, 0.7, 0.05}};
  mc::RandomStream rng(20261225, 7);
  const int n = 200000;
  for (const auto& c : cases) {
    double hits = 0.0;
    for (int i = 0; i < n; ++i) {
      const double s = c.s + c.ds * (2.0 * rng.uniform() - 1.0);
      const double t = c.t + c.dt * (2.0 * rng.uniform() - 1.0);
      hits += ((long long)std::floor(s) + (long long)std::floor(t)) & 1 ? 1.0 : 0.0;
    }
    const double mean = hits / n, f = checkerboard_tex2_fraction({c.s, c.t}, c.ds, c.dt);
    // Under the hypothesis that f is the mean, the sample mean's standard error is
    // √(f(1 − f)/n); a board that is all one texture (f = 0 or 1) must then be matched exactly.
    const double se = std::sqrt(f * (1 - f) / n);
    EXPECT_LE(std::abs(mean - f), 5.3 * se)
        << "s " << c.s << " t " << c.t << ": analytic " << f << ", sampled " << mean;
  }
}

}  // namespace
}  // namespace ruleta::render
