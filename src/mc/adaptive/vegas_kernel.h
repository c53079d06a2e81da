// The sampling kernel of VEGAS+: one chunk of hypercubes of one iteration, for a point or a
// batched integrand (vegas.h runs the chunks, vegas_lattice.h makes them).
//
// A sample of hypercube h (lower corner c_h in y, side 1/M) is a uniform y in it and, with
// antithetic pairs, its reflection y' = 2c_h + 1/M − y through the cube's centre (Hammersley &
// Morton 1956); x = grid(y) (vegas_grid.h) and its value is the pair mean of
// g = f(box(x))·J(y)·vol(box). Per sample the kernel
//   • adds g (the pair mean) to the cube's ShiftedSum (its ḡ_h and s_h², CubeStat),
//   • trains the grid with w·g² per axis increment of each point, w = V/(evaluations in the
//     cube) (VegasTraining: the estimate of ∫(fJ)² dy per increment),
//   • adds w·f·g to Σ w f g, the estimate of ∫f² dx = E_y[f²J] for plain Monte Carlo's variance
//     (IterationEstimate::plain_variance),
//   • with defensive sampling (vegas_defensive.h), counts 0 for a point the uniform points own,
//   • when the lattice records (lattice_samples.h), records the sample on the candidate lattices.
// The point form evaluates f inside the loop; the batched form draws blocks of samples,
// evaluates each block in one call and consumes it in generation order — the same arithmetic,
// bit for bit. Recording and the evaluations per sample (1, or 2 with antithetic pairs) are
// template parameters, so the usual loop carries no trace of recording and no branch on pairs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mc/accumulator.h"
#include "mc/adaptive/lattice_samples.h"
#include "mc/adaptive/vegas_defensive.h"
#include "mc/adaptive/vegas_grid.h"
#include "mc/adaptive/vegas_lattice.h"
#include "mc/box.h"
#include "mc/integrand.h"
#include "mc/rng.h"

namespace ruleta::mc::vegas_detail {

// What every chunk of one iteration shares.
struct IterationSetup {
  const Box& box;
  const VegasGrid& grid;
  VegasLattice& lattice;
  std::size_t group;  // evaluations per sample: 2 with antithetic pairs, else 1
  double box_volume;
  std::uint64_t n_uniform;  // defensive points of the iteration (0: no defensive sampling)
  DefensiveRule defensive;
  bool train_grid;
};

// The mixed-radix digits of a hypercube (its stratum per axis) and its lower corner in y,
// stepped through the cubes in index order.
class CubeCursor {
 public:
  CubeCursor(std::uint64_t cube, std::size_t dim, std::size_t strata)
      : strata_(strata),
        inv_strata_(1.0 / static_cast<double>(strata)),
        digits_(dim),
        corner_(dim) {
    for (std::size_t a = 0; a < dim; ++a) {
      digits_[a] = static_cast<std::size_t>(cube % strata);
      corner_[a] = static_cast<double>(digits_[a]) * inv_strata_;
      cube /= strata;
    }
  }
  void next() {
    for (std::size_t a = 0; a < digits_.size(); ++a) {
      if (++digits_[a] < strata_) {
        corner_[a] = static_cast<double>(digits_[a]) * inv_strata_;
        return;
      }
      digits_[a] = 0;
      corner_[a] = 0.0;
    }
  }
  const double* corner() const { return corner_.data(); }

 private:
  std::size_t strata_;
  double inv_strata_;
  std::vector<std::size_t> digits_;
  std::vector<double> corner_;
};

template <AnyIntegrand F>
class ChunkSampler {
 public:
  ChunkSampler(const F& f, const IterationSetup& setup, std::uint64_t chunk, VegasTraining& train)
      : f_(f),
        s_(setup),
        d_(setup.box.dim()),
        strata_(setup.lattice.strata()),
        inv_strata_(1.0 / static_cast<double>(strata_)),
        cube_volume_(1.0 / static_cast<double>(setup.lattice.cubes())),
        count_(setup.lattice.count()),
        stat_(setup.lattice.stat()),
        begin_(setup.lattice.chunk_begin(chunk)),
        end_(setup.lattice.chunk_begin(chunk + 1)),
        recs_(setup.lattice.records(chunk)),
        train_(train) {
    if (recs_) {
      recs_->clear();
      std::uint64_t n = 0;  // the chunk's samples: one record each, no regrowth
      for (std::uint64_t h = begin_; h < end_; ++h) n += count_[h];
      recs_->reserve(n);
    }
  }

