// Evaluations per second of the foundation estimators on the Genz family (bench/genz.h) at
// d = 2, 4, 8, beside
//   - the cost floor: RNG + evaluation (one PCG32 number per coordinate), drawn in blocks of
//     kPointBlock points then evaluated, as the estimators do ("floor"); the one-point-at-a-
//     time loop is shown beside it ("floor_fused"), and
//   - GSL's gsl_monte_plain / miser / vegas at equal calls (mt19937, GSL defaults),
// in the same run. Every method evaluates the same compiled integrand: a concrete functor type
// per family (GenzIntegrand<family>, constants precomputed, no dispatch per call); GSL gets it
// through the best C callback its interface allows (gsl_callback<F>: one indirect call per
// point, the functor inlined behind it). The floor and GSL are single-threaded; the Ruleta
// estimators run on --ruleta_threads=T threads (default 1; 0 = the library default, all
// hardware threads; with T ≠ 1 every benchmark reports wall time instead of CPU time).
// After the runs a table of ratios is printed: method / floor and method / GSL plain
// (evaluations per second; with --benchmark_repetitions, of the medians), plus the absolute
// error of the last run of each. Usage:
//   build/bench/estimators_bench [--ruleta_threads=T] [--benchmark_repetitions=5]
//                                [--benchmark_min_time=0.05] [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <gsl/gsl_monte_miser.h>
#include <gsl/gsl_monte_plain.h>
#include <gsl/gsl_monte_vegas.h>
#include <gsl/gsl_rng.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "genz.h"
#include "mc/estimators/crude.h"
#include "mc/estimators/latin_hypercube.h"
#include "mc/estimators/quasi_monte_carlo.h"
#include "mc/estimators/stratified.h"

using namespace ruleta;
using bench::TestFamily;
using bench::TestFunction;

namespace {

constexpr std::uint64_t kCalls = 1 << 16;
int ruleta_threads = 1;

mc::RunOptions options(std::uint64_t seed) {
  mc::RunOptions o;
  o.seed = seed;
  o.threads = ruleta_threads;
  return o;
}

void finish(benchmark::State& state, double value, double exact, double error) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kCalls);
  state.counters["abs_error"] = std::abs(value - exact);
  state.counters["value"] = value;
  state.counters["reported_error"] = error;
}

// The floor of issue 2 §6 taken literally: one point drawn, f evaluated, in a tight loop.
template <class G>
void floor_loop(benchmark::State& state, const G& f) {
  std::array<double, G::max_dim> buffer{};
  const std::span<double> x(buffer.data(), f.dim());
  std::uint64_t seed = 1;
  double sum = 0.0;
  for (auto _ : state) {
    mc::RandomStream rng(seed++, 0);
    sum = 0.0;
    for (std::uint64_t i = 0; i < kCalls; ++i) {
      for (double& v : x) v = rng.uniform();
      sum += f(std::span<const double>(x));
    }
    benchmark::DoNotOptimize(sum);
  }
  finish(state, sum / kCalls, f.exact(), 0.0);
}

// The floor as the estimators run it: kPointBlock points drawn (d PCG32 numbers each), then
// evaluated — the two loops pipeline separately, which beats floor_fused by up to 2× when f
// calls exp/cos. This is the floor of the ratio table.
template <class G>
void floor_blocked(benchmark::State& state, const G& f) {
  const std::size_t d = f.dim();
  std::vector<double> points(mc::kPointBlock * d);
  std::uint64_t seed = 1;
  double sum = 0.0;
  for (auto _ : state) {
    mc::RandomStream rng(seed++, 0);
    sum = 0.0;
    for (std::uint64_t i0 = 0; i0 < kCalls; i0 += mc::kPointBlock) {
      for (double& v : points) v = rng.uniform();
      for (std::uint64_t j = 0; j < mc::kPointBlock; ++j)
        sum += f(std::span<const double>(points.data() + j * d, d));
    }
    benchmark::DoNotOptimize(sum);
  }
  finish(state, sum / kCalls, f.exact(), 0.0);
}

