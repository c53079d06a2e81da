// Alpha cut-outs (pbrt-v4's "float alpha" / "texture alpha" on every shape): a float texture
// a(p, uv) that decides whether a ray hit on the shape counts.
//
//   a ≥ 1        the hit counts
//   a ≤ 0        the hit is ignored (the ray goes on)
//   0 < a < 1    the hit counts with probability a: it is ignored when u > a for a hash
//                u ∈ [0, 1) of the ray and the hit primitive (pbrt-v4, GeometricPrimitive::
//                Intersect: u = HashFloat(r.o, r.d), ignored when u > a)
//
// The decision depends on the ray and the primitive only, never on thread scheduling. The
// primitive enters the hash (pbrt-v4 spawns a new ray past each ignored hit, whose origin
// changes its hash), so two cut-out surfaces along one ray decide independently.
//
// A shape without alpha, or with a constant alpha ≥ 1, has no test at all (nullptr).
// Emission from a cut-out emitter: DiffuseAreaLight weights a sampled point's radiance by a
// at that point (lights/diffuse_area.h), which a hit found by a ray receives in expectation
// through the test above, so light sampling and BSDF sampling estimate the same emission.
#pragma once

#include <cstdint>

#include "render/geometry.h"
#include "render/textures/texture.h"

namespace ruleta::render {

// A uniform number in [0, 1) from the bits of the ray and the ids of the hit primitive.
double alpha_hash(const Ray& ray, std::uint64_t geometry, std::uint64_t primitive,
                  std::uint64_t instance);

// The alpha texture's value at a surface point (point sampling: no footprint).
double alpha_value(const FloatTexture& alpha, Vec3 p, Vec3 n, Vec2 uv);

// Whether a hit with alpha value a counts, for the hash u (the rule at the top).
inline bool alpha_keeps(double a, double u) { return a >= 1.0 || (a > 0.0 && u <= a); }

// The alpha weight of emission at a point: a clamped to [0, 1].
inline double alpha_weight(double a) { return a >= 1.0 ? 1.0 : (a > 0.0 ? a : 0.0); }

// The alpha input of a shape: nullptr when the shape is opaque (no test needed), which a
// constant alpha ≥ 1 is.
inline const FloatTexture* alpha_test(const FloatTexture* alpha) {
  if (!alpha) return nullptr;
  const auto c = alpha->constant();
  return c && *c >= 1.0 ? nullptr : alpha;
}

}  // namespace ruleta::render
