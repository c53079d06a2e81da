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
//
// Inside an object instance (ObjectBegin … ObjectInstance) a shape's alpha is evaluated at its
// point in the object's space — the world space of the ObjectBegin block — not where the
// instance puts it: pbrt-v4's TransformedPrimitive::Intersect maps the ray into the instance
// and GeometricPrimitive::Intersect tests alpha on that hit before it is mapped back
// (cpu/primitive.cpp). Instanced triangle meshes are intersected in object space and see those
// points directly; a shape that Ruleta places per instance in world space (sphere, disk,
// cylinder, bilinear mesh) reads its alpha through ObjectSpaceAlpha.
#pragma once

#include <cstdint>

#include "render/geometry.h"
#include "render/textures/texture.h"
#include "render/transform.h"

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

// The alpha texture `alpha` of a shape placed by an instance transform M (object → world),
// evaluated in object space: p' = M⁻¹ p, dp'/dx = M⁻¹ dp/dx, and the normal
// n' = ±normalize(Mᵀ n) (normals are covectors), negated when M swaps handedness, since the
// world-space shape's orientation then flipped with it. uv is the shape's own, unchanged.
class ObjectSpaceAlpha final : public FloatTexture {
 public:
  ObjectSpaceAlpha(const FloatTexture* alpha, const Transform& world_from_object,
                   const Transform& object_from_world)
      : alpha_(alpha),
        world_from_object_(world_from_object),
        object_from_world_(object_from_world),
        normal_sign_(world_from_object.determinant() < 0.0 ? -1.0 : 1.0) {}
  double evaluate(const TextureEvalContext& ctx) const override;
  std::optional<double> constant() const override { return alpha_->constant(); }

 private:
  const FloatTexture* alpha_;
  Transform world_from_object_, object_from_world_;
  double normal_sign_;
};

}  // namespace ruleta::render