template <class G, class Run>
void ruleta_method(benchmark::State& state, const G& f, Run run) {
  std::uint64_t seed = 1;
  mc::Estimate e;
  const mc::Box box(f.dim());
  for (auto _ : state) {
    e = run(f, box, options(seed++));
    // The whole struct (constraint "+m"): DoNotOptimize on the double alone ("+m,r") was
    // miscompiled here by g++ 12 at -O3 (e.value read back as garbage).
    benchmark::DoNotOptimize(e);
  }
  finish(state, e.value, f.exact(), e.standard_error);
}

enum class Gsl { plain, miser, vegas };
template <class G>
void gsl_method(benchmark::State& state, const G& f, Gsl method) {
  const std::size_t d = f.dim();
  gsl_monte_function g{bench::gsl_callback<G>, d, const_cast<G*>(&f)};
  std::vector<double> lo(d, 0.0), hi(d, 1.0);
  gsl_rng* r = gsl_rng_alloc(gsl_rng_mt19937);
  unsigned long seed = 1;
  double value = 0.0, err = 0.0;
  for (auto _ : state) {
    gsl_rng_set(r, seed++);
    if (method == Gsl::plain) {
      gsl_monte_plain_state* s = gsl_monte_plain_alloc(d);
      gsl_monte_plain_integrate(&g, lo.data(), hi.data(), d, kCalls, r, s, &value, &err);
      gsl_monte_plain_free(s);
    } else if (method == Gsl::miser) {
      gsl_monte_miser_state* s = gsl_monte_miser_alloc(d);
      gsl_monte_miser_integrate(&g, lo.data(), hi.data(), d, kCalls, r, s, &value, &err);
      gsl_monte_miser_free(s);
    } else {
      gsl_monte_vegas_state* s = gsl_monte_vegas_alloc(d);
      gsl_monte_vegas_params p;
      gsl_monte_vegas_params_get(s, &p);
      gsl_monte_vegas_integrate(&g, lo.data(), hi.data(), d, kCalls / p.iterations, r, s, &value, &err);
      gsl_monte_vegas_free(s);
    }
    benchmark::DoNotOptimize(value);
  }
  gsl_rng_free(r);
  finish(state, value, f.exact(), err);
}

// Collects items/s per (integrand, method) — the median when repetitions are asked for — and
// prints the ratio table at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      // Single runs, or the median aggregate of repetitions (never the mean or the spread).
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      if (r.run_type == Run::RT_Iteration && r.repetitions > 1) continue;
      std::string name = r.run_name.function_name;
      const auto slash = name.find('/');
      const auto it = r.counters.find("items_per_second");
      if (slash == std::string::npos || it == r.counters.end()) continue;
      rates_[name.substr(slash + 1)][name.substr(0, slash)] = it->second;
      const auto e = r.counters.find("abs_error");
      if (e != r.counters.end()) errors_[name.substr(slash + 1)][name.substr(0, slash)] = e->second;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const char* methods[] = {"crude", "stratified", "lhs", "sobol", "halton", "gsl_plain", "gsl_miser", "gsl_vegas"};
    std::printf("\nEvaluations per second relative to the floor (RNG + f), and to GSL plain "
                "(Ruleta threads: %d%s):\n\n", ruleta_threads, ruleta_threads == 0 ? " = all" : "");
    std::printf("| integrand | floor Mevals/s | floor × GSL | fused floor Mevals/s |");
    for (const char* m : methods) std::printf(" %s |", m);
    std::printf("\n|---|---|---|---|");
    for (std::size_t i = 0; i < std::size(methods); ++i) std::printf("---|");
    std::printf("\n");
    for (const auto& [integrand, rates] : rates_) {
      const auto f = rates.find("floor"), g = rates.find("gsl_plain");
      if (f == rates.end() || g == rates.end()) continue;
      const auto fused = rates.find("floor_fused");
      std::printf("| %s | %.1f | %.1f× | %.1f |", integrand.c_str(), f->second / 1e6, f->second / g->second,
                  fused == rates.end() ? 0.0 : fused->second / 1e6);
      for (const char* m : methods) {
        const auto r = rates.find(m);
        if (r == rates.end()) std::printf(" — |");
        else std::printf(" %.2f floor, %.1f× GSL |", r->second / f->second, r->second / g->second);
      }
      std::printf("\n");
    }
    std::printf("\nAbsolute error of the last run (%llu calls):\n\n| integrand |", static_cast<unsigned long long>(kCalls));
    for (const char* m : methods) std::printf(" %s |", m);
    std::printf("\n|---|");
    for (std::size_t i = 0; i < std::size(methods); ++i) std::printf("---|");
    std::printf("\n");
    for (const auto& [integrand, errs] : errors_) {
      std::printf("| %s |", integrand.c_str());
      for (const char* m : methods) {
        const auto r = errs.find(m);
        if (r == errs.end()) std::printf(" — |");
        else std::printf(" %.2e |", r->second);
      }
      std::printf("\n");
    }
  }

 private:
  std::map<std::string, std::map<std::string, double>> rates_, errors_;
};

