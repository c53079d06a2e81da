// Raw Embree 3 ray throughput: the limit the renderer's ray rate is compared against
// (the target: path tracer rays/s ≥ 50 % of this for the same mix; docs/rendering.md).
//
// Geometry: a Cornell-box-like scene of 32 triangles (room without front wall: 10, two open
// boxes: 2 × 10, two ceiling-light quads... as listed in cornell_box()), and a set of spheres
// (Embree's native RTC_GEOMETRY_TYPE_SPHERE_POINT) on a floor quad. Rays, single (rtcIntersect1 /
// rtcOccluded1), one thread, precomputed so only the query is timed:
//   bounce  origins on the surfaces (offset along the normal), cosine-distributed directions
//   shadow  segments between two surface points (tmax = 1 − 1e-4)
// The same rays through ruleta::render::Accel (float Embree + double-precision interactions,
// user-geometry spheres) show what our wrapper costs on top.
//   build/bench/embree_raw_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <cmath>
#include <vector>

#include "embree_ray.h"
#include "mc/rng.h"
#include "mc/warps.h"
#include "render/accel.h"

namespace {

using ruleta::mc::RandomStream;
using ruleta::render::Accel;
using ruleta::render::Frame;
using ruleta::render::Ray;
using ruleta::render::SphereShape;
using ruleta::render::TriangleMeshShape;
using ruleta::render::Vec3;

void add_quad(TriangleMeshShape& m, Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  const auto base = static_cast<std::uint32_t>(m.vertex_count());
  for (Vec3 p : {a, b, c, d})
    m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.z)});
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

// An axis-aligned box without its bottom face (5 quads = 10 triangles).
void add_open_box(TriangleMeshShape& m, Vec3 lo, Vec3 hi) {
  add_quad(m, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z},
           {lo.x, hi.y, hi.z});  // top
  add_quad(m, {lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
           {lo.x, hi.y, lo.z});  // −z
  add_quad(m, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z},
           {hi.x, lo.y, hi.z});  // +z
  add_quad(m, {lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z},
           {lo.x, lo.y, hi.z});  // −x
  add_quad(m, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z},
           {hi.x, hi.y, lo.z});  // +x
}

// 32 triangles: floor, ceiling, back, left, right (10), a short and a tall box (20), a light (2).
TriangleMeshShape cornell_box() {
  TriangleMeshShape m;
  add_quad(m, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1});
  add_quad(m, {0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0});
  add_quad(m, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1});
  add_quad(m, {0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0});
  add_quad(m, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1});
  add_open_box(m, {0.15, 0.0, 0.1}, {0.45, 0.3, 0.4});
  add_open_box(m, {0.55, 0.0, 0.5}, {0.85, 0.6, 0.8});
  add_quad(m, {0.4, 0.999, 0.4}, {0.4, 0.999, 0.6}, {0.6, 0.999, 0.6}, {0.6, 0.999, 0.4});
  return m;
}

std::vector<SphereShape> sphere_set() {
  std::vector<SphereShape> s;
  for (int i = 0; i < 4; ++i) s.push_back({{0.15 + 0.23 * i, 0.12, 0.5}, 0.03 + 0.03 * i});
  s.push_back({{0.2, 0.8, 0.3}, 0.01});
  s.push_back({{0.4, 0.8, 0.3}, 0.03});
  s.push_back({{0.6, 0.8, 0.3}, 0.1});
  s.push_back({{0.8, 0.8, 0.3}, 0.15});
  return s;
}

// The raw Embree scene (float, native primitives), built once per geometry kind.
struct RawScene {
  RTCDevice device;
  RTCScene scene;
  explicit RawScene(bool spheres) {
    device = rtcNewDevice(nullptr);
    scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    TriangleMeshShape m;
    if (spheres)
      add_quad(m, {-1, 0, -1}, {2, 0, -1}, {2, 0, 2}, {-1, 0, 2});
    else
      m = cornell_box();
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 12, m.vertex_count()));
    auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, m.triangle_count()));
    std::copy(m.positions.begin(), m.positions.end(), v);
    std::copy(m.indices.begin(), m.indices.end(), ix);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    if (spheres) {
      const auto set = sphere_set();
      RTCGeometry sg = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* p = static_cast<float*>(rtcSetNewGeometryBuffer(sg, RTC_BUFFER_TYPE_VERTEX, 0,
                                                            RTC_FORMAT_FLOAT4, 16, set.size()));
      for (std::size_t i = 0; i < set.size(); ++i) {
        p[4 * i] = float(set[i].center.x);
        p[4 * i + 1] = float(set[i].center.y);
        p[4 * i + 2] = float(set[i].center.z);
        p[4 * i + 3] = float(set[i].radius);
      }
      rtcCommitGeometry(sg);
      rtcAttachGeometry(scene, sg);
      rtcReleaseGeometry(sg);
    }
    rtcCommitScene(scene);
  }
  ~RawScene() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
};

