// MISER: recursive stratified sampling (Press & Farrar 1990, Computers in Physics 4, 190).
//
// miser(R, N) for a region R (volume V_R) and a budget of N evaluations:
//   • N < N_bisect: plain Monte Carlo in R, Î_R = V_R·ḡ, σ̂²_R = V_R² s²/N (a leaf);
//   • otherwise spend N_pre = max(p·N, N_min) points uniform in R, and for every axis j
//     estimate the standard deviations σ_{l,j}, σ_{r,j} of f in the two halves of R cut at its
//     midpoint (moved by ±dither·width/2 when dither > 0); bisect along the axis minimising
//       σ_l^{2/(1+α)} + σ_r^{2/(1+α)}
//     and give the halves the remaining N − N_pre points in the ratio σ_l^{2/(1+α)} : σ_r^{2/(1+α)}
//     (α = 2: the variance of a sub-estimate falls like N^−α for smooth f, Press & Farrar §3);
//   • Î_R = Î_l + Î_r, σ̂²_R = σ̂²_l + σ̂²_r.
// The pre-sample only chooses the cut; the estimate uses the halves' own points, so it stays
// unbiased (the allocation depends only on points that are not reused).
//
// Determinism: node n of the recursion tree is addressed by its path from the root
// (root = 1, children hash_combine(n, 0 | 1)); it draws from RandomStream(seed, n), and
// sub-results are summed left + right. Subtrees above `parallel_threshold` points run as
// parallel tasks, so the result is bit-identical for any thread count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include "mc/adaptive/adaptive_result.h"
#include "mc/box.h"
#include "mc/integrand.h"
#include "mc/parallel.h"
#include "mc/rng.h"

