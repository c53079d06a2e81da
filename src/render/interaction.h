// SurfaceInteraction: what a ray query returns about the surface it hit, in world space.
//
// Self-intersection: new rays leave from p offset along the geometric normal ng by
// `offset` (a bound on the error of p plus the single-precision rounding of a ray origin at
// |p|, see accel.cpp), to the side the new direction points to. spawn_ray / spawn_ray_to
// implement that; integrators never offset by hand.
#pragma once

#include "render/geometry.h"

namespace ruleta::render {

class Material;
class Light;

struct SurfaceInteraction {
  Vec3 p;               // hit point
  Vec3 ng;              // geometric normal (unit; oriented as the shape's surface normal)
  Vec3 ns;              // shading normal (unit; on the same side as ng)
  Frame shading;        // frame around ns, s along dp/du where available
  Vec2 uv;              // surface parameterisation
  Vec3 dpdu, dpdv;      // ∂p/∂u, ∂p/∂v (texture footprints, bump mapping)
  Vec3 wo;              // direction back toward the ray origin (unit)
  double t = 0.0;       // ray parameter of the hit
  double offset = 0.0;  // self-intersection offset distance along ng
  const Material* material = nullptr;
  const Light* area_light = nullptr;  // the emitter of this surface, or nullptr
  int geometry = -1, primitive = -1;  // ids in the acceleration structure
  // ns comes from a mesh's vertex normals. Then pbrt-v4's shading ∂p/∂v, which bump mapping
  // starts from, is ns × ∂p/∂u⊥ (of the length of ∂p/∂u⊥), not ∂p/∂v projected
  // (Triangle::InteractionFromIntersection).
  bool vertex_normals = false;

  // p moved off the surface by `offset` along ±ng, to the side of w.
  Vec3 offset_origin(Vec3 w) const {
    const Vec3 o = ng * offset;
    return dot(w, ng) > 0.0 ? p + o : p - o;
  }
  // A ray leaving the surface in direction w (tmax = ∞).
  Ray spawn_ray(Vec3 w) const { return Ray{offset_origin(w), w, kInfinity}; }
  // A segment toward `target` (already offset from its own surface), tmax = 1 − ε so that
  // the target surface itself is not hit: Ray{o, target − o, 1 − 1e-6}.
  Ray spawn_ray_to(Vec3 target) const {
    const Vec3 o = offset_origin(target - p);
    return Ray{o, target - o, 1.0 - 1e-6};
  }
};

}  // namespace ruleta::render
