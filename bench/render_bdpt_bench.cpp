// Cost per camera sample of lighttracer and bdpt against path on the shared Cornell box
// (../shared/scenes/cornell-box, skipped when absent) at maxdepth 8, 128×128 (the speed
// target: bdpt ≤ 3× path per sample; docs/bidirectional.md).
//
// The machine is shared, so the three integrators are rendered *interleaved in the same
// iterations* (the order reversed every other iteration, so a drift of the load weighs on all
// alike), each with one thread and timed in process CPU time. Every iteration gives its own
// ratios bdpt/path and lighttracer/path (CPU seconds per camera sample); the median over the
// iterations and its spread (quartiles, min–max) are printed at the end — one figure per
// command.
//   build/bench/render_bdpt_bench [--rounds=21] [--spp=2]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/pbrt/parser.h"
#include "render/film.h"
#include "render/integrators/integrator.h"
#include "render/render_driver.h"
#include "render/scene_builder.h"

namespace {

using namespace ruleta;

const std::string kCornell = std::string(RULETA_SHARED_SCENES) + "/cornell-box/scene-v4.pbrt";
constexpr const char* kNames[] = {"path", "lighttracer", "bdpt"};
constexpr int kCount = 3;

int g_rounds = 21, g_spp = 2;

const render::Scene* cornell() {
  static std::unique_ptr<render::Scene> scene = [] {
    std::unique_ptr<render::Scene> s;
    if (!std::filesystem::exists(kCornell)) return s;
    render::BuildOptions b;
    b.resolution = std::make_pair(128, 128);
    b.diag = [](const io::SourceLocation&, const std::string&) {};
    return render::build_scene(io::parse_pbrt_file(kCornell, b.diag), b);
  }();
  return scene.get();
}

double process_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Totals {
  double cpu = 0, samples = 0, rays = 0, shadow = 0;
};

// Per-iteration figures, kept for the summary.
struct Results {
  std::vector<double> ratio[kCount];  // CPU per sample ÷ path's, per iteration
  Totals total[kCount];
};
Results& results() {
  static Results r;
  return r;
}

void interleaved(benchmark::State& state) {
  const render::Scene* scene = cornell();
  if (!scene) {
    state.SkipWithError("no ../shared/scenes/cornell-box");
    return;
  }
  render::IntegratorSettings settings;
  settings.maxdepth = 8;
  std::unique_ptr<render::Integrator> integ[kCount];
  for (int k = 0; k < kCount; ++k) integ[k] = render::make_integrator(kNames[k], *scene, settings);
  Results& res = results();
  std::uint64_t seed = 1, iteration = 0;
  for (auto _ : state) {
    double cost[kCount];
    for (int j = 0; j < kCount; ++j) {
      const int k = iteration % 2 == 0 ? j : kCount - 1 - j;
      render::Film film(scene->camera->width(), scene->camera->height(), scene->sensor);
      render::RenderOptions o;
      o.spp = g_spp;
      o.seed = seed;
      o.threads = 1;
      const double c0 = process_cpu_seconds();
      const auto st = render::render(*scene, *integ[k], film, o);
      const double cpu = process_cpu_seconds() - c0;
      benchmark::DoNotOptimize(film.mean(0, 0));
      Totals& t = res.total[k];
      t.cpu += cpu, t.samples += double(st.camera_samples), t.rays += double(st.rays),
          t.shadow += double(st.shadow_rays);
      cost[k] = cpu / double(st.camera_samples);
    }
    for (int k = 0; k < kCount; ++k) res.ratio[k].push_back(cost[k] / cost[0]);
    ++seed, ++iteration;
  }
  for (int k = 0; k < kCount; ++k) {
    const Totals& t = res.total[k];
    state.counters[std::string(kNames[k]) + "_ksamples/cpu_s"] = t.samples / t.cpu / 1e3;
  }
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double x = q * double(v.size() - 1);
  const auto i = std::size_t(x);
  return i + 1 < v.size() ? v[i] + (x - double(i)) * (v[i + 1] - v[i]) : v[i];
}

// "--name=value" → value, removed from argv.
bool take_flag(int& argc, char** argv, const char* name, int& value) {
  const std::size_t len = std::strlen(name);
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], name, len) == 0 && argv[i][len] == '=') {
      value = std::atoi(argv[i] + len + 1);
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      return true;
    }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  take_flag(argc, argv, "--rounds", g_rounds);
  take_flag(argc, argv, "--spp", g_spp);
  g_rounds = std::max(1, g_rounds), g_spp = std::max(1, g_spp);
  benchmark::Initialize(&argc, argv);
  benchmark::RegisterBenchmark("cornell_maxdepth8/interleaved", interleaved)
      ->Iterations(g_rounds)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const Results& r = results();
  if (r.ratio[0].empty()) return 0;
  std::printf(
      "\nCornell box 128x128, maxdepth 8, %d spp per render, 1 thread, %zu interleaved rounds, "
      "process CPU time\n",
      g_spp, r.ratio[0].size());
  std::printf(
      "| integrator | k samples/CPU s | rays/sample (shadow) | cost/sample ÷ path: median "
      "[quartiles] (min–max) |\n");
  std::printf("|---|---|---|---|\n");
  for (int k = 0; k < kCount; ++k) {
    const Totals& t = r.total[k];
    const auto& v = r.ratio[k];
    std::printf("| %s | %.1f | %.2f (%.2f) | %.2f [%.2f, %.2f] (%.2f–%.2f) |\n", kNames[k],
                t.samples / t.cpu / 1e3, t.rays / t.samples, t.shadow / t.samples, quantile(v, 0.5),
                quantile(v, 0.25), quantile(v, 0.75), quantile(v, 0.0), quantile(v, 1.0));
  }
  std::printf("target: bdpt/path <= 3\n");
  return 0;
}
