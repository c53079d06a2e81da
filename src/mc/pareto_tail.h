// The Pareto tail shape k̂ of a sample: how heavy its upper tail is (Vehtari, Simpson, Gelman,
// Yao & Gabry, "Pareto smoothed importance sampling", JMLR 25 (2024), §3 — PSIS's k̂ diagnostic;
// the fit is Zhang & Stephens, "A new and efficient estimation method for the generalized Pareto
// distribution", Technometrics 51 (2009)).
//
// Above a high threshold u the excesses x − u of most distributions are close to a generalized
// Pareto distribution, P(X − u > t | X > u) = (1 + k t/σ)^{−1/k}. The shape k says which moments
// exist: E|X|^r < ∞ only for r < 1/k. k < ½ is what the central limit theorem and an honest σ̂
// need; for ½ ≤ k < 1 the mean exists but not the variance, and a finite run's sample variance is
// mostly far below the spread of its estimate; for k ≥ 1 the mean itself may not exist. PSIS
// calls an estimate from S ≥ 2200 such samples unreliable above k̂ = 0.7. Bounded samples have
// k < 0.
//
// The fit (PSIS's choices): the M = ⌊min(0.2 S, 3√S)⌋ largest of S magnitudes, their excesses
// x_1 ≤ … ≤ x_M over the (M+1)-th largest; with b = −k/σ the profile log-likelihood is
// ℓ(b) = M (log(−b/k(b)) − k(b) − 1), k(b) = mean log(1 − b x_i), evaluated on the grid
//   b_j = 1/x_M + (1 − √(m/(j − ½))) / (3 x_⌊M/4+½⌋),   j = 1…m,   m = 30 + ⌊√M⌋,
// b̄ = Σ b_j exp ℓ_j / Σ exp ℓ_i (Zhang–Stephens' posterior mean), k̂ = k(b̄), then PSIS's weak
// prior: 10 pseudo-observations at ½.
//
// Only the M + 1 largest magnitudes are needed, so a sampler keeps them in LargestMagnitudes
// (memory O(√S)) and merges per-thread or per-chunk sets; the merged set is the same multiset in
// any merge order, so k̂ does not depend on the thread count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

namespace ruleta::mc {

// PSIS's threshold: k̂ at or above it, an estimate from the sample is unreliable.
inline constexpr double heavy_tail_shape = 0.7;

// M: how many of S samples form the tail.
inline std::size_t pareto_tail_count(std::uint64_t samples) {
  const double s = static_cast<double>(samples);
  return static_cast<std::size_t>(std::min(0.2 * s, 3.0 * std::sqrt(s)));
}

// The `capacity` largest |v| added (non-finite values are skipped: they have no tail to fit).
class LargestMagnitudes {
 public:
  explicit LargestMagnitudes(std::size_t capacity = 0)
      : capacity_(capacity),
        floor_(capacity == 0 ? std::numeric_limits<double>::infinity() : -1.0) {}

  // Inline fast path: once full, most values are below the smallest kept one.
  void add(double v) {
    const double a = std::abs(v);
    if (a <= floor_) return;
    insert(a);
  }
  void merge(const LargestMagnitudes& other) {
    for (double a : other.heap_) add(a);
  }
  // Ascending.
  std::vector<double> sorted() const {
    std::vector<double> v = heap_;
    std::sort(v.begin(), v.end());
    return v;
  }

 private:
  void insert(double a) {
    if (!(a < std::numeric_limits<double>::infinity()) || capacity_ == 0) return;  // NaN, ∞
    if (heap_.size() < capacity_) {
      heap_.push_back(a);
      std::push_heap(heap_.begin(), heap_.end(), std::greater<>{});
    } else {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>{});
      heap_.back() = a;
      std::push_heap(heap_.begin(), heap_.end(), std::greater<>{});
    }
    if (heap_.size() == capacity_) floor_ = heap_.front();
  }

  std::size_t capacity_;
  double floor_;              // below or at it a value is not kept: the smallest kept once full
  std::vector<double> heap_;  // min-heap
};

// k̂ from the M + 1 largest magnitudes of a sample, ascending (the first is the threshold).
// NaN with fewer than 5 positive excesses.
inline double pareto_tail_shape(std::span<const double> largest) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (largest.size() < 6) return nan;
  const double threshold = largest.front();
  std::vector<double> x;
  x.reserve(largest.size() - 1);
  for (std::size_t i = 1; i < largest.size(); ++i)
    if (largest[i] > threshold) x.push_back(largest[i] - threshold);
  const std::size_t n = x.size();
  if (n < 5) return nan;
  const double nd = static_cast<double>(n);
  const std::size_t grid = 30 + static_cast<std::size_t>(std::sqrt(nd));
  const double x_quartile = x[static_cast<std::size_t>(nd / 4.0 + 0.5) - 1];
  const double x_max = x.back();
  auto k_of = [&](double b) {
    double sum = 0.0;
    for (double xi : x) sum += std::log1p(-b * xi);
    return sum / nd;
  };
  std::vector<double> b(grid), loglik(grid);
  for (std::size_t j = 0; j < grid; ++j) {
    b[j] = 1.0 / x_max +
           (1.0 - std::sqrt(static_cast<double>(grid) / (static_cast<double>(j) + 0.5))) /
               (3.0 * x_quartile);
    const double k = k_of(b[j]);
    loglik[j] = nd * (std::log(-b[j] / k) - k - 1.0);
  }
  double b_mean = 0.0;
  for (std::size_t j = 0; j < grid; ++j) {
    double denom = 0.0;  // Σ_i exp(ℓ_i − ℓ_j) = 1 / (normalised weight of b_j)
    for (std::size_t i = 0; i < grid; ++i) denom += std::exp(loglik[i] - loglik[j]);
    b_mean += b[j] / denom;
  }
  const double k = k_of(b_mean);
  constexpr double prior_n = 10.0, prior_k = 0.5;
  return (nd * k + prior_n * prior_k) / (nd + prior_n);
}

// k̂ of a whole sample.
inline double pareto_tail_shape_of(std::span<const double> sample) {
  LargestMagnitudes top(pareto_tail_count(sample.size()) + 1);
  for (double v : sample) top.add(v);
  const auto largest = top.sorted();
  return pareto_tail_shape(largest);
}

}  // namespace ruleta::mc
