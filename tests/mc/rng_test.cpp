#include "mc/rng.h"

#include "mc/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace ruleta::mc {
namespace {

TEST(RandomStream, SameAddressSameNumbers) {
  RandomStream a(42, 17), b(42, 17);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u32(), b.next_u32());
}

TEST(RandomStream, DifferentAddressesDiffer) {
  std::set<std::uint32_t> first;
  for (std::uint64_t s = 0; s < 1000; ++s) first.insert(RandomStream(1, s).next_u32());
  EXPECT_GT(first.size(), 995u);  // 32-bit birthday collisions among 1000 are ~1e-4 likely
  EXPECT_NE(RandomStream(1, 0).next_u32(), RandomStream(2, 0).next_u32());
}

TEST(RandomStream, UniformInUnitInterval) {
  RandomStream r(9, 9);
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform(), v = r.uniform53();
    const float f = r.uniform_float();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_GE(v, 0.0);
    ASSERT_LT(v, 1.0);
    ASSERT_GE(f, 0.0f);
    ASSERT_LT(f, 1.0f);
  }
}

// Neighbouring streams must be uncorrelated: the sample correlation of 10⁵ pairs has standard
// deviation 1/√n ≈ 0.0032; |r| < 5/√n fails with probability 5.7e-7.
TEST(RandomStream, NeighbouringStreamsUncorrelated) {
  const int n = 100000;
  for (std::uint64_t s = 0; s < 4; ++s) {
    double sx = 0, sy = 0, sxy = 0, sxx = 0, syy = 0;
    for (int i = 0; i < n; ++i) {
      RandomStream a(123, 2 * static_cast<std::uint64_t>(i) + s),
          b(123, 2 * static_cast<std::uint64_t>(i) + s + 1);
      const double x = a.uniform(), y = b.uniform();
      sx += x;
      sy += y;
      sxy += x * y;
      sxx += x * x;
      syy += y * y;
    }
    const double cov = sxy / n - sx / n * sy / n;
    const double r = cov / std::sqrt((sxx / n - sx / n * sx / n) * (syy / n - sy / n * sy / n));
    EXPECT_LT(std::abs(r), 5.0 / std::sqrt(static_cast<double>(n)));
  }
}

// bounded(b) is uniform on [0, b): a chi-square test of 2·10⁵ draws per bound, on the values
// themselves for small b, and on v mod 3 for b = 3·2³⁰, where multiply-without-rejection
// would give v ≡ 0 (mod 3) probability 1/2 (r ↦ ⌊3r/4⌋ hits every third value twice).
// Four tests at significance 2.5e-7 each (Bonferroni): false alarm < 1e-6 in total.
TEST(RandomStream, BoundedIsUniform) {
  const int n = 200000;
  for (std::uint32_t bound : {1u, 2u, 7u, 1000u, 3u << 30}) {
    RandomStream r(5, bound);
    const std::uint32_t cells = bound == (3u << 30) ? 3 : bound;
    std::vector<double> count(cells, 0.0);
    for (int i = 0; i < n; ++i) {
      const std::uint32_t v = r.bounded(bound);
      ASSERT_LT(v, bound);
      count[v % cells] += 1.0;
    }
    if (cells == 1) continue;
    const double expected = static_cast<double>(n) / cells;
    double chi2 = 0.0;
    for (double c : count) chi2 += (c - expected) * (c - expected) / expected;
    EXPECT_GT(chi_square_survival(chi2, cells - 1.0), 2.5e-7) << "bound " << bound;
  }
}

}  // namespace
}  // namespace ruleta::mc
