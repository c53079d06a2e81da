// HaltonSampler: the Halton (1960) sequence, dimension j in base b_j = the (j+1)-th prime,
// dimensions 1..1024, optionally randomised.
//
// Radical inverse: with index i = Σ_k d_k b^k (digits d_k ∈ [0, b)),
//   φ_b(i) = Σ_k d_k b^(−k−1).
// The first b^k points of a dimension have one point in each interval [c b^−k, (c+1) b^−k).
//
// Randomisations (all derived deterministically from the seed):
//  - digit_permutation: random digit scrambling — an independent uniform random permutation
//    π_(j,k) of the digits for each dimension j and digit position k (Matoušek 1998; Owen's
//    scrambling without the nesting): x = Σ_k π_(j,k)(d_k) b^(−k−1), over all positions k down
//    to the double resolution (leading zeros of i are permuted too). Each coordinate is then
//    uniform on the b-adic grid of spacing ≈ 2⁻⁵³, and the b^k-stratification is kept.
//  - random_shift: Cranley–Patterson rotation x = φ_b(i) + U_j mod 1 with U_j ~ U[0, 1).
//
// Digits are processed g at a time (b^g ≤ 256) through per-position tables of the g-digit
// group (the permuted, or just reversed, digits), so a base-2 coordinate costs 7 table steps.
// Memory and set-up time for digit_permutation grow like Σ_j b_j·53/log2(b_j): ~0.1 MB at 64
// dimensions, ~2 MB (~30 ms) at 256, ~31 MB (~0.6 s) at 1024; the other modes need < 1 ms.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mc/samplers/unit_interval.h"

namespace ruleta::mc {

enum class HaltonRandomization { none, digit_permutation, random_shift };

namespace detail {

// Division by a fixed 32-bit divisor: for n < 2³², q = ⌊M n / 2⁶⁴⌋ with M = ⌊(2⁶⁴−1)/b⌋ + 1
// is exact (Lemire, Kaser & Kurz 2019); larger n fall back to the hardware divide.
struct FixedDivisor {
  std::uint64_t divisor = 1;
  std::uint64_t magic = 0;

  FixedDivisor() = default;
  explicit FixedDivisor(std::uint32_t b) : divisor(b), magic(~std::uint64_t{0} / b + 1) {}

  std::uint64_t quotient(std::uint64_t n) const {
    if (n >> 32) [[unlikely]]
      return n / divisor;
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(magic) * n) >> 64);
  }
};

// The first n primes (n ≤ 1024 in practice).
const std::vector<std::uint32_t>& first_primes(std::size_t n);

// out[t] = min(numerator[t] / scale[t], 1 − 2⁻⁵³) for t < count: Cursor::point's conversion
// of count coordinates at once, vectorised (RULETA_VECTOR_CLONES), the same values.
void halton_finish_block(const std::int64_t* numerator, const double* scale, double* out,
                         std::size_t count);

}  // namespace detail

class HaltonSampler {
 public:
  HaltonSampler(std::size_t dim, std::uint64_t seed,
                HaltonRandomization r = HaltonRandomization::digit_permutation);

  std::size_t dim() const { return dim_; }
  HaltonRandomization randomization() const { return randomization_; }
  static std::size_t max_dim() { return 1024; }
  // Base of dimension d (the (d+1)-th prime).
  std::uint32_t base(std::size_t d) const {
    if (d >= dim_) detail::throw_invalid("HaltonSampler::base: dimension out of range");
    return axes_[d].base;
  }

  // Point `index`, all dim() coordinates. Allocation-free.
  void point(std::uint64_t index, std::span<double> out) const {
    detail::check_size(out.size(), dim_, "HaltonSampler::point");
    for (std::size_t d = 0; d < dim_; ++d) out[d] = coordinate(index, d);
  }

