// VEGAS and VEGAS+: adaptive importance sampling on a separable grid (Lepage 1978), plus
// adaptive stratified sampling over hypercubes (Lepage 2021, "Adaptive multidimensional
// integration: vegas enhanced", J. Comput. Phys. 439, 110386).
//
// One iteration k with N_k evaluations:
//   • y-space [0,1)^d is cut into M^d equal hypercubes h (volume V = M^−d), with
//     M = ⌊(S_k/ν)^{1/d}⌋, S_k = N_k/2 samples (antithetic pairs) and ν = 2, so every hypercube
//     gets at least 2 samples;
//   • hypercube h gets n_h ≥ 2 samples; a sample is a uniform y in h and its reflection
//     y' = 2c_h − y through the centre c_h (antithetic pair, option `antithetic`), x = grid(y)
//     (vegas_grid.h), and its value is the pair mean of g = f(box(x))·J(y)·vol(box);
//   • I_k = Σ_h V ḡ_h,   σ_k² = Σ_h V² s_h² / n_h        (s_h²: sample variance of the samples)
//     — unbiased for ∫f and for Var(I_k) given the grid and the allocation;
//   • VEGAS+: the next iteration allocates n_h − 2 ∝ σ̃_h^β of the remaining samples, σ̃_h² the
//     within-hypercube variance pooled over past iterations (older ones weighted ½ per
//     iteration; a 2-sample variance alone is too noisy to allocate by). β = 1 is the Neyman
//     allocation n_h ∝ V σ_h; β < 1 damps it (default 0.75); β = 0 keeps it uniform, which
//     is classic VEGAS with stratification;
//   • the grid is refined from Σ V/n_h · g² per axis increment, damped by α (default 0.5);
//   • optional defensive sampling (VegasOptions::defensive): a share λ of the evaluations is
//     uniform over the box and covers, alone, where the grid samples more sparsely than it.
//   • the uniform fallback (VegasOptions::fallback, vegas_fallback.h): after a kept iteration
//     whose own points do not show, at 95 % confidence, a lower variance than plain Monte
//     Carlo's, the rest of the run is uniform stratified sampling and the adapted iterations are
//     discarded.
// Schedule: the `warmup` first iterations share `warmup_share` (10 %) of the evaluations and
// only adapt; the other iterations share the rest, each `growth` times the one before (default
// 1: evenly), and are combined by inverse-variance weighting with χ²/dof — an iteration whose
// σ_k² has fewer than 30 degrees of freedom by its predicted variance instead (adaptive_result.h).
// Defaults (vegas_detail::resolve_schedule): 3 main iterations after 1 warm-up — or after up
// to 3 when the main iterations' lattice has at most 4 hypercubes per axis, where the grid
// alone must fit f and needs more refinements before the kept iterations. (growth = 2 with 5
// iterations — main iterations 1/15, 2/15, 4/15, 8/15 of the rest — is measured in
// docs/adaptive-history.md, "Session 8".)
// M can differ between iterations; the pooled variances are carried over by the old cube at each
// new cube's centre, or, after a coarse iteration, estimated from its samples (lattice_samples.h).
//
// Determinism: the hypercubes of an iteration are cut into chunks of about `chunk` points at
// boundaries fixed by the allocation (never by the thread count); chunk c of iteration k
// draws from RandomStream(seed, hash_combine(k, c)) and the partials are merged in chunk order,
// so the result is bit-identical for any number of threads.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "mc/adaptive/adaptive_result.h"
#include "mc/adaptive/lattice_samples.h"
#include "mc/integrand.h"
#include "mc/adaptive/vegas_defensive.h"
#include "mc/adaptive/vegas_fallback.h"
#include "mc/adaptive/vegas_grid.h"
#include "mc/accumulator.h"
#include "mc/box.h"
#include "mc/parallel.h"
#include "mc/rng.h"

