// Bilinear patches: pbrt-v4's `bilinearmesh`. A patch with corners p00, p10, p01, p11 is
//   p(u, v) = (1 − u)(1 − v) p00 + u (1 − v) p10 + (1 − u) v p01 + u v p11,   (u, v) ∈ [0, 1]²,
// with dp/du = lerp(v, p10 − p00, p11 − p01), dp/dv = lerp(u, p01 − p00, p11 − p10). Their
// cross product N(u, v) = a×b + u (a×q) + v (q×b), a = p10 − p00, b = p01 − p00,
// q = p11 − p10 − p01 + p00, is affine in (u, v) (q×q = 0), so the area element |N| is convex
// and its maximum over the square is at a corner.
//
// Orientation (pbrt-v4): the geometric normal is normalize(N), turned toward the bilinearly
// interpolated shading normal when the mesh has "N", else flipped when `flip_normals`
// (= ReverseOrientation XOR a handedness-swapping transform). Area lights emit on its side.
//
// Intersection: Reshetov 2019, "Cool Patches: A Geometric Approach to Ray/Bilinear Patch
// Intersections" (Ray Tracing Gems, ch. 8), in double precision on world-space corners: the
// ray meets the segment v ↦ p(u, v) when (p(u,0) − o)·(d × (p(u,1) − p(u,0))) = 0, a quadratic
// A u² + B u + C in u with A = ((p10 − p00)×(p01 − p11))·d, C = ((p00 − o)×d)·(p01 − p00) and
// A + B + C = ((p10 − o)×d)·(p11 − p10); for each root u ∈ [0, 1] the ray and the segment
// give v and t in closed form (perp = d × e, e the segment: v = Δ·(d × perp)/|perp|²,
// t = Δ·(e × perp)/|perp|², Δ = p(u,0) − o).
//
// Sampling:
//   patch_sample_area     (u, v) with the bilinear density of the corner area elements
//                         w_ij = |N(i, j)| (pbrt-v4's approximation of the area element;
//                         exact for parallelograms), p_A = p_uv(u, v)/|N(u, v)| — exact
//                         per unit area at every point
//   patch_sample_solid_angle   for rectangles, uniform in the spherical rectangle the patch
//                         subtends (Ureña, Fajardo & King 2013, "An Area-Preserving
//                         Parametrization for Spherical Rectangles"), pdf = 1/Ω, its square
//                         first warped, when the reference has a normal n, by the bilinear
//                         density of max(0.01, |cos θ|) toward the corners (pbrt-v4's
//                         approximation of the cosine; the pdf inverts the map); otherwise
//                         (and for Ω < kMinSphericalSolidAngle) area sampling converted to
//                         solid angle, p_A d²/|cos θ_l|
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "render/geometry.h"
#include "render/interaction.h"
#include "render/shapes/analytic_shape.h"
#include "render/shapes/triangle_mesh.h"  // ShapeSample

namespace ruleta::render {

struct BilinearPatch {
  Vec3 p00, p10, p01, p11;
  bool has_normals = false;
  Vec3 n00, n10, n01, n11;  // shading normals at the corners (if has_normals)
  bool has_uvs = false;
  Vec2 uv00, uv10, uv01, uv11;  // texture coordinates at the corners (if has_uvs)
  bool flip_normals = false;