namespace ruleta::mc {

struct MiserOptions {
  std::uint64_t evaluations = 1'000'000;      // total integrand calls, pre-samples included
  double estimate_fraction = 0.1;             // p: share of a node's points used to choose the cut
  std::uint64_t min_calls = 0;                // N_min per pre-sample; 0 = 16·d
  std::uint64_t min_calls_per_bisection = 0;  // N_bisect; 0 = 32·N_min
  double alpha = 2.0;                         // variance exponent of the allocation rule
  double dither = 0.0;                        // random shift of the cut, fraction of half a side
  bool stratified_leaves = true;  // leaves: m^d sub-cubes of ≥ 2 points (false: plain)
  std::uint64_t seed = 1;
  int threads = 0;                              // 0 = all hardware threads
  std::uint64_t parallel_threshold = 1u << 15;  // subtrees at least this big run as tasks
};

namespace miser_detail {

struct Result {
  double value = 0.0, variance = 0.0;
  std::uint64_t evaluations = 0, samples = 0;
};

struct Config {
  std::size_t dim;
  std::uint64_t min_calls, min_bisect;
  double fraction, exponent, dither;
  std::uint64_t seed, parallel_threshold;
  bool stratified_leaves;
  const Box* box;
};

inline constexpr std::size_t block = 256;

// Draws n points uniform in [lo, hi] ⊂ [0,1]^d, evaluates f, and hands each block
// (points in unit coordinates, values) to `sink`.
template <class F, class Sink>
void sample_region(F& f, const Config& c, const std::vector<double>& lo,
                   const std::vector<double>& hi, std::uint64_t n, RandomStream& rng, Sink&& sink) {
  const std::size_t d = c.dim;
  std::vector<double> us(block * d), xs(block * d), values(block);
  std::uint64_t done = 0;
  while (done < n) {
    const std::size_t m = static_cast<std::size_t>(std::min<std::uint64_t>(block, n - done));
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t a = 0; a < d; ++a) {
        const double u = lo[a] + (hi[a] - lo[a]) * rng.uniform();
        us[i * d + a] = u;
        xs[i * d + a] = c.box->lower(a) + c.box->width(a) * u;
      }
    evaluate_block(f, d, std::span<const double>(xs.data(), m * d),
                   std::span<double>(values.data(), m));
    sink(std::span<const double>(us.data(), m * d), std::span<const double>(values.data(), m));
    done += m;
  }
}

// A leaf of n points. With stratified leaves (and n ≥ 4) the leaf is cut into m^d equal
// sub-cubes, m = ⌊(n/2)^{1/d}⌋, each with n_c ≥ 2 uniform points (the n − 2m^d extra points
// spread evenly), so Î = Σ_c (V/m^d) ḡ_c and σ̂² = Σ_c (V/m^d)² s_c²/n_c — stratified sampling
// with an unbiased variance estimate, which for smooth f is far below plain Monte Carlo's.
// Otherwise (m = 1) plain Monte Carlo: Î = V ḡ, σ̂² = V² s²/n.
template <class F>
Result leaf(F& f, const Config& c, const std::vector<double>& lo, const std::vector<double>& hi,
            std::uint64_t n, double volume, RandomStream& rng) {
  const std::size_t d = c.dim;
  std::size_t m = 1;
  if (c.stratified_leaves && n >= 4) {
    m = static_cast<std::size_t>(
        std::floor(std::pow(static_cast<double>(n) / 2.0, 1.0 / static_cast<double>(d)) + 1e-9));
    while (m > 1 &&
           std::pow(static_cast<double>(m), static_cast<double>(d)) * 2.0 > static_cast<double>(n))
      --m;
    m = std::max<std::size_t>(m, 1);
  }
  std::uint64_t cubes = 1;
  for (std::size_t a = 0; a < d; ++a) cubes *= m;
  const std::uint64_t base = n / cubes, extra = n % cubes;  // cube h gets base + [h < extra]
  std::vector<double> xs(block * d), values(block), side(d);
  std::vector<std::size_t> digits(d, 0);
  for (std::size_t a = 0; a < d; ++a) side[a] = (hi[a] - lo[a]) / static_cast<double>(m);
  struct Segment {
    std::size_t begin, end;
  };
  std::vector<Segment> segments;
  double value = 0.0, variance = 0.0;
  const double cube_volume = volume / static_cast<double>(cubes);
  // Per-cube running (mean, M2, n) of the cube currently being filled across blocks.
  double cur_mean = 0.0, cur_m2 = 0.0;
  std::uint64_t cur_n = 0;
  auto close_cube = [&] {
    const double var = cur_n > 1 ? cur_m2 / static_cast<double>(cur_n - 1) : 0.0;
    value += cube_volume * cur_mean;
    variance += cube_volume * cube_volume * var / static_cast<double>(cur_n);
    cur_mean = cur_m2 = 0.0;
    cur_n = 0;
  };
  std::size_t filled = 0;
  std::vector<char> closes;  // closes[k]: segment k ends its cube
  auto flush = [&] {
    evaluate_block(f, d, std::span<const double>(xs.data(), filled * d),
                   std::span<double>(values.data(), filled));
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const Segment& sgm = segments[k];
      double sum = 0.0;
      for (std::size_t i = sgm.begin; i < sgm.end; ++i) sum += values[i];
      const double nb = static_cast<double>(sgm.end - sgm.begin), bm = sum / nb;
      double bm2 = 0.0;
      for (std::size_t i = sgm.begin; i < sgm.end; ++i) bm2 += (values[i] - bm) * (values[i] - bm);
      const double na = static_cast<double>(cur_n), delta = bm - cur_mean;
      cur_mean += delta * (nb / (na + nb));
      cur_m2 += bm2 + delta * delta * (na * nb / (na + nb));
      cur_n += sgm.end - sgm.begin;
      if (closes[k]) close_cube();
    }
    segments.clear();
    closes.clear();
    filled = 0;
  };
  for (std::uint64_t h = 0; h < cubes; ++h) {
    std::uint64_t left = base + (h < extra ? 1 : 0);
    while (left > 0) {
      const std::size_t take =
          static_cast<std::size_t>(std::min<std::uint64_t>(left, block - filled));
      for (std::size_t i = filled; i < filled + take; ++i)
        for (std::size_t a = 0; a < d; ++a) {
          const double u = lo[a] + side[a] * (static_cast<double>(digits[a]) + rng.uniform());
          xs[i * d + a] = c.box->lower(a) + c.box->width(a) * u;
        }
      segments.push_back({filled, filled + take});
      left -= take;
      closes.push_back(left == 0 ? 1 : 0);
      filled += take;
      if (filled == block) flush();
    }
    for (std::size_t a = 0; a < d && ++digits[a] == m; ++a) digits[a] = 0;  // next cube
  }
  if (filled > 0) flush();
  return {value, variance, n, n};
}

