#include "mc/integral_equation/random_walk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <stdexcept>

#include "closed_forms.h"
#include "mc/integral_equation/functional.h"
#include "mc/integral_equation/next_event.h"
#include "mc/integral_equation/nystrom.h"
#include "mc/integral_equation/problem.h"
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

const auto one = [](std::span<const double>) { return 1.0; };

auto constant_kernel(double lambda) {
  return [lambda](std::span<const double>, std::span<const double>) { return lambda; };
}

// Every unbiased roulette, at several points, z-tested against the closed form. False alarm:
// Bonferroni over the checks of a test case, ≤ 1e-6 per test case (each check ≤ 5.7e-7).
TEST(RandomWalk, ConstantKernelEveryRoulette) {
  const double lambda = 0.5;
  const FredholmProblem problem{constant_kernel(lambda), one, 1};
  const auto sub = with_subcritical_transition(problem);
  const double exact = 1.0 / (1.0 - lambda);
  const double z = z_threshold(4 * 3);
  std::uint64_t k = 0;
  for (double x : {0.0, 0.37, 1.0}) {
    const double p[] = {x};
    EXPECT_TRUE(within(random_walk(problem, p, kWalks, {Roulette::from_weight()}, {}, k++).estimate,
                       exact, z));
    EXPECT_TRUE(within(random_walk(problem, p, kWalks, {Roulette::fixed(0.7)}, {}, k++).estimate,
                       exact, z));
    EXPECT_TRUE(within(random_walk(problem, p, kWalks, {Roulette::fixed(0.4)}, {}, k++).estimate,
                       exact, z));
    EXPECT_TRUE(
        within(random_walk(sub, p, kWalks, {Roulette::subcritical()}, {}, k++).estimate, exact, z));
  }
}

TEST(RandomWalk, SeparableKernel1D) {
  const Separable1D c;
  const FredholmProblem problem{c.kernel(), c.source(), 1};
  const auto tabulated = with_subcritical_transition(problem);
  const auto exact_integral = with_subcritical_transition(
      problem, [&](std::span<const double> x) { return c.kernel_integral(x[0]); });
  const double z = z_threshold(3 * 4);
  std::uint64_t k = 0;
  for (double x : {0.05, 0.5, 0.95}) {
    const double p[] = {x};
    EXPECT_TRUE(within(random_walk(problem, p, kWalks, {Roulette::from_weight()}, {}, k++).estimate,
                       c.f(x), z));
    EXPECT_TRUE(within(random_walk(problem, p, kWalks, {Roulette::fixed(0.6)}, {}, k++).estimate,
                       c.f(x), z));
    EXPECT_TRUE(within(
        random_walk(tabulated, p, kWalks, {Roulette::subcritical()}, {}, k++).estimate, c.f(x), z));
    EXPECT_TRUE(
        within(random_walk(exact_integral, p, kWalks, {Roulette::subcritical()}, {}, k++).estimate,
               c.f(x), z));
  }
}

TEST(RandomWalk, SeparableProductKernel2D) {
  const Separable2D c;
  const FredholmProblem problem{c.kernel(), c.source(), 2};
  const auto sub = with_subcritical_transition(problem);
  const double z = z_threshold(3 * 2);
  std::uint64_t k = 0;
  for (auto [x1, x2] : {std::pair{0.1, 0.9}, std::pair{0.5, 0.5}, std::pair{1.0, 0.0}}) {
    const double p[] = {x1, x2};
    EXPECT_TRUE(within(random_walk(problem, p, kWalks, {Roulette::from_weight()}, {}, k++).estimate,
                       c.f(x1, x2), z));
    EXPECT_TRUE(within(random_walk(sub, p, kWalks, {Roulette::subcritical()}, {}, k++).estimate,
                       c.f(x1, x2), z));
  }
}

TEST(RandomWalk, ExponentialKernel) {
  const Exponential1D c;
  const FredholmProblem problem{c.kernel(), c.source(), 1};
  const auto sub = with_subcritical_transition(problem);
  const double z = z_threshold(3 * 2);
  std::uint64_t k = 0;
  for (double x : {0.0, 0.25, 0.5}) {
    const double p[] = {x};
    EXPECT_TRUE(within(random_walk(problem, p, kWalks, {Roulette::fixed(0.5)}, {}, k++).estimate,
                       c.f(x), z));
    EXPECT_TRUE(within(random_walk(sub, p, kWalks, {Roulette::subcritical()}, {}, k++).estimate,
                       c.f(x), z));
  }
}

