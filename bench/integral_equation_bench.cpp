// Walks per second of each integral-equation estimator, on a 1-D and a 3-D problem, with the
// mean walk length as a counter. Baseline: the zero-length series (f ≈ g, one source
// evaluation per walk) measured in the same run; compare methods by the ratio of their
// walks/s to it, and by walks/s ÷ (1 + mean_length) for the cost per vertex.
//   1-D: K = 0.45 e^{−|x−y|}, g = 1 + cos(4x)          (P(x) ≤ 0.36)
//   3-D: K = 0.6 e^{−|x−y|²}, g = e^{−8|x−½|²}         (P(x) ≤ 0.6)
#include <benchmark/benchmark.h>

#include <cmath>
#include <span>

#include "mc/integral_equation/adjoint.h"
#include "mc/integral_equation/neumann_series.h"
#include "mc/integral_equation/next_event.h"
#include "mc/integral_equation/problem.h"
#include "mc/integral_equation/random_walk.h"
#include "mc/integral_equation/source_sampler.h"
#include "mc/integral_equation/subcritical.h"

namespace ie = ruleta::mc::integral_equation;

namespace {

struct Kernel1D {
  double operator()(std::span<const double> x, std::span<const double> y) const {
    return 0.45 * std::exp(-std::abs(x[0] - y[0]));
  }
};
struct Source1D {
  double operator()(std::span<const double> x) const { return 1.0 + std::cos(4.0 * x[0]); }
};
struct Kernel3D {
  double operator()(std::span<const double> x, std::span<const double> y) const {
    double r2 = 0.0;
    for (int k = 0; k < 3; ++k) r2 += (x[k] - y[k]) * (x[k] - y[k]);
    return 0.6 * std::exp(-r2);
  }
};
struct Source3D {
  double operator()(std::span<const double> x) const {
    double r2 = 0.0;
    for (int k = 0; k < 3; ++k) r2 += (x[k] - 0.5) * (x[k] - 0.5);
    return std::exp(-8.0 * r2);
  }
};
struct One {
  double operator()(std::span<const double>) const { return 1.0; }
};

const ie::FredholmProblem<Kernel1D, Source1D> problem1{{}, {}, 1};
const ie::FredholmProblem<Kernel3D, Source3D> problem3{{}, {}, 3};

enum class Method { baseline, series, roulette_weight, roulette_fixed, subcritical, nee, adjoint };

template <class Problem>
void run(benchmark::State& state, const Problem& problem, Method method) {
  const ie::Point x0{0.3, 0.6, 0.5};
  const auto sub = ie::with_subcritical_transition(problem);
  const ie::TabulatedSource h(problem.source, problem.dim);
  const ie::WalkOptions weight{ie::Roulette::from_weight()};
  const ie::WalkOptions fixed{ie::Roulette::fixed(0.7)};
  const ie::WalkOptions subcritical{ie::Roulette::subcritical()};
  std::uint64_t walk = 0, steps = 0;
  double sink = 0.0;
  for (auto _ : state) {
    ruleta::mc::RandomStream rng = ie::walk_stream(1, 0, walk++);
    ie::WalkScore s;
    switch (method) {
      case Method::baseline:
        s = ie::neumann_series_score(problem, x0, 0, rng);
        break;
      case Method::series:
        s = ie::neumann_series_score(problem, x0, 10, rng);
        break;
      case Method::roulette_weight:
        s = ie::random_walk_score(problem, x0, rng, weight);
        break;
      case Method::roulette_fixed:
        s = ie::random_walk_score(problem, x0, rng, fixed);
        break;
      case Method::subcritical:
        s = ie::random_walk_score(sub, x0, rng, subcritical);
        break;
      case Method::nee:
        s = ie::next_event_score(problem, h, x0, rng, {weight});
        break;
      case Method::adjoint:
        s = ie::adjoint_score(problem, One{}, h, rng, weight);
        break;
    }
    sink += s.value;
    steps += s.length;
  }
  benchmark::DoNotOptimize(sink);
  state.counters["walks_per_s"] =
      benchmark::Counter(static_cast<double>(walk), benchmark::Counter::kIsRate);
  state.counters["mean_length"] = static_cast<double>(steps) / static_cast<double>(walk);
}

#define RULETA_IE_BENCH(name, method)                                          \
  void BM_1D_##name(benchmark::State& s) { run(s, problem1, Method::method); } \
  void BM_3D_##name(benchmark::State& s) { run(s, problem3, Method::method); } \
  BENCHMARK(BM_1D_##name);                                                     \
  BENCHMARK(BM_3D_##name);

RULETA_IE_BENCH(Baseline_SourceOnly, baseline)
RULETA_IE_BENCH(Series10, series)
RULETA_IE_BENCH(RouletteWeight, roulette_weight)
RULETA_IE_BENCH(RouletteFixed07, roulette_fixed)
RULETA_IE_BENCH(Subcritical, subcritical)
RULETA_IE_BENCH(NextEvent, nee)
RULETA_IE_BENCH(Adjoint, adjoint)

}  // namespace

BENCHMARK_MAIN();
