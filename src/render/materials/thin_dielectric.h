// A thin dielectric slab (pbrt-v4's `thindielectric`): two parallel interfaces of index η so
// close that they are one surface, with all the internal reflections summed. With
// R₀ = F(|cosθo|, η) for one interface and T₀ = 1 − R₀, the slab reflects
//   R = R₀ + T₀² R₀ / (1 − R₀²)
// and transmits T = 1 − R, both as delta lobes: the mirror direction, and ωi = −ωo (a thin
// slab does not bend light). Sampling chooses reflection with probability R/(R + T); the
// weights are then 1. Light leaves into the medium it came from, so neither transport mode
// scales by η².
#pragma once

#include <memory>

#include "render/bsdf.h"
#include "render/materials/material_factory.h"
#include "render/textures/texture.h"

namespace ruleta::render {

class ThinDielectricBsdf final : public Bsdf {
 public:
  // eta finite and > 0 (std::invalid_argument otherwise).
  explicit ThinDielectricBsdf(double eta);

  Rgb f(Vec3, Vec3, TransportMode) const override { return {}; }
  double pdf_solid_angle(Vec3, Vec3, TransportMode) const override { return 0.0; }
  std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u,
                                   TransportMode mode) const override;
  bool is_specular() const override { return true; }

  // R of the slab at |cosθ| (exposed for its test).
  double reflectance(double abs_cos) const;

 private:
  double eta_;
};

// pbrt-v4's `thindielectric`: "eta" (a float or a named glass; default 1.5).
class ThinDielectricMaterial final : public Material {
 public:
  explicit ThinDielectricMaterial(double eta = 1.5) : bsdf_(eta) {}
  // η a float texture (a constant one is built once).
  ThinDielectricMaterial(const FloatTexture* eta, const TextureFootprint* footprint);
  const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const override;
  const char* name() const override { return "thindielectric"; }
  const ThinDielectricBsdf& constant_bsdf() const { return bsdf_; }

 private:
  ThinDielectricBsdf bsdf_;
  const FloatTexture* eta_texture_ = nullptr;  // set when textured
  const TextureFootprint* footprint_ = nullptr;
};

std::unique_ptr<Material> create_thin_dielectric_material(const MaterialContext& ctx);

}  // namespace ruleta::render
