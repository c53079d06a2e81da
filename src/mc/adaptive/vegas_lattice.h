// The stratification lattice of VEGAS+ (Lepage 2021, "Adaptive multidimensional integration:
// vegas enhanced", J. Comput. Phys. 439, 110386, §3) with all of its policies: the allocation,
// the adaptive lattice (coarsening), the lattice hold, and the statistics a new lattice starts
// from (the centre rule, or lattice_samples.h after a coarse iteration).
//
// Iteration k with S_k samples cuts y-space [0,1)^d into M^d equal hypercubes h (volume
// V = M^−d) and gives hypercube h n_h ≥ 2 samples; with ḡ_h and s_h² the mean and variance of
// its sample values g,
//   I_k = Σ_h V ḡ_h,   σ_k² = Σ_h V² s_h² / n_h,
// unbiased for ∫f and for Var(I_k) given the grid and the allocation. The allocation of the next
// iteration gives each hypercube 2 samples and the rest ∝ σ̃_h^β, σ̃_h² the within-hypercube
// variance pooled over past iterations (older ones weighted ½ per iteration: a 2-sample
// variance alone is too noisy to allocate by). β = 1 is the Neyman allocation n_h ∝ V σ_h;
// β < 1 damps it; β = 0 keeps it uniform, classic VEGAS with stratification.
//
// After each iteration the Neyman gain Ĝ = n_cubes·Σσ̃_h² / (Σσ̃_h)² = Var(uniform allocation)
// / Var(Neyman allocation) on this lattice decides the next lattice:
//   • coarsening: Ĝ > redistribution_gain → the coarse lattice (2ν samples per cube), whose
//     free samples can follow σ̃_h; otherwise the fine one (ν per cube);
//   • hold: Ĝ > hold_gain and n_cubes/Ĝ ≤ hold_cubes → at most the current lattice.
// When M changes, each new cube inherits the pooled statistics of the old cube holding its
// centre — or, after a coarse iteration that recorded its samples on the new lattice, the
// estimate of lattice_samples.h.
//
// The chunks: the hypercubes are cut into chunks of about `chunk` points at boundaries fixed
// by the allocation (never by the thread count), so the driver's addressed streams give the
// same bits for any number of threads.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mc/accumulator.h"
#include "mc/adaptive/lattice_samples.h"
#include "mc/adaptive/vegas_options.h"
#include "mc/adaptive/vegas_plan.h"

