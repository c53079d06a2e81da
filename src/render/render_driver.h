// RenderDriver: everything that is not the estimator — tiles, threads, progressive passes,
// the time limit, interruption (SIGINT/SIGTERM between passes), progress, the film and the
// statistics. Integrators only estimate one pixel sample.
//
// Determinism: sample i of pixel p draws from PixelSampler(seed, p, i), and each pixel's
// samples are added in index order by the task that owns its tile, so the image is
// bit-identical for any thread count and any pass structure.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>

#include "render/film.h"
#include "render/integrators/integrator.h"
#include "render/scene.h"

namespace ruleta::render {

struct RenderOptions {
  int spp = 16;
  std::uint64_t seed = 0;
  int threads = 0;  // 0 = all cores
  double time_limit =
      0.0;  // seconds; > 0: passes until the time is up (spp is then a cap, 0 = none)
  int tile_size = 16;
  std::optional<std::pair<int, int>> only_pixel;  // --pixel X,Y
  std::optional<int> only_sample;                 // --sample I (with only_pixel)
  const std::atomic<bool>* cancel = nullptr;      // set by a signal handler; checked between passes
  // Called after every pass with (spp done, spp target or 0, seconds so far).
  std::function<void(int, int, double)> progress;
  // Debugging (--verbose): called with every camera sample, its ray and estimate.
  std::function<void(const CameraSample&, const Ray&, const Rgb&)> on_sample;
};

struct RenderStats {
  int spp = 0;  // passes completed (samples per pixel)
  double seconds = 0.0;
  std::uint64_t camera_samples = 0;
  std::uint64_t rays = 0, shadow_rays = 0;
  std::uint64_t nan_samples = 0;  // NaN or infinite estimates, kept out of the film
  bool interrupted = false;
  double samples_per_second() const { return seconds > 0 ? double(camera_samples) / seconds : 0.0; }
  double rays_per_second() const { return seconds > 0 ? double(rays) / seconds : 0.0; }
};

// Renders `scene` with `integrator` into `film` (which must match the camera's resolution).
RenderStats render(const Scene& scene, const Integrator& integrator, Film& film,
                   const RenderOptions& options);

}  // namespace ruleta::render
