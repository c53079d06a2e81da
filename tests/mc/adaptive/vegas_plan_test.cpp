// The schedule (vegas_plan.h): the evaluations per iteration and the automatic warm-up.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "mc/adaptive/vegas.h"
#include "vegas_test_support.h"

namespace ruleta::mc {
namespace {

using namespace vegas_testing;

// The schedule: the warm-up takes warmup_share (10 %); the main iterations share the rest
// evenly by default (growth 1), as 1 : 2 : 4 : 8 with growth 2 and 5 iterations.
TEST(Vegas, MainIterationsGrowByTheRatio) {
  auto sizes = [](const VegasOptions& o) {
    std::vector<std::uint64_t> n;
    for (const auto& it :
         vegas([](std::span<const double> x) { return x[0]; }, Box(2), o).per_iteration)
      n.push_back(it.evaluations);
    return n;
  };
  VegasOptions o = small(1);  // 30000 evaluations
  EXPECT_EQ(sizes(o), (std::vector<std::uint64_t>{3000, 9000, 9000, 9000}));
  o.growth = 2.0;
  o.iterations = 5;
  EXPECT_EQ(sizes(o), (std::vector<std::uint64_t>{3000, 1800, 3600, 7200, 14400}));
}

// The automatic schedule (vegas_detail::resolve_schedule): 3 main iterations after 1 warm-up,
// or up to 3 warm-ups when the main lattice has ≤ 4 hypercubes per axis, as many as leave 50
// evaluations per grid increment; explicit values are kept, an explicit iteration count caps
// the automatic warm-up.
TEST(Vegas, AutomaticScheduleAddsWarmupsWhereTheLatticeIsCoarse) {
  auto schedule = [](std::size_t d, std::uint64_t n, int iterations = automatic_schedule,
                     int warmup = automatic_schedule) {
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
// median 0.47; it must be below 0.7. The automatic runs are also unbiased: |z| < 5 over the 8
// seeds (false alarm 5.7e-7).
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
    VegasOptions o = small(700 + seed, 100'000);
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

}  // namespace
}  // namespace ruleta::mc
