// Generator matrices of the Sobol' sequence from the Joe–Kuo direction numbers, and the
// per-dimension scrambling seeds. See sobol.h for the construction.
#include "mc/samplers/sobol.h"

#include <stdexcept>
#include <string>

namespace ruleta::mc {
namespace detail {
namespace {

// Direction numbers of one dimension as 64-bit fractions: V_k = m_k · 2^(64−k), k = 1..64.
// In this scaling the recurrence of sobol.h reads
//   V_k = V_(k−s) ⊕ (V_(k−s) >> s) ⊕ ⊕_{i=1}^{s−1} a_i V_(k−i),
// exact for k ≤ 64 because V_(k−s) is a multiple of 2^s.
void direction_numbers(std::size_t dimension_index, std::uint64_t v[kSobolBits + 1]) {
  if (dimension_index == 0) {  // van der Corput: identity matrix, m_k = 1
    for (int k = 1; k <= kSobolBits; ++k) v[k] = std::uint64_t{1} << (kSobolBits - k);
    return;
  }
  const SobolPolynomial& p = kJoeKuoDirectionNumbers[dimension_index - 1];
  const int s = p.degree;
  for (int k = 1; k <= s; ++k) v[k] = std::uint64_t{p.m[k - 1]} << (kSobolBits - k);
  for (int k = s + 1; k <= kSobolBits; ++k) {
    std::uint64_t x = v[k - s] ^ (v[k - s] >> s);
    for (int i = 1; i < s; ++i)
      if ((p.coefficients >> (s - 1 - i)) & 1u) x ^= v[k - i];
    v[k] = x;
  }
}

std::vector<std::uint64_t> build_reversed_columns() {
  std::vector<std::uint64_t> columns(static_cast<std::size_t>(kSobolBits) * kSobolMaxDim);
  std::uint64_t v[kSobolBits + 1];
  for (std::size_t j = 0; j < kSobolMaxDim; ++j) {
    direction_numbers(j, v);
    for (int k = 0; k < kSobolBits; ++k)
      columns[static_cast<std::size_t>(k) * kSobolMaxDim + j] = reverse_bits(v[k + 1]);
  }
  return columns;
}

}  // namespace

const std::uint64_t* sobol_reversed_columns() {
  static const std::vector<std::uint64_t> columns = build_reversed_columns();
  return columns.data();
}

RULETA_VECTOR_CLONES
void owen_finish_block(const std::uint64_t* raw, const std::uint64_t* add,
                       const std::uint64_t* multiply, double* out, std::size_t count) {
  for (std::size_t t = 0; t < count; ++t)
    out[t] =
        fraction_from_bits(reverse_bits(owen_scramble_reversed(raw[t], {add[t], multiply[t]})));
}

RULETA_VECTOR_CLONES
void plain_finish_block(const std::uint64_t* raw, double* out, std::size_t count) {
  for (std::size_t t = 0; t < count; ++t) out[t] = fraction_from_bits(reverse_bits(raw[t]));
}

}  // namespace detail

SobolSampler::SobolSampler(std::size_t dim, std::uint64_t seed, SobolScrambling s)
    : dim_(dim), scrambling_(s), columns_(detail::sobol_reversed_columns()) {
  if (dim == 0 || dim > detail::kSobolMaxDim)
    throw std::invalid_argument("SobolSampler: dimension " + std::to_string(dim) + " outside [1, " +
                                std::to_string(detail::kSobolMaxDim) + "]");
  if (s != SobolScrambling::none && s != SobolScrambling::owen)
    throw std::invalid_argument("SobolSampler: unknown scrambling");
  prefix_.resize(static_cast<std::size_t>(detail::kSobolBits) * dim);
  for (std::size_t j = 0; j < dim; ++j) {
    std::uint64_t w = 0;
    for (int t = 0; t < detail::kSobolBits; ++t) {
      w ^= columns_[static_cast<std::size_t>(t) * detail::kSobolMaxDim + j];
      prefix_[static_cast<std::size_t>(t) * dim + j] = w;
    }
  }
  if (s == SobolScrambling::owen) {
    seeds_.resize(dim);
    for (std::size_t j = 0; j < dim; ++j) {
      const std::uint64_t key = hash_combine(seed, j);
      seeds_[j] = detail::OwenSeeds{mix64(key ^ 0x736f626f6c616464ULL),       // "soboladd"
                                    mix64(key + 0x6f77656e6d756c74ULL) | 1};  // "owenmult"
    }
  }
  tile_points_ = dim < 64 ? 64 / dim : 1;
  if (s == SobolScrambling::owen) {
    tile_add_.resize(tile_points_ * dim);
    tile_multiply_.resize(tile_points_ * dim);
    for (std::size_t p = 0; p < tile_points_; ++p)
      for (std::size_t j = 0; j < dim; ++j) {
        tile_add_[p * dim + j] = seeds_[j].add;
        tile_multiply_[p * dim + j] = seeds_[j].multiply;
      }
  }
}

}  // namespace ruleta::mc
