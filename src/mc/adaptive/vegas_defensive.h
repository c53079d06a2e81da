// Defensive sampling for VEGAS+ (VegasOptions::defensive, after Hesterberg 1995, "Weighted
// average importance sampling and defensive mixture distributions", Technometrics 37).
//
// An iteration of N_k evaluations draws n_u = λN_k of them uniformly over the box besides the
// grid's. The two point sets are combined by the maximum heuristic (Veach 1997 §9.2.1): each
// point x belongs to the set with the larger point density there,
//   ρ_grid(x) = n_h·group / (V·J(y)),   ρ_u = n_u / V_box,
// (hypercube h of y = grid⁻¹(x), V its volume, J the grid weight including V_box, `group` the
// evaluations per grid sample), and only that set's points estimate ∫f there. So
//   I_k = Σ_h V ḡ_h  +  Σ_j v_j,   v_j = f(x_j)/ρ_u if the uniform points own x_j, else 0,
//   σ_k² = Σ_h V² s_h²/n_h  +  n_u·Var(v),
// where the grid points the uniform points own count 0 in ḡ_h. Both sets decide by the same
// expression (DefensiveRule: ρ_u/ρ_grid = scale·J/n_h), so the owned regions partition the box
// and I_k is unbiased. No point weighs more than f·V_box/n_u. The uniform points train the grid
// with f²J/ρ_u = v·fJ per increment of each axis, the estimate of ∫(fJ)² dy over their region
// (the grid points give it over theirs).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "mc/accumulator.h"
#include "mc/adaptive/vegas_grid.h"
#include "mc/box.h"
#include "mc/integrand.h"
#include "mc/rng.h"

namespace ruleta::mc::vegas_detail {

// Where the uniform points own the integrand: ρ_grid < ρ_u.
struct DefensiveRule {
  double scale = 0.0;  // n_u·V / (V_box·group), so that ρ_u/ρ_grid = scale·J/n_h

  DefensiveRule(std::uint64_t n_uniform, double cube_volume, double box_volume, std::size_t group)
      : scale(static_cast<double>(n_uniform) * cube_volume /
              (box_volume * static_cast<double>(group))) {}

  bool uniform_owns(double jacobian, std::uint64_t n_h) const {
    return scale * jacobian / static_cast<double>(n_h) > 1.0;
  }
};

// Points [begin, end) of the n_uniform defensive points of an iteration, drawn from `rng`:
// the sums of their values v, and (when `train` is given) their training data. `count` holds
// the grid samples n_h per hypercube of the iteration's lattice (`strata` per axis).
template <AnyIntegrand F>
Accumulator defensive_points(const F& f, const Box& box, const VegasGrid& grid, std::size_t strata,
                             std::span<const std::uint64_t> count, const DefensiveRule& rule,
                             std::uint64_t n_uniform, std::uint64_t begin, std::uint64_t end,
                             RandomStream& rng, VegasTraining* train) {
  const std::size_t d = box.dim();
  const double box_volume = box.volume();
  const double inv_rho_uniform = box_volume / static_cast<double>(n_uniform);
  constexpr std::size_t block = 128;
  std::vector<double> xs(block * d), values(block), jac(block);
  std::vector<std::uint32_t> bins(block * d);
  std::vector<std::uint64_t> cube(block);
  Accumulator acc;
  for (std::uint64_t first = begin; first < end; first += block) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(block, end - first));
    for (std::size_t q = 0; q < n; ++q) {
      double j = box_volume;
      std::uint64_t h = 0, scale = 1;
      for (std::size_t a = 0; a < d; ++a) {
        const double u = rng.uniform();
        xs[q * d + a] = box.lower(a) + box.width(a) * u;
        std::size_t bin;
        const double y = grid.inverse(a, u, bin, j);
        bins[q * d + a] = static_cast<std::uint32_t>(bin);
        h += scale * std::min<std::uint64_t>(
                         static_cast<std::uint64_t>(y * static_cast<double>(strata)), strata - 1);
        scale *= strata;
      }
      jac[q] = j;
      cube[q] = h;
    }
    if constexpr (Integrand<F>) {
      for (std::size_t q = 0; q < n; ++q)
        values[q] = static_cast<double>(f(std::span<const double>(&xs[q * d], d)));
    } else {
      evaluate_block(f, d, std::span<const double>(xs.data(), n * d),
                     std::span<double>(values.data(), n));
    }
    for (std::size_t q = 0; q < n; ++q) {
      const double v =
          rule.uniform_owns(jac[q], count[cube[q]]) ? values[q] * inv_rho_uniform : 0.0;
      acc.add(v);
      if (train) {
        const double t = v * values[q] * jac[q];
        for (std::size_t a = 0; a < d; ++a) train->add(a, bins[q * d + a], t);
      }
    }
  }
  return acc;
}

}  // namespace ruleta::mc::vegas_detail
