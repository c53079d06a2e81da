#include "mc/adaptive/vegas_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ruleta::mc {

VegasGrid::VegasGrid(std::size_t dim, std::size_t increments)
    : dim_(dim), increments_(increments), edges_(dim * (increments + 1)) {
  if (dim == 0) throw std::invalid_argument("vegas grid: dimension must be at least 1");
  if (increments == 0) throw std::invalid_argument("vegas grid: need at least one increment");
  for (std::size_t a = 0; a < dim; ++a)
    for (std::size_t i = 0; i <= increments; ++i)
      edges_[a * (increments + 1) + i] = static_cast<double>(i) / static_cast<double>(increments);
}

double VegasGrid::density(std::size_t axis, double x) const {
  const auto e = edges(axis);
  auto it = std::upper_bound(e.begin(), e.end(), x);
  std::size_t i = it == e.begin() ? 0 : static_cast<std::size_t>(it - e.begin()) - 1;
  if (i >= increments_) i = increments_ - 1;
  const double dx = e[i + 1] - e[i];
  return dx > 0.0 ? 1.0 / (static_cast<double>(increments_) * dx) : 0.0;
}

double VegasGrid::inverse(std::size_t axis, double x, std::size_t& increment, double& jacobian) const {
  const auto e = edges(axis);
  // The increment i with x_i ≤ x < x_{i+1}; zero-width increments are never chosen.
  auto it = std::upper_bound(e.begin() + 1, e.end() - 1, x);
  const auto i = static_cast<std::size_t>(it - e.begin()) - 1;
  const double dx = e[i + 1] - e[i];
  increment = i;
  jacobian *= static_cast<double>(increments_) * dx;
  const double t = dx > 0.0 ? std::clamp((x - e[i]) / dx, 0.0, 1.0) : 0.0;
  return (static_cast<double>(i) + t) / static_cast<double>(increments_);
}

void VegasGrid::refine(const VegasTraining& training, double alpha) {
  if (training.empty() || training.increments() != increments_)
    throw std::invalid_argument("vegas grid: training data does not match the grid");
  const std::size_t n = increments_;
  if (n < 2) return;
  std::vector<double> d(n), m(n), fresh(n + 1);
  for (std::size_t a = 0; a < dim_; ++a) {
    const auto raw = training.axis(a);
    // Smoothing with the neighbours (Lepage 1978): damps the noise of sparse increments.
    d[0] = (7.0 * raw[0] + raw[1]) / 8.0;
    d[n - 1] = (raw[n - 2] + 7.0 * raw[n - 1]) / 8.0;
    for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (raw[i - 1] + 6.0 * raw[i] + raw[i + 1]) / 8.0;
    double sum = 0.0;
    for (double v : d) sum += v;
    if (!(sum > 0.0) || !std::isfinite(sum)) continue;  // no information on this axis
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = d[i] / sum;
      double w;
      if (r <= 0.0) w = 0.0;
      else if (r >= 1.0 - 1e-12) w = 1.0;
      else w = std::pow((1.0 - r) / -std::log(r), alpha);
      m[i] = w;
      total += w;
    }
    if (!(total > 0.0)) continue;
    double* e = &edges_[a * (n + 1)];
    const double share = total / static_cast<double>(n);
    fresh[0] = 0.0;
    fresh[n] = 1.0;
    double acc = 0.0;  // Σ m over the old increments passed so far
    std::size_t i = 0;
    for (std::size_t k = 1; k < n; ++k) {
      const double target = share * static_cast<double>(k);
      while (i < n - 1 && acc + m[i] < target) acc += m[i++];
      const double frac = m[i] > 0.0 ? std::clamp((target - acc) / m[i], 0.0, 1.0) : 1.0;
      fresh[k] = e[i] + frac * (e[i + 1] - e[i]);
    }
    for (std::size_t k = 1; k < n; ++k) fresh[k] = std::max(fresh[k], fresh[k - 1]);
    std::copy(fresh.begin(), fresh.end(), e);
  }
}

}  // namespace ruleta::mc
