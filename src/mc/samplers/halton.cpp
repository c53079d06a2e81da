// Halton sequence: bases, digit-group tables and the radical inverse. See halton.h.
#include "mc/samplers/halton.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "mc/rng.h"

namespace ruleta::mc {
namespace detail {

const std::vector<std::uint32_t>& first_primes(std::size_t n) {
  // Sieve of Eratosthenes up to 8192 holds the first 1028 primes (the 1024th is 8161).
  static const std::vector<std::uint32_t> primes = [] {
    constexpr std::uint32_t limit = 8192;
    std::vector<bool> composite(limit + 1, false);
    std::vector<std::uint32_t> p;
    for (std::uint32_t i = 2; i <= limit; ++i) {
      if (composite[i]) continue;
      p.push_back(i);
      for (std::uint32_t j = i * i; j <= limit; j += i) composite[j] = true;
    }
    return p;
  }();
  if (n > primes.size()) throw std::invalid_argument("first_primes: too many primes requested");
  return primes;
}

RULETA_VECTOR_CLONES
void halton_finish_block(const std::int64_t* numerator, const double* scale, double* out,
                         std::size_t count) {
  for (std::size_t t = 0; t < count; ++t) {
    const double x = static_cast<double>(numerator[t]) / scale[t];
    out[t] = x < kOneMinusEpsilon ? x : kOneMinusEpsilon;
  }
}

}  // namespace detail

namespace {

// Largest k with b^k ≤ limit.
std::uint32_t digits_within(std::uint64_t b, std::uint64_t limit) {
  std::uint32_t k = 0;
  for (std::uint64_t p = 1; p <= limit / b; p *= b) ++k;
  return k;
}

// Fills p[0..b) with a uniform random permutation of [0, b) (Fisher–Yates).
void random_permutation(std::uint32_t b, RandomStream rng, std::uint32_t* p) {
  std::iota(p, p + b, 0u);
  for (std::uint32_t i = b - 1; i > 0; --i) std::swap(p[i], p[rng.bounded(i + 1)]);
}

}  // namespace

HaltonSampler::HaltonSampler(std::size_t dim, std::uint64_t seed, HaltonRandomization r)
    : dim_(dim), randomization_(r) {
  if (dim == 0 || dim > max_dim())
    throw std::invalid_argument("HaltonSampler: dimension " + std::to_string(dim) +
                                " outside [1, " + std::to_string(max_dim()) + "]");
  if (r != HaltonRandomization::none && r != HaltonRandomization::digit_permutation &&
      r != HaltonRandomization::random_shift)
    throw std::invalid_argument("HaltonSampler: unknown randomization");
  const std::vector<std::uint32_t>& primes = detail::first_primes(dim);
  const bool permute = r == HaltonRandomization::digit_permutation;

  axes_.resize(dim);
  std::size_t table_size = 0;
  for (std::size_t d = 0; d < dim; ++d) {
    Axis& a = axes_[d];
    const std::uint32_t b = primes[d];
    const std::uint32_t g = std::max<std::uint32_t>(1, digits_within(b, 256));  // b^g ≤ 256
    std::uint32_t group_base = 1;
    for (std::uint32_t t = 0; t < g; ++t) group_base *= b;
    const std::uint32_t resolution = digits_within(b, std::uint64_t{1} << 53);  // b^K ≤ 2^53
    a.base = b;
    a.groups = (resolution + g - 1) / g;  // b^(gG) ≤ 2^53 · b^(g−1) < 2^61
    a.group_scale = 1;
    for (std::uint32_t j = 0; j < a.groups; ++j) a.group_scale *= group_base;
    a.group = detail::FixedDivisor(group_base);
    a.digit = detail::FixedDivisor(b);
    // Unpermuted single-digit groups (b > 16) need no table: the digit is its own reversal.
    a.tables = permute ? a.groups : (g > 1 ? 1 : 0);
    a.table_offset = table_size;
    table_size += static_cast<std::size_t>(a.tables) * group_base;
    if (r == HaltonRandomization::random_shift)
      a.shift = RandomStream(hash_combine(seed, d), 1u << 16).uniform53();
  }

  // Table of group j: T_j[v] = Σ_t π_(gj+t)(digit t of v) b^(g−1−t), the digits of v
  // (least significant first = lower index position) permuted and written in reverse.
  // Without permutation the groups share one plain digit-reversal table.
  tables_.resize(table_size);
  std::vector<std::uint32_t> pi;  // g permutations of [0, b), reused
  for (std::size_t d = 0; d < dim; ++d) {
    const Axis& a = axes_[d];
    const std::uint32_t b = a.base, group_base = static_cast<std::uint32_t>(a.group.divisor);
    std::uint32_t g = 0;
    for (std::uint32_t p = 1; p < group_base; p *= b) ++g;
    const std::uint64_t key = hash_combine(seed, d);
    pi.resize(static_cast<std::size_t>(g) * b);
    std::uint16_t* out = tables_.data() + a.table_offset;
    for (std::uint32_t j = 0; j < a.tables; ++j) {
      for (std::uint32_t t = 0; t < g; ++t) {
        std::uint32_t* p = pi.data() + static_cast<std::size_t>(t) * b;
        if (permute)
          random_permutation(b, RandomStream(key, j * g + t), p);
        else
          std::iota(p, p + b, 0u);
      }
      if (g == 1) {
        for (std::uint32_t v = 0; v < b; ++v) *out++ = static_cast<std::uint16_t>(pi[v]);
        continue;
      }
      // T[v] = Σ_t π_t(digit t of v) b^(g−1−t), built from the top digit down: with
      // S_g = [0] and S_t[q·b + r] = π_t(r)·b^(g−1−t) + S_(t+1)[q] for r < b, T = S_0 —
      // Σ_t b^(g−t) ≤ 2·b^g steps instead of g per entry (the same integers as Horner's rule
      // over the digits). S_t is built in place at the front of `out`, from the back, since
      // entry q·b + r ≥ q only overwrites entries of S_(t+1) already used.
      out[0] = 0;
      std::uint32_t size = 1, weight = 1;  // |S_(t+1)|, b^(g−1−t)
      for (std::uint32_t t = g; t-- > 0; size *= b, weight *= b) {
        const std::uint32_t* p = pi.data() + static_cast<std::size_t>(t) * b;
        for (std::uint32_t q = size; q-- > 0;) {
          const std::uint32_t upper = out[q];
          for (std::uint32_t r = b; r-- > 0;)
            out[q * b + r] = static_cast<std::uint16_t>(p[r] * weight + upper);
        }
      }
      out += group_base;
    }
  }
}

std::uint64_t HaltonSampler::upper_groups(std::uint64_t q, std::size_t d, bool& fits) const {
  const Axis& a = axes_[d];
  const std::uint16_t* table = tables_.data() + a.table_offset;
  const std::uint64_t group_base = a.group.divisor;
  std::uint64_t r = 0, n = q;
  for (std::uint32_t j = 1; j < a.groups; ++j) {
    const std::uint64_t next = a.group.quotient(n);
    r = r * group_base + table[j * group_base + (n - next * group_base)];
    n = next;
  }
  fits = n == 0;
  return r;
}

double HaltonSampler::coordinate(std::uint64_t index, std::size_t d) const {
  const Axis& a = axes_[d];
  const std::uint16_t* table = tables_.data() + a.table_offset;
  const std::uint64_t group_base = a.group.divisor;

  // Leading digit groups as the integer r = φ · scale, scale = b^(g·groups).
  std::uint64_t r = 0, scale = 1, n = index;
  if (randomization_ == HaltonRandomization::digit_permutation) {
    // All G groups: the leading zeros of the index are permuted digits too.
    for (std::uint32_t j = 0; j < a.groups; ++j) {
      const std::uint64_t q = a.group.quotient(n);
      r = r * group_base + table[j * group_base + (n - q * group_base)];
      n = q;
    }
    scale = a.group_scale;
  } else {
    // Stop at the last nonzero digit: while scale ≤ 2⁵³, r and scale are exact doubles and
    // r / scale is the correctly rounded radical inverse.
    for (std::uint32_t j = 0; j < a.groups && n != 0; ++j) {
      const std::uint64_t q = a.group.quotient(n);
      const std::uint64_t v = n - q * group_base;
      r = r * group_base + (a.tables != 0 ? table[v] : v);
      scale *= group_base;
      n = q;
    }
  }
  double x;
  if (n == 0) [[likely]] {
    x = static_cast<double>(r) / static_cast<double>(scale);
  } else {
    // Digits of huge indices beyond the resolution (weights < 2⁻⁵³): plain radical inverse.
    std::uint64_t tail = 0, tail_scale = 1;
    while (n != 0) {
      const std::uint64_t q = a.digit.quotient(n);
      tail = tail * a.base + (n - q * a.base);
      tail_scale *= a.base;
      n = q;
    }
    x = (static_cast<double>(r) + static_cast<double>(tail) / static_cast<double>(tail_scale)) /
        static_cast<double>(scale);
  }
  x = std::min(x, kOneMinusEpsilon);
  if (randomization_ == HaltonRandomization::random_shift) {
    x += a.shift;
    if (x >= 1.0) x -= 1.0;  // exact (Sterbenz), and x < 1 before the shift
  }
  return x;
}

}  // namespace ruleta::mc
