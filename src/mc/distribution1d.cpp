#include "mc/distribution1d.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mc/warps.h"  // one_minus_epsilon

namespace ruleta::mc {

namespace {

// Values must be finite and non-negative; returns their sum (throws on overflow).
double checked_sum(std::span<const double> f, const char* what) {
  if (f.empty()) throw std::invalid_argument(std::string(what) + ": needs at least one value");
  double sum = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double v = f[i];
    if (!(v >= 0.0) || std::isinf(v))
      throw std::invalid_argument(std::string(what) + ": value " + std::to_string(i) + " is " +
                                  (std::isnan(v) ? "NaN" : std::to_string(v)) +
                                  " (values must be finite and non-negative)");
    sum += v;
  }
  if (std::isinf(sum))
    throw std::invalid_argument(std::string(what) + ": the sum of the values overflows");
  return sum;
}

}  // namespace

Distribution1D::Distribution1D(std::vector<double> f, double min, double max, AllZero all_zero)
    : func_(std::move(f)), min_(min), max_(max) {
  if (!std::isfinite(min) || !std::isfinite(max) || !(min < max))
    throw std::invalid_argument(
        "Distribution1D: the interval [min, max] must be finite with min < max");
  sum_ = checked_sum(func_, "Distribution1D");
  const std::size_t n = func_.size();
  if (n >= std::size_t{0xffffffff})
    throw std::invalid_argument("Distribution1D: at most 2^32 − 2 values");
  max_below_ = std::nextafter(max_, min_);
  inv_delta_ = static_cast<double>(n) / (max_ - min_);
  delta_ = (max_ - min_) / static_cast<double>(n);
  cdf_.resize(n + 1);
  cdf_[0] = 0.0;
  if (sum_ > 0.0) {
    double partial = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      partial += func_[i];
      cdf_[i + 1] = partial / sum_;
    }
    integral_ = sum_ * ((max_ - min_) / static_cast<double>(n));
  } else {
    if (all_zero == AllZero::reject)
      throw std::invalid_argument(
          "Distribution1D: every value is zero, so there is no density to sample");
    fallback_ = true;
    for (std::size_t i = 0; i <= n; ++i) cdf_[i] = static_cast<double>(i) / static_cast<double>(n);
    integral_ = 0.0;
  }
  cdf_[n] = 1.0;
  build_guide();
}

// guide[k] = the bucket search's answer (before the clamp to n − 1) for u = k/n, k = 0..n.
void Distribution1D::build_guide() {
  const std::size_t n = func_.size();
  guide_.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k)
    guide_[k] = static_cast<std::uint32_t>(search(0, n, double(k) / double(n)));
}

// The largest j in [lo, hi] with cdf[j] ≤ u, given cdf[lo] ≤ u. Branch-free halving (the
// comparison becomes a conditional move), since u is random and a branchy search mispredicts
// half of its steps.
std::size_t Distribution1D::search(std::size_t lo, std::size_t hi, double u) const {
  const double* base = cdf_.data() + lo;
  std::size_t len = hi - lo + 1;
  while (len > 1) {
    const std::size_t half = len / 2;
    base = (base[half] <= u) ? base + half : base;
    len -= half;
  }
  return static_cast<std::size_t>(base - cdf_.data());
}

std::size_t Distribution1D::find_bucket(double u) const {
  // The largest i with cdf[i] ≤ u. It skips empty buckets (cdf[i] == cdf[i+1]): no u satisfies
  // cdf[i] ≤ u < cdf[i+1] for them. The guide table narrows the search to the buckets between
  // the answers for ⌊un⌋/n and (⌊un⌋ + 1)/n (usually one or two, so the first camera numbers
  // reach the ray without a nine-step search); where rounding puts u outside that range, the
  // whole table is searched. Either way the answer is the full search's.
  const std::size_t n = size();
  const std::size_t k = std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1);
  std::size_t lo = guide_[k], hi = guide_[k + 1];
  if (!(cdf_[lo] <= u) || (hi < n && cdf_[hi + 1] <= u)) lo = 0, hi = n;
  return std::min(search(lo, hi, u), n - 1);
}

std::size_t Distribution1D::bucket(double x) const {
  const double t = (x - min_) * inv_delta_;
  if (!(t > 0.0)) return 0;  // also NaN
  if (!(t < static_cast<double>(size()))) return size() - 1;
  return std::min(static_cast<std::size_t>(t), size() - 1);
}

double Distribution1D::pmf(std::size_t i) const {
  return fallback_ ? 1.0 / static_cast<double>(size()) : func_[i] / sum_;
}

