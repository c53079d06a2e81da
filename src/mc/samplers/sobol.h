// SobolSampler: the Sobol' (1967) sequence in base 2 with the Joe–Kuo (2008) direction numbers
// (new-joe-kuo-6.21201), dimensions 1..1024, optionally Owen-scrambled.
//
// Digital construction: dimension j has a 64 × 64 upper-triangular generator matrix C_j over
// GF(2) whose column k is the direction number v_(k+1) (v_k = m_k / 2^k, recurrence below).
// Point i is the XOR of the columns selected by the bits of i (random access, no Gray code):
//   x_j(i) = ⊕_{k : bit k of i is 1} v_(k+1),
// which supports every 64-bit index; the output keeps the top 53 bits, so points with index
// < 2^53 are exact dyadic rationals. For any m, the first 2^m points of every single dimension
// are a (0,m,1)-net, and dimensions 1–2 together are a (0,m,2)-net.
//
// Direction-number recurrence for a primitive polynomial x^s + a_1 x^(s−1) + … + a_(s−1) x + 1:
//   m_k = 2a_1 m_(k−1) ⊕ 2²a_2 m_(k−2) ⊕ … ⊕ 2^(s−1) a_(s−1) m_(k−s+1) ⊕ 2^s m_(k−s) ⊕ m_(k−s).
//
// Owen scrambling (nested uniform scrambling, Owen 1995) is approximated by a hash in the
// bit-reversed domain, after Laine & Karras (2011) and Burley (2020) "Practical Hash-based
// Owen Scrambling": with the most significant digit as bit 0, additions and multiplications
// only carry towards higher bits, so output bit k is input bit k XOR a function of the seed
// and of the k digits above it — a digit permutation nested on the prefix, which maps every
// elementary interval onto an elementary interval of the same shape (nets stay nets). The
// per-dimension seed is added first, so each scrambled point is exactly uniform over the 2^64
// grid (unbiased estimates); a seed-dependent odd multiplier (as in Vegdahl's 2021 variant)
// decorrelates the flips of different tree nodes. Dimension j uses seeds derived from
// (seed, j) with hash_combine/mix64.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mc/rng.h"
#include "mc/samplers/unit_interval.h"

namespace ruleta::mc {

enum class SobolScrambling { none, owen };

namespace detail {

// One row of the Joe–Kuo table (dimension 2 + row index): degree s, packed coefficients a,
// initial direction integers m_1..m_s.
struct SobolPolynomial {
  std::uint8_t degree;
  std::uint16_t coefficients;
  std::uint16_t m[13];
};
inline constexpr std::size_t kJoeKuoTableSize = 1023;  // dimensions 2..1024
extern const SobolPolynomial kJoeKuoDirectionNumbers[kJoeKuoTableSize];

inline constexpr std::size_t kSobolMaxDim = kJoeKuoTableSize + 1;
inline constexpr int kSobolBits = 64;

// Generator columns, bit-reversed, laid out [bit k][dimension j]: entry k·kSobolMaxDim + j is
// reverse(v_(k+1) of dimension j + 1) · 2^64. Built once, shared by all samplers (512 KiB).
const std::uint64_t* sobol_reversed_columns();

inline std::uint64_t reverse_bits(std::uint64_t x) {
  x = __builtin_bswap64(x);
  x = ((x >> 4) & 0x0f0f0f0f0f0f0f0fULL) | ((x & 0x0f0f0f0f0f0f0f0fULL) << 4);
  x = ((x >> 2) & 0x3333333333333333ULL) | ((x & 0x3333333333333333ULL) << 2);
  x = ((x >> 1) & 0x5555555555555555ULL) | ((x & 0x5555555555555555ULL) << 1);
  return x;
}

struct OwenSeeds {
  std::uint64_t add;       // uniform offset: makes each point exactly uniform
  std::uint64_t multiply;  // odd multiplier
};

// Nested scramble of a bit-reversed 64-bit digit string (bit 0 = most significant digit).
// Every step is a T-function: output bit k depends only on input bits ≤ k, and on bit k
// only through XOR, so the map is a bijection that permutes digit k given digits < k.
inline std::uint64_t owen_scramble_reversed(std::uint64_t x, const OwenSeeds& s) {
  x ^= x * 0x3d20adea05526c56ULL;
  x += s.add;
  x *= s.multiply;
  x ^= x * 0x6c50b47cb82f1e52ULL;
  x ^= x * 0x53a22864a2d0b3e8ULL;
  return x;
}

// Top 53 bits of a 64-bit binary fraction, in [0, 1).
inline double fraction_from_bits(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1p-53;
}

// The finishing step of count coordinates at once (elementwise, so the loop vectorises; built
// for AVX-512/AVX2 beside the portable code, see RULETA_VECTOR_CLONES):
//   out[t] = fraction_from_bits(reverse_bits(owen_scramble_reversed(raw[t], {add[t],
//   multiply[t]}))),
// or without the scramble — the values finish() gives one at a time, bit for bit.
void owen_finish_block(const std::uint64_t* raw, const std::uint64_t* add,
                       const std::uint64_t* multiply, double* out, std::size_t count);
void plain_finish_block(const std::uint64_t* raw, double* out, std::size_t count);

}  // namespace detail

class SobolSampler {
 public:
  SobolSampler(std::size_t dim, std::uint64_t seed, SobolScrambling s = SobolScrambling::owen);

