// Bump and normal mapping: the shading normal of a material's surface from a displacement
// texture or a tangent-space normal image (Blinn 1978; Pharr, Jakob & Humphreys, pbrt-v4
// §10.5.3, BumpMap() and NormalMap()). pbrt-v4's parameters of every material:
//   "displacement"  a float texture d (pbrt-v4 bump mapping)
//   "normalmap"     a string file name: an RGB image of tangent-space normals; it takes
//                   precedence over "displacement", as in pbrt-v4
//
// Each gives new shading derivatives ∂p/∂u′, ∂p/∂v′; then (pbrt-v4's SetShadingGeometry)
//   ns′ = normalize(∂p/∂u′ × ∂p/∂v′), turned to the side of the geometric normal ng,
// and the shading frame is ns′ with s along ∂p/∂u′. The shading derivatives they start from
// are si.dpdu and si.dpdv projected onto the plane ⟂ si.ns (the derivatives themselves when
// ns = ng); si.dpdu and si.dpdv stay as they are (texture footprints use them).
//
// Bump: the displaced surface p′ = p + d n has ∂p′/∂u = ∂p/∂u + (∂d/∂u) n + d ∂n/∂u, with
//   ∂d/∂u ≈ (d(u + Δu, v) − d(u, v)) / Δu,   Δu = ½(|∂u/∂x| + |∂u/∂y|), or 0.0005 when 0,
// d(u + Δu, v) evaluated at p + Δu ∂p/∂u, uv + (Δu, 0) (likewise for v). The term d ∂n/∂u is
// left out: a hit carries no ∂n/∂u (it is 0 on flat triangles), and a constant d changes
// nothing.
//
// Normal map: n_t = normalize(2 (r, g, b) − 1), the image looked up bilinearly at (u, 1 − v)
// with wrap repeat and linear values (no sRGB decoding); n′ = x n_t.x + y n_t.y + ns n_t.z in
// the frame x = normalize(∂p/∂u ⟂ ns), y = ns × x; then
//   ∂p/∂u′ = |∂p/∂u| normalize(∂p/∂u − (∂p/∂u · n′) n′),  ∂p/∂v′ = |∂p/∂v| normalize(n′ × ∂p/∂u′),
// whose cross product is along n′.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "render/interaction.h"
#include "render/materials/material_factory.h"
#include "render/textures/mipmap.h"
#include "render/textures/texture.h"

namespace ruleta::render {

class NormalPerturbation {
 public:
  virtual ~NormalPerturbation() = default;
  // The perturbed shading derivatives at si.
  virtual void derivatives(const SurfaceInteraction& si, Vec3& dpdu, Vec3& dpdv) const = 0;
  // si.ns and si.shading replaced by those of derivatives(si).
  void apply(SurfaceInteraction& si) const;
};

// si's shading normal and frame from the shading derivatives (dpdu, dpdv), as above; a
// degenerate pair leaves si as it is.
void set_shading_geometry(SurfaceInteraction& si, Vec3 dpdu, Vec3 dpdv);

// pbrt-v4's shading derivatives: ∂p/∂u⊥ = si.dpdu projected onto the plane ⟂ si.ns, and
// si.dpdv projected likewise, or ns × ∂p/∂u⊥ when ns comes from vertex normals
// (si.vertex_normals).
void shading_derivatives(const SurfaceInteraction& si, Vec3& dpdu, Vec3& dpdv);

class BumpMap final : public NormalPerturbation {
 public:
  // footprint: where Δu, Δv come from (null: 0.0005).
  BumpMap(const FloatTexture* displacement, const TextureFootprint* footprint)
      : d_(displacement), footprint_(footprint) {}
  void derivatives(const SurfaceInteraction& si, Vec3& dpdu, Vec3& dpdv) const override;

 private:
  const FloatTexture* d_;
  const TextureFootprint* footprint_;
};

class NormalMap final : public NormalPerturbation {
 public:
  // image: three or more channels (std::invalid_argument otherwise), linear values.
  explicit NormalMap(std::shared_ptr<const MIPMap> image);
  void derivatives(const SurfaceInteraction& si, Vec3& dpdu, Vec3& dpdv) const override;
  // The tangent-space normal at uv (unit).
  Vec3 tangent_normal(Vec2 uv) const;
  const MIPMap& image() const { return *image_; }

 private:
  std::shared_ptr<const MIPMap> image_;
};

// Normal-map images by resolved file name, read once per scene whatever the number of materials
// naming them.
using NormalMapImages = std::map<std::string, std::shared_ptr<const MIPMap>>;

// "normalmap" (read as linear values; a missing or unreadable file, or one of fewer than three
// channels, is an io::ParseError at the parameter) or else "displacement" (a float texture;
// a spectrum texture is a located error); nullptr when neither is given or the displacement
// is a constant.
std::shared_ptr<const NormalPerturbation> normal_perturbation_input(const MaterialContext& ctx,
                                                                    NormalMapImages& images);

}  // namespace ruleta::render