  // Samples the chunk's cubes into their CubeStat with the numbers of RandomStream(seed,
  // stream); returns Σ w·f·g over its points.
  double run(std::uint64_t seed, std::uint64_t stream) {
    if (s_.group == 2)
      run<2>(seed, stream);
    else
      run<1>(seed, stream);
    return second_;
  }

 private:
  // The evaluations per sample are a template parameter, so the loops know them.
  template <std::size_t Group>
  void run(std::uint64_t seed, std::uint64_t stream) {
    if constexpr (Integrand<F>) {
      if (recs_)
        sample_points<true, Group>(seed, stream);
      else
        sample_points<false, Group>(seed, stream);
    } else {
      if (recs_)
        sample_blocks<true, Group>(seed, stream);
      else
        sample_blocks<false, Group>(seed, stream);
    }
  }

  static constexpr std::size_t block_samples = 128;

  // The constants of the sampling loop, copied into the loop's frame: a local the loop's
  // stores through double* cannot alias, so they stay in registers.
  struct Loop {
    const Box* box;
    const VegasGrid* grid;
    std::size_t d;
    double inv_strata, box_volume;
    std::uint64_t n_uniform;
    DefensiveRule defensive;
    bool train_grid;
  };
  Loop loop() const {
    return {&s_.box,       &s_.grid,     d_,           inv_strata_,
            s_.box_volume, s_.n_uniform, s_.defensive, s_.train_grid};
  }

  double weight(std::uint64_t h) const {
    return cube_volume_ / static_cast<double>(count_[h] * s_.group);
  }

  // One sample of the current hypercube: a uniform y in it (x = grid(y), its bins and J·vol)
  // and, antithetic, the reflection 2c_h − y in the second slot.
  template <std::size_t Group>
  static void draw(const Loop& k, RandomStream& rng, const double* corner, double* x,
                   std::uint32_t* bins, double* jac) {
    const std::size_t d = k.d;
    const Box& box = *k.box;
    const VegasGrid& grid = *k.grid;
    double j0 = k.box_volume, j1 = k.box_volume;
    for (std::size_t a = 0; a < d; ++a) {
      const double u = rng.uniform();
      std::size_t bin;
      x[a] = box.lower(a) + box.width(a) * grid.map(a, corner[a] + u * k.inv_strata, bin, j0);
      bins[a] = static_cast<std::uint32_t>(bin);
      if (Group == 2) {
        x[d + a] = box.lower(a) +
                   box.width(a) * grid.map(a, corner[a] + (1.0 - u) * k.inv_strata, bin, j1);
        bins[d + a] = static_cast<std::uint32_t>(bin);
      }
    }
    jac[0] = j0;
    if (Group == 2) jac[1] = j1;
  }

  // The values g = f·J of one sample's points: training Σ w g² per axis increment, with
  // w = V/(evaluations in the cube), and the sample (the pair mean, returned) into the cube's
  // sums. With defensive sampling, a point where the uniform points own the integrand counts 0.
  // (g₀, g₁ by value: copying a just-written g[2] as one 16-byte load stalls store forwarding.)
  template <std::size_t Group>
  static double consume(const Loop& k, VegasTraining& train, ShiftedSum& sums, double w, double g0,
                        double g1, const double* jac, std::uint64_t n_h,
                        const std::uint32_t* bins) {
    const std::size_t d = k.d;
    double gw0 = g0, gw1 = g1;
    if (k.n_uniform > 0) {
      if (k.defensive.uniform_owns(jac[0], n_h)) gw0 = 0.0;
      if (Group == 2 && k.defensive.uniform_owns(jac[1], n_h)) gw1 = 0.0;
    }
    if (k.train_grid) {
      const double t0 = w * g0 * gw0;
      for (std::size_t a = 0; a < d; ++a) train.add(a, bins[a], t0);
      if (Group == 2) {
        const double t1 = w * g1 * gw1;
        for (std::size_t a = 0; a < d; ++a) train.add(a, bins[d + a], t1);
      }
    }
    const double sample = Group == 2 ? 0.5 * (gw0 + gw1) : gw0;
    sums.add(sample);
    return sample;
  }