  // Coordinate d ∈ [0, dim()) of point `index` (the same value point() gives).
  double component(std::uint64_t index, std::size_t d) const {
    if (d >= dim_) [[unlikely]]
      detail::throw_invalid("HaltonSampler::component: dimension " + std::to_string(d) +
                            " out of range [0, " + std::to_string(dim_) + ")");
    return coordinate(index, d);
  }

  class Cursor;
  // Consecutive points from `index` on, incrementally (see Cursor).
  Cursor cursor(std::uint64_t index) const;

 private:
  struct Axis {
    std::uint32_t base = 2;
    std::uint32_t groups = 0;       // G: digit groups covering ≥ 53 bits of resolution
    std::uint64_t group_scale = 1;  // B^G, B = base^g (fits in 64 bits)
    detail::FixedDivisor group;     // division by B = base^g
    detail::FixedDivisor digit;     // division by base
    std::uint32_t tables = 0;       // G (permuted), 1 (plain, g > 1) or 0 (plain, g = 1)
    std::size_t table_offset = 0;   // `tables` tables of B entries in tables_
    double shift = 0.0;             // Cranley–Patterson rotation
  };

  double coordinate(std::uint64_t index, std::size_t d) const;
  // digit_permutation: Σ_{j≥1} T_j[digit j of (q·B)] B^(G−1−j), the groups above the lowest,
  // from q = index / B; `fits` is false when q has more than G − 1 groups (huge indices).
  std::uint64_t upper_groups(std::uint64_t q, std::size_t d, bool& fits) const;

  std::size_t dim_;
  HaltonRandomization randomization_;
  std::vector<Axis> axes_;
  std::vector<std::uint16_t> tables_;
};

// Incremental radical inverse for consecutive indices. With digit_permutation the scrambled
// coordinate of index i = q·B + l (l = lowest digit group) is
//   x = (T_0[l] · B^(G−1) + U(q)) / B^G,   U(q) = Σ_{j≥1} T_j[digit j] B^(G−1−j),
// the same integer numerator coordinate() builds by Horner's rule, so point() is bit-identical
// to HaltonSampler::point(index()). Stepping increments l and recomputes U only when l wraps,
// once every B ≥ 128 points (B = b^g, or b itself for b > 16): per coordinate one table
// look-up, a multiply-add and the division by B^G. The other randomisations fall back to
// coordinate() (correct, not faster). Allocations: dim() states, and two tiles for points().
class HaltonSampler::Cursor {
 public:
  Cursor(const HaltonSampler& sampler, std::uint64_t index)
      : sampler_(&sampler),
        index_(index),
        incremental_(sampler.randomization_ == HaltonRandomization::digit_permutation),
        axes_(incremental_ ? sampler.dim_ : 0) {
    for (std::size_t d = 0; d < axes_.size(); ++d) {
      const Axis& a = sampler.axes_[d];
      State& s = axes_[d];
      s.group_base = static_cast<std::uint32_t>(a.group.divisor);
      s.table = sampler.tables_.data() + a.table_offset;
      s.weight = a.group_scale / a.group.divisor;
      s.scale = static_cast<double>(a.group_scale);
      s.upper_index = a.group.quotient(index);
      s.lowest = static_cast<std::uint32_t>(index - s.upper_index * a.group.divisor);
      s.upper = sampler.upper_groups(s.upper_index, d, s.fits);
      unfit_ += !s.fits;
    }
    if (incremental_) {
      tile_ = sampler.dim_ < 64 ? 64 / sampler.dim_ : 1;
      numerator_.resize(tile_ * sampler.dim_);
      scale_.resize(tile_ * sampler.dim_);
      for (std::size_t t = 0; t < scale_.size(); ++t) scale_[t] = axes_[t % sampler.dim_].scale;
    }
  }

  std::uint64_t index() const { return index_; }

