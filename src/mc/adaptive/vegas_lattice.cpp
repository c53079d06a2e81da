#include "mc/adaptive/vegas_lattice.h"

#include <algorithm>
#include <cmath>

namespace ruleta::mc::vegas_detail {

void allocate(std::span<const double> weight, std::uint64_t total, std::vector<std::uint64_t>& n) {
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
    std::uint64_t upto =
        h + 1 == m ? extra
                   : std::min<std::uint64_t>(
                         extra, static_cast<std::uint64_t>(share * static_cast<double>(extra)));
    upto = std::max(upto, given);
    n[h] = min_per_hypercube + (upto - given);
    given = upto;
  }
}

VegasLattice::VegasLattice(const VegasOptions& options, const Plan& plan, std::size_t dim,
                           LatticeStorage& storage)
    : o_(options),
      plan_(plan),
      dim_(dim),
      s_(storage),
      may_coarsen_(options.beta > 0.0 && options.redistribution_gain > 0.0 &&
                   options.hypercubes_per_axis == 0) {}

void VegasLattice::begin(int k, std::uint64_t samples, std::size_t group,
                         std::uint64_t chunk_points) {
  const auto ku = static_cast<std::size_t>(k);
  std::size_t m = coarsen_ ? plan_.coarse_strata[ku] : plan_.strata[ku];
  if (hold_) m = std::min(m, strata_);
  if (m != strata_) move_statistics(m);
  allocate(s_.sigf, samples, s_.count);  // samples per hypercube; all weights 0 → uniform
  std::vector<std::uint64_t>& begin = s_.chunk_begin;
  begin.clear();
  std::uint64_t acc = 0;
  for (std::uint64_t h = 0; h < cubes_; ++h) {
    if (acc == 0) begin.push_back(h);
    acc += s_.count[h] * group;
    if (acc >= chunk_points) acc = 0;
  }
  begin.push_back(cubes_);
  // A coarse iteration records each sample's cube on the next iteration's candidate lattices
  // that differ from its own (lattice_samples.h).
  recording_ = LatticeRecording{};
  if (o_.lattice_samples && coarsen_ && k + 1 < o_.iterations && o_.beta > 0.0 &&
      dim_ <= max_recorded_dim && samples <= max_lattice_samples) {
    const std::size_t next[2] = {plan_.strata[ku + 1], plan_.coarse_strata[ku + 1]};
    for (int r = 0; r < 2; ++r)
      if (next[r] != strata_) {
        recording_.strata[r] = next[r];
        for (std::size_t a = 0; a < dim_; ++a)
          recording_.stride[r][a] = a == 0 ? 1 : recording_.stride[r][a - 1] * next[r];
      }
  }
  recorded_chunks_ = recording_.active() ? chunks() : 0;
  if (recording_.active() && s_.samples.size() < chunks()) s_.samples.resize(chunks());
}

