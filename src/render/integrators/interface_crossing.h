// Surfaces without a BSDF (pbrt-v4's `interface`, materials/interface.h), as pbrt-v4's CPU
// integrators treat them (src/pbrt/cpu/integrators.cpp):
//   - a ray that hits one continues from the hit point in the same direction
//     (SurfaceInteraction::SkipIntersection), and the crossing is no bounce: maxdepth counts
//     scattering vertices only (PathIntegrator, LightPathIntegrator and BDPT's RandomWalk
//     `continue` before their depth is incremented);
//   - the path tracer treats the continued ray as after a specular bounce: emission it finds
//     has MIS weight 1 (pbrt-v4's PathIntegrator sets specularBounce), because its light
//     samples are occluded there (next point);
//   - shadow rays of the path tracer and the light tracer's connections to the camera are
//     occluded by them (Integrator::Unoccluded is IntersectP, which sees every shape);
//   - BDPT's connections see through them (its G() uses Integrator::Tr, which skips surfaces
//     without a material): crossing_blocked() below.
// An area light on an interface shape emits nothing: pbrt-v4 ignores it with a warning, and the
// scene builder notes it.
#pragma once

#include <cmath>
#include <optional>

#include "render/integrators/integrator.h"
#include "render/scene.h"

namespace ruleta::render {

// Whether the hit si is on a surface without a BSDF (a `mix` resolved at si may choose one).
inline bool is_interface(const SurfaceInteraction& si) {
  return si.material && !si.material->resolve(si).has_bsdf();
}

// The first hit along `ray` on a surface with a BSDF, crossing interfaces (each crossing is one
// more ray in stats). `ray` becomes the segment that found it; `crossed` (if given) is set when
// an interface was crossed. False when the ray escapes.
inline bool next_scattering_hit(const Scene& scene, Ray& ray, SurfaceInteraction& out,
                                PathStats& stats, bool* crossed = nullptr) {
  for (;;) {
    ++stats.rays;
    if (!scene.intersect(ray, out)) return false;
    if (!scene.has_interfaces || !is_interface(out)) return true;
    if (crossed) *crossed = true;
    ray = out.spawn_ray(ray.d);
  }
}

inline std::optional<SurfaceInteraction> next_scattering_hit(const Scene& scene, Ray& ray,
                                                             PathStats& stats,
                                                             bool* crossed = nullptr) {
  std::optional<SurfaceInteraction> hit(std::in_place);
  if (!next_scattering_hit(scene, ray, *hit, stats, crossed)) hit.reset();
  return hit;
}

// Whether a surface with a BSDF blocks the visibility ray `ray` (a segment o + t·d, t < tmax ≈ 1,
// or a ray to infinity), interfaces crossed (pbrt-v4's Integrator::Tr). Counts one shadow ray,
// and one more ray per interface crossed.
inline bool crossing_blocked(const Scene& scene, Ray ray, PathStats& stats) {
  ++stats.rays, ++stats.shadow_rays;
  if (!scene.has_interfaces) return scene.occluded(ray);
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
