// Path-tracer throughput against the limit of this machine (docs/rendering.md,
// "Performance"): camera samples/s and rays/s of `path --strategy mis` and `randomwalk` on
//   cornell    ../shared/scenes/cornell-box/scene-v4.pbrt (maxdepth 65, as in the file), 128²
//   veach-mis  ../shared/scenes/veach-mis/scene-v4.pbrt   (maxdepth 3, as in the file), 256×144
//   smallvcm   our own Cornell box laid out like SmallVCM's (5 wall quads, 2 spheres — mirror
//              and glass — and a ceiling light; maxdepth 10 ≈ SmallVCM's default path length)
// with 1 and 2 threads, and in the same run, the raw Embree rate for the same rays: one pass
// (1 spp) is rendered with Accel's ray log on, and the logged rays — bounce and shadow, in the
// order the integrator issued them — are replayed through
//   raw    rtcIntersect1 / rtcOccluded1 on an Embree scene of the same geometry (triangles,
//          native float spheres) and the same flags (robust, high-quality BVH): the limit;
//   accel  Accel::intersect / occluded (our wrapper: double-precision interactions and
//          user-geometry spheres), which tells the wrapper's cost from the integrator's.
// A shared scene is skipped (with a line on stderr) when ../shared/scenes is absent; set
// RULETA_SHARED_SCENES to point elsewhere. After the runs a ratio table is printed.
//   build/bench/render_bench                       (all; ~1 min)
//   build/bench/render_bench --benchmark_filter=cornell
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "embree_ray.h"
#include "io/pbrt/parser.h"
#include "render/film.h"
#include "render/integrators/integrator.h"
#include "render/render_driver.h"
#include "render/scene_builder.h"

#ifndef RULETA_SHARED_SCENES
#define RULETA_SHARED_SCENES "../shared/scenes"
#endif

namespace {

using namespace ruleta;

// SmallVCM's Cornell box, approximately (z up, box ≈ [−1.28, 1.28]³, camera on −y looking
// along +y with a 45° field of view): 5 diffuse walls as quads (10 triangles), a mirror and a
// glass sphere of radius 0.5 on the floor, a small one-sided light just below the ceiling.
constexpr const char* kSmallVcmBox = R"(
LookAt -0.044 -4.125 0.2225  0.0069 0.0168 0.2233  0 0 1
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 128 ] "integer yresolution" [ 128 ]
PixelFilter "box" "float xradius" [ 0.5 ] "float yradius" [ 0.5 ]
Integrator "path" "integer maxdepth" [ 10 ]
WorldBegin
Material "diffuse" "rgb reflectance" [ 0.8 0.8 0.8 ]
Shape "trianglemesh" "point3 P" [ -1.28 -1.28 -1.28  1.28 -1.28 -1.28  1.28 1.28 -1.28  -1.28 1.28 -1.28 ]
  "integer indices" [ 0 1 2 0 2 3 ]
Shape "trianglemesh" "point3 P" [ -1.28 -1.28 1.28  1.28 -1.28 1.28  1.28 1.28 1.28  -1.28 1.28 1.28 ]
  "integer indices" [ 0 1 2 0 2 3 ]
Shape "trianglemesh" "point3 P" [ -1.28 1.28 -1.28  1.28 1.28 -1.28  1.28 1.28 1.28  -1.28 1.28 1.28 ]
  "integer indices" [ 0 1 2 0 2 3 ]
Material "diffuse" "rgb reflectance" [ 0.803922 0.152941 0.152941 ]
Shape "trianglemesh" "point3 P" [ -1.28 -1.28 -1.28  -1.28 1.28 -1.28  -1.28 1.28 1.28  -1.28 -1.28 1.28 ]
  "integer indices" [ 0 1 2 0 2 3 ]
Material "diffuse" "rgb reflectance" [ 0.156863 0.803922 0.172549 ]
Shape "trianglemesh" "point3 P" [ 1.28 -1.28 -1.28  1.28 1.28 -1.28  1.28 1.28 1.28  1.28 -1.28 1.28 ]
  "integer indices" [ 0 1 2 0 2 3 ]
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 25 25 25 ]
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  Shape "trianglemesh" "point3 P" [ 0.25 0.25 1.27  0.25 -0.25 1.27  -0.25 -0.25 1.27  -0.25 0.25 1.27 ]
    "integer indices" [ 0 1 2 0 2 3 ]
