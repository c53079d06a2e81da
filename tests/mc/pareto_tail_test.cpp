// The Pareto tail shape k̂ (src/mc/pareto_tail.h) on samples whose tail shape is known exactly:
// above any threshold a Pareto(α) sample is generalized Pareto with k = 1/α, an exponential one
// with k = 0, a uniform one with k = −1. The fit's standard deviation is close to the maximum
// likelihood one, (1 + k)/√M for M tail points (Smith 1987, k > −½); each check allows 5.3 of
// it, a two-sided false-alarm rate of 1.2e-7 per check (fixed seeds: it never flakes).
#include "mc/pareto_tail.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mc/rng.h"

namespace ruleta::mc {
namespace {

constexpr std::size_t kSamples = 100000;

std::vector<double> draw(std::uint64_t seed, double (*inverse_cdf)(double, double),
                         double parameter) {
  RandomStream rng(seed, 0);
  std::vector<double> v(kSamples);
  for (double& x : v) x = inverse_cdf(rng.uniform53(), parameter);
  return v;
}
double pareto(double u, double alpha) {
  return std::pow(1.0 - u, -1.0 / alpha);
}  // P(X > x) = x^−α
double exponential(double u, double) { return -std::log1p(-u); }
double uniform(double u, double) { return u; }

double tolerance(double k) {
  return 5.3 * (1.0 + k) / std::sqrt(static_cast<double>(pareto_tail_count(kSamples)));
}

TEST(ParetoTail, RecoversTheShapeOfParetoSamples) {
  for (double alpha : {1.0, 1.25, 2.0, 4.0}) {
    const double k = 1.0 / alpha;
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
      EXPECT_NEAR(pareto_tail_shape_of(draw(seed, pareto, alpha)), k, tolerance(k))
          << "alpha " << alpha << " seed " << seed;
  }
}

TEST(ParetoTail, ExponentialIsZeroAndBoundedIsNegative) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    EXPECT_NEAR(pareto_tail_shape_of(draw(seed, exponential, 0.0)), 0.0, tolerance(0.0));
    // k = −1 is outside the fit's regular range; bounded must come out clearly negative.
    EXPECT_LT(pareto_tail_shape_of(draw(seed, uniform, 0.0)), -0.5);
  }
}

TEST(ParetoTail, MagnitudesAndSignsAlike) {
  auto v = draw(3, pareto, 2.0);
  auto w = v;
  for (std::size_t i = 0; i < w.size(); i += 2) w[i] = -w[i];
  EXPECT_EQ(pareto_tail_shape_of(v), pareto_tail_shape_of(w));
}

TEST(ParetoTail, LargestMagnitudesDoNotDependOnTheMergeOrder) {
  const auto v = draw(5, pareto, 1.5);
  const std::size_t capacity = pareto_tail_count(v.size()) + 1;
  auto sorted = v;
  std::sort(sorted.begin(), sorted.end());
  const std::vector<double> reference(sorted.end() - static_cast<std::ptrdiff_t>(capacity),
                                      sorted.end());
  std::vector<LargestMagnitudes> chunks;
  for (std::size_t b = 0; b < v.size(); b += 1000) {
    LargestMagnitudes c(capacity);
    for (std::size_t i = b; i < std::min(v.size(), b + 1000); ++i) c.add(v[i]);
    chunks.push_back(c);
  }
  LargestMagnitudes forward(capacity), backward(capacity);
  for (const auto& c : chunks) forward.merge(c);
  for (auto it = chunks.rbegin(); it != chunks.rend(); ++it) backward.merge(*it);
  EXPECT_EQ(forward.sorted(), reference);
  EXPECT_EQ(backward.sorted(), reference);
}

TEST(ParetoTail, DegenerateSamplesGiveNaN) {
  EXPECT_TRUE(std::isnan(pareto_tail_shape_of(std::vector<double>(10, 1.0))));     // too few
  EXPECT_TRUE(std::isnan(pareto_tail_shape_of(std::vector<double>(10000, 2.0))));  // no excess
  std::vector<double> v(1000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>(i);
  v[3] = INFINITY;
  v[4] = NAN;
  EXPECT_FALSE(std::isnan(pareto_tail_shape_of(v)));  // non-finite values are skipped
}

}  // namespace
}  // namespace ruleta::mc
