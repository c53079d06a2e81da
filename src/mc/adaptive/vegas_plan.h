// The plan of a VEGAS+ run (vegas.h): how many iterations, how many of them warm up, and per
// iteration its evaluations, its defensive share and its two candidate lattices.
//
// Schedule: the `warmup` first iterations share `warmup_share` (10 %) of the evaluations and
// only adapt; the other iterations share the rest, each `growth` times the one before (default
// 1: evenly). Each iteration's count is the difference of rounded cumulative shares, so the
// counts sum to VegasOptions::evaluations exactly.
//
// The automatic schedule (resolve_schedule): 3 main iterations. 1 warm-up, unless the main
// iterations' lattice is coarse — M ≤ coarse_lattice_strata hypercubes per axis (d = 8 below
// N ≈ 5·10⁶, d = 6 below 2·10⁵; d ≤ 4 only where the share affords one warm-up anyway). There
// stratification cancels little of the grid's mismatch with f, so the grid must converge
// before the kept iterations: as many warm-ups, up to 3, as leave every refinement
// ≥ warmup_samples_per_increment evaluations per grid increment (fewer leave histogram noise in
// the grid that later refinements do not remove). With an explicit iteration count K the
// lattice is judged at K − 1 main iterations, i.e. as with the one default warm-up, and W is
// capped at K − 1: judging it at K − W instead has no fixed point in places (d = 6, N = 3·10⁵,
// K = 6: M = 4 with one warm-up, M = 5 with the three that affords). What the extra warm-ups
// buy: docs/adaptive-measurements.md, "What each VEGAS+ policy buys", row `warmups`.
//
// Lattices: iteration k with S_k samples (pairs when antithetic) uses M = ⌊(S_k/ν)^{1/d}⌋
// hypercubes per axis (the fine lattice) or ⌊(S_k/2ν)^{1/d}⌋ (the coarse one); which one,
// the lattice decides (vegas_lattice.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mc/adaptive/vegas_options.h"

namespace ruleta::mc::vegas_detail {

inline constexpr std::uint64_t min_per_hypercube = 2;  // for a variance estimate
inline constexpr std::uint64_t max_hypercubes = 1u << 20;
// Automatic increments per axis: c·N_main^{1/3}, clamped to [20, 1000]. The grid is a histogram
// estimate of the optimal density, and N^{1/3} bins is Scott's rule for a histogram of N samples
// (bias² ∝ h², variance ∝ 1/(N h)). More increments leave each one few samples, so their
// widths — and the Jacobian, piecewise constant per increment — jitter from increment to
// increment; that jitter does not shrink with the hypercube side and is a variance floor for
// stratified antithetic sampling. c = 1.4 gives 20 at N_main = 3000, 43 at 3·10⁴, 94 at 3·10⁵.
inline constexpr double increments_per_cbrt = 1.4;
inline constexpr std::size_t coarse_lattice_strata = 4;
inline constexpr double warmup_samples_per_increment = 50.0;
inline constexpr int automatic_main_iterations = 3;
inline constexpr int max_automatic_warmup = 3;

// base^e, or cap + 1 once it exceeds cap.
std::uint64_t ipow(std::uint64_t base, std::size_t e, std::uint64_t cap);

// M = ⌊(n/ν)^{1/d}⌋ hypercubes per axis for n samples, ν per hypercube on average, within the
// limits (≥ 2 samples per hypercube, at most max_hypercubes).
std::size_t automatic_strata(std::uint64_t n, double nu, std::size_t dim);

// Automatic increments per axis for main iterations of n_main evaluations.
std::size_t automatic_increments(std::uint64_t n_main);

// The options with automatic iterations / warm-up replaced by the schedule rule's (see top).
VegasOptions resolve_schedule(VegasOptions o, std::size_t dim);

// The schedule: evaluations and hypercubes per axis of every iteration, and the increments.
struct Plan {
  std::vector<std::uint64_t> evaluations;  // per iteration; they sum to opt.evaluations
  std::vector<std::uint64_t> uniform;      // of which drawn uniformly (VegasOptions::defensive)
  std::vector<std::size_t> strata;         // M per iteration
  std::vector<std::size_t> coarse_strata;  // M per iteration with 2ν samples per hypercube
  std::size_t increments = 1;
};

// Validates the options (std::invalid_argument with the offending value) and plans the run.
Plan plan(const VegasOptions& options, std::size_t dim);

// Automatic lattices whose cubes mostly lie inside one grid increment per axis — M ≥ n
// hypercubes per axis (n = p.increments) and at most a quarter of the cubes holding an edge,
// 1 − (1 − (n−1)/M)^d ≤ ¼ (d = 1 when M ≥ 4(n−1), d = 2 when M ≥ 7.5(n−1); the 1-D product at
// 3333 calls: M = 250, n = 20) — are cut to M = ⌊M/n⌋·n, so that no hypercube straddles a grid
// edge: in y-space increment i is [i/n, (i+1)/n) and the Jacobian is constant on it. Unaligned,
// f·J is smooth in all but the few cubes holding an edge, where J jumps; antithetic pairs
// cancel the smooth part, so the iteration's variance sits in those few cubes of 2 samples
// each, and σ_k rests on a handful of degrees of freedom (1-D product 2x at 3333 calls:
// ν_k ≈ 1.3–2.5, σ̂ 130× below the spread over seeds). Aligned, f·J is smooth in every cube.
// Where most cubes hold an edge anyway (d ≥ 2 at the budgets of bench/adaptive_compare) the
// variance is spread already, and cutting M would cost stratification.
void align_strata(Plan& p, std::size_t dim);

}  // namespace ruleta::mc::vegas_detail
