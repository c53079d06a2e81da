// VEGAS+ as a whole: unbiased with honest error bars, classic VEGAS, exactness, determinism across
// thread counts, batched = point integrand, parameter validation, the variance's degrees of
// freedom.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "mc/adaptive/vegas.h"
#include "vegas_test_support.h"

namespace ruleta::mc {
namespace {

using namespace vegas_testing;

// Coverage and unbiasedness over 40 independent seeds.
//  • bias: z = Σ(Î_r − I)/√Σσ̂_r², |z| < 5 (false alarm 5.7e-7 two-sided, normal approx.);
//  • coverage: at least 25 of 40 runs with |Î − I| < 2σ̂. If the true coverage is ≥ 90 % (the
//    issue's bar), P(fewer than 25) = 5.9e-7.
// Together ≤ 1.2e-6 … the two events are positively correlated, each is ≤ 6e-7.
TEST(Vegas, UnbiasedWithHonestErrorBarsOnAPeakedProduct) {
  const std::size_t d = 3;
  const Box box(d);
  const double exact = PeakedProduct::exact(d);
  CoverageTally tally;
  for (int r = 0; r < 40; ++r) {
    const auto res = vegas(PeakedProduct{}, box, small(100 + r));
    ASSERT_GT(res.estimate.standard_error, 0.0);
    tally.add_run(res, exact);
    EXPECT_EQ(res.estimate.evaluations, 30000u);
    EXPECT_EQ(res.iterations, res.warmup_iterations + 3);  // the automatic schedule
    EXPECT_EQ(res.per_iteration.size(), static_cast<std::size_t>(res.iterations));
  }
  EXPECT_LT(std::abs(tally.z()), 5.0);
  EXPECT_GE(tally.covered, 25);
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
  // So does the uniform fallback's plain iteration (several chunks of it: 6000 points, 1000 a
  // chunk).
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

// The batched form sees the same points and gives the same bits as the point form.
TEST(Vegas, BatchedIntegrandMatchesPointIntegrand) {
  const Box box(3);
  const VegasOptions o = small(9);
  const auto point = vegas(PeakedProduct{}, box, o);
  std::size_t calls = 0;
  auto batched = [&calls](std::span<const double> xs, std::span<double> values) {
    ++calls;
    const std::size_t d = xs.size() / values.size();
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = PeakedProduct{}(xs.subspan(i * d, d));
  };
  const auto batch = vegas(batched, box, o);
  EXPECT_EQ(point.estimate.value, batch.estimate.value);
  EXPECT_EQ(point.estimate.standard_error, batch.estimate.standard_error);
  ASSERT_EQ(point.per_iteration.size(), batch.per_iteration.size());
  for (std::size_t k = 0; k < point.per_iteration.size();
       ++k)  // the uniform fallback decides by it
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
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = DiagonalRidge{}(xs.subspan(i * d, d));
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
  bad([](VegasOptions& b) { b.hypercubes_per_axis = 50; },
      "per hypercube");  // 2500 hypercubes, ≤ 4800 evaluations per iteration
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
    const double pairs =
        static_cast<double>(it.evaluations / 2);  // antithetic pairs are the samples
    EXPECT_NEAR(it.variance_dof, pairs - 1.0, 1e-9 * pairs);
  }
  o.hypercubes_per_axis = 0;
  const auto many = vegas(PeakedProduct{}, box, o);
  for (const auto& it : many.per_iteration) {
    const double samples = static_cast<double>(it.evaluations / 2);
    EXPECT_GE(it.variance_dof, 1.0);                                                  // n_h ≥ 2
    EXPECT_LE(it.variance_dof, samples - static_cast<double>(it.hypercubes) + 1e-6);  // Σ(n_h − 1)
    EXPECT_LT(it.variance_dof, samples - 1.0);
  }
}

}  // namespace
}  // namespace ruleta::mc
