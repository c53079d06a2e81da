#include "mc/samplers/latin_hypercube.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "mc/samplers/statistics.h"

namespace ruleta::mc {
namespace {

// Every 1-D projection has exactly one point in each [k/n, (k+1)/n).
void expect_latin(const LatinHypercube& lhs, const std::vector<double>& x) {
  const std::size_t n = lhs.size(), dim = lhs.dim();
  for (std::size_t j = 0; j < dim; ++j) {
    std::vector<char> hit(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const double v = x[i * dim + j];
      ASSERT_GE(v, 0.0);
      ASSERT_LT(v, 1.0);
      auto k = static_cast<std::size_t>(v * static_cast<double>(n));
      // x·n may round up onto the next integer just below a cell edge: use the exact bounds.
      if (k > 0 && v < static_cast<double>(k) / static_cast<double>(n)) --k;
      ASSERT_LT(k, n);
      ASSERT_FALSE(hit[k]) << "axis " << j << " interval " << k << " twice";
      hit[k] = 1;
    }
  }
}

TEST(LatinHypercube, EveryProjectionHasOnePointPerInterval) {
  for (auto [dim, n] : {std::pair<std::size_t, std::uint64_t>{1, 1},
                        {1, 1000},
                        {2, 7},
                        {3, 64},
                        {8, 1000},
                        {50, 33}}) {
    LatinHypercube lhs(dim, n);
    EXPECT_EQ(lhs.dim(), dim);
    EXPECT_EQ(lhs.size(), n);
    std::vector<double> x(n * dim);
    for (std::uint64_t rep = 0; rep < 5; ++rep) {
      RandomStream rng(17, rep);
      lhs.generate(rng, x);
      expect_latin(lhs, x);
    }
  }
}

TEST(LatinHypercube, DeterministicAndRandomised) {
  LatinHypercube lhs(3, 50);
  std::vector<double> a(150), b(150), c(150);
  RandomStream ra(1, 2), rb(1, 2), rc(1, 3);
  lhs.generate(ra, a);
  lhs.generate(rb, b);
  lhs.generate(rc, c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// Each point of the design is uniform on [0, 1)^d (π_j(i) uniform on {0..n−1}, independent
// across axes, plus uniform jitter). Points of one design are dependent, so the test takes one
// point — the first, and separately the last — from each of 20000 independent designs
// (d = 2, n = 5: a coarse grid whose strata do not align with the 12 × 12 histogram).
// Chi-square at total false-alarm rate 1e-6 (Šidák over 2 histograms).
TEST(LatinHypercube, PointsAreJointlyUniformOverReplicates) {
  LatinHypercube lhs(2, 5);
  std::vector<double> x(10);
  std::vector<std::uint64_t> first(144, 0), last(144, 0);
  for (std::uint64_t rep = 0; rep < 20000; ++rep) {
    RandomStream rng(99, rep);
    lhs.generate(rng, x);
    ++first[static_cast<std::size_t>(x[0] * 12) * 12 + static_cast<std::size_t>(x[1] * 12)];
    ++last[static_cast<std::size_t>(x[8] * 12) * 12 + static_cast<std::size_t>(x[9] * 12)];
  }
  const double alpha = test::sidak(1e-6, 2);
  for (auto* h : {&first, &last}) {
    const auto r = test::chi_square_uniform(*h);
    EXPECT_GT(r.p_value, alpha) << r.statistic << "\n" << r.histogram;
  }
}

// The pair of points 0 and 1 of one design is not independent — they never share an
// interval on any axis — but it is exchangeable and each is uniform: over replicates, the
// joint cell (k₀, k₁) of axis 0 is uniform over the n(n − 1) off-diagonal pairs.
TEST(LatinHypercube, DistinctPointsUseDistinctIntervalsUniformly) {
  const std::uint64_t n = 6;
  LatinHypercube lhs(1, n);
  std::vector<double> x(n);
  std::vector<std::uint64_t> pairs;
  std::vector<std::uint64_t> counts(n * n, 0);
  for (std::uint64_t rep = 0; rep < 30000; ++rep) {
    RandomStream rng(5, rep);
    lhs.generate(rng, x);
    ++counts[static_cast<std::size_t>(x[0] * n) * n + static_cast<std::size_t>(x[1] * n)];
  }
  for (std::uint64_t k = 0; k < n; ++k) EXPECT_EQ(counts[k * n + k], 0u);
  for (std::uint64_t a = 0; a < n; ++a)
    for (std::uint64_t b = 0; b < n; ++b)
      if (a != b) pairs.push_back(counts[a * n + b]);
  const auto r = test::chi_square_uniform(pairs);
  EXPECT_GT(r.p_value, 1e-6) << r.statistic << "\n" << r.histogram;
}

TEST(LatinHypercube, RejectsBadArguments) {
  EXPECT_THROW(LatinHypercube(0, 4), std::invalid_argument);
  EXPECT_THROW(LatinHypercube(2, 0), std::invalid_argument);
  EXPECT_THROW(LatinHypercube(2, std::uint64_t{1} << 32), std::invalid_argument);
  LatinHypercube lhs(2, 4);
  RandomStream rng(1, 1);
  std::vector<double> wrong(7);
  EXPECT_THROW(lhs.generate(rng, wrong), std::invalid_argument);
}

// permutations_for_sum(): axis 0 the identity, axes 1 … dim−1 exactly the permutations that
// permutations() draws for axes 0 … dim−2 from the same stream (so each is a uniform
// permutation, independent of the others: random_permutation's own tests), and the stream is
// left where permutations() of dim − 1 axes leaves it.
TEST(LatinHypercube, PermutationsForSumFixAxisZeroOnly) {
  for (auto [dim, n] : {std::pair<std::size_t, std::uint64_t>{1, 5}, {2, 7}, {5, 300}}) {
    const LatinHypercube lhs(dim, n), fewer(dim > 1 ? dim - 1 : 1, n);
    std::vector<std::uint32_t> sum_perm(n * dim), plain(n * (dim > 1 ? dim - 1 : 1));
    RandomStream ra(3, n), rb(3, n);
    lhs.permutations_for_sum(ra, sum_perm);
    for (std::uint64_t i = 0; i < n; ++i) ASSERT_EQ(sum_perm[i], i);
    if (dim > 1) {
      fewer.permutations(rb, plain);
      for (std::size_t j = 1; j < dim; ++j)
        for (std::uint64_t i = 0; i < n; ++i)
          ASSERT_EQ(sum_perm[j * n + i], plain[(j - 1) * n + i]) << dim << " " << j;
      EXPECT_EQ(ra.next_u32(), rb.next_u32());
    }
  }
}

// intervals_for_sum() is the transposition of permutations_for_sum()'s axis-major array into
// point-major rows, axis 0 read as the identity (axis 0's stored values deliberately wrong
// here, so a read of them shows), for every dimension with a vectorised template (1 … 8) and
// beyond, at every start and length of a stretch; out-of-range stretches throw.
TEST(LatinHypercube, IntervalsForSumTransposeThePermutations) {
  for (std::size_t dim = 1; dim <= 11; ++dim)
    for (std::uint64_t n : {1ull, 5ull, 70ull}) {
      const LatinHypercube lhs(dim, n);
      std::vector<std::uint32_t> perm(n * dim);
      RandomStream rng(8, dim * 100 + n);
      lhs.permutations_for_sum(rng, perm);
      for (std::uint64_t i = 0; i < n; ++i) perm[i] = 999u;
      for (std::uint64_t first = 0; first < n; first += 3)
        for (std::uint64_t count : {1ull, 2ull, 9ull, 64ull}) {
          if (count > n - first) continue;
          std::vector<std::uint32_t> cells(count * dim, 12345u);
          lhs.intervals_for_sum(perm, first, count, cells);
          for (std::uint64_t j = 0; j < count; ++j) {
            ASSERT_EQ(cells[j * dim], first + j) << "dim " << dim << " n " << n;
            for (std::size_t k = 1; k < dim; ++k)
              ASSERT_EQ(cells[j * dim + k], perm[k * n + first + j])
                  << "dim " << dim << " axis " << k;
          }
        }
    }
  const LatinHypercube lhs(3, 10);
  std::vector<std::uint32_t> perm(30), cells(6), short_perm(29);
  EXPECT_NO_THROW(lhs.intervals_for_sum(perm, 8, 2, cells));
  EXPECT_THROW(lhs.intervals_for_sum(perm, 9, 2, cells), std::invalid_argument);
  EXPECT_THROW(lhs.intervals_for_sum(short_perm, 0, 2, cells), std::invalid_argument);
  EXPECT_THROW(lhs.intervals_for_sum(perm, 0, 3, cells), std::invalid_argument);
}

// permutations() + jitter() on consecutive stretches of points (of any lengths) draw the
// same numbers as generate(), so the estimator (which never stores the n × d doubles)
// evaluates exactly generate()'s design; perm is axis-major and holds π_j(i) at j·n + i.
TEST(LatinHypercube, PermutationsAndJitterReproduceGenerate) {
  for (auto [dim, n] : {std::pair<std::size_t, std::uint64_t>{1, 1}, {2, 7}, {5, 300}, {3, 1000}}) {
    const LatinHypercube lhs(dim, n);
    std::vector<double> expected(n * dim), got(n * dim);
    std::vector<std::uint32_t> perm(n * dim);
    RandomStream ra(8, n), rb(8, n);
    lhs.generate(ra, expected);
    lhs.permutations(rb, perm);
    for (std::uint64_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < dim; ++j) {
        const double x = expected[i * dim + j];
        ASSERT_GE(x, static_cast<double>(perm[j * n + i]) / static_cast<double>(n));
        ASSERT_LT(x, static_cast<double>(perm[j * n + i] + 1) / static_cast<double>(n));
      }
    std::vector<std::uint32_t> intervals(n * dim);  // point-major
    for (std::uint64_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < dim; ++j) intervals[i * dim + j] = perm[j * n + i];
    for (std::size_t t0 = 0, len = 1; t0 < n * dim; t0 += len, len = len * 3 % 97 + 1) {
      const std::size_t l = std::min(len, n * dim - t0);
      lhs.jitter(rb, std::span<const std::uint32_t>(intervals.data() + t0, l),
                 std::span<double>(got.data() + t0, l));
    }
    EXPECT_EQ(got, expected);
    std::vector<double> wrong(2);
    EXPECT_THROW(lhs.jitter(rb, std::span<const std::uint32_t>(perm.data(), 3), wrong),
                 std::invalid_argument);
  }
}

// The block jitter (vectorised, numbers from fill_u32) gives detail::jittered() one value at a
// time from the same numbers, for n below and above 2²⁰ (where jittered() guards the rounding)
// and for powers of two (where the block loop multiplies by the exact 1/n instead of dividing).
TEST(JitterCells, MatchesJitteredOneAtATime) {
  for (std::uint64_t n : {1ull, 2ull, 3ull, 1000ull, 4096ull, 1ull << 20, (1ull << 20) + 7,
                          1ull << 21, 4000000000ull}) {
    std::vector<std::uint32_t> cells(700);
    RandomStream pick(4, n);
    for (auto& c : cells) c = static_cast<std::uint32_t>(pick.next_u32() % n);
    cells[0] = static_cast<std::uint32_t>(n - 1);
    std::vector<double> got(cells.size());
    RandomStream a(9, n), b(9, n);
    jitter_cells(a, cells.data(), n, got.data(), got.size());
    for (std::size_t t = 0; t < cells.size(); ++t) {
      ASSERT_EQ(got[t], detail::jittered(cells[t], b.uniform(), n)) << "n " << n << " t " << t;
      ASSERT_LT(got[t], 1.0);
    }
    EXPECT_EQ(a.next_u32(), b.next_u32());
  }
}

}  // namespace
}  // namespace ruleta::mc