namespace ruleta::mc::vegas_detail {

// Weight of the previous iterations' pooled hypercube variances in the next allocation.
inline constexpr double allocation_memory = 0.5;

// x^e for x ≥ 0 to ~0.5 % (log2 from the exponent bits and a quadratic in the mantissa, 2^r
// by a quadratic; 0.52 % at e = 0.375, 0.84 % at e = 1, test
// Vegas.ApproxPowIsWithinItsStatedError): the allocation weights are a heuristic and need no more,
// and std::pow per hypercube costs more than the integrand in low dimensions. Inline: it runs once
// per hypercube in the serial pass of every iteration (VegasLattice::finish).
inline double approx_pow(double x, double e) {
  if (!(x > 0.0)) return 0.0;
  if (!std::isfinite(x)) return x;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0) return std::pow(x, e);  // subnormal
  // x = (1 + t)·2^E, t ∈ [0, 1): log2(1 + t) ≈ t(1.3465553 − 0.3465553 t), max error ~4e-3.
  const double t =
      std::bit_cast<double>((bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull) - 1.0;
  const double l = static_cast<double>(biased - 1023) + t * (1.3465553 - 0.3465553 * t);
  const double y = e * l;
  const double fl = std::floor(y), r = y - fl;  // 2^r ≈ 1 + r(0.6565 + 0.3435 r) for r ∈ [0, 1)
  const double mantissa = 1.0 + r * (0.6565 + 0.3435 * r);
  if (fl > -1022.0 && fl < 1023.0)
    return mantissa *
           std::bit_cast<double>(static_cast<std::uint64_t>(static_cast<int>(fl) + 1023) << 52);
  return std::ldexp(mantissa, static_cast<int>(fl));
}

// One hypercube's samples in an iteration: ḡ, Σ(g − ḡ)² and n, from sums shifted by the first
// sample (ShiftedSum, accumulator.h), so a cube whose samples all lie near a large value keeps
// its variance.
struct CubeStat {
  double mean = 0.0, m2 = 0.0;
  std::uint64_t n = 0;
  CubeStat() = default;
  explicit CubeStat(const ShiftedSum& s) : mean(s.mean()), m2(s.m2()), n(s.count()) {}
};

// n_h = 2 + the share of the remaining points given by the weights (cumulative rounding, so
// Σ n_h = total exactly). Uniform when the weights sum to zero.
void allocate(std::span<const double> weight, std::uint64_t total, std::vector<std::uint64_t>& n);

// An iteration's estimate: I_k, σ_k² and Σ a²/dof over the terms a of σ_k² (for the
// Welch–Satterthwaite degrees of freedom ν = σ_k⁴ / Σ a²/dof).
struct IterationSums {
  double value = 0.0, variance = 0.0, a2_over_dof = 0.0;
  double magnitude = 0.0;  // Σ of |each term of value| (finish(): Σ_h V|ḡ_h| and the uniform share)
};

// The lattice's storage, reused by the next vegas() call on the same thread (vegas.h). Every
// vector is assigned before it is read.
struct LatticeStorage {
  std::vector<double> sigf, pooled_m2, pooled_dof, m2_next, dof_next;
  std::vector<std::uint64_t> count, chunk_begin;
  std::vector<CubeStat> stat;
  std::vector<std::vector<LatticeSample>> samples;  // per chunk (lattice_samples.h)
  LatticeSampleScratch scratch;
};

class VegasLattice {
 public:
  // `options` resolved (resolve_schedule), `plan` = plan(options, dim).
  VegasLattice(const VegasOptions& options, const Plan& plan, std::size_t dim,
               LatticeStorage& storage);

  // Iteration k of `samples` samples: chooses its lattice (coarse or fine, held), moves the
  // pooled statistics onto it, allocates the samples, cuts the cubes into chunks of about
  // `chunk_points` points (`group` points per sample), and decides whether the samples are
  // recorded for the next lattice.
  void begin(int k, std::uint64_t samples, std::size_t group, std::uint64_t chunk_points);

  std::size_t strata() const { return strata_; }
  std::uint64_t cubes() const { return cubes_; }
  std::span<const std::uint64_t> count() const { return s_.count; }
  std::span<CubeStat> stat() { return s_.stat; }
  std::uint64_t chunks() const { return s_.chunk_begin.size() - 1; }
  // Cubes [chunk_begin(c), chunk_begin(c + 1)) form chunk c.
  std::uint64_t chunk_begin(std::uint64_t c) const { return s_.chunk_begin[c]; }
  // The lattices this iteration's samples are recorded on, and chunk c's records (null when
  // not recording).
  const LatticeRecording& recording() const { return recording_; }
  std::vector<LatticeSample>* records(std::uint64_t c) {
    return recording_.active() ? &s_.samples[c] : nullptr;
  }

  // After iteration k, once stat() holds its cubes: adds I_k, σ_k² and Σa²/dof over the cubes to
  // `sums`, pools the statistics into the next allocation's weights, and measures Ĝ for the
  // next lattice. Returns Ĝ (0 when not measured).
  double finish(int k, IterationSums& sums);

  // Frees the recorded samples (up to 48 MB: not kept between calls).
  void release_records();

 private:
  void move_statistics(std::size_t m_new);

  const VegasOptions& o_;
  const Plan& plan_;
  std::size_t dim_;
  LatticeStorage& s_;
  std::size_t strata_ = 0;   // M of the current iteration
  std::uint64_t cubes_ = 0;  // M^d
  const bool may_coarsen_;
  bool coarsen_ = false;  // the next iteration uses the coarse lattice (redistribution_gain)
  bool hold_ =
      false;  // the next iteration keeps at most the current lattice (hold_gain, hold_cubes)
  LatticeRecording recording_;  // this iteration's; the previous one's until begin() replaces it
  std::uint64_t recorded_chunks_ = 0;
};

}  // namespace ruleta::mc::vegas_detail