namespace ruleta::mc {

// VegasOptions::iterations / warmup: chosen by the schedule rule (vegas_detail::resolve_schedule).
inline constexpr int automatic_schedule = -1;

struct VegasOptions {
  std::uint64_t evaluations = 1'000'000;  // total integrand calls, warm-up included
  int iterations = automatic_schedule;    // total, warm-up included; automatic: warm-up + 3
  int warmup = automatic_schedule;        // first iterations that only adapt (discarded);
                                          // automatic: 1 to 3 (vegas_detail::resolve_schedule)
  double warmup_share = 0.1;              // of the evaluations, split evenly over the warm-up
  double growth = 1.0;                    // evaluations of a main iteration ÷ the previous one's (> 0)
  double alpha = 0.5;                     // grid damping α ≥ 0 (0: no grid adaptation)
  double beta = 0.75;                     // stratification damping β ∈ [0,1] (0: classic VEGAS)
  std::size_t increments = 0;             // per axis; 0 = clamp(1.4·N_main^{1/3}, 20, 1000)
  std::size_t hypercubes_per_axis = 0;    // M; 0 = ⌊(S_k/ν)^{1/d}⌋ per iteration (S_k samples)
  double evaluations_per_hypercube = 2.0; // ν: samples per hypercube for the automatic M (≥ 2)
  // Adaptive lattice (VEGAS+, automatic M only): when the previous iteration's Neyman gain
  // Ĝ = n_cubes·Σσ̃_h² / (Σσ̃_h)² exceeds this, the next iteration uses 2ν samples per
  // hypercube — half the cubes, half the samples free to follow σ̃_h (Lepage 2021's N/4 rule).
  // Below it, the finer lattice (ν) is kept: for smooth integrands stratification gains more
  // than redistribution. 0 = never coarsen.
  double redistribution_gain = 8.0;
  // Lattice hold (VEGAS+, automatic M only): when the variance is strongly concentrated, in a
  // handful of cubes — Ĝ > hold_gain and n_cubes/Ĝ ≤ hold_cubes (n_cubes/Ĝ is the number of
  // cubes that would hold it if it were spread evenly over some and absent from the rest) — the
  // next iteration does not refine the lattice, even if its sample count would give more cubes.
  // Those few cubes keep their pooled statistics, which a finer lattice would have to re-learn
  // from a handful of samples each. Point-like peaks stay in a handful of cubes as the lattice
  // refines; an edge (`discontinuous` at d = 2) spreads over ~M^(d−1) of them and wants the
  // refinement. Measured on `corners` at d = 8, N = 10⁶: 2.5× smaller median error
  // (docs/adaptive.md, "Lattice hold"). hold_gain = 0 or hold_cubes = 0: never hold.
  double hold_gain = 32.0;
  double hold_cubes = 8.0;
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
  // make the iteration heavy-tailed there (the failure behind σ̂ too small on peaks the grid
  // has not seen), and the uniform points train the grid toward it. 0 = off.
  double defensive = 0.0;
  // Uniform fallback (vegas_fallback.h): after a kept iteration (not the last) whose variance per
  // evaluation is not, at 95 % confidence, below plain Monte Carlo's (both estimated from its
  // points), the remaining evaluations are one uniform (stratified, not adapted) iteration and the
  // adapted iterations are discarded. Off with defensive sampling.
  bool fallback = true;
  std::uint64_t seed = 1;
  int threads = 0;                        // 0 = all hardware threads
  std::uint64_t chunk = 8192;             // points per addressed stream (not thread-dependent)
};

namespace vegas_detail {

inline constexpr std::uint64_t min_per_hypercube = 2;  // for a variance estimate
inline constexpr std::uint64_t max_hypercubes = 1u << 20;
// Weight of the previous iterations' pooled hypercube variances in the next allocation.
inline constexpr double allocation_memory = 0.5;
// Automatic increments per axis: c·N_main^{1/3}, clamped to [20, 1000]. The grid is a histogram
// estimate of the optimal density, and N^{1/3} bins is Scott's rule for a histogram of N samples
// (bias² ∝ h², variance ∝ 1/(N h)). More increments leave each one few samples, so their
// widths — and the Jacobian, piecewise constant per increment — jitter from increment to
// increment; that jitter does not shrink with the hypercube side and is a variance floor for
// stratified antithetic sampling. c = 1.4 gives 20 at N_main = 3000, 43 at 3·10⁴, 94 at 3·10⁵.
inline constexpr double increments_per_cbrt = 1.4;

inline std::uint64_t ipow(std::uint64_t base, std::size_t e, std::uint64_t cap) {
  std::uint64_t r = 1;
  for (std::size_t i = 0; i < e; ++i) {
    if (r > cap / std::max<std::uint64_t>(base, 1)) return cap + 1;
    r *= base;
  }
  return r;
}

// ⌊a·k/K⌋ without overflow.
inline std::uint64_t share(std::uint64_t a, std::uint64_t k, std::uint64_t K) {
  return static_cast<std::uint64_t>(static_cast<unsigned __int128>(a) * k / K);
}

// M = ⌊(n/ν)^{1/d}⌋ hypercubes per axis for n samples, ν per hypercube on average, within the
// limits (≥ 2 samples per hypercube, at most max_hypercubes).
inline std::size_t automatic_strata(std::uint64_t n, double nu, std::size_t dim) {
  const double target = static_cast<double>(n) / nu;
  auto m = static_cast<std::size_t>(
      std::floor(std::pow(std::max(target, 1.0), 1.0 / static_cast<double>(dim)) + 1e-9));
  m = std::max<std::size_t>(m, 1);
  while (m > 1 && ipow(m, dim, max_hypercubes) * min_per_hypercube > std::min(n, max_hypercubes * 2)) --m;
  return m;
}

// Automatic increments per axis for main iterations of n_main evaluations.
inline std::size_t automatic_increments(std::uint64_t n_main) {
  return static_cast<std::size_t>(
      std::clamp<double>(std::round(increments_per_cbrt * std::cbrt(static_cast<double>(n_main))), 20.0, 1000.0));
}

// The automatic schedule. Main iterations: 3. Warm-up iterations: 1, unless the main
// iterations' lattice is coarse — M ≤ coarse_lattice_strata hypercubes per axis (d = 8 below
// N ≈ 5·10⁶, d = 6 below 2·10⁵; d ≤ 4 only where the share affords one warm-up anyway). There
// stratification cancels little of the grid's mismatch with f, so the grid must converge
// before the kept iterations: as many warm-ups, up to 3, as leave every refinement
// ≥ warmup_samples_per_increment evaluations per grid increment (fewer leave histogram noise in
// the grid that later refinements do not remove). Measured (docs/adaptive-history.md, "Session 10"):
// `continuous` at d = 8, N = 10⁵ has kept-iteration σ̂ 1.03e-5, 5.67e-6, 3.64e-6 after one
// warm-up, 1.9e-6 once the grid has converged; at d = 4 the grid converges after one refinement
// and extra small warm-ups only add noise. With an explicit iteration count K the lattice is
// judged at K − 1 main iterations, i.e. as with the one default warm-up, and W is capped at
// K − 1. (Judging it at K − W instead has no fixed point in places: at d = 6, N = 3·10⁵, K = 6
// the lattice is coarse with one warm-up, M = 4, and fine with the three that affords, M = 5.)
inline constexpr std::size_t coarse_lattice_strata = 4;
inline constexpr double warmup_samples_per_increment = 50.0;
inline constexpr int automatic_main_iterations = 3;
inline constexpr int max_automatic_warmup = 3;

inline VegasOptions resolve_schedule(VegasOptions o, std::size_t dim) {
  if (o.warmup == automatic_schedule) {
    const int main_iterations =
        o.iterations == automatic_schedule ? automatic_main_iterations : std::max(o.iterations - 1, 1);
    int w = 1;
    const double n = static_cast<double>(o.evaluations);
    if (o.warmup_share > 0.0 && o.warmup_share < 1.0 && o.growth > 0.0 && std::isfinite(o.growth)) {
      // The last (largest) main iteration: its lattice and the automatic increments.
      double weights = 0.0;
      for (int j = 0; j < main_iterations; ++j) weights += std::pow(o.growth, j);
      const double last = (1.0 - o.warmup_share) * n * std::pow(o.growth, main_iterations - 1) / weights;
      const double uniform = o.defensive > 0.0 && o.defensive < 1.0 ? o.defensive * last : 0.0;
      const auto samples = static_cast<std::uint64_t>(std::max(0.0, (last - uniform) / (o.antithetic ? 2.0 : 1.0)));
      const std::size_t m = o.hypercubes_per_axis > 0
                                ? o.hypercubes_per_axis
                                : automatic_strata(samples, std::max(o.evaluations_per_hypercube, 2.0), dim);
      if (m <= coarse_lattice_strata) {
        const double increments = static_cast<double>(
            o.increments > 0 ? o.increments : automatic_increments(static_cast<std::uint64_t>(last)));
        const double affordable = std::floor(o.warmup_share * n / (warmup_samples_per_increment * increments));
        w = static_cast<int>(std::clamp(affordable, 1.0, static_cast<double>(max_automatic_warmup)));
      }
    }
    o.warmup = o.iterations == automatic_schedule ? w : std::clamp(w, 0, std::max(o.iterations - 1, 0));
  }
  if (o.iterations == automatic_schedule) o.iterations = o.warmup + automatic_main_iterations;
  return o;
}

// The schedule: evaluations and hypercubes per axis of every iteration, and the increments.
struct Plan {
  std::vector<std::uint64_t> evaluations;  // per iteration; they sum to opt.evaluations
  std::vector<std::uint64_t> uniform;      // of which drawn uniformly (VegasOptions::defensive)
  std::vector<std::size_t> strata;         // M per iteration
  std::vector<std::size_t> coarse_strata;  // M per iteration with 2ν samples per hypercube
  std::size_t increments = 1;
};

// Validates the options (std::invalid_argument with the offending value) and plans the run.
// The warm-up iterations share ⌊warmup_share·N⌋ evenly, the others the rest in proportions
// 1 : g : g² : … (g = growth), each iteration's count the difference of rounded cumulative shares.
inline Plan plan(const VegasOptions& options, std::size_t dim) {
  const VegasOptions o = resolve_schedule(options, dim);
  auto bad = [](const std::string& what) { throw std::invalid_argument("vegas: " + what); };
  if (o.iterations < 1) bad("iterations must be at least 1 (got " + std::to_string(o.iterations) + ")");
  if (o.warmup < 0 || o.warmup >= o.iterations)
    bad("warm-up iterations must be in [0, iterations) = [0, " + std::to_string(o.iterations) +
        ") (got " + std::to_string(o.warmup) + ")");
  if (!(o.warmup_share > 0.0 && o.warmup_share < 1.0))
    bad("warm-up share must be in (0, 1) (got " + std::to_string(o.warmup_share) + ")");
  if (!(o.alpha >= 0.0) || !std::isfinite(o.alpha))
    bad("alpha (grid damping) must be a finite number >= 0 (got " + std::to_string(o.alpha) + ")");
  if (!(o.beta >= 0.0 && o.beta <= 1.0))
    bad("beta (stratification damping) must be in [0, 1] (got " + std::to_string(o.beta) + ")");
  if (!(o.evaluations_per_hypercube >= 2.0)) bad("evaluations per hypercube must be at least 2");
  if (!(o.redistribution_gain >= 0.0))
    bad("redistribution gain must be >= 0 (got " + std::to_string(o.redistribution_gain) + ")");
  if (!(o.hold_gain >= 0.0)) bad("hold gain must be >= 0 (got " + std::to_string(o.hold_gain) + ")");
  if (!(o.hold_cubes >= 0.0)) bad("hold cubes must be >= 0 (got " + std::to_string(o.hold_cubes) + ")");
  if (o.chunk == 0) bad("chunk must be at least 1");
  if (!(o.defensive >= 0.0 && o.defensive < 1.0))
    bad("defensive fraction must be in [0, 1) (got " + std::to_string(o.defensive) + ")");
  if (!(o.growth > 0.0) || !std::isfinite(o.growth))
    bad("growth (main iteration size ratio) must be a finite number > 0 (got " + std::to_string(o.growth) + ")");
  Plan p;
  const auto K = static_cast<std::uint64_t>(o.iterations), W = static_cast<std::uint64_t>(o.warmup);
  const std::uint64_t warm_total =
      W > 0 ? static_cast<std::uint64_t>(o.warmup_share * static_cast<double>(o.evaluations)) : 0;
  // Cumulative weights of the main iterations, 1 + g + … + g^(j−1), for their rounded shares.
  std::vector<double> cumulative(K - W + 1, 0.0);
  for (std::uint64_t j = 0; j < K - W; ++j)
    cumulative[j + 1] = cumulative[j] + std::pow(o.growth, static_cast<double>(j));
  const std::uint64_t main_total = o.evaluations - warm_total;
  auto main_share = [&](std::uint64_t j) {
    if (o.growth == 1.0 || j == K - W) return share(main_total, j, K - W);  // exact when even
    return static_cast<std::uint64_t>(static_cast<double>(main_total) * cumulative[j] / cumulative[K - W]);
  };
  for (std::uint64_t k = 0; k < K; ++k)
    p.evaluations.push_back(k < W ? share(warm_total, k + 1, W) - share(warm_total, k, W)
                                  : main_share(k - W + 1) - main_share(k - W));
  for (std::uint64_t k = 0; k < K; ++k) {
    // The uniform share: at least 2 points for its variance when defensive sampling is on.
    const std::uint64_t u =
        o.defensive > 0.0
            ? std::max<std::uint64_t>(min_per_hypercube,
                                      static_cast<std::uint64_t>(o.defensive * static_cast<double>(p.evaluations[k])))
            : 0;
    if (u > 0 && u >= p.evaluations[k])
      bad("evaluations (" + std::to_string(o.evaluations) + ") leave no grid samples beside the defensive share");
    p.uniform.push_back(u);
    const std::uint64_t n = (p.evaluations[k] - u) / (o.antithetic ? 2 : 1);  // samples (pairs or points)
    if (n < min_per_hypercube)
      bad("evaluations (" + std::to_string(o.evaluations) + ") must give at least " +
          std::to_string(min_per_hypercube) + (o.antithetic ? " pairs" : " points") +
          " per iteration (iteration " + std::to_string(k + 1) + " of " + std::to_string(K) +
          " gets " + std::to_string(p.evaluations[k]) + " evaluations)");
    std::size_t m;
    if (o.hypercubes_per_axis > 0) {
      m = o.hypercubes_per_axis;
      const std::uint64_t cubes = ipow(m, dim, max_hypercubes);
      if (cubes > max_hypercubes)
        bad(std::to_string(m) + "^" + std::to_string(dim) + " hypercubes exceed the limit of " +
            std::to_string(max_hypercubes));
      if (cubes * min_per_hypercube > n)
        bad("evaluations per iteration (" + std::to_string(p.evaluations[k]) + ") below " +
            std::to_string(min_per_hypercube) + (o.antithetic ? " pairs" : " points") +
            " per hypercube (" + std::to_string(cubes) + " hypercubes)");
      p.coarse_strata.push_back(m);
    } else {
      m = automatic_strata(n, o.evaluations_per_hypercube, dim);
      p.coarse_strata.push_back(automatic_strata(n, 2.0 * o.evaluations_per_hypercube, dim));
    }
    p.strata.push_back(m);
  }
  const std::uint64_t n_main = p.evaluations.back();
  p.increments = o.increments > 0 ? o.increments : automatic_increments(n_main);
  return p;
}

// x^e for x ≥ 0 to ~0.5 % (log2 from the exponent bits and a quadratic in the mantissa, 2^r
// by a quadratic; 0.52 % at e = 0.375, 0.84 % at e = 1, test Vegas.ApproxPowIsWithinItsStatedError):
// the allocation weights are a heuristic and need no more, and std::pow per
// hypercube costs more than the integrand in low dimensions.
inline double approx_pow(double x, double e) {
  if (!(x > 0.0)) return 0.0;
  if (!std::isfinite(x)) return x;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0) return std::pow(x, e);  // subnormal
  // x = (1 + t)·2^E, t ∈ [0, 1): log2(1 + t) ≈ t(1.3465553 − 0.3465553 t), max error ~4e-3.
  const double t = std::bit_cast<double>((bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull) - 1.0;
  const double l = static_cast<double>(biased - 1023) + t * (1.3465553 - 0.3465553 * t);
  const double y = e * l;
  const double fl = std::floor(y), r = y - fl;  // 2^r ≈ 1 + r(0.6565 + 0.3435 r) for r ∈ [0, 1)
  const double mantissa = 1.0 + r * (0.6565 + 0.3435 * r);
  if (fl > -1022.0 && fl < 1023.0)
    return mantissa * std::bit_cast<double>(static_cast<std::uint64_t>(static_cast<int>(fl) + 1023) << 52);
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
inline void allocate(std::span<const double> weight, std::uint64_t total,
                     std::vector<std::uint64_t>& n) {
  const std::size_t m = weight.size();
  const std::uint64_t extra = total - min_per_hypercube * m;
  double sum = 0.0;
  for (double w : weight) sum += w;
  const bool uniform = !(sum > 0.0) || !std::isfinite(sum);
  const double inv_sum = uniform ? 1.0 / static_cast<double>(m) : 1.0 / sum;
  double cum = 0.0;
  std::uint64_t given = 0;
  for (std::size_t h = 0; h < m; ++h) {
    cum += uniform ? 1.0 : weight[h];
    const double share = cum * inv_sum;
    std::uint64_t upto = h + 1 == m ? extra
                                    : std::min<std::uint64_t>(
                                          extra, static_cast<std::uint64_t>(share * static_cast<double>(extra)));
    upto = std::max(upto, given);
    n[h] = min_per_hypercube + (upto - given);
    given = upto;
  }
}

// Storage of one vegas() call, reused by the next call on the same thread (a nested call —
// an integrand that itself calls vegas — gets a fresh one). Contents never carry over: every
// vector is assigned before it is read.
struct Workspace {
  std::vector<double> sigf, pooled_m2, pooled_dof, m2_next, dof_next;
  std::vector<std::uint64_t> count, chunk_begin;
  std::vector<CubeStat> stat;
  std::vector<VegasTraining> training;
  std::vector<std::vector<LatticeSample>> lattice_samples;  // per chunk (lattice_samples.h)
  LatticeSampleScratch lattice_scratch;
  bool busy = false;
};

// The calling thread's workspace for the duration of one call.
class WorkspaceLease {
 public:
  WorkspaceLease() : workspace(cached().busy ? fresh_ : cached()) { workspace.busy = true; }
  ~WorkspaceLease() { workspace.busy = false; }
  WorkspaceLease(const WorkspaceLease&) = delete;
  WorkspaceLease& operator=(const WorkspaceLease&) = delete;

 private:
  static Workspace& cached() {
    static thread_local Workspace w;
    return w;
  }
  Workspace fresh_;

 public:
  Workspace& workspace;
};

}  // namespace vegas_detail

// VEGAS+ (β > 0, the default) or classic VEGAS (β = 0) estimate of ∫_box f.
// `trained`, when given, is the grid to start from (a grid trained on a similar integrand;
// its increments override opt.increments) and receives the final grid.
template <AnyIntegrand F>
AdaptiveResult vegas(F&& f, const Box& box, const VegasOptions& options, VegasGrid* trained = nullptr) {
  using namespace vegas_detail;
  const std::size_t d = box.dim();
  const VegasOptions opt = resolve_schedule(options, d);
  Plan p = plan(opt, d);
  if (trained) {
    if (trained->dim() != d)
      throw std::invalid_argument("vegas: the starting grid has dimension " +
                                  std::to_string(trained->dim()) + ", the box " + std::to_string(d));
    p.increments = trained->increments();
  }
  Stopwatch clock;
  VegasGrid grid = trained ? *trained : VegasGrid(d, p.increments);
  const double box_volume = box.volume();

  std::size_t strata = 0;      // M of the current iteration
  std::uint64_t nh = 0;        // M^d
  // Per-hypercube and per-chunk storage (several MB at 10⁶ evaluations) comes from a
  // workspace kept per calling thread, so repeated calls do not fault fresh pages in.
  WorkspaceLease lease;
  Workspace& ws = lease.workspace;
  std::vector<double>& sigf = ws.sigf;  // (pooled s_h²)^{β/2}: the allocation weights
  // Pooled within-hypercube sums of squares and degrees of freedom over past iterations, the
  // older ones halved per iteration (a 2-point variance alone is too noisy to allocate by).
  std::vector<double>&pooled_m2 = ws.pooled_m2, &pooled_dof = ws.pooled_dof;
  std::vector<std::uint64_t>& count = ws.count;
  std::vector<CubeStat>& stat = ws.stat;
  std::vector<std::uint64_t>& chunk_begin = ws.chunk_begin;
  std::vector<VegasTraining>& training = ws.training;  // per chunk
  VegasTraining total;

  // Whether the next iteration uses the coarse lattice (see VegasOptions::redistribution_gain).
  bool coarsen = false;
  bool hold = false;  // the next iteration keeps at most the current lattice (VegasOptions::hold_gain, hold_cubes)
  const bool may_coarsen = opt.beta > 0.0 && opt.redistribution_gain > 0.0 && opt.hypercubes_per_axis == 0;

  // The lattices the previous iteration's samples were recorded on (0: none), lattice_samples.h.
  std::size_t recorded_m[2] = {0, 0};
  std::uint64_t recorded_chunks = 0;
  AdaptiveResult result;
  result.warmup_iterations = opt.warmup;
  const bool may_fall_back = opt.fallback && opt.defensive == 0.0;
  int iterations_run = opt.iterations;
  for (int k = 0; k < opt.iterations; ++k) {
    const std::uint64_t neval = p.evaluations[static_cast<std::size_t>(k)];
    const std::uint64_t n_uniform = p.uniform[static_cast<std::size_t>(k)];
    std::size_t m_k = coarsen ? p.coarse_strata[static_cast<std::size_t>(k)] : p.strata[static_cast<std::size_t>(k)];
    if (hold) m_k = std::min(m_k, strata);
    if (m_k != strata) {
      // New hypercube lattice: each new hypercube inherits the pooled variance of the old one
      // holding its centre (nothing to inherit in the first iteration: uniform allocation) —
      // or, after a coarse iteration, the estimate from that iteration's samples.
      const std::size_t m_new = m_k;
      const std::uint64_t nh_new = ipow(m_new, d, max_hypercubes);
      std::vector<double>&m2_new = ws.m2_next, &dof_new = ws.dof_next;
      m2_new.assign(nh_new, 0.0);
      dof_new.assign(nh_new, 0.0);
      if (nh > 0) {
        // Per axis, new stratum i lies in old stratum ⌊(2i + 1)·M_old / (2M_new)⌋; walk the new
        // cubes with a mixed-radix counter, keeping the old cube's index up to date.
        std::vector<std::uint64_t> old_of(m_new), scale(d), digit(d, 0);
        for (std::size_t i = 0; i < m_new; ++i) old_of[i] = (2 * i + 1) * strata / (2 * m_new);
        std::uint64_t old = 0;
        for (std::size_t a = 0; a < d; ++a) {
          scale[a] = a == 0 ? 1 : scale[a - 1] * strata;
          old += scale[a] * old_of[0];
        }
        for (std::uint64_t h = 0; h < nh_new; ++h) {
          m2_new[h] = pooled_m2[old];
          dof_new[h] = pooled_dof[old];
          for (std::size_t a = 0; a < d; ++a) {
            old -= scale[a] * old_of[digit[a]];
            if (++digit[a] < m_new) {
              old += scale[a] * old_of[digit[a]];
              break;
            }
            digit[a] = 0;
            old += scale[a] * old_of[0];
          }
        }
      }
      if (nh > 0 && (recorded_m[0] == m_new || recorded_m[1] == m_new))
        statistics_from_samples(std::span(ws.lattice_samples.data(), recorded_chunks), recorded_m[0] == m_new ? 0 : 1,
                                m2_new, dof_new, ws.lattice_scratch);
      pooled_m2.swap(m2_new);
      pooled_dof.swap(dof_new);
      strata = m_new;
      nh = nh_new;
      sigf.assign(nh, 0.0);
      if (opt.beta > 0.0)
        for (std::uint64_t h = 0; h < nh; ++h)
          if (pooled_dof[h] > 0.0) sigf[h] = approx_pow(pooled_m2[h] / pooled_dof[h], 0.5 * opt.beta);
      count.assign(nh, 0);
      stat.assign(nh, CubeStat());
    }
    const double cube_volume = 1.0 / static_cast<double>(nh);
    const double inv_strata = 1.0 / static_cast<double>(strata);
    const std::size_t group = opt.antithetic ? 2 : 1;  // evaluations per sample
    allocate(sigf, (neval - n_uniform) / group, count);  // samples per hypercube; all weights 0 → uniform
    const DefensiveRule defensive(n_uniform, cube_volume, box_volume, group);  // vegas_defensive.h
    chunk_begin.clear();
    std::uint64_t acc = 0;
    for (std::uint64_t h = 0; h < nh; ++h) {
      if (acc == 0) chunk_begin.push_back(h);
      acc += count[h] * group;
      if (acc >= opt.chunk) acc = 0;
    }
    chunk_begin.push_back(nh);
    const std::uint64_t chunks = chunk_begin.size() - 1;
    const std::uint64_t uniform_chunks = (n_uniform + opt.chunk - 1) / opt.chunk;
    // reused across iterations; the uniform chunks' training follows the grid chunks'
    if (training.size() < chunks + uniform_chunks) training.resize(chunks + uniform_chunks);

    // The grid is refined after every iteration but the last: the last one needs no training.
    const bool train_grid = k + 1 < opt.iterations && opt.alpha > 0.0;
    // A coarse iteration records each sample's cube on the next iteration's candidate lattices
    // that differ from its own (lattice_samples.h).
    std::size_t rec_m[2] = {0, 0};
    std::uint64_t rec_stride[2][64] = {};
    if (coarsen && k + 1 < opt.iterations && opt.beta > 0.0 && d <= 64 &&
        (neval - n_uniform) / group <= max_lattice_samples) {
      const std::size_t next[2] = {p.strata[static_cast<std::size_t>(k) + 1],
                                   p.coarse_strata[static_cast<std::size_t>(k) + 1]};
      for (int r = 0; r < 2; ++r)
        if (next[r] != strata) {
          rec_m[r] = next[r];
          for (std::size_t a = 0; a < d; ++a) rec_stride[r][a] = a == 0 ? 1 : rec_stride[r][a - 1] * next[r];
        }
    }
    std::vector<double> chunk_second(chunks, 0.0);  // Σ w·f·g per chunk (V_plain)
    const bool recording = rec_m[0] > 0 || rec_m[1] > 0;
    recorded_m[0] = rec_m[0], recorded_m[1] = rec_m[1];
    recorded_chunks = recording ? chunks : 0;
    if (recording && ws.lattice_samples.size() < chunks) ws.lattice_samples.resize(chunks);
    parallel_for_index(chunks, opt.threads, [&](std::uint64_t c) {
      RandomStream rng(opt.seed, hash_combine(static_cast<std::uint64_t>(k), c));
      VegasTraining& train = training[c];
      if (train_grid) train.reset(d, p.increments);
      std::vector<LatticeSample>* recs = recording ? &ws.lattice_samples[c] : nullptr;
      if (recs) {
        recs->clear();
        std::uint64_t n = 0;  // the chunk's samples: one record each, no regrowth
        for (std::uint64_t h = chunk_begin[c]; h < chunk_begin[c + 1]; ++h) n += count[h];
        recs->reserve(n);
      }
      // Mixed-radix digits of h (its stratum per axis) and the cube's lower corner in y.
      std::vector<std::size_t> digits(d);
      std::vector<double> corner(d);
      {
        std::uint64_t code = chunk_begin[c];
        for (std::size_t a = 0; a < d; ++a) {
          digits[a] = static_cast<std::size_t>(code % strata);
          corner[a] = static_cast<double>(digits[a]) * inv_strata;
          code /= strata;
        }
      }
      auto next_cube = [&] {
        for (std::size_t a = 0; a < d; ++a) {
          if (++digits[a] < strata) {
            corner[a] = static_cast<double>(digits[a]) * inv_strata;
            return;
          }
          digits[a] = 0;
          corner[a] = 0.0;
        }
      };
      // One sample of the current hypercube: a uniform y in it (x = grid(y), its bins and J·vol)
      // and, antithetic, the reflection 2c_h − y in the second slot.
      auto draw = [&](double* x, std::uint32_t* bins, double* jac) {
        double j0 = box_volume, j1 = box_volume;
        for (std::size_t a = 0; a < d; ++a) {
          const double u = rng.uniform();
          std::size_t bin;
          x[a] = box.lower(a) + box.width(a) * grid.map(a, corner[a] + u * inv_strata, bin, j0);
          bins[a] = static_cast<std::uint32_t>(bin);
          if (group == 2) {
            x[d + a] = box.lower(a) + box.width(a) * grid.map(a, corner[a] + (1.0 - u) * inv_strata, bin, j1);
            bins[d + a] = static_cast<std::uint32_t>(bin);
          }
        }
        jac[0] = j0;
        if (group == 2) jac[1] = j1;
      };
      // Recording: a sample as seen from the candidate next lattices — its first point's y
      // (recovered by the grid's inverse within the increment draw() found, off the hot path)
      // gives its cube on each.
      auto lattice_sample = [&](const double* x, const std::uint32_t* bins, double sample, double w) {
        LatticeSample rec{{0, 0}, sample, w};
        for (std::size_t a = 0; a < d; ++a) {
          const double y = grid.inverse_in(a, (x[a] - box.lower(a)) / box.width(a), bins[a]);
          for (int r = 0; r < 2; ++r)
            if (rec_m[r] > 0) {
              const auto digit = std::min(rec_m[r] - 1, static_cast<std::size_t>(y * static_cast<double>(rec_m[r])));
              rec.cube[r] += static_cast<std::uint32_t>(digit * rec_stride[r][a]);
            }
        }
        return rec;
      };
      // Σ w·f·g over the chunk's points, summed per hypercube: the estimate of ∫ f² dx = E_y[f²J]
      // for V_plain (IterationEstimate::plain_variance; not reported with defensive sampling).
      double second = 0.0;
      // The values g = f·J of one sample's points: training Σ w g² per axis increment, with
      // w = V/(evaluations in the cube), and the sample (the pair mean, returned) into the cube's sums.
      // With defensive sampling, a point where the uniform points own the integrand counts 0.
      // (g₀, g₁ by value: copying a just-written g[2] as one 16-byte load stalled store
      // forwarding, 11 % of the loop on a cheap integrand.)
      auto consume = [&](ShiftedSum& sums, double w, double g0, double g1, const double* jac, std::uint64_t n_h,
                         const std::uint32_t* bins) {
        double gw0 = g0, gw1 = g1;
        if (n_uniform > 0) {
          if (defensive.uniform_owns(jac[0], n_h)) gw0 = 0.0;
          if (group == 2 && defensive.uniform_owns(jac[1], n_h)) gw1 = 0.0;
        }
        if (train_grid) {
          const double t0 = w * g0 * gw0;
          for (std::size_t a = 0; a < d; ++a) train.add(a, bins[a], t0);
          if (group == 2) {
            const double t1 = w * g1 * gw1;
            for (std::size_t a = 0; a < d; ++a) train.add(a, bins[d + a], t1);
          }
        }
        const double sample = group == 2 ? 0.5 * (gw0 + gw1) : gw0;
        sums.add(sample);
        return sample;
      };
      auto weight = [&](std::uint64_t h) { return cube_volume / static_cast<double>(count[h] * group); };

      if constexpr (Integrand<F>) {
        // f inlined into the loop: no buffers. The recording variant is a separate
        // instantiation, so the usual loop carries no trace of it (measured: a run-time test
        // per sample cost 12 % on a cheap integrand).
        auto sample_cubes = [&](auto record) {
          std::vector<double> x(group * d);
          std::vector<std::uint32_t> bins(group * d);
          for (std::uint64_t h = chunk_begin[c]; h < chunk_begin[c + 1]; ++h, next_cube()) {
            ShiftedSum sums;
            const double w = weight(h);
            double fg = 0.0;  // Σ f·g in the cube
            for (std::uint64_t q = 0; q < count[h]; ++q) {
              double jac[2] = {}, g[2] = {};
              draw(x.data(), bins.data(), jac);
              for (std::size_t i = 0; i < group; ++i) {
                const double fx = static_cast<double>(f(std::span<const double>(x.data() + i * d, d)));
                g[i] = fx * jac[i];
                fg += fx * g[i];
              }
              const double sample = consume(sums, w, g[0], g[1], jac, count[h], bins.data());
              if constexpr (decltype(record)::value)
                recs->push_back(lattice_sample(x.data(), bins.data(), sample, w));
            }
            second += w * fg;
            stat[h] = CubeStat(sums);
          }
        };
        if (recs) sample_cubes(std::true_type{});
        else sample_cubes(std::false_type{});
      } else {
        // Batched: samples are generated in blocks, evaluated in one call, then consumed in
        // generation order — the same arithmetic as the point path, bit for bit.
        auto sample_blocks = [&](auto record) {
          constexpr std::size_t block_samples = 128;
          std::vector<double> xs(block_samples * group * d), values(block_samples * group),
              jac(block_samples * group);
          std::vector<std::uint32_t> bins(block_samples * group * d);
          std::vector<std::uint64_t> cube_of(block_samples);
          std::size_t filled = 0;  // samples in the block
          ShiftedSum sums;
          double fg = 0.0;  // Σ f·g in the current cube (summed as the point path does)
          std::uint64_t current = chunk_begin[c];
          auto flush = [&] {
            evaluate_block(f, d, std::span<const double>(xs.data(), filled * group * d),
                           std::span<double>(values.data(), filled * group));
            for (std::size_t q = 0; q < filled; ++q) {
              if (cube_of[q] != current) {
                stat[current] = CubeStat(sums);
                second += weight(current) * fg;
                sums = ShiftedSum{};
                fg = 0.0;
                current = cube_of[q];
              }
              double g[2] = {};
              for (std::size_t i = 0; i < group; ++i) {
                g[i] = values[q * group + i] * jac[q * group + i];
                fg += values[q * group + i] * g[i];
              }
              const double sample = consume(sums, weight(current), g[0], g[1], &jac[q * group], count[current],
                                            &bins[q * group * d]);
              if constexpr (decltype(record)::value)
                recs->push_back(lattice_sample(&xs[q * group * d], &bins[q * group * d], sample, weight(current)));
            }
            filled = 0;
          };
          for (std::uint64_t h = chunk_begin[c]; h < chunk_begin[c + 1]; ++h, next_cube())
            for (std::uint64_t q = 0; q < count[h]; ++q) {
              cube_of[filled] = h;
              draw(&xs[filled * group * d], &bins[filled * group * d], &jac[filled * group]);
              if (++filled == block_samples) flush();
            }
          if (filled > 0) flush();
          stat[current] = CubeStat(sums);
          second += weight(current) * fg;
        };
        if (recs) sample_blocks(std::true_type{});
        else sample_blocks(std::false_type{});
      }
      chunk_second[c] = second;
    });

    // The defensive points, in chunks of their own (addressed streams, merged in order).
    std::vector<Accumulator> uniform_stat(uniform_chunks);
    parallel_for_index(uniform_chunks, opt.threads, [&](std::uint64_t c) {
      RandomStream rng(opt.seed, hash_combine(hash_combine(static_cast<std::uint64_t>(k), ~0ull), c));
      VegasTraining& train = training[chunks + c];
      if (train_grid) train.reset(d, p.increments);
      const std::uint64_t begin = c * opt.chunk, end = std::min(n_uniform, begin + opt.chunk);
      uniform_stat[c] = defensive_points(f, box, grid, strata, count, defensive, n_uniform, begin, end, rng,
                                         train_grid ? &train : nullptr);
    });

    // Iteration estimate (serial, in hypercube order) and the next allocation.
    double value = 0.0, variance = 0.0;
    double sum_a2_dof = 0.0;  // Σ a²/dof over the variance's terms a, for the Satterthwaite ν
    if (n_uniform > 0) {
      Accumulator all;
      for (const auto& a : uniform_stat) all.merge(a);
      value += static_cast<double>(n_uniform) * all.mean();
      const double a = static_cast<double>(n_uniform) * all.variance();
      variance += a;
      if (n_uniform > 1) sum_a2_dof += a * a / static_cast<double>(n_uniform - 1);
    }
    double sum_sigma = 0.0, sum_var = 0.0;  // Σσ̃_h, Σσ̃_h² for the Neyman gain
    const bool measure_gain = may_coarsen && k + 1 < opt.iterations;
    for (std::uint64_t h = 0; h < nh; ++h) {
      const CubeStat& s = stat[h];
      const double var_g = s.n > 1 ? s.m2 / static_cast<double>(s.n - 1) : 0.0;
      value += cube_volume * s.mean;
      const double a = cube_volume * cube_volume * var_g / static_cast<double>(s.n);
      variance += a;
      if (s.n > 1) sum_a2_dof += a * a / static_cast<double>(s.n - 1);
      pooled_m2[h] = allocation_memory * pooled_m2[h] + s.m2;
      pooled_dof[h] = allocation_memory * pooled_dof[h] + static_cast<double>(s.n - 1);
      if (opt.beta > 0.0 && k + 1 < opt.iterations)
        sigf[h] = approx_pow(pooled_m2[h] / pooled_dof[h], 0.5 * opt.beta);
      if (measure_gain) {
        const double v = pooled_m2[h] / pooled_dof[h];
        sum_var += v;
        sum_sigma += std::sqrt(v);
      }
    }
    // Ĝ = (uniform-allocation variance) / (Neyman-allocation variance) on this lattice.
    const double gain = measure_gain && sum_sigma > 0.0
                            ? static_cast<double>(nh) * sum_var / (sum_sigma * sum_sigma)
                            : 0.0;
    if (measure_gain) {
      coarsen = gain > opt.redistribution_gain;
      hold = opt.hold_gain > 0.0 && opt.hold_cubes > 0.0 && gain > opt.hold_gain &&
             static_cast<double>(nh) <= opt.hold_cubes * gain;
    }
    double second = 0.0;  // estimate of ∫ f² dx over the grid points' region
    for (double m : chunk_second) second += m;
    result.per_iteration.push_back(
        {value, std::sqrt(variance), (neval - n_uniform) / group * group + n_uniform, k < opt.warmup, nh, gain,
         sum_a2_dof > 0.0 ? variance * variance / sum_a2_dof : std::numeric_limits<double>::infinity(),
         n_uniform == 0 ? std::max(box_volume * second - value * value, 0.0) : 0.0});

    if (train_grid) {
      total.reset(d, p.increments);
      for (std::uint64_t c = 0; c < chunks + uniform_chunks; ++c) total.merge(training[c]);
      grid.refine(total, opt.alpha);
    }
    if (may_fall_back && k >= opt.warmup && k + 1 < opt.iterations &&
        adaptation_fails(result.per_iteration.back())) {
      // The rest of the budget: one uniform iteration (vegas_fallback.h); the adapted ones are discarded.
      for (auto& it : result.per_iteration) it.warmup = true;
      std::uint64_t n = 0;
      for (std::size_t j = static_cast<std::size_t>(k) + 1; j < p.evaluations.size(); ++j) n += p.evaluations[j];
      const std::size_t strata_u = automatic_strata(n, static_cast<double>(fallback_points_per_cube), d);
      result.per_iteration.push_back(uniform_iteration(f, box, n, strata_u, opt.seed, static_cast<std::uint64_t>(k) + 1,
                                                       opt.threads, opt.chunk));
      result.uniform_fallback = true;
      iterations_run = k + 2;
      break;
    }
  }
  result.iterations = iterations_run;
  if (trained) *trained = grid;
  for (auto& r : ws.lattice_samples) std::vector<LatticeSample>().swap(r);  // up to 48 MB: not kept
  combine_iterations(result, opt.weighting);
  result.estimate.seconds = clock.seconds();
  return result;
}

}  // namespace ruleta::mc
