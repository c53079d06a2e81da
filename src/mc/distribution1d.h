// Tabulated 1-D distributions: importance sampling by inversion of a piecewise-constant CDF
// (Distribution1D), and O(1) discrete sampling with Walker's alias method (AliasTable).
//
// Distribution1D: from n values f₀…f_{n−1} ≥ 0 on [min, max] (buckets of width Δ = (max−min)/n)
//   density   p(x) = f_i / I  for x in bucket i,   I = Σ f_i Δ = ∫ f   (per unit length)
//   CDF       P(x) = (Σ_{j<i} f_j + f_i (x − x_i)/Δ) Δ / I,  sampled by inversion:
//   x = P⁻¹(u), found by binary search in the tabulated CDF (O(log n)), then linear inside the
//   bucket. Buckets with f_i = 0 are never returned. Discrete use: bucket i with pmf f_i / Σ f.
// AliasTable (Walker 1977; Vose 1991): the same pmf in O(1) per sample.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ruleta::mc {

// What to do when every value is zero (so no density exists).
enum class AllZero {
  reject,   // throw std::invalid_argument (the default)
  uniform,  // fall back to the uniform density on [min, max]; integral() stays 0
};

struct ContinuousSample {
  double x;           // in [min, max)
  double pdf;         // p(x) per unit length, > 0
  std::size_t index;  // the bucket x lies in, so the caller can read f_index
};

struct DiscreteSample {
  std::size_t index;  // bucket drawn with probability pmf
  double pmf;
  double u_remapped;  // (u − CDF_i)/(CDF_{i+1} − CDF_i) ∈ [0,1): a fresh uniform for reuse
};

class Distribution1D {
 public:
  // Throws std::invalid_argument if f is empty, a value is negative, NaN or infinite, the sum
  // overflows, min < max fails (or either is not finite), or every value is 0 with
  // AllZero::reject.
  explicit Distribution1D(std::vector<double> f, double min = 0.0, double max = 1.0,
                          AllZero all_zero = AllZero::reject);
  explicit Distribution1D(std::span<const double> f, double min = 0.0, double max = 1.0,
                          AllZero all_zero = AllZero::reject)
      : Distribution1D(std::vector<double>(f.begin(), f.end()), min, max, all_zero) {}

  std::size_t size() const { return func_.size(); }
  double min() const { return min_; }
  double max() const { return max_; }
  // I = ∫ f over [min, max] = Σ f_i Δ (0 under the uniform fallback).
  double integral() const { return integral_; }
  bool uniform_fallback() const { return fallback_; }
  std::span<const double> function() const { return func_; }
  // The normalised CDF at the n+1 bucket edges: cdf[0] = 0, cdf[n] = 1.
  std::span<const double> cdf() const { return cdf_; }

  // x = P⁻¹(u) for u ∈ [0,1), with p(x) and its bucket.
  ContinuousSample sample_continuous(double u) const;
  // The same, under the name a sampling technique has (sample / pdf side by side).
  ContinuousSample sample(double u) const { return sample_continuous(u); }
  // p(x) per unit length; 0 outside [min, max].
  double pdf(double x) const;
  // P(x) ∈ [0,1): the u that sample_continuous maps to x (0 below min, → 1 above max).
  double invert(double x) const;

  // Bucket i with probability pmf(i) = f_i / Σ f (by the same CDF, so the frequencies of
  // sample_discrete are those of the bucket index of sample_continuous).
  DiscreteSample sample_discrete(double u) const;
  double pmf(std::size_t i) const;

  // The bucket containing x (clamped to [0, n−1]).
  std::size_t bucket(double x) const;

 private:
  std::size_t find_bucket(double u) const;  // cdf[i] ≤ u < cdf[i+1], with cdf[i+1] > cdf[i]
  std::size_t search(std::size_t lo, std::size_t hi, double u) const;
  void build_guide();

  std::vector<double> func_;
  std::vector<double> cdf_;
  double min_, max_, max_below_;      // max_below_: largest double < max
  double inv_delta_;                  // n / (max − min)
  double delta_;                      // (max − min) / n
  std::vector<std::uint32_t> guide_;  // guide_[k]: the bucket search's answer for u = k/n
  double sum_ = 0.0;                  // Σ f_i
  double integral_ = 0.0;             // Σ f_i Δ
  bool fallback_ = false;
};

struct AliasSample {
  std::size_t index;
  double pmf;
  double u_remapped;  // the unused fraction of u, rescaled to [0,1)
};

// Walker's alias method with Vose's stable construction: bin i keeps itself with probability
// threshold_i and otherwise yields alias_i. sample(u) uses u·n for both the bin and the coin, so
// with 32-bit uniforms the coin has 32 − log₂ n bits of resolution.
class AliasTable {
 public:
  // Same validation as Distribution1D (no all-zero fallback).
  explicit AliasTable(std::span<const double> weights);
  explicit AliasTable(const std::vector<double>& weights)
      : AliasTable(std::span<const double>(weights)) {}

  std::size_t size() const { return bins_.size(); }
  AliasSample sample(double u) const;
  // The index and pmf of sample(u), without the remapped fraction (and its division): for
  // callers that draw their next numbers afresh (a renderer's light selection).
  struct Pick {
    std::size_t index;
    double pmf;
  };
  Pick pick(double u) const;
  double pmf(std::size_t i) const { return bins_[i].pmf; }

 private:
  struct BinCoin {
    std::size_t bin;
    double coin;
  };
  BinCoin bin_and_coin(double u) const;
  struct Bin {
    double threshold;   // probability of keeping i, in [0,1]
    std::size_t alias;  // the other outcome of bin i
    double pmf;         // w_i / Σ w
  };
  std::vector<Bin> bins_;
};

}  // namespace ruleta::mc
