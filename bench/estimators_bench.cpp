// Evaluations per second of the foundation estimators on the Genz family (bench/genz.h) at
// d = 2, 4, 8, beside
//   - the cost floor: RNG + evaluation (one PCG32 number per coordinate), drawn in blocks of
//     kPointBlock points then evaluated, as the estimators do ("floor"); the one-point-at-a-
//     time loop is shown beside it ("floor_fused"), and
//   - GSL's gsl_monte_plain / miser / vegas at equal calls (mt19937, GSL defaults),
// in the same run. Every integrand comes in two forms, each with its own floor:
//   - point form: a concrete functor type per family (GenzIntegrand<family>, constants
//     precomputed, no dispatch per call), one call per point — what GSL gets too, through the
//     best C callback its interface allows (gsl_callback<F>: one indirect call per point, the
//     functor inlined behind it);
//   - batched form (rows "<integrand>_batched"): GenzBatch<family> (genz_batched.h), one call
//     per block of points, vectorised with glibc's libmvec (mc/vector_math.h). GSL cannot take
//     a block, so its column in these rows is the point form's.
// The floor and GSL are single-threaded; the Ruleta estimators run on --ruleta_threads=T
// threads (default 1; 0 = the library default, all hardware threads; with T ≠ 1 every
// benchmark reports wall time instead of CPU time). After the runs, tables of ratios are
// printed: method / floor and method / GSL plain (evaluations per second; with
// --benchmark_repetitions, of the medians), the count of cells meeting the speed targets
// (≥ 0.7 of the floor, ≥ 4× GSL plain) per method and form, and the absolute error of the last
// run of each; --ruleta_results=FILE also writes that report to FILE. Usage:
//   build/bench/estimators_bench [--ruleta_threads=T] [--ruleta_results=FILE]
//   [--benchmark_repetitions=5]
//                                [--benchmark_min_time=0.05] [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <gsl/gsl_monte_miser.h>
#include <gsl/gsl_monte_plain.h>
#include <gsl/gsl_monte_vegas.h>
#include <gsl/gsl_rng.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "genz.h"
#include "genz_batched.h"
#include "mc/estimators/crude.h"
#include "mc/estimators/latin_hypercube.h"
#include "mc/estimators/quasi_monte_carlo.h"
#include "mc/estimators/stratified.h"

using namespace ruleta;
using bench::TestFamily;
using bench::TestFunction;

namespace {

constexpr std::uint64_t kCalls = 1 << 16;
// Suffix of the rows of the batched integrands (genz_batched.h); their GSL column is the point
// form's row (GSL cannot take a block).
constexpr const char* kBatched = "_batched";
int ruleta_threads = 1;
// --ruleta_results=FILE: the report is also written to FILE, headed by the command line and the
// machine (bench/results/estimators_bench.md is the copy docs/estimators.md links to).
std::string results_path, command_line;

// The CPU model, logical CPUs and load average, so a results file says where it was measured.
std::string machine() {
  std::string model = "unknown CPU";
  if (FILE* f = std::fopen("/proc/cpuinfo", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f))
      if (std::strncmp(line, "model name", 10) == 0) {
        const char* colon = std::strchr(line, ':');
        if (colon != nullptr) model.assign(colon + 2, std::strcspn(colon + 2, "\n"));
        break;
      }
    std::fclose(f);
  }
  double load[3] = {0, 0, 0};
  const int got = getloadavg(load, 3);
  char text[768];
  std::snprintf(text, sizeof text,
                "%s, %u logical CPUs, load average %.2f %.2f %.2f at the end of the run",
                model.c_str(), std::thread::hardware_concurrency(), got > 0 ? load[0] : 0.0,
                got > 1 ? load[1] : 0.0, got > 2 ? load[2] : 0.0);
  return text;
}

void write_results(const char* report) {
  FILE* f = std::fopen(results_path.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "estimators_bench: cannot write %s\n", results_path.c_str());
    return;
  }
  std::fprintf(f,
               "# estimators_bench results\n\nWritten by `%s` (bench/README.md). Machine: %s. "
               "Each cell: evaluations per second as a fraction of the floor and as a multiple of "
               "GSL plain.\n",
               command_line.c_str(), machine().c_str());
  std::fputs(report, f);
  std::fclose(f);
}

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

