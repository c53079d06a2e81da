#include "mc/integral_equation/next_event.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "closed_forms.h"
#include "mc/accumulator.h"
#include "mc/integral_equation/nystrom.h"
#include "mc/integral_equation/problem.h"
#include "mc/integral_equation/random_walk.h"
#include "mc/integral_equation/source_sampler.h"
#include "mc/integral_equation/subcritical.h"

namespace ruleta::mc::integral_equation {
namespace {

using testing::Exponential1D;
using testing::Separable1D;
using testing::Separable2D;
using testing::within;
using testing::z_threshold;

constexpr std::uint64_t kWalks = 40000;

TEST(NextEvent, SeparableAndExponentialKernels) {
  const double z = z_threshold(3 * 3 + 2 * 2);
  std::uint64_t k = 0;
  {
    const Separable1D c;
    const FredholmProblem problem{c.kernel(), c.source(), 1};
    const TabulatedSource h(problem.source, 1);
    for (double x : {0.0, 0.5, 1.0}) {
      const double p[] = {x};
      EXPECT_TRUE(within(next_event(problem, h, p, kWalks, {}, {}, k++).estimate, c.f(x), z));
      EXPECT_TRUE(
          within(next_event(problem, UniformSource{}, p, kWalks, {}, {}, k++).estimate, c.f(x), z));
      const NextEventOptions mis{{Roulette::fixed(0.6)}, true};
      EXPECT_TRUE(within(next_event(problem, h, p, kWalks, mis, {}, k++).estimate, c.f(x), z));
    }
  }
  {
    const Exponential1D c;
    const FredholmProblem problem{c.kernel(), c.source(), 1};
    const auto sub = with_subcritical_transition(problem);
    const TabulatedSource h(problem.source, 1);
    for (double x : {0.1, 0.7}) {
      const double p[] = {x};
      EXPECT_TRUE(within(
          next_event(sub, h, p, kWalks, {{Roulette::subcritical()}}, {}, k++).estimate, c.f(x), z));
      EXPECT_TRUE(
          within(next_event(sub, h, p, kWalks, {{Roulette::subcritical()}, true}, {}, k++).estimate,
                 c.f(x), z));
    }
  }
}

TEST(NextEvent, ProductKernel2D) {
  const Separable2D c;
  const FredholmProblem problem{c.kernel(), c.source(), 2};
  const TabulatedSource h(problem.source, 2);
  const double p[] = {0.25, 0.75};
  EXPECT_TRUE(within(next_event(problem, h, p, kWalks).estimate, c.f(0.25, 0.75), z_threshold(1)));
}

// A source with a narrow peak: g = exp(−(x − ½)²/(2σ²)), σ = 0.01, K = ½ e^{−(x−y)²}.
// Plain roulette finds the peak only when a vertex lands in it (probability ~2.5 % per
// vertex); next-event estimation samples it from the tabulated |g|. The claim "Var_NEE <
// Var_roulette" is tested as a large-sample test on the log variance ratio that holds for
// non-normal scores (Layard 1973): Var(ln s²) ≈ (κ − 1)/n with κ the sample kurtosis;
// rejecting H₀: Var_NEE ≥ Var_roulette needs z > 4.75 (one-sided, false alarm 1e-6).
// The two means must also agree with the Nyström reference and each other (z-tests).
TEST(NextEvent, LowerVarianceThanRouletteOnANarrowPeak) {
  const double sigma = 0.01;
  const FredholmProblem problem{[](std::span<const double> x, std::span<const double> y) {
                                  const double d = x[0] - y[0];
                                  return 0.5 * std::exp(-d * d);
                                },
                                [sigma](std::span<const double> x) {
                                  const double d = x[0] - 0.5;
                                  return std::exp(-d * d / (2 * sigma * sigma));
                                },
                                1};
  const TabulatedSource h(problem.source, 1, 1024);
  const Point x0{0.2, 0.0, 0.0};
  const WalkOptions walk{Roulette::from_weight()};
  struct Moments {
    Accumulator a;
    std::vector<double> xs;
    double kurtosis() const {
      double m4 = 0.0;
      for (double x : xs) m4 += std::pow(x - a.mean(), 4);
      m4 /= static_cast<double>(xs.size());
      return m4 / (a.variance() * a.variance());
    }
  } roulette, nee;
  const std::uint64_t n = 30000;
  for (std::uint64_t w = 0; w < n; ++w) {
    RandomStream r1 = walk_stream(5, 0, w), r2 = walk_stream(5, 1, w);
    const double s1 = random_walk_score(problem, x0, r1, walk).value;
    const double s2 = next_event_score(problem, h, x0, r2, NextEventOptions{walk}).value;
    roulette.a.add(s1), roulette.xs.push_back(s1);
    nee.a.add(s2), nee.xs.push_back(s2);
  }
  const double nn = static_cast<double>(n);
  const double z = (std::log(roulette.a.variance()) - std::log(nee.a.variance())) /
                   std::sqrt((roulette.kurtosis() - 1) / nn + (nee.kurtosis() - 1) / nn);
  EXPECT_GT(z, 4.75) << "variances: roulette " << roulette.a.variance() << ", NEE "
                     << nee.a.variance();
  // Both unbiased: agree with Nyström (256 nodes resolve the peak: error < 1e-6 ≪ σ̂).
  const double reference = nystrom(problem, 256)(coords(x0, 1));
  const double zz = z_threshold(2);
  EXPECT_TRUE(within(roulette.a.estimate(0), reference, zz));
  EXPECT_TRUE(within(nee.a.estimate(0), reference, zz));
}

}  // namespace
}  // namespace ruleta::mc::integral_equation
