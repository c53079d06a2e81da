#include "mc/samplers/random_permutation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "mc/samplers/statistics.h"

namespace ruleta::mc {
namespace {

// Rank of a permutation of {0..n−1} in lexicographic order (Lehmer code), in [0, n!).
std::uint64_t rank(const std::vector<std::uint32_t>& p) {
  std::uint64_t r = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::uint64_t smaller = 0;
    for (std::size_t j = i + 1; j < p.size(); ++j) smaller += p[j] < p[i];
    r = r * (p.size() - i) + smaller;
  }
  return r;
}

// All n! orders equally likely: chi-square over the 24 (n = 4) and 120 (n = 5) permutations,
// 100 draws per cell, at total false-alarm rate 1e-6 (Šidák over the 2 tests). A modulo-biased
// or off-by-one Fisher–Yates (e.g. r on [0, i) — Sattolo's cycles only) fails.
TEST(RandomPermutation, EveryOrderEquallyLikely) {
  const double alpha = test::sidak(1e-6, 2);
  for (std::size_t n : {4u, 5u}) {
    std::uint64_t cells = 1;
    for (std::size_t k = 2; k <= n; ++k) cells *= k;
    std::vector<std::uint64_t> counts(cells, 0);
    std::vector<std::uint32_t> p(n);
    RandomStream rng(2024, n);
    for (std::uint64_t rep = 0; rep < 100 * cells; ++rep) {
      random_permutation(rng, p.data(), n, 1);
      ++counts[rank(p)];
    }
    const auto r = test::chi_square_uniform(counts);
    EXPECT_GT(r.p_value, alpha) << "n " << n << " chi2 " << r.statistic << "\n" << r.histogram;
  }
}

// A larger n crosses several blocks of 256 draws: every value is equally likely at every
// position. Positions 0, 1, 300 and 999 of n = 1000, 10000 permutations, binned into 50 value
// classes each; chi-square at total false-alarm rate 1e-6 (Šidák over 4 positions). The
// stride leaves the values in between untouched.
TEST(RandomPermutation, LargeStridedPermutationIsUniformAndInPlace) {
  const std::size_t n = 1000, stride = 3;
  const std::size_t positions[] = {0, 1, 300, 999};
  std::vector<std::vector<std::uint64_t>> counts(4, std::vector<std::uint64_t>(50, 0));
  std::vector<std::uint32_t> p(n * stride);
  RandomStream rng(77, 1);
  for (int rep = 0; rep < 10000; ++rep) {
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = i % stride == 0 ? 0u : 7777u;
    random_permutation(rng, p.data(), n, stride);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (i % stride != 0) {
        ASSERT_EQ(p[i], 7777u);
      }
    std::vector<std::uint32_t> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = p[i * stride];
    std::vector<char> seen(n, 0);  // a permutation: every value once
    for (std::uint32_t v : values) {
      ASSERT_LT(v, n);
      ASSERT_FALSE(seen[v]) << "value " << v << " twice";
      seen[v] = 1;
    }
    for (int k = 0; k < 4; ++k) ++counts[k][values[positions[k]] / 20];
  }
  const double alpha = test::sidak(1e-6, 4);
  for (int k = 0; k < 4; ++k) {
    const auto r = test::chi_square_uniform(counts[k]);
    EXPECT_GT(r.p_value, alpha) << "position " << positions[k] << " chi2 " << r.statistic;
  }
}

// The rejection path: bound b = 3·2³⁰ + 1 rejects a word with probability ≈ 1/4, the
// replacement words come from the stream. With m = w·b for every w of a stream, the draws are
// exactly uniform on [0, b): the residues mod 3 of 3·10⁵ draws are uniform (multiply without
// rejection gives r ≡ 0 (mod 3) with probability ≈ 1/2, see rng_test). Chi-square at 1e-6.
TEST(RandomPermutation, BoundedRetryIsUniform) {
  const std::uint32_t bound = 3u * (1u << 30) + 1;
  RandomStream rng(3, 3);
  std::vector<std::uint64_t> residues(3, 0);
  for (int i = 0; i < 300000; ++i) {
    const std::uint64_t m = std::uint64_t{rng.next_u32()} * bound;
    std::uint32_t r = static_cast<std::uint32_t>(m >> 32);
    if (static_cast<std::uint32_t>(m) < bound) r = detail::bounded_retry(rng, m, bound);
    ASSERT_LT(r, bound);
    ++residues[r % 3];
  }
  const auto r = test::chi_square_uniform(residues);
  EXPECT_GT(r.p_value, 1e-6) << r.statistic << "\n" << r.histogram;
}

// bounded_block (vectorised) gives ⌊w·b/2³²⌋ for b = first, first + 1, … and flags a block
// exactly when some low word is below its bound: small bounds (flag rare), bounds near 2³²
// (flag nearly certain) and single words built to be or not to be candidates.
TEST(RandomPermutation, BoundedBlockMatchesTheScalarDraw) {
  for (std::uint32_t first : {1u, 2u, 1000u, 4000000000u, 0xffffffffu - 300u})
    for (std::size_t count : {1u, 7u, 8u, 31u, 256u}) {
      if (first + (count - 1) < first) continue;  // bounds must fit in 32 bits
      RandomStream rng(first, count);
      std::vector<std::uint32_t> w(count), r(count);
      rng.fill_u32(w);
      const bool flagged = detail::bounded_block(w.data(), first, r.data(), count);
      bool candidate = false;
      for (std::size_t t = 0; t < count; ++t) {
        const std::uint32_t b = first + static_cast<std::uint32_t>(t);
        const std::uint64_t m = std::uint64_t{w[t]} * b;
        ASSERT_EQ(r[t], static_cast<std::uint32_t>(m >> 32)) << "first " << first << " t " << t;
        candidate = candidate || static_cast<std::uint32_t>(m) < b;
      }
      EXPECT_EQ(flagged, candidate) << "first " << first << " count " << count;
    }
  std::uint32_t r = 0;
  const std::uint32_t zero = 0, one = 1;  // low words 0 (< 5: a candidate) and 5 (not one)
  EXPECT_TRUE(detail::bounded_block(&zero, 5, &r, 1));
  EXPECT_FALSE(detail::bounded_block(&one, 5, &r, 1));
}

// The permutation is the one of the one-pass loop (each draw then its move, the retries in
// place), consuming the same numbers: the two-pass form changes nothing but the speed.
TEST(RandomPermutation, MatchesTheOnePassLoop) {
  for (std::size_t n : {2u, 3u, 256u, 257u, 1000u, 5000u}) {
    RandomStream ra(12, n), rb(12, n);
    std::vector<std::uint32_t> got(n), want(n);
    random_permutation(ra, got.data(), n, 1);
    want[0] = 0;
    std::vector<std::uint32_t> w(256);
    for (std::size_t i = 1; i < n;) {
      const std::size_t nb = std::min<std::size_t>(256, n - i);
      for (std::size_t t = 0; t < nb; ++t) w[t] = rb.next_u32();
      for (std::size_t t = 0; t < nb; ++t, ++i) {
        const auto bound = static_cast<std::uint32_t>(i + 1);
        const std::uint64_t m = std::uint64_t{w[t]} * bound;
        std::uint32_t r = static_cast<std::uint32_t>(m >> 32);
        if (static_cast<std::uint32_t>(m) < bound) r = detail::bounded_retry(rb, m, bound);
        want[i] = want[r];
        want[r] = static_cast<std::uint32_t>(i);
      }
    }
    ASSERT_EQ(got, want) << "n " << n;
    EXPECT_EQ(ra.next_u32(), rb.next_u32());
  }
}

TEST(RandomPermutation, TrivialSizes) {
  RandomStream rng(1, 1), untouched(1, 1);
  std::vector<std::uint32_t> p{42};
  random_permutation(rng, p.data(), 0, 1);
  EXPECT_EQ(p[0], 42u);
  random_permutation(rng, p.data(), 1, 1);
  EXPECT_EQ(p[0], 0u);
  EXPECT_EQ(rng.next_u32(), untouched.next_u32());  // n ≤ 1 draws nothing
}

}  // namespace
}  // namespace ruleta::mc
