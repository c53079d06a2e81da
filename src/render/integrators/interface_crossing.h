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

// The loops through interfaces of the functions below (interface_crossing.cpp), out of line:
// in a scene without interfaces those cost one test.
bool cross_interfaces(const Scene& scene, Ray& ray, SurfaceInteraction& hit, PathStats& stats,
                      bool* crossed);
bool blocked_across_interfaces(const Scene& scene, Ray ray, PathStats& stats);

// The first hit along `ray` on a surface with a BSDF, crossing interfaces (each crossing is one
// more ray in stats). `ray` becomes the segment that found it; `crossed` (if given) is set when
// an interface was crossed. False when the ray escapes.
inline bool next_scattering_hit(const Scene& scene, Ray& ray, SurfaceInteraction& out,
                                PathStats& stats, bool* crossed = nullptr) {
  ++stats.rays;
  if (!scene.intersect(ray, out)) return false;
  return !scene.has_interfaces || cross_interfaces(scene, ray, out, stats, crossed);
}

inline std::optional<SurfaceInteraction> next_scattering_hit(const Scene& scene, Ray& ray,
                                                             PathStats& stats,
                                                             bool* crossed = nullptr) {
  ++stats.rays;
  // One object, returned on every path (no copy of the interaction).
  std::optional<SurfaceInteraction> hit = scene.intersect(ray);
  if (hit && scene.has_interfaces && !cross_interfaces(scene, ray, *hit, stats, crossed))
    hit.reset();
  return hit;
}

// Whether a surface with a BSDF blocks the visibility ray `ray` (a segment o + t·d, t < tmax ≈ 1,
// or a ray to infinity), interfaces crossed (pbrt-v4's Integrator::Tr). Counts one shadow ray,
// and one more ray per interface crossed.
inline bool crossing_blocked(const Scene& scene, const Ray& ray, PathStats& stats) {
  ++stats.rays, ++stats.shadow_rays;
  if (!scene.has_interfaces) return scene.occluded(ray);
  return blocked_across_interfaces(scene, ray, stats);
}

}  // namespace ruleta::render
