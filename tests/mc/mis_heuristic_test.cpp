// The MIS weighting functions of src/mc/mis.h against their formulas (Veach 1997, §9.2): every
// heuristic's weights sum to 1 wherever some density is positive (what makes the combined
// estimator unbiased), are 0 where all are 0, and infinite densities (delta techniques) share
// the weight equally. The two-technique forms the renderer uses agree with the general one.
// Deterministic: no sampling.
#include "mc/mis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "mc/rng.h"

namespace ruleta::mc::mis {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<Heuristic> all_heuristics() {
  return {average(),  maximum(),   balance(),   power(2.0),
          power(3.5), cutoff(0.1), cutoff(0.0), cutoff(1.0)};
}

double weight_sum(const Heuristic& h, const std::vector<double>& q,
                  const std::vector<double>& share) {
  double s = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double w = h.weight(i, q, share);
    EXPECT_GE(w, 0.0);
    EXPECT_LE(w, 1.0);
    s += w;
  }
  return s;
}

TEST(MisHeuristic, WeightsSumToOneOverWideRanges) {
  RandomStream rng(17, 0);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t k = 2 + trial % 4;
    std::vector<double> q(k), share(k, 1.0 / static_cast<double>(k));
    for (double& v : q)
      v = rng.uniform() < 0.2 ? 0.0 : std::pow(10.0, -300.0 + 600.0 * rng.uniform53());
    bool any = false;
    for (double v : q) any = any || v > 0.0;
    for (const auto& h : all_heuristics()) {
      if (!any && h.kind != Kind::average) {
        EXPECT_EQ(weight_sum(h, q, share), 0.0) << name(h.kind);
        continue;
      }
      EXPECT_NEAR(weight_sum(h, q, share), 1.0, 1e-12) << name(h.kind) << " trial " << trial;
    }
  }
}

TEST(MisHeuristic, MatchTheirFormulas) {
  const std::vector<double> q = {1.0, 3.0, 0.25, 0.0}, share = {0.1, 0.2, 0.3, 0.4};
  const double sum = 4.25, sum2 = 1.0 + 9.0 + 0.0625;
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_DOUBLE_EQ(average().weight(i, q, share), share[i]);
    EXPECT_DOUBLE_EQ(maximum().weight(i, q, share), i == 1 ? 1.0 : 0.0);
    EXPECT_DOUBLE_EQ(balance().weight(i, q, share), q[i] / sum);
    EXPECT_NEAR(power(2.0).weight(i, q, share), q[i] * q[i] / sum2, 1e-15);
    // cutoff α = 0.1: q_max = 3, threshold 0.3 drops 0.25 and 0.
    EXPECT_DOUBLE_EQ(cutoff(0.1).weight(i, q, share), i < 2 ? q[i] / 4.0 : 0.0);
  }
  // Ties in the maximum go to the lowest index.
  const std::vector<double> tie = {2.0, 5.0, 5.0};
  EXPECT_EQ(maximum().weight(1, tie, share), 1.0);
  EXPECT_EQ(maximum().weight(2, tie, share), 0.0);
  // Large β and large densities do not overflow: (q/q_max)^β; nor does a sum near the largest
  // double.
  const std::vector<double> big = {1e300, 5e299};
  EXPECT_NEAR(power(8.0).weight(0, big, share), 256.0 / 257.0, 1e-15);
  const std::vector<double> huge = {1.5e308, 1.5e308, 0.0};
  for (const auto& h : {balance(), cutoff(0.5)}) {
    EXPECT_DOUBLE_EQ(h.weight(0, huge, share), 0.5) << name(h.kind);
    EXPECT_DOUBLE_EQ(h.weight(1, huge, share), 0.5) << name(h.kind);
  }
}

TEST(MisHeuristic, InfiniteDensitiesShareTheWeight) {
  const std::vector<double> share = {0.25, 0.25, 0.25, 0.25};
  const std::vector<double> one_inf = {2.0, inf, 0.0, 7.0}, two_inf = {inf, 1.0, inf, 0.0};
  for (const auto& h : {balance(), power(2.0), power(0.5), cutoff(0.1), maximum()}) {
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(h.weight(i, one_inf, share), i == 1 ? 1.0 : 0.0) << name(h.kind);
      if (h.kind != Kind::maximum) {
        EXPECT_EQ(h.weight(i, two_inf, share), i % 2 == 0 ? 0.5 : 0.0) << name(h.kind);
      }
    }
  }
  EXPECT_EQ(maximum().weight(0, two_inf, share), 1.0);  // the lowest index among the ties
}

TEST(MisHeuristic, TwoTechniqueFormsAgreeWithTheGeneralOne) {
  const std::vector<double> values = {0.0, 1e-300, 1e-160, 0.3,     1.0,
                                      7.5, 1e160,  1e300,  1.5e308, inf};
  const std::vector<double> share = {0.5, 0.5};
  for (double f : values)
    for (double g : values) {
      const std::vector<double> q = {f, g};
      EXPECT_EQ(balance_heuristic(1.0, f, 1.0, g), balance().weight(0, q, share)) << f << " " << g;
      for (double beta : {2.0, 3.0}) {
        const double general = power(beta).weight(0, q, share);
        EXPECT_NEAR(power_heuristic(beta, 1.0, f, 1.0, g), general, 1e-15)
            << f << " " << g << " beta " << beta;
      }
      if (f > 0.0 || g > 0.0) {
        EXPECT_NEAR(balance_heuristic(1.0, f, 1.0, g) + balance_heuristic(1.0, g, 1.0, f), 1.0,
                    1e-15);
        EXPECT_NEAR(power_heuristic(2.0, 1.0, f, 1.0, g) + power_heuristic(2.0, 1.0, g, 1.0, f),
                    1.0, 1e-15);
      }
    }
}

}  // namespace
}  // namespace ruleta::mc::mis