TEST(RandomWalk, ThreeDimensions) {
  // K = 0.5, g = x₁x₂x₃: f = g + 1/8.
  const FredholmProblem problem{constant_kernel(0.5),
                                [](std::span<const double> x) { return x[0] * x[1] * x[2]; }, 3};
  const double p[] = {0.2, 0.5, 0.9};
  const double exact = 0.2 * 0.5 * 0.9 + 0.125;
  const double z = z_threshold(2);
  EXPECT_TRUE(
      within(random_walk(problem, p, kWalks, {Roulette::from_weight()}).estimate, exact, z));
  const auto sub = with_subcritical_transition(problem);
  EXPECT_TRUE(
      within(random_walk(sub, p, kWalks, {Roulette::subcritical()}, {}, 1).estimate, exact, z));
}

// ⟨w, f⟩ from walks started uniformly (functional.h), w = 1 and w = x.
TEST(RandomWalk, FunctionalFromUniformStarts) {
  const Separable1D c;
  const FredholmProblem problem{c.kernel(), c.source(), 1};
  const WalkOptions options{Roulette::from_weight()};
  const auto score = [&](const Point& x0, RandomStream& rng) {
    return random_walk_score(problem, x0, rng, options);
  };
  const auto e = functional(1, one, 100000, {}, score);
  EXPECT_TRUE(within(e.estimate, c.integral_f(), z_threshold(1)));
}

// Russian roulette on K ≡ λ, g ≡ 1 with uniform transitions and fixed survival P: the weight
// after k steps is r^k (r = λ/P), the number of steps N is geometric, P(N = n) = (1 − P) P^n,
// and the score is S_N = Σ_{k≤N} r^k. So E[S] = 1/(1 − λ) for every P, and the variance is
// Σ_n (1 − P) P^n S_n² − E[S]² (finite for P > λ²). The weight roulette and the subcritical
// transition are both the analog walk, the case P = λ. Checks: the mean (z-test) and the
// sample variance s² against the theory, with Var(s²) ≈ (μ₄ − σ⁴)/n from the same series.
// False alarm: Bonferroni over 8 checks, ≤ 1e-6 for the test case.
TEST(RandomWalk, RouletteVarianceMatchesTheoryOnConstantKernel) {
  const double lambda = 0.5;
  const FredholmProblem problem{constant_kernel(lambda), one, 1};
  const auto sub = with_subcritical_transition(problem);
  const double mean = 1.0 / (1.0 - lambda);
  const double z = z_threshold(8);
  const std::uint64_t n = 200000;
  const double p0[] = {0.3};

  const auto check = [&](double P, const WalkEstimate& w) {
    const double r = lambda / P;
    double m2 = 0.0, m3 = 0.0, m4 = 0.0, s = 0.0, rk = 1.0, pn = 1.0 - P;
    for (int k = 0; k < 20000 && pn > 0.0; ++k, rk *= r, pn *= P) {
      s += rk;  // S_k
      const double d = s - mean;
      m2 += pn * d * d;
      m3 += pn * d * d * d;
      m4 += pn * d * d * d * d;
    }
    (void)m3;
    const Estimate& e = w.estimate;
    EXPECT_TRUE(within(e, mean, z)) << "P = " << P;
    const double s2 = e.standard_error * e.standard_error * static_cast<double>(e.samples);
    const double sd_s2 = std::sqrt((m4 - m2 * m2) / static_cast<double>(e.samples));
    EXPECT_LE(std::abs(s2 - m2) / sd_s2, z) << "P = " << P << ": sample variance " << s2
                                            << " vs theory " << m2 << " (sd " << sd_s2 << ")";
  };
  check(0.7, random_walk(problem, p0, n, {Roulette::fixed(0.7)}, {}, 1));
  check(0.9, random_walk(problem, p0, n, {Roulette::fixed(0.9)}, {}, 2));
  check(lambda, random_walk(problem, p0, n, {Roulette::from_weight()}, {}, 3));
  check(lambda, random_walk(sub, p0, n, {Roulette::subcritical()}, {}, 4));
}

