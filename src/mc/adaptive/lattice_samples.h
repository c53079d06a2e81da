// The hypercube statistics of VEGAS+'s next lattice, estimated from the current iteration's
// samples (used when the lattice changes after a coarse iteration; vegas.h).
//
// VEGAS+ allocates samples by the pooled within-cube variances of past iterations. When the
// next iteration has another lattice, the default is the centre rule: each new cube inherits
// the statistics of the old cube holding its centre. That is a fine prior when the variance is
// spread evenly, but not after a coarse iteration — the adaptive lattice coarsens exactly when
// the variance is concentrated (Neyman gain above redistribution_gain). Refining then spreads a
// peak's variance over every new cube whose centre lies in the peak's old cube: from M = 2 to 3
// at d = 8, 2⁸ cubes for one peak, each with the old cube's full degrees of freedom. Measured on
// `corners`' shape (d = 8, N = 10⁶, 3 warm-up iterations; Vegas.LatticeChangeKeepsTheAllocation…):
// the first iteration on the new lattice had 85–164× the per-evaluation variance of the last
// one on the old lattice, against 1.9–2.4× with the estimate below.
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

namespace ruleta::mc::vegas_detail {

// One sample as seen from the two candidate next lattices (fine, coarse).
struct LatticeSample {
  std::uint32_t cube[2];
  double value, weight;
};

// At most this many samples are recorded per iteration (24 bytes each); beyond, the centre rule.
inline constexpr std::uint64_t max_lattice_samples = std::uint64_t(1) << 21;
inline constexpr double lattice_prior_dof = 16.0;

struct LatticeSampleScratch {
  std::vector<double> w, s, q;
  std::vector<std::uint64_t> n;
};

// samples: per chunk, in order; slot: 0 or 1, which recorded lattice; m2/dof: the centre rule's
// statistics on the new lattice in, the estimate above out.
inline void statistics_from_samples(std::span<const std::vector<LatticeSample>> samples, int slot,
                                    std::vector<double>& m2, std::vector<double>& dof, LatticeSampleScratch& t) {
  const std::size_t cubes = m2.size();
  t.w.assign(cubes, 0.0), t.s.assign(cubes, 0.0), t.q.assign(cubes, 0.0), t.n.assign(cubes, 0);
  for (const auto& chunk : samples)
    for (const LatticeSample& x : chunk) {
      const std::uint32_t H = x.cube[slot];
      t.w[H] += x.weight, t.s[H] += x.weight * x.value, t.q[H] += x.weight * x.value * x.value, ++t.n[H];
    }
  for (std::size_t H = 0; H < cubes; ++H) {
    const double centre = dof[H] > 0.0 ? m2[H] / dof[H] : 0.0;
    m2[H] = lattice_prior_dof * centre;
    dof[H] = lattice_prior_dof;
    if (t.n[H] >= 2) {
      const double mean = t.s[H] / t.w[H];
      const double nu = static_cast<double>(t.n[H] - 1);
      const double var = std::max(0.0, t.q[H] / t.w[H] - mean * mean) * static_cast<double>(t.n[H]) / nu;
      m2[H] += nu * var;
      dof[H] += nu;
    }
  }
}

}  // namespace ruleta::mc::vegas_detail