  // Forced inline, as SobolSampler::Cursor's.
  [[gnu::always_inline]] void point(std::span<double> out) const {
    const std::size_t dim = sampler_->dim_;
    detail::check_size(out.size(), dim, "HaltonSampler::Cursor::point");
    if (!incremental_) {
      for (std::size_t d = 0; d < dim; ++d) out[d] = sampler_->coordinate(index_, d);
      return;
    }
    for (std::size_t d = 0; d < dim; ++d) {
      const State& s = axes_[d];
      if (s.fits) [[likely]] {
        // numerator < B^G < 2^61: exact as a signed conversion.
        const auto r = static_cast<std::int64_t>(s.table[s.lowest] * s.weight + s.upper);
        const double x = static_cast<double>(r) / s.scale;
        out[d] = x < kOneMinusEpsilon ? x : kOneMinusEpsilon;
      } else {
        out[d] = sampler_->coordinate(index_, d);
      }
    }
  }

  [[gnu::always_inline]] void next() {
    ++index_;
    for (std::size_t d = 0; d < axes_.size(); ++d) {
      State& s = axes_[d];
      if (++s.lowest == s.group_base) [[unlikely]] {
        s.lowest = 0;
        const bool fitted = s.fits;
        s.upper = sampler_->upper_groups(++s.upper_index, d, s.fits);
        unfit_ += fitted && !s.fits;  // (indices only grow: a numerator never fits again)
      }
    }
  }

  // The next out.size()/dim() points (row-major) and steps past them: the values of point();
  // next() for each, bit for bit. With digit_permutation, per tile of ⌊64/dim⌋ points the
  // integer numerators are built (one table look-up and multiply-add per coordinate), then
  // divided and clamped by one vectorised loop (halton_finish_block); points with an axis whose
  // numerator does not fit (indices beyond ~2⁵³), and the other randomisations, go one by one.
  void points(std::span<double> out) {
    const std::size_t dim = sampler_->dim_;
    if (out.size() % dim != 0) [[unlikely]]
      detail::throw_invalid("HaltonSampler::Cursor::points: " + std::to_string(out.size()) +
                            " values are not whole points of dimension " + std::to_string(dim));
    const std::size_t count = out.size() / dim;
    for (std::size_t p = 0; p < count;) {
      if (!incremental_ || unfit_ != 0) [[unlikely]] {
        point(out.subspan(p * dim, dim));
        next();
        ++p;
        continue;
      }
      const std::size_t limit = count - p < tile_ ? count - p : tile_;
      std::size_t np = 0;
      for (std::int64_t* r = numerator_.data(); np < limit && unfit_ == 0; ++np, r += dim) {
        for (std::size_t d = 0; d < dim; ++d) {
          const State& s = axes_[d];
          r[d] = static_cast<std::int64_t>(s.table[s.lowest] * s.weight + s.upper);
        }
        next();
      }
      detail::halton_finish_block(numerator_.data(), scale_.data(), out.data() + p * dim, np * dim);
      p += np;
    }
  }

 private:
  struct State {
    std::uint32_t lowest = 0;              // l: the lowest digit group of the index
    std::uint32_t group_base = 1;          // B
    std::uint64_t upper_index = 0;         // q = index / B
    std::uint64_t upper = 0;               // U(q)
    std::uint64_t weight = 1;              // B^(G−1)
    double scale = 1.0;                    // B^G
    const std::uint16_t* table = nullptr;  // T_0
    bool fits = true;
  };
  const HaltonSampler* sampler_;
  std::uint64_t index_;
  bool incremental_;
  std::vector<State> axes_;
  std::size_t unfit_ = 0;                // axes whose numerator does not fit (State::fits false)
  std::size_t tile_ = 1;                 // points per tile of points()
  std::vector<std::int64_t> numerator_;  // one tile of numerators
  std::vector<double> scale_;            // B^G of each coordinate of a tile
};

inline HaltonSampler::Cursor HaltonSampler::cursor(std::uint64_t index) const {
  return Cursor(*this, index);
}

}  // namespace ruleta::mc