// Our Accel over the same geometry (spheres as double-precision user geometry).
Accel& accel(bool spheres) {
  static Accel* a[2] = {nullptr, nullptr};
  if (!a[spheres]) {
    a[spheres] = new Accel;
    if (spheres) {
      TriangleMeshShape floor;
      add_quad(floor, {-1, 0, -1}, {2, 0, -1}, {2, 0, 2}, {-1, 0, 2});
      a[spheres]->add_mesh(floor);
      for (const auto& s : sphere_set()) a[spheres]->add_sphere(s);
    } else {
      a[spheres]->add_mesh(cornell_box());
    }
    a[spheres]->commit();
  }
  return *a[spheres];
}

// Precomputed rays: surface points found from inside the scene, then bounce or shadow rays.
std::vector<Ray> make_rays(bool spheres, bool shadow) {
  const Accel& a = accel(spheres);
  RandomStream rng(42, spheres ? 1 : 0);
  std::vector<ruleta::render::SurfaceInteraction> points;
  while (points.size() < (1u << 14)) {
    const Vec3 o{0.05 + 0.9 * rng.uniform(), 0.02 + 0.9 * rng.uniform(),
                 0.05 + 0.9 * rng.uniform()};
    const Vec3 d = ruleta::mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    if (auto si = a.intersect({o, d, ruleta::render::kInfinity})) points.push_back(*si);
  }
  std::vector<Ray> rays;
  rays.reserve(1u << 16);
  for (std::size_t i = 0; i < (1u << 16); ++i) {
    const auto& p = points[i % points.size()];
    const Vec3 n = ruleta::render::face_forward(p.ng, p.wo);
    if (shadow) {
      const auto& q = points[(i * 7919 + 13) % points.size()];
      const Ray r = p.spawn_ray_to(q.offset_origin(p.p - q.p));
      rays.push_back({r.o, r.d, 1.0 - 1e-4});
    } else {
      const Vec3 w = Frame::from_normal(n).to_world(
          ruleta::mc::square_to_cosine_hemisphere({rng.uniform(), rng.uniform()}));
      rays.push_back(p.spawn_ray(w));
    }
  }
  return rays;
}

using ruleta::bench::to_rtc;

void raw(benchmark::State& state, bool spheres, bool shadow) {
  static RawScene* scenes[2] = {nullptr, nullptr};
  if (!scenes[spheres]) scenes[spheres] = new RawScene(spheres);
  const RTCScene scene = scenes[spheres]->scene;
  const std::vector<Ray> rays = make_rays(spheres, shadow);
  std::vector<RTCRay> rtc;
  for (const Ray& r : rays) rtc.push_back(to_rtc(r));
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (shadow) {
      RTCRay r = rtc[i];
      rtcOccluded1(scene, &ctx, &r);
      hits += r.tfar < 0.0f;
    } else {
      RTCRayHit rh;
      rh.ray = rtc[i];
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &ctx, &rh);
      hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
    i = (i + 1) & (rtc.size() - 1);
  }
  benchmark::DoNotOptimize(hits);
  state.counters["rays_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void ours(benchmark::State& state, bool spheres, bool shadow) {
  const Accel& a = accel(spheres);
  const std::vector<Ray> rays = make_rays(spheres, shadow);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    if (shadow)
      hits += a.occluded(rays[i]);
    else
      hits += a.intersect(rays[i]).has_value();
    i = (i + 1) & (rays.size() - 1);
  }
  benchmark::DoNotOptimize(hits);
  state.counters["rays_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RawCornellBounce(benchmark::State& s) { raw(s, false, false); }
void BM_RawCornellShadow(benchmark::State& s) { raw(s, false, true); }
void BM_RawSpheresBounce(benchmark::State& s) { raw(s, true, false); }
void BM_RawSpheresShadow(benchmark::State& s) { raw(s, true, true); }
void BM_AccelCornellBounce(benchmark::State& s) { ours(s, false, false); }
void BM_AccelCornellShadow(benchmark::State& s) { ours(s, false, true); }
void BM_AccelSpheresBounce(benchmark::State& s) { ours(s, true, false); }
void BM_AccelSpheresShadow(benchmark::State& s) { ours(s, true, true); }

BENCHMARK(BM_RawCornellBounce);
BENCHMARK(BM_RawCornellShadow);
BENCHMARK(BM_RawSpheresBounce);
BENCHMARK(BM_RawSpheresShadow);
BENCHMARK(BM_AccelCornellBounce);
BENCHMARK(BM_AccelCornellShadow);
BENCHMARK(BM_AccelSpheresBounce);
BENCHMARK(BM_AccelSpheresShadow);

}  // namespace

BENCHMARK_MAIN();
