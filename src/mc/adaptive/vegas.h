// VEGAS and VEGAS+: adaptive importance sampling on a separable grid (Lepage 1978, "A new
// algorithm for adaptive multidimensional integration", J. Comput. Phys. 27, 192), plus
// adaptive stratified sampling over hypercubes (Lepage 2021, "Adaptive multidimensional
// integration: vegas enhanced", J. Comput. Phys. 439, 110386). docs/adaptive.md is the
// reference; this file is the schedule driver, the pieces are
//   vegas_options.h    VegasOptions
//   vegas_plan.h       the schedule: iterations, warm-up, evaluations and lattices per iteration
//   vegas_grid.h       the adaptive map y → x and its refinement (VegasGrid, VegasTraining)
//   vegas_lattice.h    the stratification lattice and its policies (allocation, coarsening,
//                      hold, lattice_samples.h)
//   vegas_kernel.h     the sampling kernel: one chunk of hypercubes, point or batched integrand
//   vegas_defensive.h  defensive sampling: the uniform share of an iteration
//   vegas_fallback.h   the uniform fallback: the test and the uniform iteration
//   adaptive_result.h  AdaptiveResult and the combination of the kept iterations
//
// One iteration k with N_k evaluations: the lattice allocates the S_k = (N_k − n_uniform)/2
// samples (antithetic pairs) over its hypercubes; the kernel samples them chunk by chunk,
// training the grid; the defensive points, if any, are drawn in chunks of their own; then
//   I_k = Σ_h V ḡ_h (+ the defensive points' Σ v_j),   σ_k² = Σ_h V² s_h²/n_h (+ n_u·Var(v)),
// the lattice pools the cube statistics for the next allocation and chooses the next lattice,
// and the grid is refined from the training, damped by α. After a kept iteration (not the
// last) the fallback test may replace the rest of the run by one uniform iteration. The kept
// iterations are combined by combine_iterations (adaptive_result.h).
//
// Determinism: chunk c of iteration k draws from RandomStream(seed, hash_combine(k, c)), the
// defensive chunks from RandomStream(seed, hash_combine(hash_combine(k, ~0), c)); the partials
// are merged in chunk order, so the result is bit-identical for any number of threads.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "mc/accumulator.h"
#include "mc/adaptive/adaptive_result.h"
#include "mc/adaptive/vegas_defensive.h"
#include "mc/adaptive/vegas_fallback.h"
#include "mc/adaptive/vegas_grid.h"
#include "mc/adaptive/vegas_kernel.h"
#include "mc/adaptive/vegas_lattice.h"
#include "mc/adaptive/vegas_options.h"
#include "mc/adaptive/vegas_plan.h"
#include "mc/box.h"
#include "mc/integrand.h"
#include "mc/parallel.h"
#include "mc/rng.h"

namespace ruleta::mc {

namespace vegas_detail {

// Storage of one vegas() call, reused by the next call on the same thread so that repeated
// calls do not fault fresh pages in (several MB at 10⁶ evaluations). A nested call — an
// integrand that itself calls vegas — gets a fresh one.
struct Workspace {
  LatticeStorage lattice;
  std::vector<VegasTraining> training;  // per chunk
  bool busy = false;
};

// The calling thread's workspace for the duration of one call.
class WorkspaceLease {
 public:
  WorkspaceLease();
  ~WorkspaceLease();
  WorkspaceLease(const WorkspaceLease&) = delete;
  WorkspaceLease& operator=(const WorkspaceLease&) = delete;

 private:
  Workspace fresh_;