// New hypercube lattice: each new hypercube inherits the pooled variance of the old one
// holding its centre (nothing to inherit in the first iteration: uniform allocation) — or,
// after a coarse iteration that recorded its samples on this lattice, the estimate from them.
void VegasLattice::move_statistics(std::size_t m_new) {
  const std::uint64_t nh_new = ipow(m_new, dim_, max_hypercubes);
  std::vector<double>&m2_new = s_.m2_next, &dof_new = s_.dof_next;
  m2_new.assign(nh_new, 0.0);
  dof_new.assign(nh_new, 0.0);
  if (cubes_ > 0) {
    // Per axis, new stratum i lies in old stratum ⌊(2i + 1)·M_old / (2M_new)⌋; walk the new
    // cubes with a mixed-radix counter, keeping the old cube's index up to date.
    std::vector<std::uint64_t> old_of(m_new), scale(dim_), digit(dim_, 0);
    for (std::size_t i = 0; i < m_new; ++i) old_of[i] = (2 * i + 1) * strata_ / (2 * m_new);
    std::uint64_t old = 0;
    for (std::size_t a = 0; a < dim_; ++a) {
      scale[a] = a == 0 ? 1 : scale[a - 1] * strata_;
      old += scale[a] * old_of[0];
    }
    for (std::uint64_t h = 0; h < nh_new; ++h) {
      m2_new[h] = s_.pooled_m2[old];
      dof_new[h] = s_.pooled_dof[old];
      for (std::size_t a = 0; a < dim_; ++a) {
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
  if (cubes_ > 0 && (recording_.strata[0] == m_new || recording_.strata[1] == m_new))
    statistics_from_samples(std::span(s_.samples.data(), recorded_chunks_),
                            recording_.strata[0] == m_new ? 0 : 1, m2_new, dof_new, s_.scratch);
  s_.pooled_m2.swap(m2_new);
  s_.pooled_dof.swap(dof_new);
  strata_ = m_new;
  cubes_ = nh_new;
  s_.sigf.assign(cubes_, 0.0);
  if (o_.beta > 0.0)
    for (std::uint64_t h = 0; h < cubes_; ++h)
      if (s_.pooled_dof[h] > 0.0)
        s_.sigf[h] = approx_pow(s_.pooled_m2[h] / s_.pooled_dof[h], 0.5 * o_.beta);
  s_.count.assign(cubes_, 0);
  s_.stat.assign(cubes_, CubeStat());
}

double VegasLattice::finish(int k, IterationSums& sums) {
  const bool more = k + 1 < o_.iterations;
  const double cube_volume = 1.0 / static_cast<double>(cubes_);
  const bool weigh_next = o_.beta > 0.0 && more;
  const double exponent = 0.5 * o_.beta;
  const bool measure_gain = may_coarsen_ && more;
  // Locals, so that the stores into the pooled statistics cannot alias them.
  double value = sums.value, variance = sums.variance, a2_over_dof = sums.a2_over_dof,
         magnitude = std::abs(sums.value);
  double sum_sigma = 0.0, sum_var = 0.0;  // Σσ̃_h, Σσ̃_h² for the Neyman gain
  const CubeStat* stat = s_.stat.data();
  double *pooled_m2 = s_.pooled_m2.data(), *pooled_dof = s_.pooled_dof.data(),
         *sigf = s_.sigf.data();
  for (std::uint64_t h = 0; h < cubes_; ++h) {
    const CubeStat& s = stat[h];
    const double var_g = s.n > 1 ? s.m2 / static_cast<double>(s.n - 1) : 0.0;
    value += cube_volume * s.mean;
    magnitude += cube_volume * std::abs(s.mean);
    const double a = cube_volume * cube_volume * var_g / static_cast<double>(s.n);
    variance += a;
    if (s.n > 1) a2_over_dof += a * a / static_cast<double>(s.n - 1);
    pooled_m2[h] = allocation_memory * pooled_m2[h] + s.m2;
    pooled_dof[h] = allocation_memory * pooled_dof[h] + static_cast<double>(s.n - 1);
    if (weigh_next) sigf[h] = approx_pow(pooled_m2[h] / pooled_dof[h], exponent);
    if (measure_gain) {
      const double v = pooled_m2[h] / pooled_dof[h];
      sum_var += v;
      sum_sigma += std::sqrt(v);
    }
  }
  sums = {value, variance, a2_over_dof, magnitude};
  // Ĝ = (uniform-allocation variance) / (Neyman-allocation variance) on this lattice.
  const double gain = measure_gain && sum_sigma > 0.0
                          ? static_cast<double>(cubes_) * sum_var / (sum_sigma * sum_sigma)
                          : 0.0;
  if (measure_gain) {
    coarsen_ = gain > o_.redistribution_gain;
    hold_ = o_.hold_gain > 0.0 && o_.hold_cubes > 0.0 && gain > o_.hold_gain &&
            static_cast<double>(cubes_) <= o_.hold_cubes * gain;
  }
  return gain;
}

void VegasLattice::release_records() {
  for (auto& r : s_.samples) std::vector<LatticeSample>().swap(r);
}

}  // namespace ruleta::mc::vegas_detail