AttributeEnd
AttributeBegin
  Material "conductor" "float roughness" [ 0 ] "rgb eta" [ 1 1 1 ] "rgb k" [ 9 9 9 ]
  Translate -0.45 0.35 -0.78
  Shape "sphere" "float radius" [ 0.5 ]
AttributeEnd
AttributeBegin
  Material "dielectric" "float eta" [ 1.6 ]
  Translate 0.5 -0.35 -0.78
  Shape "sphere" "float radius" [ 0.5 ]
AttributeEnd
)";

std::string shared_scenes() {
  const char* env = std::getenv("RULETA_SHARED_SCENES");
  return env ? env : RULETA_SHARED_SCENES;
}

struct Case {
  std::string name;
  std::unique_ptr<render::Scene> scene;
  int spp;  // per timed render
};

// The renders compared: (integrator name, strategy) → table column.
struct Variant {
  const char* label;
  const char* integrator;
  render::Strategy strategy;
};
constexpr Variant kVariants[] = {{"path-mis", "path", render::Strategy::mis},
                                 {"randomwalk", "randomwalk", render::Strategy::bsdf}};

render::IntegratorSettings settings_for(const Case& c, const Variant& v) {
  render::IntegratorSettings s;
  s.maxdepth = c.scene->settings.maxdepth;
  s.strategy = v.strategy;
  return s;
}

// Raw Embree scene with the geometry of an Accel: triangles as triangles, spheres as native
// (float) sphere points; the same flags as Accel's default (robust, high-quality BVH).
struct RawScene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  explicit RawScene(const render::Accel& accel) {
    device = rtcNewDevice(nullptr);
    scene = rtcNewScene(device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    for (int g = 0; g < accel.geometry_count(); ++g) {
      RTCGeometry geom;
      if (accel.kind(g) == render::GeometryKind::triangle_mesh) {
        const auto& m = accel.mesh(g);
        geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, m.vertex_count()));
        auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, m.triangle_count()));
        std::copy(m.positions.begin(), m.positions.end(), v);
        std::copy(m.indices.begin(), m.indices.end(), ix);
      } else {
        const auto& s = accel.sphere(g);
        geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* p = static_cast<float*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 16, 1));
        p[0] = float(s.center.x), p[1] = float(s.center.y), p[2] = float(s.center.z),
        p[3] = float(s.radius);
      }
      rtcCommitGeometry(geom);
      rtcAttachGeometry(scene, geom);
      rtcReleaseGeometry(geom);
    }
    rtcCommitScene(scene);
  }
  ~RawScene() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
};

using ruleta::bench::to_rtc;

// The rays of one 1-spp pass at 1 thread, in issue order.
render::Accel::RayLog capture(const Case& c, const Variant& v) {
  const auto integ = render::make_integrator(v.integrator, *c.scene, settings_for(c, v));
  render::Film film(c.scene->camera->width(), c.scene->camera->height(), c.scene->sensor);
  render::RenderOptions o;
  o.spp = 1;
  o.seed = 99;
  o.threads = 1;
  render::Accel::RayLog log;
  auto& accel = const_cast<render::Accel&>(c.scene->accel);
  accel.set_ray_log(&log);
  render::render(*c.scene, *integ, film, o);
  accel.set_ray_log(nullptr);
  return log;
}

double process_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// One replay of the logged rays through raw Embree; returns the hit count (kept alive).
std::uint64_t replay_raw(const RawScene& raw, const std::vector<RTCRay>& rays,
                         const std::vector<bool>& shadow) {
  std::uint64_t hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (shadow[i]) {
      RTCRay r = rays[i];
      rtcOccluded1(raw.scene, &ctx, &r);
      hits += r.tfar < 0.0f;
    } else {
      RTCRayHit rh;
      rh.ray = rays[i];
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(raw.scene, &ctx, &rh);
      hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
  }
  return hits;
}

std::uint64_t replay_accel(const render::Accel& accel, const render::Accel::RayLog& log) {
  std::uint64_t hits = 0;
  for (std::size_t i = 0; i < log.rays.size(); ++i)
    hits += log.shadow[i] ? accel.occluded(log.rays[i]) : accel.intersect(log.rays[i]).has_value();
  return hits;
}

