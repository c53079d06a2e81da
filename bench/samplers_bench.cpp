// Point samplers on [0, 1)^d: nanoseconds per d-dimensional point at d = 2, 8, 64.
// The baseline is IndependentSampler (one PCG32 step per coordinate) in the same run: compare
// the "ns_per_point" counters as ratios to BM_Independent at the same d.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "mc/rng.h"
#include "mc/samplers/halton.h"
#include "mc/samplers/independent.h"
#include "mc/samplers/latin_hypercube.h"
#include "mc/samplers/sobol.h"
#include "mc/samplers/stratified.h"

namespace {

using namespace ruleta::mc;

void set_counters(benchmark::State& state, std::int64_t points) {
  state.SetItemsProcessed(points);
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(points) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// A sum of the coordinates keeps the stores alive without costing much.
double consume(const std::vector<double>& p) {
  double s = 0;
  for (double x : p) s += x;
  return s;
}

void BM_Independent(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  IndependentSampler sampler(d);
  RandomStream rng(1, 2);
  std::vector<double> p(d);
  double sink = 0;
  for (auto _ : state) {
    sampler.point(rng, p);
    sink += consume(p);
  }
  benchmark::DoNotOptimize(sink);
  set_counters(state, static_cast<std::int64_t>(state.iterations()));
}

void BM_Stratified(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  StratifiedSampler sampler(d, d <= 8 ? 4 : 2);  // 4^d strata; 2^62 at d = 62 (the cap)
  const std::uint64_t strata = sampler.strata();
  RandomStream rng(1, 2);
  std::vector<double> p(d);
  std::uint64_t s = 0;
  double sink = 0;
  for (auto _ : state) {
    sampler.point(s, rng, p);
    sink += consume(p);
    if (++s == strata) s = 0;
  }
  benchmark::DoNotOptimize(sink);
  set_counters(state, static_cast<std::int64_t>(state.iterations()));
}

void BM_LatinHypercube(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  const std::uint64_t n = 1024;
  LatinHypercube lhs(d, n);
  RandomStream rng(1, 2);
  std::vector<double> x(n * d);
  double sink = 0;
  for (auto _ : state) {
    lhs.generate(rng, x);
    sink += x[0];
  }
  benchmark::DoNotOptimize(sink);
  set_counters(state, static_cast<std::int64_t>(state.iterations() * n));
}

template <HaltonRandomization R>
void BM_Halton(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  HaltonSampler sampler(d, 7, R);
  std::vector<double> p(d);
  std::uint64_t i = 0;
  double sink = 0;
  for (auto _ : state) {
    sampler.point(i++ & 0xfffff, p);  // indices below 2^20, as in a million-point run
    sink += consume(p);
  }
  benchmark::DoNotOptimize(sink);
  set_counters(state, static_cast<std::int64_t>(state.iterations()));
}

template <SobolScrambling S>
void BM_Sobol(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  SobolSampler sampler(d, 7, S);
  std::vector<double> p(d);
  std::uint64_t i = 0;
  double sink = 0;
  for (auto _ : state) {
    sampler.point(i++ & 0xfffff, p);
    sink += consume(p);
  }
  benchmark::DoNotOptimize(sink);
  set_counters(state, static_cast<std::int64_t>(state.iterations()));
}

// One coordinate at a time (what a path tracer asking dimension by dimension pays).
void BM_SobolOwenComponent(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  SobolSampler sampler(d, 7);
  std::uint64_t i = 0;
  double sink = 0;
  for (auto _ : state) {
    const std::uint64_t index = i++ & 0xfffff;
    for (std::size_t j = 0; j < d; ++j) sink += sampler.component(index, j);
  }
  benchmark::DoNotOptimize(sink);
  set_counters(state, static_cast<std::int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(BM_Independent)->Arg(2)->Arg(8)->Arg(64);
BENCHMARK(BM_Stratified)->Arg(2)->Arg(8)->Arg(62);
BENCHMARK(BM_LatinHypercube)->Arg(2)->Arg(8)->Arg(64);
BENCHMARK(BM_Halton<HaltonRandomization::none>)->Arg(2)->Arg(8)->Arg(64);
BENCHMARK(BM_Halton<HaltonRandomization::digit_permutation>)->Arg(2)->Arg(8)->Arg(64);
BENCHMARK(BM_Halton<HaltonRandomization::random_shift>)->Arg(2)->Arg(8)->Arg(64);
BENCHMARK(BM_Sobol<SobolScrambling::none>)->Arg(2)->Arg(8)->Arg(64);
BENCHMARK(BM_Sobol<SobolScrambling::owen>)->Arg(2)->Arg(8)->Arg(64);
BENCHMARK(BM_SobolOwenComponent)->Arg(2)->Arg(8)->Arg(64);

BENCHMARK_MAIN();