ContinuousSample Distribution1D::sample_continuous(double u) const {
  const std::size_t i = find_bucket(u);
  const double width = cdf_[i + 1] - cdf_[i];
  const double du = width > 0.0 ? std::clamp((u - cdf_[i]) / width, 0.0, one_minus_epsilon) : 0.0;
  const double x = std::min(min_ + (static_cast<double>(i) + du) * delta_, max_below_);
  const double p = fallback_ ? inv_delta_ / static_cast<double>(size()) : func_[i] / integral_;
  return {x, p, i};
}

double Distribution1D::pdf(double x) const {
  if (!(x >= min_ && x <= max_)) return 0.0;
  if (fallback_) return inv_delta_ / static_cast<double>(size());
  return func_[bucket(x)] / integral_;
}

double Distribution1D::invert(double x) const {
  if (!(x > min_)) return 0.0;
  if (x >= max_) return one_minus_epsilon;
  const std::size_t i = bucket(x);
  const double frac = std::clamp((x - min_) * inv_delta_ - static_cast<double>(i), 0.0, 1.0);
  return std::min(cdf_[i] + frac * (cdf_[i + 1] - cdf_[i]), one_minus_epsilon);
}

DiscreteSample Distribution1D::sample_discrete(double u) const {
  const std::size_t i = find_bucket(u);
  const double width = cdf_[i + 1] - cdf_[i];
  const double remapped =
      width > 0.0 ? std::clamp((u - cdf_[i]) / width, 0.0, one_minus_epsilon) : 0.0;
  return {i, pmf(i), remapped};
}

// ---- AliasTable ---------------------------------------------------------------------------

AliasTable::AliasTable(std::span<const double> weights) {
  const double sum = checked_sum(weights, "AliasTable");
  if (!(sum > 0.0)) throw std::invalid_argument("AliasTable: every weight is zero");
  const std::size_t n = weights.size();
  bins_.resize(n);
  // Vose: q_i = n p_i; pair each q_s < 1 with some q_l ≥ 1, which gives away 1 − q_s.
  std::vector<double> q(n);
  std::vector<std::size_t> small, large;
  small.reserve(n);
  large.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    bins_[i].pmf = weights[i] / sum;
    q[i] = bins_[i].pmf * static_cast<double>(n);
    (q[i] < 1.0 ? small : large).push_back(i);
  }
  while (!small.empty() && !large.empty()) {
    const std::size_t s = small.back(), l = large.back();
    small.pop_back();
    large.pop_back();
    bins_[s].threshold = q[s];
    bins_[s].alias = l;
    q[l] = (q[l] + q[s]) - 1.0;  // (q_l + q_s) − 1 loses less than q_l − (1 − q_s)
    (q[l] < 1.0 ? small : large).push_back(l);
  }
  // Whatever is left has q = 1 up to rounding: it keeps itself.
  for (std::size_t i : large) bins_[i] = {1.0, i, bins_[i].pmf};
  for (std::size_t i : small) bins_[i] = {1.0, i, bins_[i].pmf};
}

// Bin ⌊u n⌋ and the coin u n − ⌊u n⌋, clamped before the conversion (u outside [0,1) or NaN
// would make it undefined).
AliasTable::BinCoin AliasTable::bin_and_coin(double u) const {
  const double n = static_cast<double>(bins_.size());
  const double scaled = u * n;
  const std::size_t i = scaled > 0.0 ? static_cast<std::size_t>(std::min(scaled, n - 1.0)) : 0;
  return {i, std::clamp(scaled - static_cast<double>(i), 0.0, one_minus_epsilon)};
}

AliasTable::Pick AliasTable::pick(double u) const {
  const auto [i, coin] = bin_and_coin(u);
  const std::size_t index = coin < bins_[i].threshold ? i : bins_[i].alias;
  return {index, bins_[index].pmf};
}

AliasSample AliasTable::sample(double u) const {
  const auto [i, coin] = bin_and_coin(u);
  const Bin& b = bins_[i];
  // Selects rather than branches (the coin is random). The divisor is positive on the side
  // taken: keeping needs coin < threshold, aliasing needs threshold ≤ coin < 1.
  const bool keep = coin < b.threshold;
  const std::size_t index = keep ? i : b.alias;
  const double numerator = keep ? coin : coin - b.threshold;
  const double denominator = keep ? b.threshold : 1.0 - b.threshold;
  return {index, bins_[index].pmf, std::clamp(numerator / denominator, 0.0, one_minus_epsilon)};
}

}  // namespace ruleta::mc
