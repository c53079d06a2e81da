// Layered BSDFs (render/materials/layered_bsdf.h): nanoseconds per call of construction, f,
// pdf_solid_angle, evaluate and sample, for pbrt-v4's defaults and rough / scattering variants
// of coateddiffuse and coatedconductor (maxdepth 10, nsamples 1). The baselines, in the same
// run, are the single-layer BSDFs the walks are made of: DiffuseBsdf and a rough DielectricBsdf.
// Directions: ωo fixed at 40°, ωi cosine-distributed (a fixed table, so every call is a
// different pair and the per-call streams differ).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "mc/rng.h"
#include "mc/warps.h"
#include "render/materials/dielectric.h"
#include "render/materials/diffuse.h"
#include "render/materials/layered_bsdf.h"

namespace {

using namespace ruleta;
using namespace ruleta::render;

const Vec3 kWo = normalize(Vec3{0.6428, 0.0, 0.766});

const std::vector<Vec3>& directions() {
  static const std::vector<Vec3> d = [] {
    std::vector<Vec3> v(4096);
    mc::RandomStream rng(3, 0);
    for (Vec3& w : v) w = mc::square_to_cosine_hemisphere({rng.uniform(), rng.uniform()});
    return v;
  }();
  return d;
}

void set_counters(benchmark::State& state) {
  state.counters["ns_per_call"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

CoatedDiffuseParams diffuse_params(int variant) {
  CoatedDiffuseParams p;  // 0: pbrt-v4's defaults (smooth coat, no scattering)
  if (variant >= 1) p.alpha_x = p.alpha_y = 0.3;
  if (variant >= 2) {
    p.layer.albedo = Rgb(0.8);
    p.layer.thickness = 0.3;
    p.layer.g = 0.5;
  }
  return p;
}

CoatedConductorParams conductor_params(int variant) {
  CoatedConductorParams p;  // 0: pbrt-v4's defaults (smooth, smooth: a delta, sample only)
  if (variant >= 1) {
    p.interface_alpha_x = p.interface_alpha_y = 0.2;
    p.conductor_alpha_x = p.conductor_alpha_y = 0.3;
  }
  if (variant >= 2) {
    p.layer.albedo = Rgb(0.8);
    p.layer.thickness = 0.3;
  }
  return p;
}

const Bsdf& layered(bool conductor, int variant) {
  static const CoatedDiffuseBsdf d[3] = {CoatedDiffuseBsdf(diffuse_params(0)),
                                         CoatedDiffuseBsdf(diffuse_params(1)),
                                         CoatedDiffuseBsdf(diffuse_params(2))};
  static const CoatedConductorBsdf c[3] = {CoatedConductorBsdf(conductor_params(0)),
                                           CoatedConductorBsdf(conductor_params(1)),
                                           CoatedConductorBsdf(conductor_params(2))};
  return conductor ? static_cast<const Bsdf&>(c[variant]) : static_cast<const Bsdf&>(d[variant]);
}

const Bsdf& single(int which) {
  static const DiffuseBsdf diffuse(Rgb(0.5));
  static const DielectricBsdf dielectric(1.5, TrowbridgeReitz(0.3, 0.3));
  return which == 0 ? static_cast<const Bsdf&>(diffuse) : static_cast<const Bsdf&>(dielectric);
}

template <class Call>
void run(benchmark::State& state, Call&& call) {
  const std::vector<Vec3>& d = directions();
  std::size_t i = 0;
  double sink = 0.0;
  for (auto _ : state) {
    sink += call(d[i]);
    i = (i + 1) & (d.size() - 1);
  }
  benchmark::DoNotOptimize(sink);
  set_counters(state);
}

void bench_f(benchmark::State& state, const Bsdf& b) {
  run(state, [&](Vec3 wi) { return b.f(kWo, wi, TransportMode::radiance).g; });
}
void bench_pdf(benchmark::State& state, const Bsdf& b) {
  run(state, [&](Vec3 wi) { return b.pdf_solid_angle(kWo, wi, TransportMode::radiance); });
}
void bench_evaluate(benchmark::State& state, const Bsdf& b) {
  run(state, [&](Vec3 wi) { return b.evaluate(kWo, wi, TransportMode::radiance).pdf; });
}
void bench_sample(benchmark::State& state, const Bsdf& b) {
  run(state, [&](Vec3 u) {
    const auto s = b.sample(kWo, u.z, {0.5 + 0.5 * u.x, 0.5 + 0.5 * u.y}, TransportMode::radiance);
    return s ? s->weight.g : 0.0;
  });
}

void BM_Layered(benchmark::State& state) {
  const Bsdf& b = layered(state.range(0) == 1, static_cast<int>(state.range(1)));
  switch (state.range(2)) {
    case 0:
      return bench_f(state, b);
    case 1:
      return bench_pdf(state, b);
    case 2:
      return bench_evaluate(state, b);
    default:
      return bench_sample(state, b);
  }
}
// base (0 diffuse, 1 conductor) × variant (0 defaults, 1 rough, 2 rough + scattering slab) ×
// call (0 f, 1 pdf, 2 evaluate = f + 2 pdf, 3 sample)
BENCHMARK(BM_Layered)->ArgsProduct({{0, 1}, {0, 1, 2}, {0, 1, 2, 3}});

void BM_SingleLayer(benchmark::State& state) {
  const Bsdf& b = single(static_cast<int>(state.range(0)));
  if (state.range(1) == 0) return bench_f(state, b);
  return bench_sample(state, b);
}
// 0 diffuse, 1 rough dielectric × (0 f, 1 sample)
BENCHMARK(BM_SingleLayer)->ArgsProduct({{0, 1}, {0, 1}});

// Per-hit construction from the factory's parameter struct.
void BM_Construct(benchmark::State& state) {
  const CoatedDiffuseParams d = diffuse_params(1);
  const CoatedConductorParams c = conductor_params(1);
  double sink = 0.0;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      const CoatedDiffuseBsdf b(d);
      benchmark::DoNotOptimize(&b);
      sink += b.layer().thickness;
    } else {
      const CoatedConductorBsdf b(c);
      benchmark::DoNotOptimize(&b);
      sink += b.layer().thickness;
    }
  }
  benchmark::DoNotOptimize(sink);
  set_counters(state);
}
BENCHMARK(BM_Construct)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