template <class F>
Result recurse(F& f, const Config& c, std::vector<double> lo, std::vector<double> hi,
               std::uint64_t n, std::uint64_t node) {
  const std::size_t d = c.dim;
  double volume = c.box->volume();
  for (std::size_t a = 0; a < d; ++a) volume *= hi[a] - lo[a];
  RandomStream rng(c.seed, node);

  const std::uint64_t pre = std::max<std::uint64_t>(
      c.min_calls, static_cast<std::uint64_t>(c.fraction * static_cast<double>(n)));
  if (n < c.min_bisect || n < pre + 4) return leaf(f, c, lo, hi, n, volume, rng);

  // Pre-sample: per axis and half, Σ1, Σf, Σf² about a shift (the first value) for stability.
  std::vector<double> mid(d);
  for (std::size_t a = 0; a < d; ++a) {
    const double shift = c.dither > 0.0 ? c.dither * (2.0 * rng.uniform() - 1.0) : 0.0;
    mid[a] = lo[a] + (hi[a] - lo[a]) * 0.5 * (1.0 + shift);
  }
  std::vector<double> s1(2 * d, 0.0), sf(2 * d, 0.0), sf2(2 * d, 0.0);
  bool have_shift = false;
  double shift = 0.0;
  sample_region(f, c, lo, hi, pre, rng, [&](std::span<const double> us, std::span<const double> v) {
    if (!have_shift && !v.empty()) shift = v[0], have_shift = true;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double g = v[i] - shift;
      for (std::size_t a = 0; a < d; ++a) {
        const std::size_t side = 2 * a + (us[i * d + a] >= mid[a] ? 1 : 0);
        s1[side] += 1.0;
        sf[side] += g;
        sf2[side] += g * g;
      }
    }
  });
  int best = -1;
  double best_sum = std::numeric_limits<double>::infinity(), best_l = 0.0, best_r = 0.0;
  for (std::size_t a = 0; a < d; ++a) {
    const double nl = s1[2 * a], nr = s1[2 * a + 1];
    if (nl < 2.0 || nr < 2.0) continue;
    const double vl = std::max(0.0, (sf2[2 * a] - sf[2 * a] * sf[2 * a] / nl) / (nl - 1.0));
    const double vr =
        std::max(0.0, (sf2[2 * a + 1] - sf[2 * a + 1] * sf[2 * a + 1] / nr) / (nr - 1.0));
    const double wl = std::pow(std::sqrt(vl), c.exponent), wr = std::pow(std::sqrt(vr), c.exponent);
    if (wl + wr < best_sum)
      best_sum = wl + wr, best = static_cast<int>(a), best_l = wl, best_r = wr;
  }
  double frac = 0.5;
  if (best < 0) {  // too few points on some side: cut the longest side in half
    best = 0;
    for (std::size_t a = 1; a < d; ++a)
      if (hi[a] - lo[a] > hi[best] - lo[best]) best = static_cast<int>(a);
    mid[best] = 0.5 * (lo[best] + hi[best]);
  } else if (best_l + best_r > 0.0) {
    frac = best_l / (best_l + best_r);
  }
  const std::uint64_t rest = n - pre;
  const std::uint64_t floor_n =
      std::max<std::uint64_t>(2, std::min<std::uint64_t>(c.min_calls, rest / 2));
  std::uint64_t nl = static_cast<std::uint64_t>(std::llround(frac * static_cast<double>(rest)));
  nl = std::clamp<std::uint64_t>(nl, floor_n, rest - floor_n);
  const std::uint64_t nr = rest - nl;

  const std::size_t axis = static_cast<std::size_t>(best);
  std::vector<double> lo_r = lo, hi_l = hi;
  hi_l[axis] = mid[axis];
  lo_r[axis] = mid[axis];
  Result left, right;
  const std::uint64_t node_l = hash_combine(node, 0), node_r = hash_combine(node, 1);
  auto run_l = [&] { left = nl > 0 ? recurse(f, c, lo, hi_l, nl, node_l) : Result{}; };
  auto run_r = [&] { right = nr > 0 ? recurse(f, c, lo_r, hi, nr, node_r) : Result{}; };
  if (n >= c.parallel_threshold)
    tbb::parallel_invoke(run_l, run_r);
  else
    run_l(), run_r();
  return {left.value + right.value, left.variance + right.variance,
          pre + left.evaluations + right.evaluations, left.samples + right.samples};
}

}  // namespace miser_detail