  Vec3 point(Vec2 uv) const;
  Vec3 dpdu(double v) const { return (p10 - p00) * (1.0 - v) + (p11 - p01) * v; }
  Vec3 dpdv(double u) const { return (p01 - p00) * (1.0 - u) + (p11 - p10) * u; }
  // N(u, v) = dp/du × dp/dv; |N| is the area element.
  Vec3 area_normal(Vec2 uv) const { return cross(dpdu(uv.y), dpdv(uv.x)); }
  // The texture coordinates at parameters (u, v): the corners' "uv" interpolated bilinearly
  // when given, else (u, v) itself.
  Vec2 texture_uv(Vec2 uv) const;
  // The interpolated shading normal at (u, v), not normalised (zero if none).
  Vec3 shading_normal(Vec2 uv) const;
  // normalize(N(u, v)) oriented as the top of this file says (on an edge where N vanishes,
  // the limit from the interior).
  Vec3 geometric_normal(Vec2 uv) const;
  // The four corner area elements |N(0,0)|, |N(1,0)|, |N(0,1)|, |N(1,1)|.
  std::array<double, 4> corner_weights() const;
  // Planar with right angles at the corners (relative tolerance 1e-6): p11 = p10 + p01 − p00
  // and (p10 − p00)·(p01 − p00) = 0.
  bool is_rectangle() const;
  // ∫∫ |N(u, v)| du dv by 8 × 8 Gauss–Legendre points on 4 × 4 cells (|N| is smooth unless
  // N vanishes, which a patch of positive area avoids in its interior); |a × b| when q = 0.
  double area() const;
  // Self-intersection offset: 2⁻²⁸ · max |coordinate| of the corners (the intersector runs in
  // double on the unrounded ray; the margin covers the conditioning of the quadratic).
  double offset() const;
  // The (u, v) of a point on (or next to) the patch: Gauss–Newton on |p(u, v) − p|², from the
  // parallelogram estimate, clamped to [0, 1]².
  Vec2 parameters_of(Vec3 p) const;
};

struct PatchHit {
  double t;
  Vec2 uv;  // the patch parameters (u, v)
};
// The closest t ∈ (0, ray.tmax) (see the top of this file).
std::optional<PatchHit> intersect(const BilinearPatch& patch, const Ray& ray);

// The interaction at parameters uv: p = p(u, v) recomputed, ng oriented, ns interpolated from
// "N" and put on ng's side, uv interpolated from the corners' "uv" when given (dp/du and dp/dv
// then by the chain rule, ∂p/∂(s,t) = ∂p/∂(u,v) · (∂(s,t)/∂(u,v))⁻¹, unless singular), else
// (u, v) itself. material, area_light, geometry, primitive are left to the caller.
SurfaceInteraction patch_interaction(const BilinearPatch& patch, Vec2 uv, const Ray& ray,
                                     double offset);

// What the samplers need that depends on the patch only (each patch light keeps one).
struct PreparedPatch {
  BilinearPatch patch;
  std::array<double, 4> w{};  // corner_weights()
  double area = 0.0;
  double offset = 0.0;
  bool rectangle = false;
};
PreparedPatch prepare_patch(const BilinearPatch& patch);

// Density per unit area of patch_sample_area at parameters uv.
double patch_pdf_area(const PreparedPatch& patch, Vec2 uv);
ShapeSample patch_sample_area(const PreparedPatch& patch, Vec2 u);
// Solid-angle sampling seen from ref with (shading) normal ns, or ns = 0; pdf per unit solid
// angle. nullopt when nothing can be sampled (ref in the plane of a rectangle, a degenerate
// sample).
std::optional<ShapeSample> patch_sample_solid_angle(const PreparedPatch& patch, Vec3 ref, Vec2 u,
                                                    Vec3 ns = {});
// The density patch_sample_solid_angle draws the patch point p_on with, seen from ref with ns.
double patch_pdf_solid_angle(const PreparedPatch& patch, Vec3 ref, Vec3 p_on, Vec3 ns = {});
// The solid angle of a rectangle seen from ref (the spherical rectangle's area, Ureña et al.).
double rectangle_solid_angle(const BilinearPatch& rect, Vec3 ref);

// A mesh of patches as one Embree user geometry of patch_count() primitives (accel.cpp); the
// corners are in world space, so the ObjectFrame is the identity.
class BilinearPatchMesh final : public AnalyticShape {
 public:
  // Throws std::invalid_argument for no patches or non-finite corners.
  explicit BilinearPatchMesh(std::vector<BilinearPatch> patches);

  std::size_t primitive_count() const override { return patches_.size(); }
  std::optional<double> intersect_primitive(const Ray& ray, std::size_t i) const override;
  SurfaceInteraction primitive_interaction(const Ray& ray, double t, std::size_t i) const override;
  void primitive_bounds(std::size_t i, Vec3& lo, Vec3& hi) const override;

  // The whole mesh: the closest patch hit; interaction() finds the patch again.
  std::optional<double> intersect(const Ray& ray) const override;
  SurfaceInteraction interaction(const Ray& ray, double t) const override;
  double area() const override { return area_; }
  // A patch with probability ∝ its area, then patch_sample_area (pdf per unit area).
  ShapeSample sample_area(Vec2 u) const override;

  const BilinearPatch& patch(std::size_t i) const { return patches_[i]; }
  std::size_t patch_count() const { return patches_.size(); }
  // The light of each patch (nullptr: not emitting), empty when the mesh does not emit.
  std::vector<const Light*> emitters;

 private:
  std::vector<BilinearPatch> patches_;
  std::vector<double> areas_, cdf_;
  double area_ = 0.0;
};

struct ShapeContext;
// pbrt-v4's `bilinearmesh`: "point3 P", "integer indices" (4 per patch: p00, p10, p01, p11;
// may be omitted for exactly 4 vertices), "normal N" and "point2 uv" (one per vertex). ParseError
// at the parameter for an index count that is not a positive multiple of 4, an index out of
// range, or an N / uv count other than the vertex count; "faceIndices" is read (a note when its
// count is not the patch count) and "emissionfilename" is reported unsupported. "alpha" cuts
// the patches out (render/alpha.h; the texture sees p, the oriented geometric normal and
// texture_uv). Inside an AreaLightSource block, one DiffuseAreaLight per patch of positive area,
// its emission weighted by the alpha at the sampled point.
void create_bilinear_mesh(const ShapeContext& ctx);

}  // namespace ruleta::render
