// VegasGrid: the separable adaptive importance map of VEGAS (Lepage 1978; Lepage 2021 §2).
//
// Each axis j of the unit cube is cut into n increments x_{j,0} = 0 < x_{j,1} < … < x_{j,n} = 1.
// A uniform y ∈ [0,1) is mapped piecewise linearly: with t = n·y, i = ⌊t⌋,
//   x = x_i + (t − i)·Δx_i,   Δx_i = x_{i+1} − x_i,   Jacobian J_j(y) = n·Δx_i,
// so the density of x on axis j is p_j(x) = 1/(n·Δx_i) and a point has weight J = Π_j J_j.
// Sampling y uniformly and averaging f(x(y))·J(y) is unbiased for ∫f for any grid.
//
// Refinement. The training data of axis j is, per increment i, an estimate of
//   d_i = ∫_{y in increment i} (f J)² dy          (VegasTraining accumulates it)
// At the optimal separable density all d_i are equal. d is smoothed with its neighbours,
// (d_{i−1} + 6 d_i + d_{i+1})/8 (7:1 at the ends), normalised to r_i = d_i/Σd, damped
//   m_i = ((1 − r_i) / ln(1/r_i))^α                        (Lepage 1978, eq. 17)
// and new increments are placed so that each holds an equal share of Σ m_i, spreading m_i
// uniformly over old increment i. α = 0 leaves the grid unchanged; larger α adapts faster
// (and noisier). Increments never have zero width unless the data says so, and the density
// stays positive everywhere, so the estimate stays unbiased.
//
// Dead runs (Ruleta's addition). An increment whose raw training is exactly zero saw no point
// with f ≠ 0 (none that trains it: with defensive sampling, grid points where the uniform
// points own the integrand train nothing). Lepage's rule merges a run of such increments into
// one new increment together with a piece of the live neighbour, so that increment straddles
// the edge of the support: its live sliver is sampled at the dead region's tiny density, with
// weights J ≈ n·(width of the dead region) — heavy tails that grow with every refinement at
// α ≥ 1 (Genz "discontinuous").
// Instead, each maximal run of dead increments becomes exactly one new increment on its own
// outer edges, and the live runs share the other increments in proportion to their Σ m
// (largest remainder, at least one each), placed by the rule above within each run. Without
// dead increments this is Lepage's rule, bit for bit.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ruleta::mc {

// Per-axis, per-increment sums Σ w·(f J)², with w = V_h/n_h the weight of a sample drawn in
// hypercube h (so each entry estimates ∫_increment (f J)² dy). Merged in chunk order.
class VegasTraining {
 public:
  VegasTraining() = default;
  VegasTraining(std::size_t dim, std::size_t increments)
      : increments_(increments), sums_(dim * increments, 0.0) {}

  void add(std::size_t axis, std::size_t increment, double weight) {
    sums_[axis * increments_ + increment] += weight;
  }
  void merge(const VegasTraining& o) {
    if (sums_.empty()) {
      *this = o;
      return;
    }
    for (std::size_t i = 0; i < sums_.size(); ++i) sums_[i] += o.sums_[i];
  }
  // Zeroes the sums, keeping the storage (no page faults when reused across iterations).
  void reset(std::size_t dim, std::size_t increments) {
    if (increments_ != increments || sums_.size() != dim * increments) {
      *this = VegasTraining(dim, increments);
      return;
    }
    std::fill(sums_.begin(), sums_.end(), 0.0);
  }
  std::span<const double> axis(std::size_t a) const {
    return std::span<const double>(sums_).subspan(a * increments_, increments_);
  }
  std::size_t increments() const { return increments_; }
  bool empty() const { return sums_.empty(); }

 private:
  std::size_t increments_ = 0;
  std::vector<double> sums_;
};

class VegasGrid {
 public:
  // A uniform grid of `increments` equal increments per axis.
  VegasGrid(std::size_t dim, std::size_t increments);

  std::size_t dim() const { return dim_; }
  std::size_t increments() const { return increments_; }

  // Maps y ∈ [0,1) on `axis` to x; sets the increment index and multiplies `jacobian` by n·Δx.
  double map(std::size_t axis, double y, std::size_t& increment, double& jacobian) const {
    // Signed conversions: double ↔ unsigned costs a branch on x86-64.
    const auto n = static_cast<std::int64_t>(increments_);
    const double t = y * static_cast<double>(n);
    std::int64_t i = static_cast<std::int64_t>(t);
    if (i >= n) i = n - 1;
    const double* e = &edges_[axis * (increments_ + 1)];
    const double dx = e[i + 1] - e[i];
    increment = static_cast<std::size_t>(i);
    if (!uniform_[axis]) jacobian *= static_cast<double>(n) * dx;  // J = 1 exactly if uniform
    return e[i] + (t - static_cast<double>(i)) * dx;
  }

  // Density of the map on `axis` at x ∈ [0,1]: p_j(x) = 1/(n·Δx_i) for the increment holding x.
  double density(std::size_t axis, double x) const;

  // The inverse of map(): y with map(y) = x for x ∈ [0,1); sets the increment and multiplies
  // `jacobian` by n·Δx, like map(). For the density of a point drawn from somewhere else.
  double inverse(std::size_t axis, double x, std::size_t& increment, double& jacobian) const;
  // The same y when the increment holding x is known (a point this grid mapped): no search.
  double inverse_in(std::size_t axis, double x, std::size_t increment) const {
    const double* e = &edges_[axis * (increments_ + 1)];
    const double dx = e[increment + 1] - e[increment];
    const double t = dx > 0.0 ? std::clamp((x - e[increment]) / dx, 0.0, 1.0) : 0.0;
    return (static_cast<double>(increment) + t) / static_cast<double>(increments_);
  }

  // Edges x_{axis,0..n}.
  std::span<const double> edges(std::size_t axis) const {
    return std::span<const double>(edges_).subspan(axis * (increments_ + 1), increments_ + 1);
  }

  // Moves the increments toward equal shares of the damped training data (see top).
  void refine(const VegasTraining& training, double alpha);

 private:
  std::size_t dim_, increments_;
  std::vector<double> edges_;  // dim × (increments + 1)
  // Per axis: never refined, edges i/n. map() then takes J = 1 exactly, so that a constant f
  // gives the same value at every point (n·(x_{i+1} − x_i) rounds to 1 ± 2ε in some increments,
  // which would make the estimate depend on where the points fell, by ~1e-16).
  std::vector<char> uniform_;
};

}  // namespace ruleta::mc