  std::size_t dim() const { return dim_; }
  SobolScrambling scrambling() const { return scrambling_; }
  static std::size_t max_dim() { return detail::kSobolMaxDim; }

  // Point `index` of the sequence, all dim() coordinates. Allocation-free. Few dimensions:
  // list the set bits of the index once, then XOR per dimension; many dimensions: XOR whole
  // rows of 64 dimensions at a time (vectorised), then scramble and convert.
  void point(std::uint64_t index, std::span<double> out) const {
    detail::check_size(out.size(), dim_, "SobolSampler::point");
    if (dim_ <= 8) {
      std::size_t rows[detail::kSobolBits];
      int n = 0;
      for (std::uint64_t bits = index; bits != 0; bits &= bits - 1)
        rows[n++] = static_cast<std::size_t>(__builtin_ctzll(bits)) * detail::kSobolMaxDim;
      for (std::size_t d = 0; d < dim_; ++d) {
        std::uint64_t acc = 0;
        for (int t = 0; t < n; ++t) acc ^= columns_[rows[t] + d];
        out[d] = finish(acc, d);
      }
      return;
    }
    constexpr std::size_t block = 64;
    std::uint64_t acc[block];
    for (std::size_t d0 = 0; d0 < dim_; d0 += block) {
      const std::size_t nb = dim_ - d0 < block ? dim_ - d0 : block;
      for (std::size_t j = 0; j < nb; ++j) acc[j] = 0;
      for (std::uint64_t bits = index; bits != 0; bits &= bits - 1) {
        const std::uint64_t* row =
            columns_ + static_cast<std::size_t>(__builtin_ctzll(bits)) * detail::kSobolMaxDim + d0;
        for (std::size_t j = 0; j < nb; ++j) acc[j] ^= row[j];
      }
      if (scrambling_ == SobolScrambling::owen) {
        for (std::size_t j = 0; j < nb; ++j)
          out[d0 + j] = detail::fraction_from_bits(
              detail::reverse_bits(detail::owen_scramble_reversed(acc[j], seeds_[d0 + j])));
      } else {
        for (std::size_t j = 0; j < nb; ++j)
          out[d0 + j] = detail::fraction_from_bits(detail::reverse_bits(acc[j]));
      }
    }
  }

