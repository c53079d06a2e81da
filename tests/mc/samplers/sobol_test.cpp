#include "mc/samplers/sobol.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "mc/rng.h"
#include "mc/samplers/cursor_check.h"
#include "mc/samplers/sha256.h"
#include "mc/samplers/statistics.h"

namespace ruleta::mc {
namespace {

using detail::kJoeKuoDirectionNumbers;
using detail::kJoeKuoTableSize;

// ---- the table itself ----------------------------------------------------------------------

// Polynomials over GF(2) as bit masks (bit i = coefficient of x^i), multiplied mod p.
std::uint32_t mulmod(std::uint32_t a, std::uint32_t b, std::uint32_t p, int degree) {
  std::uint32_t r = 0;
  for (; b != 0; b >>= 1) {
    if (b & 1u) r ^= a;
    a <<= 1;
    if (a >> degree & 1u) a ^= p;
  }
  return r;
}
std::uint32_t powmod_x(std::uint64_t e, std::uint32_t p, int degree) {
  std::uint32_t result = 1, base = 2 % p;  // x
  if (degree == 1) base = 1;               // x ≡ 1 mod (x + 1)
  for (; e != 0; e >>= 1) {
    if (e & 1) result = mulmod(result, base, p, degree);
    base = mulmod(base, base, p, degree);
  }
  return result;
}

// p is primitive iff x has multiplicative order exactly 2^s − 1 modulo p.
bool primitive(std::uint32_t p, int s) {
  const std::uint64_t order = (std::uint64_t{1} << s) - 1;
  if (powmod_x(order, p, s) != 1) return false;
  std::uint64_t n = order;
  for (std::uint64_t q = 2; q * q <= n; ++q) {
    if (n % q) continue;
    if (powmod_x(order / q, p, s) == 1) return false;
    while (n % q == 0) n /= q;
  }
  if (n > 1 && n != order && powmod_x(order / n, p, s) == 1) return false;
  return true;
}

TEST(SobolDirectionNumbers, PolynomialsArePrimitiveAndDistinct) {
  std::set<std::pair<int, int>> seen;
  int previous_degree = 1;
  for (std::size_t i = 0; i < kJoeKuoTableSize; ++i) {
    const auto& row = kJoeKuoDirectionNumbers[i];
    const int s = row.degree;
    ASSERT_GE(s, previous_degree) << "row " << i;  // sorted by degree
    ASSERT_LE(s, 13);
    previous_degree = s;
    ASSERT_LT(row.coefficients, 1u << std::max(s - 1, 0)) << "dimension " << i + 2;
    // x^s + a_1 x^(s−1) + … + a_(s−1) x + 1, a = (a_1 … a_(s−1)) in binary.
    const std::uint32_t p = (1u << s) | (std::uint32_t{row.coefficients} << 1) | 1u;
    EXPECT_TRUE(primitive(p, s)) << "dimension " << i + 2 << " polynomial " << p;
    EXPECT_TRUE(seen.insert({s, row.coefficients}).second) << "duplicate at dimension " << i + 2;
    for (int k = 1; k <= s; ++k) {
      const unsigned m = row.m[k - 1];
      EXPECT_EQ(m % 2, 1u) << "dimension " << i + 2 << " m_" << k;
      EXPECT_LT(m, 1u << k) << "dimension " << i + 2 << " m_" << k;
    }
  }
  // There are φ(2^s − 1)/s primitive polynomials of degree s; Joe–Kuo use all of them in
  // order of degree, e.g. 2 of degree 3 and 18 of degree 7 (spot checks of the counts).
  auto count = [&](int s) {
    int c = 0;
    for (const auto& [deg, a] : seen) c += deg == s;
    return c;
  };
  EXPECT_EQ(count(1), 1);
  EXPECT_EQ(count(3), 2);
  EXPECT_EQ(count(7), 18);
  EXPECT_EQ(count(12), 144);
  EXPECT_EQ(kJoeKuoDirectionNumbers[kJoeKuoTableSize - 1].degree, 13);
}

TEST(SobolDirectionNumbers, Sha256KnownAnswers) {
  EXPECT_EQ(test::sha256_hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(test::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

// The table re-printed in the upstream layout of new-joe-kuo-6.21201 (columns d, s, a padded
// to 8 characters, each m_i followed by a space) must hash to the published file's first 1024
// lines: 63469 bytes, SHA-256 52eeb577…9257. Any edited digit changes the digest.
TEST(SobolDirectionNumbers, TableMatchesThePublishedFile) {
  std::string text = "d       s       a       m_i     \n";
  char field[16];
  for (std::size_t i = 0; i < kJoeKuoTableSize; ++i) {
    const auto& row = kJoeKuoDirectionNumbers[i];
    std::snprintf(field, sizeof field, "%-8zu", i + 2);
    text += field;
    std::snprintf(field, sizeof field, "%-8d", row.degree);
    text += field;
    std::snprintf(field, sizeof field, "%-8d", row.coefficients);
    text += field;
    for (int k = 0; k < row.degree; ++k) text += std::to_string(row.m[k]) + " ";
    text += "\n";
  }
  EXPECT_EQ(text.size(), 63469u);
  EXPECT_EQ(test::sha256_hex(text),
            "52eeb57738dd69f5e1f593f2085c4efb3fb410c3af241d5396d7a2bef60b9257");
}

// ---- unscrambled sequence ------------------------------------------------------------------

TEST(SobolSampler, FirstDimensionIsVanDerCorput) {
  SobolSampler s(1, 0, SobolScrambling::none);
  for (std::uint64_t i = 0; i < 5000; ++i) {
    double phi = 0, w = 0.5;  // radical inverse in base 2
    for (std::uint64_t n = i; n; n >>= 1, w /= 2) phi += static_cast<double>(n & 1) * w;
    ASSERT_EQ(s.component(i, 0), phi) << i;
  }
  // Large indices: bit k of i maps to 2^−(k+1), kept to 53 bits.
  EXPECT_EQ(s.component((std::uint64_t{1} << 52) | 1, 0), 0.5 + 0x1p-53);
  EXPECT_EQ(s.component(std::uint64_t{1} << 40, 0), 0x1p-41);
}

// Known points, derived by hand from the first table rows with x(i) = ⊕ bits of i · v_k:
//   dim 2: s=1, a=0, m=(1):    m_k = 3 m_(k−1) mod-2 → m = 1, 3, 5: v = .5, .75, .625
//   dim 3: s=2, a=1, m=(1, 3): m_3 = 2·3 ⊕ 4·1 ⊕ 1 = 3:          v = .5, .75, .375
//   dim 4: s=3, a=1, m=(1, 3, 1):                                   v = .5, .75, .125
TEST(SobolSampler, KnownPoints) {
  SobolSampler s(4, 0, SobolScrambling::none);
  const double expected[8][4] = {{0, 0, 0, 0},
                                 {.5, .5, .5, .5},
                                 {.25, .75, .75, .75},
                                 {.75, .25, .25, .25},
                                 {.125, .625, .375, .125},
                                 {.625, .125, .875, .625},
                                 {.375, .375, .625, .875},
                                 {.875, .875, .125, .375}};
  for (int i = 0; i < 8; ++i) {
    double p[4];
    s.point(static_cast<std::uint64_t>(i), p);
    for (int d = 0; d < 4; ++d)
      EXPECT_EQ(p[d], expected[i][d]) << "point " << i << " dim " << d + 1;
  }
  // Point 1 is 0.5 in every dimension (first column of every generator matrix is 1/2).
  SobolSampler all(SobolSampler::max_dim(), 0, SobolScrambling::none);
  std::vector<double> p(all.dim());
  all.point(1, p);
  for (double x : p) ASSERT_EQ(x, 0.5);
}

// Counts the first 2^m points of dims (a, b) in each elementary interval
// [i 2^−k, (i+1) 2^−k) × [j 2^−(m−k), (j+1) 2^−(m−k)); a (0,m,2)-net has exactly one in each.
bool is_zero_m_2_net(const SobolSampler& s, std::size_t a, std::size_t b, int m) {
  const std::uint64_t n = std::uint64_t{1} << m;
  for (int k = 0; k <= m; ++k) {
    std::vector<int> count(n, 0);
    for (std::uint64_t i = 0; i < n; ++i) {
      const auto cx = static_cast<std::uint64_t>(std::ldexp(s.component(i, a), k));
      const auto cy = static_cast<std::uint64_t>(std::ldexp(s.component(i, b), m - k));
      if (++count[(cx << (m - k)) | cy] > 1) return false;
    }
  }
  return true;
}

TEST(SobolSampler, FirstTwoDimensionsFormZeroM2Nets) {
  SobolSampler plain(2, 0, SobolScrambling::none);
  for (int m = 1; m <= 14; ++m) EXPECT_TRUE(is_zero_m_2_net(plain, 0, 1, m)) << "m = " << m;
  for (std::uint64_t seed : {1ull, 2ull, 77ull, 123456789ull}) {
    SobolSampler owen(2, seed, SobolScrambling::owen);
    for (int m = 1; m <= 14; ++m)
      EXPECT_TRUE(is_zero_m_2_net(owen, 0, 1, m)) << "seed " << seed << " m = " << m;
  }
}

// Dims 3 and 4 form no (0,m,2)-net (their matrices share v_1, v_2 and both put points 2, 3
// at the same places), so the check can fail: a guard against a vacuous net test.
TEST(SobolSampler, NetCheckCanFail) {
  SobolSampler plain(4, 0, SobolScrambling::none);
  EXPECT_FALSE(is_zero_m_2_net(plain, 1, 2, 2));
}

// Every dimension alone is a (0,m,1)-net: the first 2^m points fall one per [j 2^−m, (j+1) 2^−m).
// This exercises every row of the table (a wrong m_k or recurrence breaks it quickly).
TEST(SobolSampler, EveryDimensionStratifiesDyadically) {
  const int m = 10;
  const std::uint64_t n = std::uint64_t{1} << m;
  for (SobolScrambling sc : {SobolScrambling::none, SobolScrambling::owen}) {
    SobolSampler s(SobolSampler::max_dim(), 99, sc);
    std::vector<std::vector<char>> hit(s.dim(), std::vector<char>(n, 0));
    std::vector<double> p(s.dim());
    for (std::uint64_t i = 0; i < n; ++i) {
      s.point(i, p);
      for (std::size_t d = 0; d < s.dim(); ++d) {
        const auto cell = static_cast<std::size_t>(std::ldexp(p[d], m));
        ASSERT_FALSE(hit[d][cell]) << "dimension " << d + 1 << " point " << i;
        hit[d][cell] = 1;
      }
    }
  }
}

// ---- common properties ---------------------------------------------------------------------

TEST(SobolSampler, PointMatchesComponentAndStaysInUnitInterval) {
  for (SobolScrambling sc : {SobolScrambling::none, SobolScrambling::owen}) {
    SobolSampler s(300, 5, sc);  // more than one 64-dimension block
    std::vector<double> p(s.dim());
    for (std::uint64_t i : {0ull, 1ull, 2ull, 1000ull, 123456789ull, ~0ull, (1ull << 63) + 7}) {
      s.point(i, p);
      for (std::size_t d = 0; d < s.dim(); ++d) {
        ASSERT_EQ(p[d], s.component(i, d)) << i << " " << d;
        ASSERT_GE(p[d], 0.0);
        ASSERT_LT(p[d], 1.0);
      }
    }
  }
}

TEST(SobolSampler, SeedsAreDeterministicAndDistinct) {
  SobolSampler a(8, 42), b(8, 42), c(8, 43);
  int differ = 0;
  for (std::uint64_t i = 0; i < 64; ++i)
    for (std::size_t d = 0; d < 8; ++d) {
      EXPECT_EQ(a.component(i, d), b.component(i, d));
      differ += a.component(i, d) != c.component(i, d);
    }
  EXPECT_GT(differ, 500);  // 512 coordinates; equal 53-bit values are ~2⁻⁵³ likely each
  // Dimensions get different scrambles: the same unscrambled value 0.5 (point 1) maps apart.
  std::set<double> at_one;
  for (std::size_t d = 0; d < 8; ++d) at_one.insert(a.component(1, d));
  EXPECT_EQ(at_one.size(), 8u);
}

TEST(SobolSampler, RejectsBadArguments) {
  EXPECT_THROW(SobolSampler(0, 1), std::invalid_argument);
  EXPECT_THROW(SobolSampler(SobolSampler::max_dim() + 1, 1), std::invalid_argument);
  EXPECT_THROW(SobolSampler(2, 1, static_cast<SobolScrambling>(7)), std::invalid_argument);
  EXPECT_NO_THROW(SobolSampler(SobolSampler::max_dim(), 1));
  SobolSampler s(3, 1);
  std::vector<double> wrong(2);
  EXPECT_THROW(s.point(0, wrong), std::invalid_argument);
  EXPECT_THROW(s.component(0, 3), std::invalid_argument);
  EXPECT_GE(SobolSampler::max_dim(), 1024u);
}

// ---- randomisation -------------------------------------------------------------------------

// Over random scrambles, every point of an Owen-scrambled net is uniform on [0, 1)^d. For a
// few fixed indices, 20000 independent seeds give 20000 independent uniform points; dims 1–2
// are binned on a 16 × 16 grid and dims 64, 1024 on 64 cells each. Chi-square at total
// false-alarm rate 1e-6 (Šidák over the 3 indices × 3 histograms).
TEST(SobolSampler, OwenScrambledPointsAreUniformOverSeeds) {
  const int seeds = 20000, tests = 9;
  const double alpha = test::sidak(1e-6, tests);
  for (std::uint64_t index : {1ull, 6ull, 1000003ull}) {
    std::vector<std::uint64_t> grid(256, 0), d64(64, 0), d1024(64, 0);
    for (int s = 0; s < seeds; ++s) {
      SobolSampler sampler(SobolSampler::max_dim(), 1000 + static_cast<std::uint64_t>(s));
      const double x = sampler.component(index, 0), y = sampler.component(index, 1);
      ++grid[static_cast<std::size_t>(x * 16) * 16 + static_cast<std::size_t>(y * 16)];
      ++d64[static_cast<std::size_t>(sampler.component(index, 63) * 64)];
      ++d1024[static_cast<std::size_t>(sampler.component(index, 1023) * 64)];
    }
    for (auto* h : {&grid, &d64, &d1024}) {
      const auto r = test::chi_square_uniform(*h);
      EXPECT_GT(r.p_value, alpha) << "index " << index << " chi2 " << r.statistic << " dof "
                                  << r.dof << "\n"
                                  << r.histogram;
    }
  }
}

// Owen scrambling flips digit k of a point by a random bit attached to the node of the
// point's first k digits, independently for different nodes. A random digital shift (one
// flip per level) would keep nets and uniformity, but flips sibling nodes together. For
// pairs of points of the first 32 whose unscrambled values differ in their first k digits
// (k = 1..5), the flips at digit k + 1 agree with probability 1/2 over 4000 seeds: binomial
// z-test per pair at |z| < 6.1 (two-sided 1.1e-9); with ≤ 600 pairs the total false-alarm
// rate is < 6.4e-7.
TEST(SobolSampler, OwenFlipsOfDifferentNodesAreIndependent) {
  const int seeds = 4000;
  SobolSampler plain(3, 0, SobolScrambling::none);
  std::vector<SobolSampler> scrambled;
  for (int s = 0; s < seeds; ++s) scrambled.emplace_back(3, 31337 + static_cast<std::uint64_t>(s));
  auto digits = [](double x) { return static_cast<std::uint64_t>(std::ldexp(x, 53)); };
  int pairs = 0;
  double worst = 0;
  for (std::size_t d = 0; d < 3; ++d)
    for (int k = 1; k <= 5; ++k)
      for (std::uint64_t i = 0; i < 32; i += 3)
        for (std::uint64_t j = i + 1; j < 32; j += 5) {
          const std::uint64_t xi = digits(plain.component(i, d)),
                              xj = digits(plain.component(j, d));
          if ((xi >> (53 - k)) == (xj >> (53 - k))) continue;  // same node at depth k
          int agree = 0;
          for (const SobolSampler& s : scrambled) {
            const std::uint64_t fi = (digits(s.component(i, d)) ^ xi) >> (52 - k) & 1;
            const std::uint64_t fj = (digits(s.component(j, d)) ^ xj) >> (52 - k) & 1;
            agree += fi == fj;
          }
          const double z = (agree - seeds / 2.0) / std::sqrt(seeds / 4.0);
          worst = std::max(worst, std::abs(z));
          ++pairs;
          EXPECT_LT(std::abs(z), 6.1)
              << "dim " << d << " depth " << k << " points " << i << ", " << j;
        }
  EXPECT_GT(pairs, 100);
  EXPECT_LE(pairs, 600);  // the Bonferroni bound above assumes at most 600 pairs
  RecordProperty("worst_z", std::to_string(worst));
}

// Randomised QMC integration of a smooth 5-D function (statistics.h) with R independent Owen
// scrambles of N = 4096 points.
//  - Unbiased: |mean − I| < 5 SE with SE from the spread of the R estimates; with R = 500,
//    Student t with 499 dof exceeds 5 with probability 8e-7.
//  - Much better than crude MC: the replicate variance s² is asserted below σ²/(1000 N).
//    Scrambled-net variance for smooth f decays like N⁻³ (log N)^(s−1) (Owen 1997); measured
//    here s² ≈ σ²/N / 7·10⁵. Failing needs s² to overshoot its expectation by ×700; with
//    (R−1)s²/σ²_RQMC ~ χ²_499 (each estimate is a mean of 4096 terms, near normal) that has
//    probability far below 1e-100, so the bound is a sure thing, yet it catches a scramble
//    that breaks the net structure (crude MC gives ratio 1; a broken scramble far below 1000).
TEST(SobolSampler, OwenScrambledIntegrationIsUnbiasedAndBeatsMonteCarlo) {
  const int replicates = 500;
  const std::uint64_t n = 4096;
  test::SmoothExponential f;
  std::vector<double> estimates(replicates);
  double p[test::SmoothExponential::dim];
  for (int r = 0; r < replicates; ++r) {
    SobolSampler s(test::SmoothExponential::dim, 7000 + static_cast<std::uint64_t>(r));
    double sum = 0;
    for (std::uint64_t i = 0; i < n; ++i) {
      s.point(i, p);
      sum += f(p);
    }
    estimates[r] = sum / static_cast<double>(n);
  }
  const auto rep = test::summarize(estimates);
  const double exact = test::SmoothExponential::integral();
  EXPECT_LT(std::abs(rep.mean - exact), 5 * rep.standard_error)
      << "mean " << rep.mean << " exact " << exact << " se " << rep.standard_error;
  const double mc_variance = test::SmoothExponential::variance() / static_cast<double>(n);
  EXPECT_LT(rep.variance, mc_variance / 1000)
      << "RQMC variance " << rep.variance << " vs MC " << mc_variance << " (ratio "
      << mc_variance / rep.variance << ")";
  RecordProperty("variance_reduction", std::to_string(mc_variance / rep.variance));
}

// The cursor (x(i+1) = x(i) ⊕ prefix column) gives point(i) bit for bit, across carries into
// high index bits, from any start, with and without scrambling, few and many dimensions.
TEST(SobolSampler, CursorMatchesRandomAccess) {
  for (SobolScrambling sc : {SobolScrambling::none, SobolScrambling::owen})
    for (std::size_t dim : {1u, 3u, 8u, 70u}) {
      SobolSampler s(dim, 11, sc);
      std::vector<double> a(dim), b(dim);
      for (std::uint64_t start : {0ull, 1ull, 1000ull, (1ull << 40) - 3, (1ull << 62) - 100}) {
        auto cursor = s.cursor(start);
        for (std::uint64_t i = start; i < start + 300; ++i, cursor.next()) {
          ASSERT_EQ(cursor.index(), i);
          cursor.point(a);
          s.point(i, b);
          ASSERT_EQ(a, b) << "index " << i << " dim " << dim;
        }
      }
    }
}

// Cursor::points (tiles of XOR states, vectorised scramble) gives point(i) bit for bit for
// any count of points — within a tile, across tiles, across carries — and leaves the cursor
// where as many next() would. A span that is not whole points is refused.
TEST(SobolSampler, CursorPointsMatchRandomAccess) {
  for (SobolScrambling sc : {SobolScrambling::none, SobolScrambling::owen})
    for (std::size_t dim : {1u, 2u, 3u, 8u, 63u, 64u, 70u}) {
      SobolSampler s(dim, 12, sc);
      EXPECT_EQ(s.tile_points(), dim < 64 ? 64 / dim : 1u);
      test::expect_cursor_points_match_point(s, dim, {0ull, 5ull, (1ull << 40) - 3},
                                             {1u, 7u, 64u, 65u, 200u, 0u, 3u});
    }
}

}  // namespace
}  // namespace ruleta::mc
