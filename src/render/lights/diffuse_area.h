// DiffuseAreaLight (pbrt `AreaLightSource "diffuse"`): constant radiance L·scale leaving one
// triangle, one sphere, one analytic shape (disk, cylinder) or one bilinear patch, on the side of
// its oriented surface normal only (both sides when `twosided`). The normal already includes
// ReverseOrientation (see the shapes' headers).
//
//   radiance(p, w)   L·scale if twosided or n·w > 0, else 0
//   sample_li        a point by the shape's solid-angle sampler (triangles: spherical triangle
//                    sampling or area sampling, by `TriangleSampling`; spheres: the visible
//                    cone, area sampling from inside; analytic shapes: area sampling, as
//                    pbrt-v4 samples disks and cylinders, its density converted to solid
//                    angle d²/(|cos θ_l| A); bilinear patches: the spherical rectangle for
//                    rectangles, else area sampling, bilinear_patch.h); pdf in solid angle
//                    at the reference
//   pdf_li           the same density, for a point hit by a ray from the reference
//   sample_le        origin uniform by area (pdf 1/A; a non-rectangular bilinear patch: its
//                    area sampler's density at the origin), direction cosine-weighted about the
//                    emitting side's normal (pdf |cosθ|/π, halved when twosided: the side is
//                    chosen with probability ½)
//   power            Φ = π A L·scale (×2 when twosided)
//
// With an alpha cut-out (render/alpha.h, set_alpha), a sampled point x emits L·a(x), a clamped
// to [0, 1] and evaluated at x's uv (sample_li, sample_le; no sample where a(x) ≤ 0). A ray hit
// on the shape counts with probability a(x) (the accelerator's alpha test) and then emits L
// (radiance), so light sampling and BSDF sampling estimate the same a·L: their MIS weights use
// the unchanged pdfs. pbrt-v4 (DiffuseAreaLight::AlphaMasked) instead drops a sampled point when
// HashFloat(x) > a, the same emission in expectation for the light-sampling estimate. power() is
// the unmasked Φ, as in pbrt-v4. A constant alpha of exactly 0 makes an invisible light, as in
// pbrt-v4: rays never hit it, light sampling sees it fully emissive and marks its samples
// `delta`, so the path tracer gives them MIS weight 1 (pbrt-v4's LightType::DeltaPosition for
// such lights); its emission samples are marked `delta_position`, so bdpt's weights too leave
// out the strategies that would hit it.
#pragma once

#include <memory>
#include <optional>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/scene_description.h"
#include "render/light.h"
#include "render/shapes/analytic_shape.h"
#include "render/shapes/bilinear_patch.h"
#include "render/shapes/sphere.h"
#include "render/shapes/triangle_mesh.h"

namespace ruleta::render {

enum class TriangleSampling { area, solid_angle };

class DiffuseAreaLight final : public Light {
 public:
  // Throws std::invalid_argument for a degenerate triangle, a bad sphere, a negative or
  // non-finite L or scale.
  DiffuseAreaLight(const Triangle& triangle, Rgb L, double scale = 1.0, bool twosided = false,
                   TriangleSampling sampling = TriangleSampling::solid_angle);
  DiffuseAreaLight(const SphereShape& sphere, Rgb L, double scale = 1.0, bool twosided = false);
  // Throws std::invalid_argument for a null shape or one without a positive finite area.
  DiffuseAreaLight(std::shared_ptr<const AnalyticShape> shape, Rgb L, double scale = 1.0,
                   bool twosided = false);
  // Throws std::invalid_argument for a patch without a positive finite area.
  DiffuseAreaLight(const PreparedPatch& patch, Rgb L, double scale = 1.0, bool twosided = false);

