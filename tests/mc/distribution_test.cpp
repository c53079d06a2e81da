// Tabulated distributions: Distribution1D (continuous and discrete), AliasTable, Distribution2D.
// Chi-square tests have a false-alarm rate ≤ 1e−6 per test case (Šidák over sub-tests).
#include "mc/distribution1d.h"
#include "mc/distribution2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "mc/rng.h"
#include "mc/warps.h"  // one_minus_epsilon
#include "support/chi_square.h"

namespace ruleta::mc {
namespace {

using test::chi_square_discrete_test;
using test::chi_square_test;
using test::ChiSquareOptions;
using test::IntervalDomain;
using test::SquareDomain;

ChiSquareOptions subtests(double m, std::uint64_t seed = 1) {
  ChiSquareOptions o;
  o.subtests = m;
  o.seed = seed;
  return o;
}

// 37 values with zero runs, a spike and a slow trend: f_i = 1 + sin(i)² except zeros.
std::vector<double> lumpy(std::size_t n = 37) {
  std::vector<double> f(n);
  for (std::size_t i = 0; i < n; ++i)
    f[i] = 1.0 + std::sin(static_cast<double>(i)) * std::sin(static_cast<double>(i));
  f[0] = 0.0;
  f[5] = f[6] = f[7] = 0.0;
  f[n - 1] = 0.0;
  f[20] = 12.0;
  return f;
}

// ---- Distribution1D ----------------------------------------------------------------------------

TEST(Distribution1D, RejectsInvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Distribution1D(std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(Distribution1D(std::vector<double>{1.0, -0.5}), std::invalid_argument);
  EXPECT_THROW(Distribution1D(std::vector<double>{1.0, nan}), std::invalid_argument);
  EXPECT_THROW(Distribution1D(std::vector<double>{1.0, inf}), std::invalid_argument);
  EXPECT_THROW(Distribution1D(std::vector<double>{0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(Distribution1D(std::vector<double>{1e308, 1e308}), std::invalid_argument);
  EXPECT_THROW(Distribution1D(std::vector<double>{1.0}, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Distribution1D(std::vector<double>{1.0}, 2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Distribution1D(std::vector<double>{1.0}, 0.0, inf), std::invalid_argument);
  EXPECT_NO_THROW(Distribution1D(std::vector<double>{0.0, 0.0}, 0.0, 1.0, AllZero::uniform));
}

// The guide table must not change a single answer: the bucket of every u is the largest i
// with cdf[i] ≤ u (empty buckets skipped), found here by std::upper_bound over the whole CDF.
// Tables with empty runs, one spike among tiny values (many buckets in one guide cell), one
// and two buckets; u random, at every CDF value and one ulp either side of it, and at the
// guide cells' edges k/n.
TEST(Distribution1D, GuidedSearchFindsTheFullSearchsBucket) {
  std::vector<std::vector<double>> tables = {
      {1.0}, {0.0, 1.0}, {3.0, 0.0, 0.0, 1.0, 0.0, 2.0, 0.0}};
  std::vector<double> spike(1000, 1e-9);
  spike[400] = 1.0;
  tables.push_back(spike);
  std::vector<double> ramp(257);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = (i % 7 == 3) ? 0.0 : double(i * i);
  tables.push_back(ramp);
  RandomStream rng(31, 0);
  for (const auto& f : tables) {
    const Distribution1D d(f, 0.0, 1.0);
    const auto cdf = d.cdf();
    const std::size_t n = d.size();
    auto expected = [&](double u) {
      const auto j =
          static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()) - 1;
      return std::min(j, n - 1);
    };
    std::vector<double> us;
    for (int k = 0; k < 20000; ++k) us.push_back(rng.uniform53());
    for (double c : cdf)
      for (double u : {std::nextafter(c, 0.0), c, std::nextafter(c, 1.0)}) us.push_back(u);
    for (std::size_t k = 0; k <= n; ++k)
      for (double u : {std::nextafter(double(k) / double(n), 0.0), double(k) / double(n)})
        us.push_back(u);
    for (double u : us) {
      if (!(u >= 0.0 && u < 1.0)) continue;
      ASSERT_EQ(d.sample_discrete(u).index, expected(u)) << "n = " << n << ", u = " << u;
    }
  }
}

TEST(Distribution1D, TabulatedValues) {
  // f = {1, 3, 0, 4} on [−1, 3]: Δ = 1, I = 8, CDF at the edges {0, 1/8, 1/2, 1/2, 1}.
  const Distribution1D d(std::vector<double>{1.0, 3.0, 0.0, 4.0}, -1.0, 3.0);
  EXPECT_EQ(d.size(), 4u);
  EXPECT_DOUBLE_EQ(d.integral(), 8.0);
  const std::vector<double> cdf = {0.0, 0.125, 0.5, 0.5, 1.0};
  for (std::size_t i = 0; i < cdf.size(); ++i) EXPECT_DOUBLE_EQ(d.cdf()[i], cdf[i]);
  EXPECT_DOUBLE_EQ(d.pdf(-0.5), 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(d.pdf(0.5), 3.0 / 8.0);
  EXPECT_EQ(d.pdf(1.5), 0.0);
  EXPECT_DOUBLE_EQ(d.pdf(2.5), 4.0 / 8.0);
  EXPECT_EQ(d.pdf(-1.5), 0.0);
  EXPECT_EQ(d.pdf(3.5), 0.0);
  EXPECT_DOUBLE_EQ(d.pmf(1), 3.0 / 8.0);
  EXPECT_EQ(d.pmf(2), 0.0);
  // u = 0.3 lies in bucket 1 (CDF 0.125 … 0.5): x = 0 + (0.3 − 0.125)/0.375.
  const ContinuousSample s = d.sample_continuous(0.3);
  EXPECT_EQ(s.index, 1u);
  EXPECT_DOUBLE_EQ(s.x, (0.3 - 0.125) / 0.375);
  EXPECT_DOUBLE_EQ(s.pdf, 3.0 / 8.0);
  // u = 0.5 skips the empty bucket 2.
  EXPECT_EQ(d.sample_continuous(0.5).index, 3u);
  EXPECT_EQ(d.sample_discrete(0.5).index, 3u);
  EXPECT_DOUBLE_EQ(d.invert(2.0), 0.5);
  EXPECT_EQ(d.invert(-7.0), 0.0);
  EXPECT_LT(d.invert(3.0), 1.0);
  // u → 1 stays inside [min, max).
  EXPECT_LT(d.sample_continuous(one_minus_epsilon).x, 3.0);
}

TEST(Distribution1D, ContinuousChiSquare) {
  const Distribution1D d(lumpy(), -2.0, 5.0);
  auto sample = [&](Vec2 u) { return d.sample_continuous(u.x).x; };
  auto pdf = [&](double x) { return d.pdf(x); };
  // Cells aligned with the buckets, and misaligned cells (the pdf jumps inside them).
  for (std::size_t cells : {37u, 50u}) {
    SCOPED_TRACE(cells);
    const auto r =
        chi_square_test(IntervalDomain(-2.0, 5.0, cells), sample, pdf, subtests(2, cells));
    EXPECT_TRUE(r.passed()) << r.report();
    EXPECT_NEAR(r.pdf_integral, 1.0, 1e-6);
  }
}

TEST(Distribution1D, SamplesAreConsistentAndInvertible) {
  const std::vector<double> f = lumpy();
  const Distribution1D d(f, -2.0, 5.0);
  RandomStream rng(3, 0);
  for (int k = 0; k < 100000; ++k) {
    const double u = rng.uniform53();
    const ContinuousSample s = d.sample_continuous(u);
    ASSERT_GT(f[s.index], 0.0);  // empty buckets are never drawn
    ASSERT_EQ(d.bucket(s.x), s.index);
    ASSERT_GE(s.x, -2.0);
    ASSERT_LT(s.x, 5.0);
    ASSERT_DOUBLE_EQ(s.pdf, d.pdf(s.x));
    // f/p is the integral for every sample: the zero-variance case of importance sampling.
    ASSERT_NEAR(f[s.index] / s.pdf, d.integral(), 1e-14 * d.integral());
    ASSERT_NEAR(d.invert(s.x), u, 1e-12);
  }
}

TEST(Distribution1D, DiscreteFrequenciesAndRemappedUniform) {
  const Distribution1D d(lumpy(), 0.0, 1.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) sum += d.pmf(i);
  EXPECT_NEAR(sum, 1.0, 1e-14);
  const auto freq = chi_square_discrete_test(
      d.size(), [&](double u) { return d.sample_discrete(u).index; },
      [&](std::size_t i) { return d.pmf(i); }, subtests(2, 1));
  EXPECT_TRUE(freq.passed()) << freq.report();
  // The remapped u is a fresh uniform on [0,1).
  const auto remap = chi_square_test(
      IntervalDomain(0.0, 1.0, 50), [&](Vec2 u) { return d.sample_discrete(u.x).u_remapped; },
      [](double) { return 1.0; }, subtests(2, 2));
  EXPECT_TRUE(remap.passed()) << remap.report();
  // pmf reported with the sample is the pmf of its index.
  RandomStream rng(4, 0);
  for (int k = 0; k < 1000; ++k) {
    const DiscreteSample s = d.sample_discrete(rng.uniform());
    ASSERT_EQ(s.pmf, d.pmf(s.index));
  }
}

TEST(Distribution1D, UniformFallbackForAllZero) {
  const Distribution1D d(std::vector<double>(5, 0.0), 1.0, 3.0, AllZero::uniform);
  EXPECT_TRUE(d.uniform_fallback());
  EXPECT_EQ(d.integral(), 0.0);
  EXPECT_DOUBLE_EQ(d.pdf(2.2), 0.5);
  EXPECT_DOUBLE_EQ(d.pmf(3), 0.2);
  const auto r = chi_square_test(
      IntervalDomain(1.0, 3.0, 40), [&](Vec2 u) { return d.sample_continuous(u.x).x; },
      [&](double x) { return d.pdf(x); });
  EXPECT_TRUE(r.passed()) << r.report();
}

TEST(Distribution1D, SingleBucketIsUniform) {
  const Distribution1D d(std::vector<double>{2.5}, 0.0, 4.0);
  EXPECT_DOUBLE_EQ(d.integral(), 10.0);
  EXPECT_DOUBLE_EQ(d.sample_continuous(0.25).x, 1.0);
  EXPECT_DOUBLE_EQ(d.pdf(3.9), 0.25);
}

// ---- AliasTable --------------------------------------------------------------------------------

TEST(AliasTable, RejectsInvalidInput) {
  EXPECT_THROW(AliasTable(std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(AliasTable(std::vector<double>{0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(AliasTable(std::vector<double>{1.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(AliasTable(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}),
               std::invalid_argument);
}

TEST(AliasTable, FrequenciesMatchPmf) {
  const std::vector<double> w = lumpy(101);
  const AliasTable t(w);
  double sum = 0.0, total = 0.0;
  for (double v : w) total += v;
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_DOUBLE_EQ(t.pmf(i), w[i] / total);
    sum += t.pmf(i);
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
  const auto freq = chi_square_discrete_test(
      t.size(), [&](double u) { return t.sample(u).index; },
      [&](std::size_t i) { return t.pmf(i); }, subtests(2, 1));
  EXPECT_TRUE(freq.passed()) << freq.report();
  const auto remap = chi_square_test(
      IntervalDomain(0.0, 1.0, 50), [&](Vec2 u) { return t.sample(u.x).u_remapped; },
      [](double) { return 1.0; }, subtests(2, 2));
  EXPECT_TRUE(remap.passed()) << remap.report();
  RandomStream rng(5, 0);
  for (int k = 0; k < 10000; ++k) {
    const AliasSample s = t.sample(rng.uniform());
    ASSERT_GT(w[s.index], 0.0);
    ASSERT_EQ(s.pmf, t.pmf(s.index));
  }
  for (int k = 0; k < 100000; ++k) {  // pick() is sample() without the remapped fraction
    const double u = k < 4 ? (k == 0   ? 0.0
                              : k == 1 ? one_minus_epsilon
                              : k == 2 ? 0.5
                                       : 1e-300)
                           : rng.uniform();
    const AliasSample s = t.sample(u);
    const AliasTable::Pick p = t.pick(u);
    ASSERT_EQ(p.index, s.index) << u;
    ASSERT_EQ(p.pmf, s.pmf) << u;
  }
  EXPECT_LT(t.sample(one_minus_epsilon).index, t.size());
}

TEST(AliasTable, OneOutcome) {
  const AliasTable t(std::vector<double>{3.0});
  EXPECT_EQ(t.sample(0.7).index, 0u);
  EXPECT_EQ(t.sample(0.7).pmf, 1.0);
}

// ---- Distribution2D ----------------------------------------------------------------------------

// 7 × 5 grid on [−1, 2] × [0.5, 1.5] with an empty row (iv = 2) and scattered zeros.
std::vector<double> grid_values(std::size_t nu = 7, std::size_t nv = 5) {
  std::vector<double> f(nu * nv);
  for (std::size_t iv = 0; iv < nv; ++iv)
    for (std::size_t iu = 0; iu < nu; ++iu)
      f[iv * nu + iu] =
          (iv == 2 || (iu + iv) % 4 == 0) ? 0.0 : 1.0 + static_cast<double>((iu * 3 + iv * 5) % 7);
  return f;
}

TEST(Distribution2D, RejectsInvalidInput) {
  const std::vector<double> f(6, 1.0);
  EXPECT_THROW(Distribution2D(f, 4, 2), std::invalid_argument);  // size mismatch
  EXPECT_THROW(Distribution2D(f, 0, 6), std::invalid_argument);
  EXPECT_THROW(Distribution2D(std::vector<double>(6, 0.0), 3, 2), std::invalid_argument);
  std::vector<double> bad = f;
  bad[4] = -1.0;
  EXPECT_THROW(Distribution2D(bad, 3, 2), std::invalid_argument);
  EXPECT_THROW(Distribution2D(f, 3, 2, {0, 0}, {0, 1}), std::invalid_argument);
}

TEST(Distribution2D, PdfIsFunctionOverIntegral) {
  const std::vector<double> f = grid_values();
  const Distribution2D d(f, 7, 5, {-1.0, 0.5}, {2.0, 1.5});
  double sum = 0.0;
  for (double v : f) sum += v;
  const double cell_area = (3.0 / 7.0) * (1.0 / 5.0);
  EXPECT_NEAR(d.integral(), sum * cell_area, 1e-13 * sum);
  for (std::size_t iv = 0; iv < 5; ++iv)
    for (std::size_t iu = 0; iu < 7; ++iu) {
      const Vec2 centre{-1.0 + (iu + 0.5) * 3.0 / 7.0, 0.5 + (iv + 0.5) / 5.0};
      EXPECT_NEAR(d.pdf(centre), f[iv * 7 + iu] / d.integral(), 1e-14);
    }
  EXPECT_EQ(d.pdf({-1.5, 1.0}), 0.0);
  EXPECT_EQ(d.pdf({0.0, 1.6}), 0.0);
}

TEST(Distribution2D, ChiSquare) {
  const Distribution2D d(grid_values(), 7, 5, {-1.0, 0.5}, {2.0, 1.5});
  auto sample = [&](Vec2 u) { return d.sample(u).x; };
  auto pdf = [&](Vec2 x) { return d.pdf(x); };
  // Aligned cells (two per grid cell each way) and misaligned ones.
  const auto a =
      chi_square_test(SquareDomain({-1.0, 0.5}, {2.0, 1.5}, 14, 10), sample, pdf, subtests(2, 1));
  EXPECT_TRUE(a.passed()) << a.report();
  const auto b =
      chi_square_test(SquareDomain({-1.0, 0.5}, {2.0, 1.5}, 9, 13), sample, pdf, subtests(2, 2));
  EXPECT_TRUE(b.passed()) << b.report();
}

TEST(Distribution2D, SamplesAreConsistentAndInvertible) {
  const std::vector<double> f = grid_values();
  const Distribution2D d(f, 7, 5, {-1.0, 0.5}, {2.0, 1.5});
  RandomStream rng(6, 0);
  for (int k = 0; k < 100000; ++k) {
    const Vec2 u{rng.uniform53(), rng.uniform53()};
    const Sample2D s = d.sample(u);
    ASSERT_GT(s.pdf, 0.0);
    ASSERT_NEAR(s.pdf, d.pdf(s.x), 1e-13 * s.pdf);
    ASSERT_TRUE(s.x.x >= -1.0 && s.x.x < 2.0 && s.x.y >= 0.5 && s.x.y < 1.5);
    const Vec2 back = d.invert(s.x);
    ASSERT_NEAR(back.x, u.x, 1e-12);
    ASSERT_NEAR(back.y, u.y, 1e-12);
  }
}

}  // namespace
}  // namespace ruleta::mc
