// The hypercube statistics of VEGAS+'s next lattice, estimated from the current iteration's
// samples (used when the lattice changes after a coarse iteration; vegas_lattice.h).
//
// VEGAS+ allocates samples by the pooled within-cube variances of past iterations. When the
// next iteration has another lattice, the default is the centre rule: each new cube inherits
// the statistics of the old cube holding its centre. That is a fine prior when the variance is
// spread evenly, but not after a coarse iteration — the adaptive lattice coarsens exactly when
// the variance is concentrated (Neyman gain above redistribution_gain). Refining then spreads a
// peak's variance over every new cube whose centre lies in the peak's old cube: from M = 2 to 3
// at d = 8, 2⁸ cubes for one peak, each with the old cube's full degrees of freedom.
// Test Vegas.LatticeChangeKeepsTheAllocationOnThePeaks: on `corners`' shape (d = 8, N = 10⁶,
// 3 warm-up iterations) the first iteration on the new lattice has 1.9–2.4× the per-evaluation
// variance of the last one on the old lattice, 85–164× with the centre rule alone.
//
// The estimate. During the coarse iteration every sample records its cube H on the candidate
// next lattices, its value g (the pair mean) and its inverse density w = V_h/n_h in y (samples
// are uniform within old cube h, n_h of them). A new cube's variance under uniform sampling is
// the weighted sample variance
//   s²_H = n_H/(n_H − 1) · (Σ w g² / Σ w − (Σ w g / Σ w)²)
// with n_H − 1 degrees of freedom, shrunk toward the centre rule's variance s²_c by a prior
// worth κ = lattice_prior_dof degrees of freedom:
//   m2_H = (n_H − 1)·s²_H + κ·s²_c,    dof_H = (n_H − 1) + κ
// (cubes with fewer than two samples keep s²_c, at κ degrees of freedom).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "mc/adaptive/vegas_grid.h"
#include "mc/box.h"

namespace ruleta::mc::vegas_detail {

// One sample as seen from the two candidate next lattices (fine, coarse).
struct LatticeSample {
  std::uint32_t cube[2];
  double value, weight;
};

// At most this many samples are recorded per iteration (24 bytes each); beyond, the centre rule.
inline constexpr std::uint64_t max_lattice_samples = std::uint64_t(1) << 21;
inline constexpr double lattice_prior_dof = 16.0;
inline constexpr std::size_t max_recorded_dim = 64;

// The candidate next lattices a coarse iteration records its samples on: M per slot (0: not
// recorded, the lattice the iteration already uses) and the mixed-radix strides of a cube index.
struct LatticeRecording {
  std::size_t strata[2] = {0, 0};
  std::uint64_t stride[2][max_recorded_dim] = {};

  bool active() const { return strata[0] > 0 || strata[1] > 0; }

  // The sample whose first point is x (in the box), drawn in grid increments `bins`: its y,
  // recovered by the grid's inverse within those increments, gives its cube on each lattice.
  LatticeSample record(const VegasGrid& grid, const Box& box, const double* x,
                       const std::uint32_t* bins, double value, double weight) const {
    LatticeSample rec{{0, 0}, value, weight};
    for (std::size_t a = 0; a < box.dim(); ++a) {
      const double y = grid.inverse_in(a, (x[a] - box.lower(a)) / box.width(a), bins[a]);
      for (int r = 0; r < 2; ++r)
        if (strata[r] > 0) {
          const auto digit =
              std::min(strata[r] - 1, static_cast<std::size_t>(y * static_cast<double>(strata[r])));
          rec.cube[r] += static_cast<std::uint32_t>(digit * stride[r][a]);
        }
    }
    return rec;
  }
};

struct LatticeSampleScratch {
  std::vector<double> w, s, q;
  std::vector<std::uint64_t> n;
};

// samples: per chunk, in order; slot: 0 or 1, which recorded lattice; m2/dof: the centre rule's
// statistics on the new lattice in, the estimate above out.
void statistics_from_samples(std::span<const std::vector<LatticeSample>> samples, int slot,
                             std::vector<double>& m2, std::vector<double>& dof,
                             LatticeSampleScratch& t);

}  // namespace ruleta::mc::vegas_detail