  // The cut-out of the shape (nullptr: none) and, for a triangle, the uvs of its vertices
  // (triangle_vertex_uvs) that locate a sampled point in the texture (a bilinear patch locates
  // it by its parameters, BilinearPatch::parameters_of and texture_uv).
  void set_alpha(const FloatTexture* alpha, const Vec2 uv[3] = nullptr);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ref, Vec2 u) const override;
  double pdf_li(const LightSampleContext& ref, Vec3 wi,
                const SurfaceInteraction& on_light) const override;
  Rgb radiance(const SurfaceInteraction& on_light, Vec3 w) const override;
  std::optional<LightLeSample> sample_le(Vec2 u_position, Vec2 u_direction) const override;
  LightLePdf pdf_le(const Ray& ray, Vec3 n_light) const override;
  Rgb power() const override;

  // L_e leaving a point with oriented normal n toward w.
  Rgb emitted(Vec3 n, Vec3 w) const { return (twosided_ || dot(n, w) > 0.0) ? Le_ : Rgb{}; }
  double area() const { return area_; }
  bool twosided() const { return twosided_; }
  bool is_sphere() const { return is_sphere_; }

 private:
  // ns: the reference's shading normal (or zero), for the bilinear patch's cosine warp.
  std::optional<ShapeSample> sample_solid_angle(Vec3 ref, Vec2 u, Vec3 ns = {}) const;
  double pdf_solid_angle(Vec3 ref, Vec3 p_on, Vec3 ns = {}) const;
  ShapeSample sample_area(Vec2 u) const;
  // The density per unit area of emission origin p (sample_area's).
  double pdf_area(Vec3 p) const;
  // Cosine-weighted emission density of unit direction w from a point with normal n.
  double pdf_direction(Vec3 n, Vec3 w) const;
  // The alpha weight a(p) ∈ [0, 1] of a point p of the shape with normal n (1 without alpha).
  double alpha_at(Vec3 p, Vec3 n) const;

  bool is_sphere_;
  PreparedTriangle triangle_{};  // the triangle and what sampling it needs (prepare_triangle)
  PreparedSphere sphere_{};
  std::shared_ptr<const AnalyticShape> analytic_;  // set for a disk or a cylinder
  bool is_patch_ = false;
  PreparedPatch patch_{};  // a bilinear patch (if is_patch_)
  TriangleSampling sampling_ = TriangleSampling::solid_angle;
  Rgb Le_;
  bool twosided_;
  double area_, inv_area_;  // inv_area_ = 1/area_, for the per-sample densities
  // One-sided triangle whose emitting side is the same at every point (no shading normals, or
  // vertex normals all on one side of the plane): that side's unit normal, so sample_li can
  // return at once for a reference point behind the light. Zero otherwise.
  Vec3 emitting_side_{};
  const FloatTexture* alpha_ = nullptr;
  bool invisible_ = false;  // constant alpha 0 (set_alpha)
  Vec2 uv_[3] = {};         // the triangle's vertex uvs (with alpha)
};

// What an `AreaLightSource "diffuse"` gives the shapes of its block: "L" (default 1, an
// illuminant spectrum: light_factory.h), "scale" (default 1), "twosided" (default false),
// "power" (Φ_v: when > 0 each emitting primitive — each triangle, each sphere, as pbrt-v4
// makes one light per shape primitive — gets scale · Φ_v / (π A (×2 two-sided)), A its own
// area; so a mesh of n triangles emits n Φ_v); an image "filename" is unsupported. ParseError
// at the directive for a type other than "diffuse" (the only one pbrt-v4 has), at the
// parameter for a negative value.
struct AreaEmission {
  Rgb L;
  double scale = 1.0;
  bool twosided = false;
  std::optional<double> power;
  // The scale of one emitting primitive of area A.
  double scale_for(double area) const {
    return power ? scale * *power / (kPi * area * (twosided ? 2.0 : 1.0)) : scale;
  }
};
AreaEmission area_emission_params(const io::AreaLightDescription& light,
                                  const io::Diagnostics& diag);

}  // namespace ruleta::render
