// adaptive_bench: evaluations per second of Ruleta's VEGAS+ and MISER against GSL's
// gsl_monte_vegas, gsl_monte_miser and gsl_monte_plain, in the same run, at equal calls.
//
//   build/bench/adaptive_bench --benchmark_counters_tabular=true
//
// Integrands: a cheap compiled one (f = Π 2xᵢ·… a product of d linear factors, d = 4: the
// per-evaluation cost is the integrator's own) and the Genz Gaussian (bench/genz.h, d = 4).
// Every benchmark performs N = 10⁶ evaluations per iteration; the counter `evals/s` is the
// figure to compare (GSL's are single-threaded; Ruleta's run with 1 and with 2 threads).
#include <benchmark/benchmark.h>

#include <span>
#include <vector>

#include "genz.h"
#include "mc/adaptive/miser.h"
#include "mc/adaptive/vegas.h"

#ifdef RULETA_HAVE_GSL
#include <gsl/gsl_monte_miser.h>
#include <gsl/gsl_monte_plain.h>
#include <gsl/gsl_monte_vegas.h>
#include <gsl/gsl_rng.h>
#endif

using namespace ruleta;

namespace {

constexpr std::size_t dim = 4;
constexpr std::uint64_t calls = 1'000'000;

// The cheap integrand: Π (0.5 + xᵢ), integral 1.
struct Cheap {
  double operator()(std::span<const double> x) const {
    double p = 1.0;
    for (double v : x) p *= 0.5 + v;
    return p;
  }
};

const bench::TestFunction& genz_gaussian() {
  static const bench::TestFunction f(bench::TestFamily::gaussian, dim);
  return f;
}

void set_rate(benchmark::State& state) {
  state.counters["evals/s"] =
      benchmark::Counter(static_cast<double>(calls), benchmark::Counter::kIsIterationInvariantRate);
}

template <class F>
void ruleta_vegas(benchmark::State& state, const F& f) {
  mc::VegasOptions o;
  o.evaluations = calls;
  o.threads = static_cast<int>(state.range(0));
  std::uint64_t seed = 1;
  for (auto _ : state) {
    o.seed = seed++;
    benchmark::DoNotOptimize(mc::vegas(f, mc::Box(dim), o).estimate.value);
  }
  set_rate(state);
}

template <class F>
void ruleta_miser(benchmark::State& state, const F& f) {
  mc::MiserOptions o;
  o.evaluations = calls;
  o.threads = static_cast<int>(state.range(0));
  std::uint64_t seed = 1;
  for (auto _ : state) {
    o.seed = seed++;
    benchmark::DoNotOptimize(mc::miser(f, mc::Box(dim), o).estimate.value);
  }
  set_rate(state);
}

void BM_RuletaVegas_Cheap(benchmark::State& s) { ruleta_vegas(s, Cheap{}); }
void BM_RuletaMiser_Cheap(benchmark::State& s) { ruleta_miser(s, Cheap{}); }
void BM_RuletaVegas_Gaussian(benchmark::State& s) { ruleta_vegas(s, genz_gaussian()); }
void BM_RuletaMiser_Gaussian(benchmark::State& s) { ruleta_miser(s, genz_gaussian()); }
BENCHMARK(BM_RuletaVegas_Cheap)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RuletaMiser_Cheap)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RuletaVegas_Gaussian)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RuletaMiser_Gaussian)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

#ifdef RULETA_HAVE_GSL
double gsl_cheap(double* x, size_t d, void*) { return Cheap{}(std::span<const double>(x, d)); }
double gsl_gaussian(double* x, size_t d, void*) {
  return genz_gaussian()(std::span<const double>(x, d));
}

enum class Gsl { vegas, miser, plain };

void gsl_run(benchmark::State& state, Gsl method, double (*fn)(double*, size_t, void*)) {
  std::vector<double> lo(dim, 0.0), hi(dim, 1.0);
  gsl_monte_function g{fn, dim, nullptr};
  gsl_rng* r = gsl_rng_alloc(gsl_rng_mt19937);
  unsigned long seed = 1;
  for (auto _ : state) {
    gsl_rng_set(r, seed++);
    double value = 0, err = 0;
    if (method == Gsl::vegas) {
      gsl_monte_vegas_state* s = gsl_monte_vegas_alloc(dim);
      gsl_monte_vegas_params p;
      gsl_monte_vegas_params_get(s, &p);
      // calls per gsl_monte_vegas_integrate iteration × its default iterations = calls.
      gsl_monte_vegas_integrate(&g, lo.data(), hi.data(), dim, calls / p.iterations, r, s, &value,
                                &err);
      gsl_monte_vegas_free(s);
    } else if (method == Gsl::miser) {
      gsl_monte_miser_state* s = gsl_monte_miser_alloc(dim);
      gsl_monte_miser_integrate(&g, lo.data(), hi.data(), dim, calls, r, s, &value, &err);
      gsl_monte_miser_free(s);
    } else {
      gsl_monte_plain_state* s = gsl_monte_plain_alloc(dim);
      gsl_monte_plain_integrate(&g, lo.data(), hi.data(), dim, calls, r, s, &value, &err);
      gsl_monte_plain_free(s);
    }
    benchmark::DoNotOptimize(value);
  }
  gsl_rng_free(r);
  set_rate(state);
}

void BM_GslVegas_Cheap(benchmark::State& s) { gsl_run(s, Gsl::vegas, gsl_cheap); }
void BM_GslMiser_Cheap(benchmark::State& s) { gsl_run(s, Gsl::miser, gsl_cheap); }
void BM_GslPlain_Cheap(benchmark::State& s) { gsl_run(s, Gsl::plain, gsl_cheap); }
void BM_GslVegas_Gaussian(benchmark::State& s) { gsl_run(s, Gsl::vegas, gsl_gaussian); }
void BM_GslMiser_Gaussian(benchmark::State& s) { gsl_run(s, Gsl::miser, gsl_gaussian); }
void BM_GslPlain_Gaussian(benchmark::State& s) { gsl_run(s, Gsl::plain, gsl_gaussian); }
BENCHMARK(BM_GslVegas_Cheap)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GslMiser_Cheap)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GslPlain_Cheap)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GslVegas_Gaussian)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GslMiser_Gaussian)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GslPlain_Gaussian)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

}  // namespace

BENCHMARK_MAIN();
