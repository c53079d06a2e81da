#include "mc/samplers/stratified.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "mc/samplers/statistics.h"

namespace ruleta::mc {
namespace {

TEST(StratifiedSampler, CountsStrata) {
  EXPECT_EQ(StratifiedSampler(3, 5).strata(), 125u);
  EXPECT_EQ(StratifiedSampler(1, 4000000000u).strata(), 4000000000u);
  EXPECT_EQ(StratifiedSampler(62, 2).strata(), std::uint64_t{1} << 62);
  EXPECT_EQ(StratifiedSampler(1000, 1).strata(), 1u);
  EXPECT_THROW(StratifiedSampler(63, 2), std::invalid_argument);  // 2^63 > 2^62
  EXPECT_THROW(StratifiedSampler(3, 2000000), std::invalid_argument);
  EXPECT_THROW(StratifiedSampler(0, 4), std::invalid_argument);
  EXPECT_THROW(StratifiedSampler(2, 0), std::invalid_argument);
}

// Stratum s = Σ k_i n^i (axis 0 fastest) must put coordinate i in [k_i/n, (k_i+1)/n).
void expect_point_in_cell(const StratifiedSampler& s, std::uint64_t stratum, const double* p) {
  const std::uint64_t n = s.strata_per_axis();
  std::uint64_t rest = stratum;
  for (std::size_t i = 0; i < s.dim(); ++i) {
    const std::uint64_t k = rest % n;
    rest /= n;
    const double lo = static_cast<double>(k) / static_cast<double>(n);
    const double hi = static_cast<double>(k + 1) / static_cast<double>(n);
    ASSERT_GE(p[i], lo) << "stratum " << stratum << " axis " << i;
    ASSERT_LT(p[i], hi) << "stratum " << stratum << " axis " << i;
    ASSERT_LT(p[i], 1.0);
  }
}

TEST(StratifiedSampler, EachStratumGetsItsPointInsideItsCell) {
  for (auto [dim, n] :
       {std::pair<std::size_t, std::uint32_t>{1, 1000}, {2, 17}, {3, 5}, {5, 3}, {10, 2}}) {
    StratifiedSampler s(dim, n);
    RandomStream rng(3, dim);
    std::vector<double> p(dim);
    for (int pass = 0; pass < 4; ++pass)
      for (std::uint64_t k = 0; k < s.strata(); ++k) {
        s.point(k, rng, p);
        expect_point_in_cell(s, k, p.data());
      }
  }
  // Huge strata counts: the last strata per axis still land inside their cells.
  StratifiedSampler wide(1, 4294967295u);
  RandomStream rng(8, 8);
  double x;
  for (std::uint64_t k : {0ull, 1ull, 4294967294ull, 4294967293ull, 2147483648ull})
    for (int t = 0; t < 100; ++t) {
      wide.point(k, rng, {&x, 1});
      expect_point_in_cell(wide, k, &x);
    }
}

// With n > 2²⁰, k + u rounds; a u just below 1 must not push the point into the next cell.
TEST(StratifiedSampler, JitterNeverLeavesTheCell) {
  const double u_max = 1 - 0x1p-32;  // largest RandomStream::uniform()
  for (std::uint64_t n : {std::uint64_t{3}, std::uint64_t{1} << 20, std::uint64_t{(1u << 20) + 1},
                          std::uint64_t{4294967295u}, std::uint64_t{4000000007u}})
    for (std::uint64_t k : {std::uint64_t{0}, n / 2, n - 2, n - 1}) {
      const double x = detail::jittered(k, u_max, n);
      EXPECT_LT(x, static_cast<double>(k + 1) / static_cast<double>(n)) << n << " " << k;
      EXPECT_GE(x, static_cast<double>(k) / static_cast<double>(n)) << n << " " << k;
      EXPECT_LT(x, 1.0);
      EXPECT_EQ(detail::jittered(k, 0.0, n), static_cast<double>(k) / static_cast<double>(n));
    }
}

// Within its cell the point is uniform: the relative position (x − k/n)·n of 4 × 10⁴ draws of
// one 2-D stratum, on an 8 × 8 grid. Chi-square, false alarm 1e-6.
TEST(StratifiedSampler, PointIsUniformWithinItsCell) {
  StratifiedSampler s(2, 7);
  RandomStream rng(21, 0);
  std::vector<std::uint64_t> grid(64, 0);
  const std::uint64_t stratum = 3 + 7 * 5;  // cell (3, 5)
  double p[2];
  for (int i = 0; i < 40000; ++i) {
    s.point(stratum, rng, p);
    const double rx = p[0] * 7 - 3, ry = p[1] * 7 - 5;
    ++grid[static_cast<std::size_t>(std::min(rx, 0.999999) * 8) * 8 +
           static_cast<std::size_t>(std::min(ry, 0.999999) * 8)];
  }
  const auto r = test::chi_square_uniform(grid);
  EXPECT_GT(r.p_value, 1e-6) << r.statistic << "\n" << r.histogram;
}

TEST(StratifiedSampler, RejectsBadArguments) {
  StratifiedSampler s(2, 3);
  RandomStream rng(1, 1);
  std::vector<double> p(2), wrong(3);
  EXPECT_THROW(s.point(9, rng, p), std::invalid_argument);
  EXPECT_THROW(s.point(0, rng, wrong), std::invalid_argument);
  EXPECT_NO_THROW(s.point(8, rng, p));
}

// cell() + next_cell() walk the strata in order (odometer, axis 0 fastest, wrapping at the
// end) and point_in_cell() is point() from the same numbers.
TEST(StratifiedSampler, CellWalkMatchesPoint) {
  for (auto [dim, n] : {std::pair<std::size_t, std::uint32_t>{1, 5}, {3, 4}, {4, 7}}) {
    const StratifiedSampler s(dim, n);
    std::vector<std::uint32_t> k(dim);
    std::vector<double> a(dim), b(dim);
    s.cell(0, k);
    for (std::uint64_t j = 0; j < 2 * s.strata(); ++j, s.next_cell(k)) {
      const std::uint64_t stratum = j % s.strata();
      RandomStream ra(3, j), rb(3, j);
      s.point_in_cell(k, ra, a);
      s.point(stratum, rb, b);
      ASSERT_EQ(a, b) << "stratum " << stratum;
      std::vector<std::uint32_t> direct(dim);
      s.cell(stratum, direct);
      ASSERT_EQ(k, direct);
    }
  }
  std::vector<std::uint32_t> k(2);
  EXPECT_THROW(StratifiedSampler(2, 3).cell(9, k), std::invalid_argument);
}

// cells(k, repeat, count, out) writes each of `count` consecutive strata's digits `repeat`
// times and leaves k where as many next_cell() steps leave it (wrapping past the last stratum),
// for the dimensions with a fixed-size template (1 … 8) and beyond, from every start.
TEST(StratifiedSampler, CellsRepeatTheOdometersDigits) {
  for (std::size_t dim = 1; dim <= 10; ++dim)
    for (std::uint32_t n : {1u, 2u, 3u}) {
      const StratifiedSampler s(dim, n);
      if (s.strata() > 1000) continue;  // 3^7 and beyond: the same code as 3^6, only slower
      for (std::uint64_t start = 0; start < s.strata(); start += 1 + s.strata() / 7)
        for (std::uint32_t repeat : {1u, 2u, 3u})
          for (std::uint64_t count : {std::uint64_t{1}, std::uint64_t{5}, 2 * s.strata() + 1}) {
            std::vector<std::uint32_t> k(dim), walk(dim);
            s.cell(start, k);
            s.cell(start, walk);
            std::vector<std::uint32_t> out(count * repeat * dim, 777u);
            s.cells(k, repeat, count, out.data());
            for (std::uint64_t j = 0; j < count; ++j, s.next_cell(walk))
              for (std::uint32_t i = 0; i < repeat; ++i)
                for (std::size_t a = 0; a < dim; ++a)
                  ASSERT_EQ(out[(j * repeat + i) * dim + a], walk[a])
                      << "dim " << dim << " n " << n << " stratum " << start + j;
            ASSERT_EQ(k, walk) << "dim " << dim << " n " << n;
          }
    }
  std::vector<std::uint32_t> wrong(3), out(6);
  EXPECT_THROW(StratifiedSampler(2, 3).cells(wrong, 1, 1, out.data()), std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::mc
