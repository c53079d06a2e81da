// Integrator: one estimator of the radiance arriving along a camera ray. The render driver
// (render_driver.h) owns tiles, threads, passes, time limits, interruption and the film; an
// integrator only writes the estimator of one pixel sample.
//
// Adding an integrator: one file in src/render/integrators/ with a class derived from
// Integrator, and one line in registry.cpp.
//
// Splatting (light tracing, BDPT): an integrator whose paths reach arbitrary pixels overrides
// li_with_splats and appends Splats — a value at a raster point, before the pixel filter. The
// driver keeps one buffer per tile and adds them to the film after each pass in tile order
// (so the image does not depend on thread scheduling), spread over the pixels whose filter
// covers the point (Film::add_splat) and divided by the number of light paths per pixel.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "mc/mis.h"
#include "mc/russian_roulette.h"
#include "render/pixel_sampler.h"
#include "render/plugin_registry.h"
#include "render/scene.h"
#include "render/spectrum.h"

namespace ruleta::render {

// Russian roulette on a path's throughput (mc/russian_roulette.h), as every integrator here
// plays it: from depth `roulette_depth` on, a path whose throughput measure m (the largest
// channel of β, relative to the path's start, times η² across refractions — each integrator
// says which) is below 1 survives with probability m and carries β/m on. One uniform number
// is drawn only when the game is played. False: the path ends.
inline bool survives_roulette(double m, int depth, int roulette_depth, PixelSampler& sampler,
                              Rgb& beta) {
  if (depth < roulette_depth || !(m < 1.0)) return true;
  if (!mc::roulette_survives(m, sampler.get1d())) return false;
  beta *= 1.0 / m;
  return true;
}

// Counters one thread keeps while estimating (merged per tile, then per pass).
struct PathStats {
  std::uint64_t rays = 0;  // intersection + shadow queries
  std::uint64_t shadow_rays = 0;
  void merge(const PathStats& o) {
    rays += o.rays;
    shadow_rays += o.shadow_rays;
  }
};

enum class Strategy { bsdf, light, mis };

// A light path's contribution to the film at a raster point (see Film::add_splat).
struct Splat {
  Vec2 raster;
  Rgb value;
};
using SplatBuffer = std::vector<Splat>;

// The camera sample being estimated: pixel, sample index and the raster point of its ray.
struct CameraSample {
  int x = 0, y = 0;
  std::uint64_t index = 0;
  Vec2 raster;
};

class BdptRecorder;  // integrators/bdpt_recorder.h: per-strategy images, --verbose

struct IntegratorSettings {
  int maxdepth = 5;  // pbrt's maxdepth: 1 = direct lighting only
  Strategy strategy = Strategy::mis;
  mc::mis::Heuristic heuristic = mc::mis::power(2.0);
  int roulette_depth = 1;  // Russian roulette from this depth on (pbrt: depth > 1)
  // bdpt: strategies with at most this many light vertices (s ≤ max_light_vertices) are used
  // and weighted; 1 makes bdpt a path tracer with NEE (tests). Negative: no limit.
  int max_light_vertices = -1;
  // bdpt / lighttracer: told about every connection (strategy images, --verbose); may be null.
  BdptRecorder* recorder = nullptr;
  // path: --verbose prints each vertex, light sample and MIS weight here (null: silent).
  std::FILE* trace = nullptr;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Estimate of L arriving at the camera along `ray`.
  virtual Rgb li(const Ray& ray, PixelSampler& sampler, PathStats& stats) const = 0;
  // What the driver calls: the estimate for camera sample `cs` (its ray `ray`), and any splats
  // to other pixels appended to `splats`. Integrators that do not splat keep this default.
  virtual Rgb li_with_splats(const CameraSample& cs, const Ray& ray, PixelSampler& sampler,
                             PathStats& stats, SplatBuffer& splats) const {
    return li(ray, sampler, stats);
  }
};

// Integrators by name (registry.cpp; the CLI's --integrator choices and help come from it).
// Adding one: its class and factory in one file of this folder, one line in registry.cpp, and
// its test (docs/architecture.md, "Adding a plugin").
using IntegratorFactory = std::unique_ptr<Integrator> (*)(const Scene&, const IntegratorSettings&);
const PluginRegistry<IntegratorFactory>& integrator_registry();

// A new integrator of that name for `scene`; std::invalid_argument for a name the registry
// does not implement (naming the closest one).
std::unique_ptr<Integrator> make_integrator(const std::string& name, const Scene& scene,
                                            const IntegratorSettings& settings);

}  // namespace ruleta::render
