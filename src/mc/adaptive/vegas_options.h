// VegasOptions: the parameters of vegas() (vegas.h). docs/adaptive.md has the table of
// defaults and, per policy, the benchmark row that shows what it buys.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mc/adaptive/adaptive_result.h"

namespace ruleta::mc {

// VegasOptions::iterations / warmup: chosen by the schedule rule (vegas_detail::resolve_schedule).
inline constexpr int automatic_schedule = -1;

struct VegasOptions {
  std::uint64_t evaluations = 1'000'000;  // total integrand calls, warm-up included
  int iterations = automatic_schedule;    // total, warm-up included; automatic: warm-up + 3
  int warmup = automatic_schedule;        // first iterations that only adapt (discarded);
                                          // automatic: 1 to 3 (vegas_detail::resolve_schedule)
  double warmup_share = 0.1;              // of the evaluations, split evenly over the warm-up
  double growth = 1.0;         // evaluations of a main iteration ÷ the previous one's (> 0)
  double alpha = 0.5;          // grid damping α ≥ 0 (0: no grid adaptation)
  double beta = 0.75;          // stratification damping β ∈ [0,1] (0: classic VEGAS)
  std::size_t increments = 0;  // per axis; 0 = clamp(1.4·N_main^{1/3}, 20, 1000)
  std::size_t hypercubes_per_axis = 0;  // M; 0 = ⌊(S_k/ν)^{1/d}⌋ per iteration (S_k samples)
  double evaluations_per_hypercube = 2.0;  // ν: samples per hypercube for the automatic M (≥ 2)
  // Adaptive lattice (VEGAS+, automatic M only; vegas_lattice.h): when the previous
  // iteration's Neyman gain Ĝ = n_cubes·Σσ̃_h² / (Σσ̃_h)² exceeds this, the next iteration uses
  // 2ν samples per hypercube — half the cubes, half the samples free to follow σ̃_h (Lepage
  // 2021's N/4 rule). Below it the finer lattice (ν) is kept: for smooth integrands
  // stratification gains more than redistribution. 0 = never coarsen.
  double redistribution_gain = 8.0;
  // Lattice hold (VEGAS+, automatic M only; vegas_lattice.h): when the variance is strongly
  // concentrated, in a handful of cubes — Ĝ > hold_gain and n_cubes/Ĝ ≤ hold_cubes (n_cubes/Ĝ is
  // the number of cubes that would hold it if it were spread evenly over some and absent from
  // the rest) — the next iteration does not refine the lattice, even if its sample count would
  // give more cubes. Those few cubes keep their pooled statistics, which a finer lattice would
  // have to re-learn from a handful of samples each. Point-like peaks stay in a handful of cubes
  // as the lattice refines; an edge (`discontinuous` at d = 2) spreads over ~M^(d−1) of them
  // and wants the refinement. hold_gain = 0 or hold_cubes = 0: never hold.
  double hold_gain = 32.0;
  double hold_cubes = 8.0;
  // Lattice samples (VEGAS+, lattice_samples.h): after a coarse iteration, a new lattice's cubes
  // start from the variances of the samples that fell in them instead of the centre rule.
  bool lattice_samples = true;
  // Antithetic pairs: each draw u in a hypercube is used twice, at y and at its reflection
  // through the hypercube's centre; the pair mean is the sample (Hammersley & Morton 1956).
  // For smooth f·J the pair cancels the linear term, so the in-cube variance falls from
  // O(side²) to O(side⁴); the error estimate stays unbiased (pairs are i.i.d.).
  bool antithetic = true;
  IterationWeighting weighting = IterationWeighting::automatic;  // adaptive_result.h
  // Defensive sampling (vegas_defensive.h): this fraction λ of every iteration's evaluations
  // is drawn uniformly over the box; where the grid's point density is below theirs the uniform
  // points alone estimate ∫f (maximum heuristic), elsewhere the grid points alone. No point then
  // weighs more than f·V_box/(λN): a grid that starves a region no sample has found yet cannot
  // make the iteration heavy-tailed there, and the uniform points train the grid toward it.
  // 0 = off.
  double defensive = 0.0;
  // Uniform fallback (vegas_fallback.h): after a kept iteration (not the last) whose variance per
  // evaluation is not, at 95 % confidence, below plain Monte Carlo's (both estimated from its
  // points), the remaining evaluations are one uniform (stratified, not adapted) iteration and the
  // adapted iterations are discarded. Off with defensive sampling.
  bool fallback = true;
  std::uint64_t seed = 1;
  int threads = 0;             // 0 = all hardware threads
  std::uint64_t chunk = 8192;  // points per addressed stream (not thread-dependent)
};

}  // namespace ruleta::mc