 public:
  Workspace& workspace;
};

// The defensive points of iteration k (vegas_defensive.h), in chunks of their own; their
// training goes to training[first_training + c].
template <AnyIntegrand F>
void sample_defensive(const F& f, const IterationSetup& s, const VegasOptions& opt,
                      std::size_t increments, int k, std::vector<VegasTraining>& training,
                      std::uint64_t first_training, IterationSums& sums) {
  const std::uint64_t n_uniform = s.n_uniform;
  const std::uint64_t chunks = (n_uniform + opt.chunk - 1) / opt.chunk;
  std::vector<Accumulator> stat(chunks);
  parallel_for_index(chunks, opt.threads, [&](std::uint64_t c) {
    RandomStream rng(opt.seed, hash_combine(hash_combine(static_cast<std::uint64_t>(k), ~0ull), c));
    VegasTraining& train = training[first_training + c];
    if (s.train_grid) train.reset(s.box.dim(), increments);
    const std::uint64_t begin = c * opt.chunk, end = std::min(n_uniform, begin + opt.chunk);
    stat[c] = defensive_points(f, s.box, s.grid, s.lattice.strata(), s.lattice.count(), s.defensive,
                               n_uniform, begin, end, rng, s.train_grid ? &train : nullptr);
  });
  if (n_uniform == 0) return;
  Accumulator all;
  for (const auto& a : stat) all.merge(a);
  sums.value += static_cast<double>(n_uniform) * all.mean();
  const double a = static_cast<double>(n_uniform) * all.variance();
  sums.variance += a;
  if (n_uniform > 1) sums.a2_over_dof += a * a / static_cast<double>(n_uniform - 1);
}

}  // namespace vegas_detail

// VEGAS+ (β > 0, the default) or classic VEGAS (β = 0) estimate of ∫_box f.
// `trained`, when given, is the grid to start from (a grid trained on a similar integrand;
// its increments override opt.increments) and receives the final grid.
template <AnyIntegrand F>
AdaptiveResult vegas(F&& f, const Box& box, const VegasOptions& options,
                     VegasGrid* trained = nullptr) {
  using namespace vegas_detail;
  const std::size_t d = box.dim();
  const VegasOptions opt = resolve_schedule(options, d);
  Plan p = plan(opt, d);
  if (trained) {
    if (trained->dim() != d)
      throw std::invalid_argument("vegas: the starting grid has dimension " +
                                  std::to_string(trained->dim()) + ", the box " +
                                  std::to_string(d));
    p.increments = trained->increments();
    if (opt.hypercubes_per_axis == 0) align_strata(p, d);
  }
  Stopwatch clock;
  VegasGrid grid = trained ? *trained : VegasGrid(d, p.increments);
  WorkspaceLease lease;
  Workspace& ws = lease.workspace;
  VegasLattice lattice(opt, p, d, ws.lattice);
  std::vector<VegasTraining>& training = ws.training;
  VegasTraining total;
  const std::size_t group = opt.antithetic ? 2 : 1;  // evaluations per sample
  AdaptiveResult result;
  result.warmup_iterations = opt.warmup;
  const bool may_fall_back = opt.fallback && opt.defensive == 0.0;
  int iterations_run = opt.iterations;
  for (int k = 0; k < opt.iterations; ++k) {
    const std::uint64_t neval = p.evaluations[static_cast<std::size_t>(k)];
    const std::uint64_t n_uniform = p.uniform[static_cast<std::size_t>(k)];
    lattice.begin(k, (neval - n_uniform) / group, group, opt.chunk);
    const std::uint64_t nh = lattice.cubes();
    const double cube_volume = 1.0 / static_cast<double>(nh);
    // The grid is refined after every iteration but the last: the last one needs no training.
    const IterationSetup setup{box,
                               grid,
                               lattice,
                               group,
                               box.volume(),
                               n_uniform,
                               DefensiveRule(n_uniform, cube_volume, box.volume(), group),
                               k + 1 < opt.iterations && opt.alpha > 0.0};
    const std::uint64_t chunks = lattice.chunks();
    const std::uint64_t uniform_chunks = (n_uniform + opt.chunk - 1) / opt.chunk;
    // reused across iterations; the uniform chunks' training follows the grid chunks'
    if (training.size() < chunks + uniform_chunks) training.resize(chunks + uniform_chunks);
    std::vector<double> chunk_second(chunks, 0.0);  // Σ w·f·g per chunk (V_plain)
    parallel_for_index(chunks, opt.threads, [&](std::uint64_t c) {
      VegasTraining& train = training[c];
      if (setup.train_grid) train.reset(d, p.increments);
      chunk_second[c] = ChunkSampler<std::remove_cvref_t<F>>(f, setup, c, train)
                            .run(opt.seed, hash_combine(static_cast<std::uint64_t>(k), c));
    });
    IterationSums sums;
    sample_defensive(f, setup, opt, p.increments, k, training, chunks, sums);
    const double gain = lattice.finish(k, sums);
    // Nothing to learn: when Σ_h V²s_h²/n_h ≤ (ε·Σ_h V|ḡ_h|)² the iteration is exact up to
    // rounding — f·J constant in every cube (a constant f on the unrefined grid), or linear in
    // every cube, which the antithetic pairs integrate exactly (1-D product 2x at 3333 calls:
    // σ̂ = 2e-18). No map improves on the current one, and a refinement would only follow the
    // noise in the samples per increment (a constant f in 2-D at 1000 calls: a refined grid
    // gives σ̂ ≈ 3e-4 about 1, and the fallback picks plain Monte Carlo in some runs only, with
    // 0 ± 0). The grid is kept.
    const double rounding = std::numeric_limits<double>::epsilon() * sums.magnitude;
    const bool exact = sums.variance <= rounding * rounding;
    double second = 0.0;  // estimate of ∫ f² dx over the grid points' region
    for (double m : chunk_second) second += m;
    result.per_iteration.push_back(
        {sums.value, std::sqrt(sums.variance), (neval - n_uniform) / group * group + n_uniform,
         k<opt.warmup, nh, gain, sums.a2_over_dof> 0.0
             ? sums.variance * sums.variance / sums.a2_over_dof
             : std::numeric_limits<double>::infinity(),
         n_uniform == 0 ? std::max(box.volume() * second - sums.value * sums.value, 0.0) : 0.0});

    if (setup.train_grid && !exact) {
      total.reset(d, p.increments);
      for (std::uint64_t c = 0; c < chunks + uniform_chunks; ++c) total.merge(training[c]);
      grid.refine(total, opt.alpha);
    }
    if (may_fall_back && k >= opt.warmup && k + 1 < opt.iterations &&
        adaptation_fails(result.per_iteration.back())) {
      // The rest of the budget: one uniform iteration (vegas_fallback.h); the adapted ones are
      // discarded.
      for (auto& it : result.per_iteration) it.warmup = true;
      std::uint64_t n = 0;
      for (std::size_t j = static_cast<std::size_t>(k) + 1; j < p.evaluations.size(); ++j)
        n += p.evaluations[j];
      const std::size_t strata_u =
          automatic_strata(n, static_cast<double>(fallback_points_per_cube), d);
      result.per_iteration.push_back(uniform_iteration(f, box, n, strata_u, opt.seed,
                                                       static_cast<std::uint64_t>(k) + 1,
                                                       opt.threads, opt.chunk));
      result.uniform_fallback = true;
      iterations_run = k + 2;
      break;
    }
  }
  result.iterations = iterations_run;
  if (trained) *trained = grid;
  lattice.release_records();
  combine_iterations(result, opt.weighting);
  result.estimate.seconds = clock.seconds();
  return result;
}

}  // namespace ruleta::mc