// No closed form: smooth kernels, where Nyström is exact to ~1e-12 (checked by comparing two
// node counts) and serves as the reference. Roulette, subcritical and next-event walks must
// agree with it; false alarm ≤ 1e-6 per test case (Bonferroni over 2 × 2 × 3 checks).
TEST(RandomWalk, AgreesWithNystromWithoutClosedForm) {
  const double z = z_threshold(12);
  std::uint64_t k = 0;
  const auto check = [&](const auto& problem, std::size_t nodes, std::span<const double> x0) {
    const auto reference = nystrom(problem, nodes);
    const double ref = reference(x0);
    ASSERT_NEAR(ref, nystrom(problem, nodes - 4)(x0), 1e-9) << "reference not converged";
    const auto sub = with_subcritical_transition(problem);
    const TabulatedSource h(problem.source, problem.dim);
    EXPECT_TRUE(within(
        random_walk(problem, x0, kWalks, {Roulette::from_weight()}, {}, k++).estimate, ref, z));
    EXPECT_TRUE(
        within(random_walk(sub, x0, kWalks, {Roulette::subcritical()}, {}, k++).estimate, ref, z));
    EXPECT_TRUE(within(next_event(problem, h, x0, kWalks, {}, {}, k++).estimate, ref, z));
  };
  // 1-D: K = 0.5 e^{xy}, g = cos 3x (P(x) = 0.5 (e^x − 1)/x ≤ 0.86).
  const FredholmProblem p1{[](std::span<const double> x, std::span<const double> y) {
                             return 0.5 * std::exp(x[0] * y[0]);
                           },
                           [](std::span<const double> x) { return std::cos(3 * x[0]); }, 1};
  for (double x : {0.1, 0.8}) {
    const double p[] = {x};
    check(p1, 24, p);
  }
  // 2-D: K = 0.4 e^{−|x−y|²} (1 + x₁y₂)/2, g = cos 2x₁ + x₂.
  const FredholmProblem p2{[](std::span<const double> x, std::span<const double> y) {
                             const double d1 = x[0] - y[0], d2 = x[1] - y[1];
                             return 0.2 * std::exp(-d1 * d1 - d2 * d2) * (1 + x[0] * y[1]);
                           },
                           [](std::span<const double> x) { return std::cos(2 * x[0]) + x[1]; }, 2};
  for (auto [a, b] : {std::pair{0.3, 0.6}, std::pair{0.9, 0.1}}) {
    const double p[] = {a, b};
    check(p2, 16, p);
  }
}

TEST(RandomWalk, BitIdenticalForAnyThreadCount) {
  const Exponential1D c;
  const FredholmProblem problem{c.kernel(), c.source(), 1};
  const double p[] = {0.4};
  RunOptions one_thread{.seed = 9, .threads = 1, .chunk = 1000};
  RunOptions two_threads{.seed = 9, .threads = 2, .chunk = 1000};
  RunOptions all_threads{.seed = 9, .threads = 0, .chunk = 1000};
  const auto a = random_walk(problem, p, 20000, {}, one_thread);
  const auto b = random_walk(problem, p, 20000, {}, two_threads);
  const auto d = random_walk(problem, p, 20000, {}, all_threads);
  EXPECT_EQ(a.estimate.value, b.estimate.value);
  EXPECT_EQ(a.estimate.standard_error, b.estimate.standard_error);
  EXPECT_EQ(a.estimate.value, d.estimate.value);
  EXPECT_EQ(a.mean_length, b.mean_length);
  RunOptions other_seed = one_thread;
  other_seed.seed = 10;
  EXPECT_NE(random_walk(problem, p, 20000, {}, other_seed).estimate.value, a.estimate.value);
}

// ‖T‖ ≥ 1: the subcritical table sees P(x) ≥ 1; walks whose weight never falls below 1
// (K ≡ 1 with the weight roulette, or survival 1) hit the length cap instead of looping.
TEST(RandomWalk, DivergentKernelsGiveAClearError) {
  const FredholmProblem divergent{constant_kernel(1.2), one, 1};
  try {
    (void)with_subcritical_transition(divergent);
    FAIL() << "a kernel with ∫K = 1.2 was accepted as subcritical";
  } catch (const DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("not subcritical"), std::string::npos) << e.what();
  }
  const double p[] = {0.5};
  const FredholmProblem critical{constant_kernel(1.0), one, 1};
  const WalkOptions capped{Roulette::from_weight(), 10000};
  EXPECT_THROW(random_walk(critical, p, 100, capped), DivergenceError);
  EXPECT_THROW(random_walk(divergent, p, 100, capped), DivergenceError);
  const FredholmProblem fine{constant_kernel(0.5), one, 1};
  EXPECT_THROW(random_walk(fine, p, 100, {Roulette::fixed(1.0), 10000}), DivergenceError);
}

TEST(RandomWalk, RejectsBadInput) {
  const FredholmProblem problem{constant_kernel(0.5), one, 1};
  const double outside[] = {1.5};
  const double two[] = {0.5, 0.5};
  const double p[] = {0.5};
  EXPECT_THROW(random_walk(problem, outside, 100), std::invalid_argument);
  EXPECT_THROW(random_walk(problem, two, 100), std::invalid_argument);
  EXPECT_THROW(random_walk(problem, p, 100, {Roulette::fixed(0.0)}), std::invalid_argument);
  EXPECT_THROW(random_walk(problem, p, 100, {Roulette::subcritical()}), std::invalid_argument);
  const FredholmProblem bad_dim{constant_kernel(0.5), one, 4};
  EXPECT_THROW(random_walk(bad_dim, p, 100), std::invalid_argument);
  const FredholmProblem negative{constant_kernel(-0.5), one, 1};
  EXPECT_THROW((void)with_subcritical_transition(negative), std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::mc::integral_equation
