#include "mc/adaptive/lattice_samples.h"

namespace ruleta::mc::vegas_detail {

void statistics_from_samples(std::span<const std::vector<LatticeSample>> samples, int slot,
                             std::vector<double>& m2, std::vector<double>& dof,
                             LatticeSampleScratch& t) {
  const std::size_t cubes = m2.size();
  t.w.assign(cubes, 0.0), t.s.assign(cubes, 0.0), t.q.assign(cubes, 0.0), t.n.assign(cubes, 0);
  for (const auto& chunk : samples)
    for (const LatticeSample& x : chunk) {
      const std::uint32_t H = x.cube[slot];
      t.w[H] += x.weight, t.s[H] += x.weight * x.value, t.q[H] += x.weight * x.value * x.value,
          ++t.n[H];
    }
  for (std::size_t H = 0; H < cubes; ++H) {
    const double centre = dof[H] > 0.0 ? m2[H] / dof[H] : 0.0;
    m2[H] = lattice_prior_dof * centre;
    dof[H] = lattice_prior_dof;
    if (t.n[H] >= 2) {
      const double mean = t.s[H] / t.w[H];
      const double nu = static_cast<double>(t.n[H] - 1);
      const double var =
          std::max(0.0, t.q[H] / t.w[H] - mean * mean) * static_cast<double>(t.n[H]) / nu;
      m2[H] += nu * var;
      dof[H] += nu;
    }
  }
}

}  // namespace ruleta::mc::vegas_detail
