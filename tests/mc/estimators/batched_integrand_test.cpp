// Batched integrands (mc/integrand.h) in the blocked estimators: the same points, the same
// values and so the same bits as the point form, delivered a block per call; and a vectorised
// integrand (mc/vector_math.h) estimates its integral without bias.
#include <gtest/gtest.h>

#include <atomic>

#include "mc/estimators/closed_forms.h"
#include "mc/estimators/crude.h"
#include "mc/estimators/latin_hypercube.h"
#include "mc/estimators/quasi_monte_carlo.h"
#include "mc/estimators/stratified.h"
#include "mc/vector_math.h"

namespace ruleta::mc {
namespace {
using namespace test;

// ProductExponential's batched form, counting its calls and points.
struct BatchedProductExponential {
  std::atomic<std::uint64_t>* calls;
  std::atomic<std::uint64_t>* points;
  void operator()(std::span<const double> xs, std::span<double> values) const {
    ++*calls;
    *points += values.size();
    const std::size_t d = xs.size() / values.size();
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = ProductExponential{}(xs.subspan(i * d, d));
  }
};

static_assert(Integrand<ProductExponential> && !BatchedIntegrand<ProductExponential>);
static_assert(BatchedIntegrand<BatchedProductExponential> && !Integrand<BatchedProductExponential>);
static_assert(AnyIntegrand<ProductExponential> && AnyIntegrand<BatchedProductExponential>);

// Runs `estimate` with the point form and the batched form: bit-identical results, every point
// evaluated once, in blocks (at most one call per 16 points).
template <class Estimator>
void expect_same_bits(const char* name, std::uint64_t evaluations, Estimator estimate) {
  std::atomic<std::uint64_t> calls{0}, points{0};
  const Estimate point = estimate(ProductExponential{});
  const Estimate batch = estimate(BatchedProductExponential{&calls, &points});
  EXPECT_EQ(point.value, batch.value) << name;
  EXPECT_EQ(point.standard_error, batch.standard_error) << name;
  EXPECT_EQ(points.load(), evaluations) << name;
  EXPECT_LE(calls.load() * 16, evaluations) << name;
}

TEST(BatchedIntegrand, SameBitsAsThePointFormInEveryBlockedEstimator) {
  const Box box(std::vector<double>(3, -1.0), std::vector<double>(3, 2.0));
  RunOptions o;
  o.seed = 5;
  o.threads = 2;
  o.chunk = 5000;
  expect_same_bits("crude", 100003, [&](const auto& f) { return crude(f, box, 100003, o); });
  for (std::uint32_t m : {1u, 2u, 3u, 100u}) {
    const StratifiedDesign design{10, m, m == 1 ? 8u : 0u};
    const std::uint64_t n = 1000ull * m * (m == 1 ? 8 : 1);
    expect_same_bits("stratified", n, [&](const auto& f) { return stratified(f, box, design, o); });
  }
  expect_same_bits("latin hypercube", 8 * 10007,
                   [&](const auto& f) { return latin_hypercube(f, box, 10007, 8, o); });
  expect_same_bits("halton", 8 * 10007, [&](const auto& f) {
    return quasi_monte_carlo(f, box, QmcSequence::halton, 10007, 8, o);
  });
  expect_same_bits("sobol", 8 * 10007, [&](const auto& f) {
    return quasi_monte_carlo(f, box, QmcSequence::sobol, 10007, 8, o);
  });
}

// exp(−Σxₖ) with vmath::exp in a loop the compiler vectorises.
struct VectorisedProductExponential {
  void operator()(std::span<const double> xs, std::span<double> values) const {
    const std::size_t n = values.size(), d = xs.size() / n;
    for (std::size_t i = 0; i < n; ++i) {
      double s = 0.0;
      for (std::size_t k = 0; k < d; ++k) s += xs[i * d + k];
      values[i] = -s;
    }
    for (std::size_t i = 0; i < n; ++i) values[i] = vmath::exp(values[i]);
  }
};

// Unbiased: 5σ z-tests (false alarm 5.7e-7 each) on [−1, 2]^3; and bit-identical for 1 and 2
// threads (the blocks are the chunks' whatever the thread count).
TEST(BatchedIntegrand, VectorisedIntegrandIsUnbiasedAndDeterministic) {
  const std::size_t d = 3;
  const Box box(std::vector<double>(d, -1.0), std::vector<double>(d, 2.0));
  const double exact = ProductExponential::integral(d, -1.0, 2.0);
  RunOptions one, two;
  one.seed = two.seed = 17;
  one.threads = 1;
  two.threads = 2;
  one.chunk = two.chunk = 4096;
  const Estimate a = crude(VectorisedProductExponential{}, box, 400000, one);
  const Estimate b = crude(VectorisedProductExponential{}, box, 400000, two);
  EXPECT_LT(std::abs(z_score(a, exact)), kFiveSigma);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.standard_error, b.standard_error);
  const Estimate s =
      stratified(VectorisedProductExponential{}, box, StratifiedDesign{20, 4, 0}, one);
  EXPECT_LT(std::abs(z_score(s, exact)), kFiveSigma);
  const Estimate q =
      quasi_monte_carlo(VectorisedProductExponential{}, box, QmcSequence::sobol, 8192, 16, one);
  EXPECT_LT(std::abs(z_score(q, exact)), kFiveSigma);
}

}  // namespace
}  // namespace ruleta::mc
