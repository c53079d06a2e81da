#include "mc/samplers/halton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "mc/samplers/cursor_check.h"
#include "mc/samplers/statistics.h"

namespace ruleta::mc {
namespace {

constexpr HaltonRandomization kAll[] = {HaltonRandomization::none,
                                        HaltonRandomization::digit_permutation,
                                        HaltonRandomization::random_shift};

TEST(HaltonSampler, BasesAreTheFirstPrimes) {
  HaltonSampler h(HaltonSampler::max_dim(), 1, HaltonRandomization::none);
  EXPECT_EQ(h.base(0), 2u);
  EXPECT_EQ(h.base(1), 3u);
  EXPECT_EQ(h.base(2), 5u);
  EXPECT_EQ(h.base(9), 29u);
  EXPECT_EQ(h.base(99), 541u);    // the 100th prime
  EXPECT_EQ(h.base(255), 1619u);  // the 256th prime
  EXPECT_EQ(h.base(1023), 8161u);
  for (std::size_t d = 1; d < h.dim(); ++d) {
    const std::uint32_t b = h.base(d);
    ASSERT_GT(b, h.base(d - 1));
    for (std::uint32_t q = 2; q * q <= b; ++q) ASSERT_NE(b % q, 0u) << b;
  }
}

// φ_b(i) = Σ d_k b^(−k−1); these are exact fractions, correctly rounded.
TEST(HaltonSampler, KnownRadicalInverses) {
  HaltonSampler h(2, 0, HaltonRandomization::none);
  const double base2[] = {0, .5, .25, .75, .125, .625, .375, .875, .0625};
  const double base3[] = {0,      1. / 3, 2. / 3, 1. / 9, 4. / 9,
                          7. / 9, 2. / 9, 5. / 9, 8. / 9, 1. / 27};
  for (std::uint64_t i = 0; i < 9; ++i) EXPECT_EQ(h.component(i, 0), base2[i]) << i;
  for (std::uint64_t i = 0; i < 10; ++i) EXPECT_EQ(h.component(i, 1), base3[i]) << i;
  // 10 = 101₃ → 1/3 + 1/27 = 10/27; 100 = 10201₃ → 1/3 + 2/27 + 1/243 = 100/243... reversed:
  // digits (low first) 1,0,2,0,1 → 1/3 + 0 + 2/27 + 0 + 1/243 = 100/243.
  EXPECT_EQ(h.component(10, 1), 10. / 27);
  EXPECT_EQ(h.component(100, 1), 100. / 243);
  // Large indices stay exact: bit k of i contributes 2^−(k+1) for any 64-bit i.
  EXPECT_EQ(h.component(std::uint64_t{1} << 62, 0), 0x1p-63);
  EXPECT_EQ(h.component((std::uint64_t{1} << 60) | (std::uint64_t{1} << 55), 0), 0x1p-61 + 0x1p-56);
  EXPECT_EQ(h.component((std::uint64_t{1} << 52) | 1, 0), 0.5 + 0x1p-53);
  // 3^39 → 3^−40 (relative error ≤ 2 ulp), 2·3^39 + 1 → 1/3 + 2·3^−40.
  std::uint64_t p39 = 1;
  for (int k = 0; k < 39; ++k) p39 *= 3;
  EXPECT_NEAR(h.component(p39, 1), std::pow(3.0, -40), 4e-16 * std::pow(3.0, -40));
  EXPECT_NEAR(h.component(2 * p39 + 1, 1), 1. / 3 + 2 * std::pow(3.0, -40), 1e-16);
  // 3^40 − 1 (all 40 digits equal to 2) → 1 − 3^−40, above the largest double below 1.
  EXPECT_EQ(h.component(3 * p39 - 1, 1), kOneMinusEpsilon);
  EXPECT_LT(h.component(~std::uint64_t{0}, 0), 1.0);  // 1 − 2⁻⁶⁴ is clamped below 1
}

// The first b^k points of the dimension with base b have exactly one point in every interval
// [c b^−k, (c+1) b^−k) — unrandomised, and with digit permutations (each digit position is
// permuted bijectively, so the first k digits still take every combination once).
void expect_b_adic_stratification(const HaltonSampler& h, std::size_t d, int k) {
  const std::uint32_t b = h.base(d);
  std::uint64_t n = 1;
  for (int t = 0; t < k; ++t) n *= b;
  const bool exact_edges = h.randomization() == HaltonRandomization::none;
  std::vector<char> hit(n, 0);
  for (std::uint64_t i = 0; i < n; ++i) {
    const double xn = h.component(i, d) * static_cast<double>(n);
    // Unrandomised points sit on the left edges c/b^k, which x·b^k may miss by an ulp.
    std::uint64_t cell;
    if (exact_edges) {
      cell = static_cast<std::uint64_t>(std::llround(xn));
      ASSERT_NEAR(xn, static_cast<double>(cell), 1e-9) << "not on a cell edge: point " << i;
    } else {
      cell = static_cast<std::uint64_t>(xn);
    }
    ASSERT_LT(cell, n);
    ASSERT_FALSE(hit[cell]) << "dimension " << d << " base " << b << " k " << k << " point " << i;
    hit[cell] = 1;
  }
}

TEST(HaltonSampler, FirstPowersOfTheBaseStratify) {
  for (HaltonRandomization r :
       {HaltonRandomization::none, HaltonRandomization::digit_permutation}) {
    for (std::uint64_t seed : {3ull, 4ull}) {
      HaltonSampler h(300, seed, r);
      for (int k = 1; k <= 14; ++k) expect_b_adic_stratification(h, 0, k);  // base 2
      for (int k = 1; k <= 8; ++k) expect_b_adic_stratification(h, 1, k);   // base 3
      for (int k = 1; k <= 5; ++k) expect_b_adic_stratification(h, 2, k);   // base 5
      for (int k = 1; k <= 4; ++k) expect_b_adic_stratification(h, 3, k);   // base 7
      for (std::size_t d : {4u, 5u, 6u, 9u, 20u}) {                         // 11 … 73
        expect_b_adic_stratification(h, d, 2);
        expect_b_adic_stratification(h, d, 3);
      }
      for (std::size_t d : {99u, 255u, 299u}) expect_b_adic_stratification(h, d, 1);
    }
  }
}

TEST(HaltonSampler, RandomShiftIsARotationOfTheSequence) {
  HaltonSampler plain(16, 0, HaltonRandomization::none),
      shifted(16, 8, HaltonRandomization::random_shift);
  for (std::size_t d = 0; d < 16; ++d) {
    const double u = shifted.component(0, d);  // φ(0) = 0, so point 0 is the shift itself
    for (std::uint64_t i = 1; i < 500; ++i) {
      double back = shifted.component(i, d) - u;
      if (back < 0) back += 1;
      ASSERT_NEAR(back, plain.component(i, d), 1e-15) << d << " " << i;
    }
  }
}

TEST(HaltonSampler, PointMatchesComponentAndStaysInUnitInterval) {
  for (HaltonRandomization r : kAll) {
    // All 1024 bases; the permutation tables of 1024 dimensions take ~31 MB, so 300 there.
    HaltonSampler h(r == HaltonRandomization::digit_permutation ? 300 : HaltonSampler::max_dim(),
                    21, r);
    std::vector<double> p(h.dim());
    for (std::uint64_t i : {0ull, 1ull, 7ull, 123456789ull, (1ull << 53) - 1, ~0ull, ~0ull - 1}) {
      h.point(i, p);
      for (std::size_t d = 0; d < h.dim(); ++d) {
        ASSERT_EQ(p[d], h.component(i, d));
        ASSERT_GE(p[d], 0.0);
        ASSERT_LT(p[d], 1.0) << "index " << i << " dimension " << d;
      }
    }
  }
}

TEST(HaltonSampler, SeedsAreDeterministicAndDistinct) {
  for (HaltonRandomization r :
       {HaltonRandomization::digit_permutation, HaltonRandomization::random_shift}) {
    HaltonSampler a(8, 42, r), b(8, 42, r), c(8, 43, r);
    int differ = 0;
    for (std::uint64_t i = 0; i < 64; ++i)
      for (std::size_t d = 0; d < 8; ++d) {
        EXPECT_EQ(a.component(i, d), b.component(i, d));
        differ += a.component(i, d) != c.component(i, d);
      }
    EXPECT_GT(differ, 500);
  }
}

TEST(HaltonSampler, RejectsBadArguments) {
  EXPECT_THROW(HaltonSampler(0, 1), std::invalid_argument);
  EXPECT_THROW(HaltonSampler(HaltonSampler::max_dim() + 1, 1), std::invalid_argument);
  EXPECT_THROW(HaltonSampler(2, 1, static_cast<HaltonRandomization>(9)), std::invalid_argument);
  EXPECT_GE(HaltonSampler::max_dim(), 256u);
  HaltonSampler h(3, 1);
  std::vector<double> wrong(4);
  EXPECT_THROW(h.point(0, wrong), std::invalid_argument);
  EXPECT_THROW(h.component(0, 3), std::invalid_argument);
  EXPECT_THROW(h.base(3), std::invalid_argument);
}

// Over seeds, a randomised Halton point is uniform: random digits make each coordinate uniform
// on the b-adic grid, with independent digits per dimension; the rotation is uniform mod 1.
// 10000 seeds, two indices each; dims 1–2 on a 16 × 16 grid, dim 8 (base 19) on 64 cells.
// Chi-square, total false-alarm rate 1e-6 (Šidák over 2 modes × 2 indices × 2 histograms).
TEST(HaltonSampler, RandomisedPointsAreUniformOverSeeds) {
  const int seeds = 10000;
  const double alpha = test::sidak(1e-6, 8);
  for (HaltonRandomization r :
       {HaltonRandomization::digit_permutation, HaltonRandomization::random_shift}) {
    const std::uint64_t indices[2] = {5, 987654321};
    std::vector<std::vector<std::uint64_t>> hist = {
        std::vector<std::uint64_t>(256, 0), std::vector<std::uint64_t>(64, 0),
        std::vector<std::uint64_t>(256, 0), std::vector<std::uint64_t>(64, 0)};
    for (int s = 0; s < seeds; ++s) {
      HaltonSampler h(8, 500 + static_cast<std::uint64_t>(s), r);
      for (int k = 0; k < 2; ++k) {
        const double x = h.component(indices[k], 0), y = h.component(indices[k], 1);
        ++hist[2 * k][static_cast<std::size_t>(x * 16) * 16 + static_cast<std::size_t>(y * 16)];
        ++hist[2 * k + 1][static_cast<std::size_t>(h.component(indices[k], 7) * 64)];
      }
    }
    for (std::size_t k = 0; k < hist.size(); ++k) {
      const auto c = test::chi_square_uniform(hist[k]);
      EXPECT_GT(c.p_value, alpha) << "mode " << static_cast<int>(r) << " histogram " << k
                                  << " chi2 " << c.statistic << "\n"
                                  << c.histogram;
    }
  }
}

// Randomised Halton integration of the smooth 5-D function (bases 2, 3, 5, 7, 11), R = 500
// independent randomisations of N = 4096 points each.
//  - Unbiased: |mean − I| < 5 SE (Student t, 499 dof: false alarm 8e-7).
//  - Far below crude MC: asserted s² < σ²/(30 N). The Halton star discrepancy is
//    O((log N)^d / N), so the error of a smooth integrand falls like N⁻¹ (log N)^d instead of
//    N^(−1/2); measured ratios σ²/(N s²) are ≈ 1300 (digit permutation) and ≈ 330 (random
//    shift). Failing needs s² to overshoot its expectation by ×11: for (R−1)s²/σ²_RQMC ≈ χ²_499
//    that is more than 100 standard deviations away — a sure thing.
TEST(HaltonSampler, RandomisedIntegrationIsUnbiasedAndBeatsMonteCarlo) {
  const int replicates = 500;
  const std::uint64_t n = 4096;
  test::SmoothExponential f;
  for (HaltonRandomization r :
       {HaltonRandomization::digit_permutation, HaltonRandomization::random_shift}) {
    std::vector<double> estimates(replicates);
    double p[test::SmoothExponential::dim];
    for (int k = 0; k < replicates; ++k) {
      HaltonSampler h(test::SmoothExponential::dim, 9000 + static_cast<std::uint64_t>(k), r);
      double sum = 0;
      for (std::uint64_t i = 0; i < n; ++i) {
        h.point(i, p);
        sum += f(p);
      }
      estimates[k] = sum / static_cast<double>(n);
    }
    const auto rep = test::summarize(estimates);
    const double exact = test::SmoothExponential::integral();
    EXPECT_LT(std::abs(rep.mean - exact), 5 * rep.standard_error)
        << "mode " << static_cast<int>(r) << " mean " << rep.mean << " exact " << exact;
    const double mc_variance = test::SmoothExponential::variance() / static_cast<double>(n);
    EXPECT_LT(rep.variance, mc_variance / 30)
        << "mode " << static_cast<int>(r) << " ratio " << mc_variance / rep.variance;
    RecordProperty(r == HaltonRandomization::random_shift ? "ratio_shift" : "ratio_permutation",
                   std::to_string(mc_variance / rep.variance));
  }
}

// The incremental cursor gives point(i) bit for bit: across wraps of the lowest digit group
// (every B points, B = 2⁸ for base 2, 3⁵ for base 3, b for b > 16), from any start, and for
// the randomisations it does not speed up.
TEST(HaltonSampler, CursorMatchesRandomAccess) {
  for (HaltonRandomization r : kAll)
    for (std::size_t dim : {1u, 4u, 40u}) {
      HaltonSampler h(dim, 21, r);
      std::vector<double> a(dim), b(dim);
      for (std::uint64_t start : {0ull, 250ull, 123456ull, (1ull << 53) - 700, (1ull << 63) + 5}) {
        auto cursor = h.cursor(start);
        for (std::uint64_t i = start; i < start + 1000; ++i, cursor.next()) {
          ASSERT_EQ(cursor.index(), i);
          cursor.point(a);
          h.point(i, b);
          ASSERT_EQ(a, b) << "index " << i << " dim " << dim;
        }
      }
    }
}

// Cursor::points (tiles of integer numerators, vectorised division) gives point(i) bit for
// bit for any count of points, with every randomisation, across the indices where upper digit
// groups stop fitting (≈ 2⁵³: points then go one by one), and leaves the cursor where as
// many next() would. A span that is not whole points is refused.
TEST(HaltonSampler, CursorPointsMatchRandomAccess) {
  for (HaltonRandomization r : kAll)
    for (std::size_t dim : {1u, 2u, 3u, 8u, 40u, 70u}) {
      HaltonSampler h(dim, 22, r);
      test::expect_cursor_points_match_point(
          h, dim, {0ull, 250ull, 123456ull, (1ull << 53) - 700, (1ull << 63) + 5},
          {1u, 7u, 64u, 65u, 300u, 0u, 400u});
    }
}

}  // namespace
}  // namespace ruleta::mc