  // Coordinate d ∈ [0, dim()) of point `index` (the same value point() gives).
  double component(std::uint64_t index, std::size_t d) const {
    if (d >= dim_) [[unlikely]]
      detail::throw_invalid("SobolSampler::component: dimension " + std::to_string(d) +
                            " out of range [0, " + std::to_string(dim_) + ")");
    return finish(unscrambled(index, d), d);
  }

  class Cursor;
  // Consecutive points from `index` on, one XOR per coordinate per step (see Cursor).
  Cursor cursor(std::uint64_t index) const;

  // Points per tile of Cursor::points(): ⌊64/dim⌋ (at least 1), so a tile holds ≤ 64
  // coordinates when dim ≤ 64.
  std::size_t tile_points() const { return tile_points_; }

 private:
  // XOR of the (bit-reversed) columns selected by the bits of index, dimension d.
  std::uint64_t unscrambled(std::uint64_t index, std::size_t d) const {
    std::uint64_t acc = 0;
    for (std::uint64_t bits = index; bits != 0; bits &= bits - 1)
      acc ^= columns_[static_cast<std::size_t>(__builtin_ctzll(bits)) * detail::kSobolMaxDim + d];
    return acc;
  }

  // Bit-reversed XOR of columns → (scrambled) fraction in [0, 1).
  double finish(std::uint64_t acc, std::size_t d) const {
    if (scrambling_ == SobolScrambling::owen) acc = detail::owen_scramble_reversed(acc, seeds_[d]);
    return detail::fraction_from_bits(detail::reverse_bits(acc));
  }

  std::size_t dim_;
  SobolScrambling scrambling_;
  const std::uint64_t* columns_;
  std::vector<detail::OwenSeeds> seeds_;
  // The seeds repeated for tile_points() consecutive points, split by field: entry p·dim + j
  // holds dimension j's seeds (the elementwise layout owen_finish_block wants).
  std::size_t tile_points_ = 1;
  std::vector<std::uint64_t> tile_add_, tile_multiply_;
  // Prefix XORs of the columns, [bit t][dimension j] = v_1 ⊕ … ⊕ v_(t+1) of dimension j + 1
  // (bit-reversed), for Cursor: 64 · dim() words.
  std::vector<std::uint64_t> prefix_;
};

// Sequential generation (Antonov & Saleev 1979 use the Gray code; this is the natural order):
// going from index i to i + 1 flips the index bits 0..t, t = ctz(i + 1), so
//   x(i + 1) = x(i) ⊕ w_t,   w_t = v_1 ⊕ … ⊕ v_(t+1),
// one XOR per coordinate instead of one per set bit of the index. point() gives exactly what
// SobolSampler::point(index()) gives (the scramble is applied to the XOR, as there). The
// cursor owns (1 + tile_points())·dim() words of state (two allocations); valid for indices
// below 2^64 − 1.
class SobolSampler::Cursor {
 public:
  Cursor(const SobolSampler& sampler, std::uint64_t index)
      : sampler_(&sampler),
        index_(index),
        acc_(sampler.dim_),
        raw_(sampler.dim_ * sampler.tile_points_) {
    for (std::size_t d = 0; d < sampler.dim_; ++d) acc_[d] = sampler.unscrambled(index, d);
  }

  std::uint64_t index() const { return index_; }

  // Forced inline: the estimator's loop is this, f, and next(); g++ does not inline it by itself.
  [[gnu::always_inline]] void point(std::span<double> out) const {
    const std::size_t dim = sampler_->dim_;
    detail::check_size(out.size(), dim, "SobolSampler::Cursor::point");
    const std::uint64_t* acc = acc_.data();
    if (sampler_->scrambling_ == SobolScrambling::owen) {
      const detail::OwenSeeds* seeds = sampler_->seeds_.data();
      for (std::size_t d = 0; d < dim; ++d)
        out[d] = detail::fraction_from_bits(
            detail::reverse_bits(detail::owen_scramble_reversed(acc[d], seeds[d])));
    } else {
      for (std::size_t d = 0; d < dim; ++d)
        out[d] = detail::fraction_from_bits(detail::reverse_bits(acc[d]));
    }
  }