// One iteration = a render of c.spp passes with 1 thread, the same with 2 threads, and one
// replay of the logged 1-spp rays through raw Embree and through Accel — interleaved, so the
// load of the shared machine weighs on all four alike. Times are *process CPU time* (all
// threads, TBB's idle spinning included), beside the wall clock of each render:
// samples_per_cpu_second × 2 (2 threads) is what two free cores give.
void bench_scene(benchmark::State& state, const Case& c, const Variant& v) {
  const render::Accel::RayLog log = capture(c, v);
  const RawScene raw(c.scene->accel);
  std::vector<RTCRay> rtc;
  rtc.reserve(log.rays.size());
  for (const auto& r : log.rays) rtc.push_back(to_rtc(r));
  std::uint64_t shadow = 0, hits = 0;
  for (bool sh : log.shadow) shadow += sh;
  const auto integ = render::make_integrator(v.integrator, *c.scene, settings_for(c, v));
  double cpu_raw = 0, cpu_accel = 0, replayed = 0;
  double cpu[3] = {0, 0, 0}, wall[3] = {0, 0, 0}, rays[3] = {0, 0, 0}, samples[3] = {0, 0, 0},
         shadows = 0;
  for (auto _ : state) {
    for (int threads : {1, 2}) {
      render::RenderOptions o;
      o.spp = c.spp;
      o.seed = 7;
      o.threads = threads;
      render::Film film(c.scene->camera->width(), c.scene->camera->height(), c.scene->sensor);
      const double c0 = process_cpu_seconds();
      const render::RenderStats st = render::render(*c.scene, *integ, film, o);
      cpu[threads] += process_cpu_seconds() - c0;
      wall[threads] += st.seconds;
      rays[threads] += double(st.rays), samples[threads] += double(st.camera_samples);
      if (threads == 1) shadows += double(st.shadow_rays);
      benchmark::DoNotOptimize(film);
    }
    // Replays, repeated to about the length of one render pass.
    for (int k = 0; k < c.spp; ++k) {
      double c0 = process_cpu_seconds();
      hits += replay_raw(raw, rtc, log.shadow);
      cpu_raw += process_cpu_seconds() - c0;
      c0 = process_cpu_seconds();
      hits += replay_accel(c.scene->accel, log);
      cpu_accel += process_cpu_seconds() - c0;
      replayed += double(rtc.size());
    }
  }
  benchmark::DoNotOptimize(hits);
  auto& k = state.counters;
  k["rays_per_sample"] = rays[1] / samples[1];
  k["shadow_fraction"] = shadows / rays[1];
  k["raw_Mrays_s"] = replayed / cpu_raw / 1e6;
  k["accel_Mrays_s"] = replayed / cpu_accel / 1e6;
  k["1T_Msamples_s"] = samples[1] / cpu[1] / 1e6;
  k["1T_Mrays_s"] = rays[1] / cpu[1] / 1e6;
  k["2T_Msamples_s"] = 2.0 * samples[2] / cpu[2] / 1e6;
  k["wall_1T_Msamples_s"] = samples[1] / wall[1] / 1e6;
  k["wall_2T_Msamples_s"] = samples[2] / wall[2] / 1e6;
  k["logged_shadow_fraction"] = double(shadow) / double(std::max<std::size_t>(1, rtc.size()));
}