  void record(const double* x, const std::uint32_t* bins, double sample, double w) {
    recs_->push_back(s_.lattice.recording().record(s_.grid, s_.box, x, bins, sample, w));
  }

  // Point integrand: f inlined into the loop, no buffers.
  template <bool Record, std::size_t Group>
  void sample_points(std::uint64_t seed, std::uint64_t stream) {
    RandomStream rng(seed, stream);
    const Loop k = loop();
    constexpr std::size_t group = Group;
    const std::size_t d = k.d;
    CubeCursor cube(begin_, d, strata_);
    std::vector<double> x(group * d);
    std::vector<std::uint32_t> bins(group * d);
    for (std::uint64_t h = begin_; h < end_; ++h, cube.next()) {
      ShiftedSum sums;
      const double w = weight(h);
      double fg = 0.0;  // Σ f·g in the cube
      for (std::uint64_t q = 0; q < count_[h]; ++q) {
        double jac[2] = {}, g[2] = {};
        draw<Group>(k, rng, cube.corner(), x.data(), bins.data(), jac);
        for (std::size_t i = 0; i < group; ++i) {
          const double fx = static_cast<double>(f_(std::span<const double>(x.data() + i * d, d)));
          g[i] = fx * jac[i];
          fg += fx * g[i];
        }
        const double sample =
            consume<Group>(k, train_, sums, w, g[0], g[1], jac, count_[h], bins.data());
        if constexpr (Record) record(x.data(), bins.data(), sample, w);
      }
      second_ += w * fg;
      stat_[h] = CubeStat(sums);
    }
  }

  // Batched integrand: blocks of samples, evaluated in one call, consumed in generation order.
  template <bool Record, std::size_t Group>
  void sample_blocks(std::uint64_t seed, std::uint64_t stream) {
    RandomStream rng(seed, stream);
    const Loop k = loop();
    constexpr std::size_t group = Group;
    const std::size_t d = k.d;
    CubeCursor cube(begin_, d, strata_);
    std::vector<double> xs(block_samples * group * d), values(block_samples * group),
        jac(block_samples * group);
    std::vector<std::uint32_t> bins(block_samples * group * d);
    std::vector<std::uint64_t> cube_of(block_samples);
    std::size_t filled = 0;  // samples in the block
    ShiftedSum sums;
    double fg = 0.0;  // Σ f·g in the current cube (summed as the point form does)
    std::uint64_t current = begin_;
    auto flush = [&] {
      evaluate_block(f_, d, std::span<const double>(xs.data(), filled * group * d),
                     std::span<double>(values.data(), filled * group));
      for (std::size_t q = 0; q < filled; ++q) {
        if (cube_of[q] != current) {
          stat_[current] = CubeStat(sums);
          second_ += weight(current) * fg;
          sums = ShiftedSum{};
          fg = 0.0;
          current = cube_of[q];
        }
        double g[2] = {};
        for (std::size_t i = 0; i < group; ++i) {
          g[i] = values[q * group + i] * jac[q * group + i];
          fg += values[q * group + i] * g[i];
        }
        const double sample =
            consume<Group>(k, train_, sums, weight(current), g[0], g[1], &jac[q * group],
                           count_[current], &bins[q * group * d]);
        if constexpr (Record)
          record(&xs[q * group * d], &bins[q * group * d], sample, weight(current));
      }
      filled = 0;
    };
    for (std::uint64_t h = begin_; h < end_; ++h, cube.next())
      for (std::uint64_t q = 0; q < count_[h]; ++q) {
        cube_of[filled] = h;
        draw<Group>(k, rng, cube.corner(), &xs[filled * group * d], &bins[filled * group * d],
                    &jac[filled * group]);
        if (++filled == block_samples) flush();
      }
    if (filled > 0) flush();
    stat_[current] = CubeStat(sums);
    second_ += weight(current) * fg;
  }

  const F& f_;
  const IterationSetup& s_;
  const std::size_t d_, strata_;
  const double inv_strata_, cube_volume_;
  const std::span<const std::uint64_t> count_;
  const std::span<CubeStat> stat_;
  const std::uint64_t begin_, end_;
  std::vector<LatticeSample>* const recs_;
  VegasTraining& train_;
  double second_ = 0.0;  // Σ w·f·g over the chunk's points
};

}  // namespace ruleta::mc::vegas_detail