// The fused floor: one point drawn, f evaluated, in a tight loop.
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
// For a batched integrand (genz_batched.h) the block is evaluated in one call — its floor.
template <class G>
void floor_blocked(benchmark::State& state, const G& f) {
  const std::size_t d = f.dim();
  std::vector<double> points(mc::kPointBlock * d), values(mc::kPointBlock);
  std::uint64_t seed = 1;
  double sum = 0.0;
  for (auto _ : state) {
    mc::RandomStream rng(seed++, 0);
    sum = 0.0;
    for (std::uint64_t i0 = 0; i0 < kCalls; i0 += mc::kPointBlock) {
      for (double& v : points) v = rng.uniform();
      if constexpr (mc::Integrand<G>) {
        for (std::uint64_t j = 0; j < mc::kPointBlock; ++j)
          sum += f(std::span<const double>(points.data() + j * d, d));
      } else {
        f(std::span<const double>(points), std::span<double>(values));
        for (double v : values) sum += v;
      }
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
    // The whole struct (constraint "+m"): with the double alone ("+m,r"), g++ at -O3 reads
    // e.value back as garbage here.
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
      gsl_monte_vegas_integrate(&g, lo.data(), hi.data(), d, kCalls / p.iterations, r, s, &value,
                                &err);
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
    // The report goes to stdout and, with --ruleta_results=FILE, into FILE (bench/results/).
    char* text = nullptr;
    std::size_t size = 0;
    FILE* report = open_memstream(&text, &size);
    if (report == nullptr) return;
    std::fprintf(report,
                 "\nEvaluations per second relative to the floor (RNG + f), and to GSL plain "
                 "(Ruleta threads: %d%s):\n",
                 ruleta_threads, ruleta_threads == 0 ? " = all" : "");
    for (const bool batched : {false, true}) {
      std::fprintf(
          report,
          batched
              ? "\nBatched integrands (genz_batched.h: one call per block, vectorised; the floor "
                "evaluates the same blocks; GSL plain is the point form's, the one GSL can "
                "call):\n\n"
              : "\nPoint integrands (GenzIntegrand: one call per point):\n\n");
      std::fprintf(report, "| integrand | floor Mevals/s | floor × GSL | fused floor Mevals/s |");
      for (const char* m : methods_) std::fprintf(report, " %s |", m);
      std::fprintf(report, "\n|---|---|---|---|");
      for (std::size_t i = 0; i < std::size(methods_); ++i) std::fprintf(report, "---|");
      std::fprintf(report, "\n");
      for (const auto& [integrand, rates] : rates_) {
        if (is_batched(integrand) != batched) continue;
        const double floor = rate(integrand, "floor"), gsl = gsl_plain(integrand);
        if (floor == 0.0 || gsl == 0.0) continue;
        std::fprintf(report, "| %s | %.1f | %.1f× |", integrand.c_str(), floor / 1e6, floor / gsl);
        const double fused = rate(integrand, "floor_fused");  // point form only
        if (fused == 0.0)
          std::fprintf(report, " — |");
        else
          std::fprintf(report, " %.1f |", fused / 1e6);
        for (const char* m : methods_) {
          const double r = rate(integrand, m);
          if (r == 0.0)
            std::fprintf(report, " — |");
          else
            std::fprintf(report, " %.2f floor, %.1f× GSL |", r / floor, r / gsl);
        }
        std::fprintf(report, "\n");
      }
    }
    // The speed targets per method: ≥ 0.7 of the floor, ≥ 4× GSL plain; "reachable" counts the
    // cells whose floor itself is ≥ 4× GSL plain. "Either form": per cell, the faster of the
    // point and the batched form (its own floor for the first count) — what a user choosing the
    // form gets.
    std::fprintf(
        report,
        "\nTargets (cells: integrand × dimension): at >= 0.7 of the floor | at >= 4x GSL plain "
        "(of them where the floor itself is >= 4x GSL)\n\n| method | point form | batched | either "
        "form |\n"
        "|---|---|---|---|\n");
    for (const char* m : {"crude", "stratified", "lhs", "sobol", "halton"}) {
      std::fprintf(report, "| %s |", m);
      for (const int form : {0, 1, 2}) {  // point, batched, the faster of the two
        int cells = 0, at_floor = 0, at_gsl = 0, reachable = 0, reached = 0;
        for (const auto& [integrand, rates] : rates_) {
          if (is_batched(integrand)) continue;
          const std::string batch = integrand + kBatched;
          const double gsl = gsl_plain(integrand);
          double floor = rate(integrand, "floor"), r = rate(integrand, m);
          const double floor_b = rate(batch, "floor"), r_b = rate(batch, m);
          if (form == 1 || (form == 2 && r_b > r)) floor = floor_b, r = r_b;
          if (floor == 0.0 || gsl == 0.0 || r == 0.0) continue;
          ++cells;
          at_floor += r >= 0.7 * floor;
          at_gsl += r >= 4.0 * gsl;
          if (floor >= 4.0 * gsl) ++reachable, reached += r >= 4.0 * gsl;
        }
        std::fprintf(report, " %d/%d, %d/%d (%d/%d) |", at_floor, cells, at_gsl, cells, reached,
                     reachable);
      }
      std::fprintf(report, "\n");
    }
    std::fprintf(report, "\nAbsolute error of the last run (%llu calls):\n\n| integrand |",
                 static_cast<unsigned long long>(kCalls));
    for (const char* m : methods_) std::fprintf(report, " %s |", m);
    std::fprintf(report, "\n|---|");
    for (std::size_t i = 0; i < std::size(methods_); ++i) std::fprintf(report, "---|");
    std::fprintf(report, "\n");
    for (const auto& [integrand, errs] : errors_) {
      std::fprintf(report, "| %s |", integrand.c_str());
      for (const char* m : methods_) {
        const auto r = errs.find(m);
        if (r == errs.end())
          std::fprintf(report, " — |");
        else
          std::fprintf(report, " %.2e |", r->second);
      }
      std::fprintf(report, "\n");
    }
    std::fclose(report);
    std::fputs(text, stdout);
    if (!results_path.empty()) write_results(text);
    std::free(text);
  }

 private:
  static constexpr const char* methods_[] = {"crude",  "stratified", "lhs",       "sobol",
                                             "halton", "gsl_plain",  "gsl_miser", "gsl_vegas"};
  static bool is_batched(const std::string& integrand) {
    const std::string suffix = kBatched;
    return integrand.size() > suffix.size() &&
           integrand.compare(integrand.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  // items/s of (integrand, method), 0 when not measured.
  double rate(const std::string& integrand, const std::string& method) const {
    const auto i = rates_.find(integrand);
    if (i == rates_.end()) return 0.0;
    const auto m = i->second.find(method);
    return m == i->second.end() ? 0.0 : m->second;
  }
  // GSL plain's items/s for this integrand: the point form's row for a batched one.
  double gsl_plain(const std::string& integrand) const {
    if (!is_batched(integrand)) return rate(integrand, "gsl_plain");
    return rate(integrand.substr(0, integrand.size() - std::string(kBatched).size()), "gsl_plain");
  }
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
  if constexpr (mc::Integrand<G>)
    reg("floor_fused", [](benchmark::State& s, const G& g) { floor_loop(s, g); });
  reg("crude", [](benchmark::State& s, const G& g) {
    ruleta_method(s, g, [](const G& h, const mc::Box& b, mc::RunOptions o) {
      return mc::crude(h, b, kCalls, o);
    });
  });
  reg("stratified", [](benchmark::State& s, const G& g) {
    ruleta_method(s, g, [](const G& h, const mc::Box& b, mc::RunOptions o) {
      // k^d strata with m = kCalls/k^d ≥ 2 samples each.
      const auto k = static_cast<std::uint32_t>(
          std::floor(std::pow(kCalls / 2.0, 1.0 / double(b.dim())) + 1e-9));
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
  if constexpr (mc::Integrand<G>) {  // GSL takes one point per call: the point form only
    reg("gsl_plain", [](benchmark::State& s, const G& g) { gsl_method(s, g, Gsl::plain); });
    reg("gsl_miser", [](benchmark::State& s, const G& g) { gsl_method(s, g, Gsl::miser); });
    reg("gsl_vegas", [](benchmark::State& s, const G& g) { gsl_method(s, g, Gsl::vegas); });
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Our flags, taken out before Google Benchmark parses the rest.
  command_line = "build/bench/estimators_bench";
  for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--ruleta_threads=", 17) == 0)
      ruleta_threads = std::atoi(argv[i] + 17);
    else if (std::strncmp(argv[i], "--ruleta_results=", 17) == 0)
      results_path = argv[i] + 17;
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  for (std::size_t d : {2u, 4u, 8u})
    for (TestFamily family : bench::genz_families) {
      const TestFunction f(family, d);
      const std::string tag = f.name() + "_d" + std::to_string(d);
      bench::with_genz_integrand(f, [&](const auto& g) { register_methods(g, tag); });
      bench::with_genz_batch(f, [&](const auto& g) { register_methods(g, tag + kBatched); });
    }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