// Collects the counters and prints the ratio table (medians when --benchmark_repetitions).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(const std::vector<Case>* cases) : cases_(cases) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      // "scene/variant/min_time:…/process_time[_median]" → "scene/variant"
      std::string name = r.benchmark_name();
      if (const auto a = name.find('/'); a != std::string::npos)
        if (const auto b = name.find('/', a + 1); b != std::string::npos) name.erase(b);
      for (const auto& [k, counter] : r.counters) values_[name][k] = counter.value;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf(
        "\nRates per second of process CPU time, all four measured interleaved in the same "
        "iterations (the machine "
        "is shared; see bench/README.md). 2T: samples per CPU second × 2 (what two free cores "
        "give); 2T ÷ 1T is "
        "the scaling; in parentheses the wall-clock ratio under the current load.\n\n"
        "| scene | integrator | rays/sample (shadow) | 1T M samples/s | 1T M rays/s | raw Embree M "
        "rays/s |"
        " rays/s ÷ raw | Accel replay ÷ raw | 2T M samples/s | 2T ÷ 1T (wall) | vs reference |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Case& c : *cases_)
      for (const Variant& v : kVariants) {
        const std::string key = c.name + "/" + v.label;
        const auto raw = get(key, "raw_Mrays_s"), acc = get(key, "accel_Mrays_s");
        const auto r1 = get(key, "1T_Mrays_s"), s1 = get(key, "1T_Msamples_s"),
                   s2 = get(key, "2T_Msamples_s");
        const auto w1 = get(key, "wall_1T_Msamples_s"), w2 = get(key, "wall_2T_Msamples_s");
        const auto rps = get(key, "rays_per_sample"), shf = get(key, "shadow_fraction");
        if (!s1 || !raw || !acc || !r1 || !s2 || !w1 || !w2 || !rps || !shf) continue;
        std::printf(
            "| %s | %s | %.2f (%.0f %%) | %.3f | %.2f | %.2f | %.0f %% | %.0f %% | %.3f | %.2f× "
            "(%.2f×) | %s |\n",
            c.name.c_str(), v.label, *rps, 100 * *shf, *s1, *r1, *raw, 100 * *r1 / *raw,
            100 * *acc / *raw, *s2, *s2 / *s1, *w2 / *w1,
            reference(c.name, v, *s1 * 1e6, *s2 * 1e6).c_str());
      }
    std::printf(
        "\nReferences (measured on a machine like this one): pbrt-v4 veach-mis 0.47 M and Cornell "
        "box "
        "(maxdepth 65) 0.41 M camera samples/s on two cores (target 3×); SmallVCM's path tracer "
        "0.7 M paths/s per "
        "core on its Cornell box.\n");
  }

 private:
  static std::string fmt(const char* f, double a, double b = 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, a, b);
    return buf;
  }
  std::optional<double> get(const std::string& name, const std::string& counter) const {
    const auto n = values_.find(name);
    if (n == values_.end()) return std::nullopt;
    const auto c = n->second.find(counter);
    if (c == n->second.end()) return std::nullopt;
    return c->second;
  }
  static std::string reference(const std::string& scene, const Variant& v, double s1, double s2) {
    if (std::string(v.integrator) != "path") return "—";
    if (scene == "smallvcm") return fmt("%.2f× SmallVCM (1 core)", s1 / 0.7e6);
    if (scene == "veach-mis") return fmt("%.2f× pbrt-v4 (2 cores)", s2 / 0.47e6);
    if (scene == "cornell") return fmt("%.2f× pbrt-v4 (2 cores)", s2 / 0.41e6);
    return "—";
  }
  const std::vector<Case>* cases_;
  std::map<std::string, std::map<std::string, double>> values_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  static std::vector<Case> cases;
  const render::BuildOptions quiet;  // no warnings printed
  auto add_file = [&](const std::string& name, const std::string& rel, int w, int h, int spp) {
    const std::string path = shared_scenes() + "/" + rel;
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "render_bench: %s not found, scene '%s' skipped\n", path.c_str(),
                   name.c_str());
      return;
    }
    render::BuildOptions b = quiet;
    b.resolution = std::make_pair(w, h);
    cases.push_back({name, render::build_scene(io::parse_pbrt_file(path), b), spp});
  };
  add_file("cornell", "cornell-box/scene-v4.pbrt", 128, 128, 4);
  add_file("veach-mis", "veach-mis/scene-v4.pbrt", 256, 144, 4);
  cases.push_back(
      {"smallvcm",
       render::build_scene(io::parse_pbrt_string(kSmallVcmBox, "smallvcm.pbrt", "."), quiet), 8});

  for (const Case& c : cases)
    for (const Variant& v : kVariants) {
      const std::string key = c.name + "/" + v.label;
      const Case* pc = &c;
      const Variant* pv = &v;
      benchmark::RegisterBenchmark(key.c_str(),
                                   [pc, pv](benchmark::State& s) { bench_scene(s, *pc, *pv); })
          ->Unit(benchmark::kMillisecond)
          ->MeasureProcessCPUTime()
          ->MinTime(2.0);
    }
  RatioReporter reporter(&cases);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