  [[gnu::always_inline]] void next() {
    const std::size_t dim = sampler_->dim_;
    const auto t = static_cast<std::size_t>(__builtin_ctzll(++index_));
    const std::uint64_t* w = sampler_->prefix_.data() + t * dim;
    std::uint64_t* acc = acc_.data();
    for (std::size_t d = 0; d < dim; ++d) acc[d] ^= w[d];
  }

  // The next out.size()/dim() points (row-major: point p is out[p·dim .. p·dim + dim)) and
  // steps past them: the values of point(); next() for each, bit for bit. Per tile of
  // tile_points() points the XOR states are copied out (one XOR step per point), then
  // scrambled and converted by one elementwise, vectorised loop (owen_finish_block).
  void points(std::span<double> out) {
    const std::size_t dim = sampler_->dim_;
    if (out.size() % dim != 0) [[unlikely]]
      detail::throw_invalid("SobolSampler::Cursor::points: " + std::to_string(out.size()) +
                            " values are not whole points of dimension " + std::to_string(dim));
    const std::size_t count = out.size() / dim;
    switch (dim) {  // few dimensions: the state in registers, the loops unrolled
      case 1:
        return points_of<1>(out.data(), count);
      case 2:
        return points_of<2>(out.data(), count);
      case 3:
        return points_of<3>(out.data(), count);
      case 4:
        return points_of<4>(out.data(), count);
      case 5:
        return points_of<5>(out.data(), count);
      case 6:
        return points_of<6>(out.data(), count);
      case 7:
        return points_of<7>(out.data(), count);
      case 8:
        return points_of<8>(out.data(), count);
      default:
        return points_of<0>(out.data(), count);
    }
  }

 private:
  // points() with the dimension D fixed at compile time (D = 0: dim() at run time).
  template <std::size_t D>
  void points_of(double* out, std::size_t count) {
    const std::size_t dim = D == 0 ? sampler_->dim_ : D;
    const std::size_t tile = sampler_->tile_points_;
    const bool owen = sampler_->scrambling_ == SobolScrambling::owen;
    const std::uint64_t* prefix = sampler_->prefix_.data();
    std::uint64_t fixed[D == 0 ? 1 : D];
    std::uint64_t* acc = D == 0 ? acc_.data() : fixed;
    if constexpr (D != 0)
      for (std::size_t d = 0; d < D; ++d) fixed[d] = acc_[d];
    for (std::size_t p0 = 0; p0 < count; p0 += tile) {
      const std::size_t np = count - p0 < tile ? count - p0 : tile;
      std::uint64_t* raw = raw_.data();
      for (std::size_t p = 0; p < np; ++p, raw += dim) {
        for (std::size_t d = 0; d < dim; ++d) raw[d] = acc[d];
        const auto t = static_cast<std::size_t>(__builtin_ctzll(++index_));  // as next()
        const std::uint64_t* w = prefix + t * dim;
        for (std::size_t d = 0; d < dim; ++d) acc[d] ^= w[d];
      }
      double* o = out + p0 * dim;
      if (owen)
        detail::owen_finish_block(raw_.data(), sampler_->tile_add_.data(),
                                  sampler_->tile_multiply_.data(), o, np * dim);
      else
        detail::plain_finish_block(raw_.data(), o, np * dim);
    }
    if constexpr (D != 0)
      for (std::size_t d = 0; d < D; ++d) acc_[d] = fixed[d];
  }

  const SobolSampler* sampler_;
  std::uint64_t index_;
  std::vector<std::uint64_t> acc_;
  std::vector<std::uint64_t> raw_;  // one tile of XOR states, for points()
};

inline SobolSampler::Cursor SobolSampler::cursor(std::uint64_t index) const {
  return Cursor(*this, index);
}

}  // namespace ruleta::mc