template <class G>
void register_methods(const G& f, const std::string& tag) {
  auto reg = [&](const char* method, auto body) {
    benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(
        (std::string(method) + "/" + tag).c_str(), [f, body](benchmark::State& s) { body(s, f); });
    // Several threads: CPU time of the calling thread would miss the workers' time, so every
    // benchmark of the run (floor and GSL too, for same-clock ratios) reports wall time.
    if (ruleta_threads != 1) b->UseRealTime();
  };
  reg("floor", [](benchmark::State& s, const G& g) { floor_blocked(s, g); });
  reg("floor_fused", [](benchmark::State& s, const G& g) { floor_loop(s, g); });
  reg("crude", [](benchmark::State& s, const G& g) {
    ruleta_method(s, g, [](const G& h, const mc::Box& b, mc::RunOptions o) { return mc::crude(h, b, kCalls, o); });
  });
  reg("stratified", [](benchmark::State& s, const G& g) {
    ruleta_method(s, g, [](const G& h, const mc::Box& b, mc::RunOptions o) {
      // k^d strata with m = kCalls/k^d ≥ 2 samples each.
      const auto k = static_cast<std::uint32_t>(std::floor(std::pow(kCalls / 2.0, 1.0 / double(b.dim())) + 1e-9));
      const auto m = static_cast<std::uint32_t>(kCalls / std::pow(double(k), double(b.dim())));
      return mc::stratified(h, b, mc::StratifiedDesign{k, m, 0}, o);
    });
  });
  reg("lhs", [](benchmark::State& s, const G& g) {
    ruleta_method(s, g, [](const G& h, const mc::Box& b, mc::RunOptions o) {
      return mc::latin_hypercube(h, b, kCalls / 16, 16, o);
    });
  });
  reg("sobol", [](benchmark::State& s, const G& g) {
    ruleta_method(s, g, [](const G& h, const mc::Box& b, mc::RunOptions o) {
      return mc::quasi_monte_carlo(h, b, mc::QmcSequence::sobol, kCalls / 16, 16, o);
    });
  });
  reg("halton", [](benchmark::State& s, const G& g) {
    ruleta_method(s, g, [](const G& h, const mc::Box& b, mc::RunOptions o) {
      return mc::quasi_monte_carlo(h, b, mc::QmcSequence::halton, kCalls / 16, 16, o);
    });
  });
  reg("gsl_plain", [](benchmark::State& s, const G& g) { gsl_method(s, g, Gsl::plain); });
  reg("gsl_miser", [](benchmark::State& s, const G& g) { gsl_method(s, g, Gsl::miser); });
  reg("gsl_vegas", [](benchmark::State& s, const G& g) { gsl_method(s, g, Gsl::vegas); });
}

}  // namespace

int main(int argc, char** argv) {
  // Our one flag, taken out before Google Benchmark parses the rest.
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--ruleta_threads=", 17) == 0) ruleta_threads = std::atoi(argv[i] + 17);
    else argv[kept++] = argv[i];
  }
  argc = kept;
  for (std::size_t d : {2u, 4u, 8u})
    for (TestFamily family : bench::genz_families) {
      const TestFunction f(family, d);
      bench::with_genz_integrand(f, [&](const auto& g) { register_methods(g, f.name() + "_d" + std::to_string(d)); });
    }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
