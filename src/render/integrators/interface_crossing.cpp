#include "render/integrators/interface_crossing.h"

namespace ruleta::render {

// From the hit `hit` of `ray` on: while it is an interface, continue from it in the same
// direction (pbrt-v4's SkipIntersection). False when the continued ray escapes.
bool cross_interfaces(const Scene& scene, Ray& ray, SurfaceInteraction& hit, PathStats& stats,
                      bool* crossed) {
  while (is_interface(hit)) {
    if (crossed) *crossed = true;
    ray = hit.spawn_ray(ray.d);
    ++stats.rays;
    if (!scene.intersect(ray, hit)) return false;
  }
  return true;
}

bool blocked_across_interfaces(const Scene& scene, Ray ray, PathStats& stats) {
  const bool to_infinity = std::isinf(ray.tmax);
  const Vec3 end = ray.o + ray.d;  // the segment's target (spawn_ray_to: d = target − o)
  for (SurfaceInteraction si;;) {
    if (!scene.intersect(ray, si)) return false;
    if (!is_interface(si)) return true;
    ray = to_infinity ? si.spawn_ray(ray.d) : si.spawn_ray_to(end);
    ++stats.rays;
  }
}

}  // namespace ruleta::render
