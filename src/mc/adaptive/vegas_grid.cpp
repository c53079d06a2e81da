#include "mc/adaptive/vegas_grid.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ruleta::mc {

VegasGrid::VegasGrid(std::size_t dim, std::size_t increments)
    : dim_(dim), increments_(increments), edges_(dim * (increments + 1)), uniform_(dim, 1) {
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
  if (uniform_[axis]) return 1.0;
  const double dx = e[i + 1] - e[i];
  return dx > 0.0 ? 1.0 / (static_cast<double>(increments_) * dx) : 0.0;
}

double VegasGrid::inverse(std::size_t axis, double x, std::size_t& increment,
                          double& jacobian) const {
  const auto e = edges(axis);
  // The increment i with x_i ≤ x < x_{i+1}; zero-width increments are never chosen.
  auto it = std::upper_bound(e.begin() + 1, e.end() - 1, x);
  const auto i = static_cast<std::size_t>(it - e.begin()) - 1;
  increment = i;
  if (!uniform_[axis]) jacobian *= static_cast<double>(increments_) * (e[i + 1] - e[i]);
  return inverse_in(axis, x, i);
}

namespace {

// A maximal run [begin, end) of old increments that are all dead (their training is exactly
// zero; see vegas_grid.h) or all live; `share` new increments go to it.
struct Run {
  std::size_t begin, end;
  bool dead;
  double mass;  // Σ m over the run (0 for a dead run)
  std::size_t share;
};

// Runs of one axis, and their shares of the n new increments: one per dead run, the rest to the
// live runs in proportion to their mass (largest remainder, at least one each; there are at
// most n runs, so this always fits).
void share_increments(std::span<const double> raw, std::span<const double> m,
                      std::vector<Run>& runs) {
  const std::size_t n = raw.size();
  runs.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const bool dead = raw[i] == 0.0;
    if (runs.empty() || runs.back().dead != dead)
      runs.push_back({i, i + 1, dead, 0.0, 0});
    else
      runs.back().end = i + 1;
    if (!dead) runs.back().mass += m[i];
  }
  std::size_t dead_runs = 0;
  double live_mass = 0.0;
  for (const Run& r : runs) {
    dead_runs += r.dead ? 1 : 0;
    live_mass += r.mass;
  }
  const std::size_t live_increments = n - dead_runs;
  std::size_t given = 0;
  std::vector<std::pair<double, std::size_t>> remainder;  // (fractional part, run)
  for (std::size_t j = 0; j < runs.size(); ++j) {
    Run& r = runs[j];
    if (r.dead) {
      r.share = 1;
      continue;
    }
    const double exact = r.mass / live_mass * static_cast<double>(live_increments);
    r.share = std::max<std::size_t>(1, static_cast<std::size_t>(exact));
    given += r.share;
    remainder.push_back({exact - std::floor(exact), j});
  }
  std::stable_sort(remainder.begin(), remainder.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  for (std::size_t q = 0; given < live_increments; q = (q + 1) % remainder.size(), ++given)
    ++runs[remainder[q].second].share;
  while (given > live_increments) {  // the "at least one" rounded some runs up
    Run* widest = nullptr;
    for (Run& r : runs)
      if (!r.dead && r.share > 1 && (!widest || r.share > widest->share)) widest = &r;
    --widest->share;
    --given;
  }
}

}  // namespace

void VegasGrid::refine(const VegasTraining& training, double alpha) {
  if (training.empty() || training.increments() != increments_)
    throw std::invalid_argument("vegas grid: training data does not match the grid");
  const std::size_t n = increments_;
  if (n < 2) return;
  std::vector<double> d(n), m(n), fresh(n + 1);
  std::vector<Run> runs;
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
      if (r <= 0.0)
        w = 0.0;
      else if (r >= 1.0 - 1e-12)
        w = 1.0;
      else
        w = std::pow((1.0 - r) / -std::log(r), alpha);
      m[i] = w;
      total += w;
    }
    if (!(total > 0.0)) continue;
    share_increments(raw, m, runs);
    double* e = &edges_[a * (n + 1)];
    // Each run keeps its outer edges; inside a live run the new edges cut Σ m into equal shares
    // (m_i spread uniformly over old increment i); a dead run becomes a single increment.
    std::size_t out = 0;
    fresh[0] = 0.0;
    for (const Run& r : runs) {
      if (!r.dead) {
        const double share = r.mass / static_cast<double>(r.share);
        double acc = 0.0;  // Σ m over the old increments of the run passed so far
        std::size_t i = r.begin;
        for (std::size_t k = 1; k < r.share; ++k) {
          const double target = share * static_cast<double>(k);
          while (i < r.end - 1 && acc + m[i] < target) acc += m[i++];
          const double frac = m[i] > 0.0 ? std::clamp((target - acc) / m[i], 0.0, 1.0) : 1.0;
          fresh[++out] = e[i] + frac * (e[i + 1] - e[i]);
        }
      }
      fresh[++out] = e[r.end];
    }
    fresh[n] = 1.0;
    for (std::size_t k = 1; k < n; ++k) fresh[k] = std::max(fresh[k], fresh[k - 1]);
    std::copy(fresh.begin(), fresh.end(), e);
    uniform_[a] = 0;
  }
}

}  // namespace ruleta::mc