// MISER estimate of ∫_box f. The result has one "iteration" (and one summary row); χ² is
// undefined: chi2_degrees_of_freedom = 0, chi2_dof and chi2_q NaN.
template <AnyIntegrand F>
AdaptiveResult miser(F&& f, const Box& box, const MiserOptions& opt) {
  const std::size_t d = box.dim();
  auto bad = [](const std::string& what) { throw std::invalid_argument("miser: " + what); };
  if (!(opt.estimate_fraction > 0.0 && opt.estimate_fraction < 1.0))
    bad("estimate fraction must be in (0, 1) (got " + std::to_string(opt.estimate_fraction) + ")");
  if (!(opt.alpha >= 0.0) || !std::isfinite(opt.alpha))
    bad("alpha must be a finite number >= 0 (got " + std::to_string(opt.alpha) + ")");
  if (!(opt.dither >= 0.0 && opt.dither < 1.0))
    bad("dither must be in [0, 1) (got " + std::to_string(opt.dither) + ")");
  miser_detail::Config c;
  c.dim = d;
  c.min_calls = opt.min_calls > 0 ? opt.min_calls : 16 * d;
  c.min_bisect = opt.min_calls_per_bisection > 0 ? opt.min_calls_per_bisection : 32 * c.min_calls;
  if (c.min_calls < 2) bad("min calls must be at least 2");
  if (c.min_bisect < 2 * c.min_calls)
    bad("min calls per bisection (" + std::to_string(c.min_bisect) +
        ") must be at least twice min calls (" + std::to_string(c.min_calls) + ")");
  if (opt.evaluations < 2)
    bad("evaluations must be at least 2 for a variance estimate (got " +
        std::to_string(opt.evaluations) + ")");
  c.fraction = opt.estimate_fraction;
  c.exponent = 2.0 / (1.0 + opt.alpha);
  c.dither = opt.dither;
  c.stratified_leaves = opt.stratified_leaves;
  c.seed = opt.seed;
  c.parallel_threshold = std::max<std::uint64_t>(opt.parallel_threshold, c.min_bisect);
  c.box = &box;
  // The cube [0,1]^d; Config::box maps it (and its volume) onto the box.
  std::vector<double> lo(d, 0.0), hi(d, 1.0);

  Stopwatch clock;
  miser_detail::Result r;
  if (opt.threads == 1) {
    c.parallel_threshold = std::numeric_limits<std::uint64_t>::max();
    r = miser_detail::recurse(f, c, lo, hi, opt.evaluations, 1);
  } else {
    tbb::task_arena arena(opt.threads > 0 ? opt.threads : tbb::task_arena::automatic);
    arena.execute([&] { r = miser_detail::recurse(f, c, lo, hi, opt.evaluations, 1); });
  }
  AdaptiveResult result;
  result.estimate =
      Estimate{r.value, std::sqrt(r.variance), r.samples, r.evaluations, clock.seconds()};
  result.iterations = 1;
  result.per_iteration.push_back({r.value, std::sqrt(r.variance), r.evaluations, false});
  result.summary.push_back(
      {0, r.value, std::sqrt(r.variance), r.evaluations, r.value, std::sqrt(r.variance)});
  return result;
}

}  // namespace ruleta::mc
