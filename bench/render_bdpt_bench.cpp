// Camera samples per second of path, lighttracer and bdpt on the shared Cornell box
// (../shared/scenes/cornell-box, skipped when absent) at maxdepth 8, 128×128, all threads, and
// the cost ratio bdpt/path per camera sample (target ≤ 3), measured in the same run.
//   build/bench/render_bdpt_bench [--benchmark_min_time=2]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "io/pbrt/parser.h"
#include "io/scene_builder.h"
#include "mc/parallel.h"
#include "render/film.h"
#include "render/integrators/integrator.h"
#include "render/render_driver.h"

namespace {

using namespace ruleta;

const std::string kCornell = std::string(RULETA_SHARED_SCENES) + "/cornell-box/scene-v4.pbrt";

const render::Scene* cornell() {
  static std::unique_ptr<render::Scene> scene = [] {
    std::unique_ptr<render::Scene> s;
    if (!std::filesystem::exists(kCornell)) return s;
    io::BuildOptions b;
    b.resolution = std::make_pair(128, 128);
    b.warn = [](const io::SourceLocation&, const std::string&) {};
    return io::build_scene(io::parse_pbrt_file(kCornell, b.warn), b);
  }();
  return scene.get();
}

std::map<std::string, double>& rates() {
  static std::map<std::string, double> r;
  return r;
}

void render_integrator(benchmark::State& state, const char* name) {
  const render::Scene* scene = cornell();
  if (!scene) {
    state.SkipWithError("no ../shared/scenes/cornell-box");
    return;
  }
  render::IntegratorSettings settings;
  settings.maxdepth = 8;
  const auto integrator = render::make_integrator(name, *scene, settings);
  std::uint64_t samples = 0, seed = 1;
  double seconds = 0.0;
  for (auto _ : state) {
    render::Film film(scene->camera->width(), scene->camera->height());
    render::RenderOptions o;
    o.spp = 1;
    o.seed = seed++;
    const auto stats = render::render(*scene, *integrator, film, o);
    samples += stats.camera_samples;
    seconds += stats.seconds;
    benchmark::DoNotOptimize(film.mean(0, 0));
  }
  state.counters["camera_samples/s"] = benchmark::Counter(double(samples), benchmark::Counter::kIsRate);
  if (seconds > 0) rates()[name] = double(samples) / seconds;
}

BENCHMARK_CAPTURE(render_integrator, path, "path")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(render_integrator, lighttracer, "lighttracer")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(render_integrator, bdpt, "bdpt")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  auto& r = rates();
  if (r.count("path") && r.count("bdpt"))
    std::printf("cost per camera sample: bdpt/path = %.2f (target <= 3), lighttracer/path = %.2f\n",
                r["path"] / r["bdpt"], r.count("lighttracer") ? r["path"] / r["lighttracer"] : 0.0);
  return 0;
}
