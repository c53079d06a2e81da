#include "mc/adaptive/vegas_plan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ruleta::mc::vegas_detail {
namespace {

// ⌊a·k/K⌋ without overflow.
std::uint64_t share(std::uint64_t a, std::uint64_t k, std::uint64_t K) {
  return static_cast<std::uint64_t>(static_cast<unsigned __int128>(a) * k / K);
}

}  // namespace

std::uint64_t ipow(std::uint64_t base, std::size_t e, std::uint64_t cap) {
  std::uint64_t r = 1;
  for (std::size_t i = 0; i < e; ++i) {
    if (r > cap / std::max<std::uint64_t>(base, 1)) return cap + 1;
    r *= base;
  }
  return r;
}

std::size_t automatic_strata(std::uint64_t n, double nu, std::size_t dim) {
  const double target = static_cast<double>(n) / nu;
  auto m = static_cast<std::size_t>(
      std::floor(std::pow(std::max(target, 1.0), 1.0 / static_cast<double>(dim)) + 1e-9));
  m = std::max<std::size_t>(m, 1);
  while (m > 1 &&
         ipow(m, dim, max_hypercubes) * min_per_hypercube > std::min(n, max_hypercubes * 2))
    --m;
  return m;
}

std::size_t automatic_increments(std::uint64_t n_main) {
  return static_cast<std::size_t>(std::clamp<double>(
      std::round(increments_per_cbrt * std::cbrt(static_cast<double>(n_main))), 20.0, 1000.0));
}

VegasOptions resolve_schedule(VegasOptions o, std::size_t dim) {
  if (o.warmup == automatic_schedule) {
    const int main_iterations = o.iterations == automatic_schedule ? automatic_main_iterations
                                                                   : std::max(o.iterations - 1, 1);
    int w = 1;
    const double n = static_cast<double>(o.evaluations);
    if (o.warmup_share > 0.0 && o.warmup_share < 1.0 && o.growth > 0.0 && std::isfinite(o.growth)) {
      // The last (largest) main iteration: its lattice and the automatic increments.
      double weights = 0.0;
      for (int j = 0; j < main_iterations; ++j) weights += std::pow(o.growth, j);
      const double last =
          (1.0 - o.warmup_share) * n * std::pow(o.growth, main_iterations - 1) / weights;
      const double uniform = o.defensive > 0.0 && o.defensive < 1.0 ? o.defensive * last : 0.0;
      const auto samples =
          static_cast<std::uint64_t>(std::max(0.0, (last - uniform) / (o.antithetic ? 2.0 : 1.0)));
      const std::size_t m =
          o.hypercubes_per_axis > 0
              ? o.hypercubes_per_axis
              : automatic_strata(samples, std::max(o.evaluations_per_hypercube, 2.0), dim);
      if (m <= coarse_lattice_strata) {
        const double increments = static_cast<double>(
            o.increments > 0 ? o.increments
                             : automatic_increments(static_cast<std::uint64_t>(last)));
        const double affordable =
            std::floor(o.warmup_share * n / (warmup_samples_per_increment * increments));
        w = static_cast<int>(
            std::clamp(affordable, 1.0, static_cast<double>(max_automatic_warmup)));
      }
    }
    o.warmup =
        o.iterations == automatic_schedule ? w : std::clamp(w, 0, std::max(o.iterations - 1, 0));
  }
  if (o.iterations == automatic_schedule) o.iterations = o.warmup + automatic_main_iterations;
  return o;
}

// The warm-up iterations share ⌊warmup_share·N⌋ evenly, the others the rest in proportions
// 1 : g : g² : … (g = growth), each iteration's count the difference of rounded cumulative shares.
Plan plan(const VegasOptions& options, std::size_t dim) {
  const VegasOptions o = resolve_schedule(options, dim);
  auto bad = [](const std::string& what) { throw std::invalid_argument("vegas: " + what); };
  if (o.iterations < 1)
    bad("iterations must be at least 1 (got " + std::to_string(o.iterations) + ")");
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
  if (!(o.hold_gain >= 0.0))
    bad("hold gain must be >= 0 (got " + std::to_string(o.hold_gain) + ")");
  if (!(o.hold_cubes >= 0.0))
    bad("hold cubes must be >= 0 (got " + std::to_string(o.hold_cubes) + ")");
  if (o.chunk == 0) bad("chunk must be at least 1");
  if (!(o.defensive >= 0.0 && o.defensive < 1.0))
    bad("defensive fraction must be in [0, 1) (got " + std::to_string(o.defensive) + ")");
  if (!(o.growth > 0.0) || !std::isfinite(o.growth))
    bad("growth (main iteration size ratio) must be a finite number > 0 (got " +
        std::to_string(o.growth) + ")");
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
    return static_cast<std::uint64_t>(static_cast<double>(main_total) * cumulative[j] /
                                      cumulative[K - W]);
  };
  for (std::uint64_t k = 0; k < K; ++k)
    p.evaluations.push_back(k < W ? share(warm_total, k + 1, W) - share(warm_total, k, W)
                                  : main_share(k - W + 1) - main_share(k - W));
  for (std::uint64_t k = 0; k < K; ++k) {
    // The uniform share: at least 2 points for its variance when defensive sampling is on.
    const std::uint64_t u =
        o.defensive > 0.0
            ? std::max<std::uint64_t>(
                  min_per_hypercube,
                  static_cast<std::uint64_t>(o.defensive * static_cast<double>(p.evaluations[k])))
            : 0;
    if (u > 0 && u >= p.evaluations[k])
      bad("evaluations (" + std::to_string(o.evaluations) +
          ") leave no grid samples beside the defensive share");
    p.uniform.push_back(u);
    const std::uint64_t n =
        (p.evaluations[k] - u) / (o.antithetic ? 2 : 1);  // samples (pairs or points)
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
  if (o.increments == 0) {
    // The first refinement learns from the first iteration alone: below
    // warmup_samples_per_increment evaluations per increment its histogram is noise (the 1-D
    // Gaussian of width 0.1 at 298 calls: a 28-evaluation warm-up on 20 increments, and a main
    // iteration 8.8σ̂ off with ν_k = 1.6). Fewer increments, down to 1 (no adaptation): with
    // one warm-up of warmup_share = 0.1, below N = 20·50/0.1 = 10⁴ evaluations.
    const auto affordable = static_cast<std::size_t>(static_cast<double>(p.evaluations.front()) /
                                                     warmup_samples_per_increment);
    p.increments = std::clamp<std::size_t>(affordable, 1, p.increments);
  }
  if (o.hypercubes_per_axis == 0) align_strata(p, dim);
  return p;
}

void align_strata(Plan& p, std::size_t dim) {
  const std::size_t n = p.increments;
  auto align = [n, dim](std::size_t& m) {
    if (m < n) return;
    // The share of cubes holding an edge along some axis, 1 − (1 − (n−1)/M)^d.
    const double holding = 1.0 - std::pow(1.0 - static_cast<double>(n - 1) / static_cast<double>(m),
                                          static_cast<double>(dim));
    if (holding <= 0.25) m = m / n * n;
  };
  for (std::size_t& m : p.strata) align(m);
  for (std::size_t& m : p.coarse_strata) align(m);
}

}  // namespace ruleta::mc::vegas_detail
