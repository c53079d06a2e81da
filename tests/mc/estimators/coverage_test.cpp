// Honest error bars: for every estimator, over 2000 independent runs the 95 % confidence
// interval (normal, or Student t with R − 1 dof for replicate errors) must cover the exact
// integral in 90 %–99 % of runs. With true coverage 0.95 the count is Binomial(2000, 0.95):
// P(count < 1800) + P(count > 1980) is computed below and asserted to be ≤ 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "mc/estimators/closed_forms.h"
#include "mc/estimators/control_variate.h"
#include "mc/estimators/crude.h"
#include "mc/estimators/importance.h"
#include "mc/estimators/latin_hypercube.h"
#include "mc/estimators/multiple_importance.h"
#include "mc/estimators/quasi_monte_carlo.h"
#include "mc/estimators/russian_roulette.h"
#include "mc/estimators/stratified.h"
#include "mc/statistics.h"
#include "mc/technique.h"

namespace ruleta::mc {
namespace {
using namespace test;
using Fn = std::function<double(double)>;
using Tech = InverseCdfTechnique<Fn, Fn>;

constexpr int kRuns = 2000;

double f2(std::span<const double> x) { return std::exp(x[0] + 0.5 * x[1]); }
const double kI2 = (std::exp(1.0) - 1.0) * 2.0 * (std::exp(0.5) - 1.0);
double f1(std::span<const double> x) { return std::exp(x[0]); }
const double kI1 = std::exp(1.0) - 1.0;

void expect_honest(const std::function<Estimate(std::uint64_t)>& run, double exact,
                   const char* name) {
  int covered = 0;
  for (int k = 0; k < kRuns; ++k) {
    const Estimate e = run(5000 + k);
    const double z =
        e.replicates > 1 ? student_t_quantile(0.975, double(e.replicates - 1)) : 1.959963984540054;
    covered += std::abs(e.value - exact) <= z * e.standard_error;
  }
  const double rate = double(covered) / kRuns;
  std::printf("  %-22s coverage %.4f\n", name, rate);
  EXPECT_GE(rate, 0.90) << name;
  EXPECT_LE(rate, 0.99) << name;
}

RunOptions serial(std::uint64_t seed) {
  RunOptions o;
  o.seed = seed;
  o.threads = 1;
  return o;
}

TEST(Coverage, FalseAlarmRateIsBelowOnePerMillion) {
  const double alarm =
      binomial_lower_tail(1799, kRuns, 0.95) + binomial_upper_tail(1981, kRuns, 0.95);
  EXPECT_LT(alarm, 1e-6);
}

TEST(Coverage, IndependentSampleEstimators) {
  const Box box2(2), box1(1);
  expect_honest([&](std::uint64_t s) { return crude(f2, box2, 200, serial(s)); }, kI2, "crude");
  expect_honest(
      [&](std::uint64_t s) {
        return stratified(f2, box2, StratifiedDesign{8, 3, 0}, serial(s));
      },
      kI2, "stratified");
  expect_honest([&](std::uint64_t s) { return russian_roulette(f2, box2, 0.6, 300, serial(s)); },
                kI2, "roulette");
  const Tech linear(Fn([](double x) { return 0.5 + x; }),
                    Fn([](double u) { return 0.5 * (std::sqrt(1 + 8 * u) - 1); }));
  const Tech uniform(Fn([](double) { return 1.0; }), Fn([](double u) { return u; }));
  const std::vector<Tech> pair = {linear, uniform};
  const std::array<std::uint64_t, 2> counts = {100, 100};
  const std::array<double, 2> c = {0.5, 0.5};
  expect_honest([&](std::uint64_t s) { return importance(f1, linear, 200, serial(s)); }, kI1,
                "importance");
  expect_honest(
      [&](std::uint64_t s) {
        return mis_multi_sample(f1, std::span<const Tech>(pair), counts, mis::balance(), serial(s));
      },
      kI1, "mis balance");
  expect_honest(
      [&](std::uint64_t s) {
        return mis_multi_sample(f1, std::span<const Tech>(pair), counts, mis::power(), serial(s));
      },
      kI1, "mis power");
  expect_honest(
      [&](std::uint64_t s) {
        return mis_one_sample(f1, std::span<const Tech>(pair), c, mis::balance(), 200, serial(s));
      },
      kI1, "one-sample mis");
  const auto g = [](std::span<const double> x) { return 1.0 + x[0]; };
  expect_honest(
      [&](std::uint64_t s) { return control_variate(f1, g, 1.5, box1, 200, serial(s)).estimate; },
      kI1, "control fixed");
  expect_honest(
      [&](std::uint64_t s) {
        return control_variate_regression(f1, g, 1.5, box1, 200, serial(s)).estimate;
      },
      kI1, "control regression");
}

TEST(Coverage, ReplicateEstimators) {
  const Box box2(2);
  expect_honest(
      [&](std::uint64_t s) {
        return stratified(f2, box2, StratifiedDesign{6, 1, 8}, serial(s));
      },
      kI2, "stratified replicates");
  expect_honest([&](std::uint64_t s) { return latin_hypercube(f2, box2, 32, 8, serial(s)); }, kI2,
                "lhs");
  expect_honest(
      [&](std::uint64_t s) {
        return quasi_monte_carlo(f2, box2, QmcSequence::halton, 32, 8, serial(s));
      },
      kI2, "halton");
  expect_honest(
      [&](std::uint64_t s) {
        return quasi_monte_carlo(f2, box2, QmcSequence::sobol, 32, 8, serial(s));
      },
      kI2, "sobol");
}

}  // namespace
}  // namespace ruleta::mc
