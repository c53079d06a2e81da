// Dielectric interface (glass): Fresnel reflection and refraction, smooth or Trowbridge–Reitz
// rough (pbrt-v4's `dielectric`). eta = η_inside/η_outside, the side of +z being outside:
// ωo.z > 0 means the path arrives from outside (entering), ωo.z < 0 from inside.
//
// Notation: η' = η(ωi's side)/η(ωo's side) for a refraction (eta in BsdfSample), 1 for a
// reflection. Radiance mode divides refracted f by η'² (radiance is compressed into the denser
// medium, Veach 1997 §5.2); importance mode does not — f_importance(ωo, ωi) = f_radiance(ωi, ωo)
// (the adjoint BSDF).
//
// Smooth (max α < 1e−3, or η = 1): two delta lobes, chosen with probabilities R = F(cosθo, η)
// and T = 1 − R; weights R/R = 1 (reflection) and T/T = 1 (importance) or 1/η'² (radiance).
//
// Rough (Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces"), with
// the generalized half vector ωm = ±normalize(η' ωi + ωo) facing +z; microfacets that are
// back-facing to ωo or ωi contribute nothing:
//   reflection   f = D G F / (4 |cosθo cosθi|)
//   transmission f = D G (1 − F) |ωi·ωm| |ωo·ωm| / (|cosθo cosθi| (ωi·ωm + ωo·ωm/η')²)  [/η'²]
// with F = F(ωo·ωm, η). Sampling: ωm ~ D_ωo (visible normals), reflection with probability
// F, refraction otherwise, so
//   p(ωi) = D_ωo(ωm) F / (4|ωo·ωm|)                              (reflection)
//   p(ωi) = D_ωo(ωm) (1 − F) |ωi·ωm| / (ωi·ωm + ωo·ωm/η')²        (transmission: dωm/dωi)
// and the weight is G/G1(ωo) (importance), G/(G1(ωo) η'²) (radiance, transmission).
#pragma once

#include <memory>
#include <optional>

#include "render/bsdf.h"
#include "render/materials/material_factory.h"
#include "render/materials/material_inputs.h"
#include "render/materials/microfacet.h"

namespace ruleta::render {

class DielectricBsdf final : public Bsdf {
 public:
  // eta finite and > 0 (std::invalid_argument otherwise).
  DielectricBsdf(double eta, TrowbridgeReitz distribution);

  Rgb f(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  double pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u,
                                   TransportMode mode) const override;
  bool is_specular() const override { return smooth(); }
  // sample() without the density of a rough sample (pdf_solid_angle NaN; a smooth one keeps its
  // lobe probability): the random walks of layered_bsdf.h, which need only the weight.
  std::optional<BsdfSample> sample_weight_only(Vec3 wo, double u_lobe, Vec2 u,
                                               TransportMode mode) const;

  double eta() const { return eta_; }
  const TrowbridgeReitz& distribution() const { return distribution_; }
  // Both lobes are deltas (smooth surface, or no index contrast).
  bool smooth() const { return eta_ == 1.0 || distribution_.effectively_smooth(); }
  // The generalized half vector of (ωo, ωi) facing +z and η'; false when the pair cannot be
  // produced by any front-facing microfacet.
  bool half_vector(Vec3 wo, Vec3 wi, Vec3& wm, double& etap) const;

 private:
  template <bool kDensity>
  std::optional<BsdfSample> sample_lobe(Vec3 wo, double u_lobe, Vec2 u, TransportMode mode) const;

  double eta_;
  TrowbridgeReitz distribution_;
};

// pbrt-v4's `dielectric`: "eta" (a float or glass-*; default 1.5) and the roughness inputs
// (material_inputs.h; textures allowed).
class DielectricMaterial final : public Material {
 public:
  // eta = η_inside/η_outside (pbrt-v4 default 1.5); smooth when max(αx, αy) < 1e−3.
  explicit DielectricMaterial(double eta = 1.5, double alpha_x = 0.0, double alpha_y = 0.0)
      : bsdf_(eta, TrowbridgeReitz(alpha_x, alpha_y)) {}
  // Textured η (a float texture; null or constant: `eta`) and roughness (a constant one is
  // built once).
  DielectricMaterial(double eta, RoughnessInputs roughness, const TextureFootprint* footprint,
                     const FloatTexture* eta_texture = nullptr);

  const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const override;
  const char* name() const override { return "dielectric"; }
  const DielectricBsdf& constant_bsdf() const { return bsdf_; }

 private:
  DielectricBsdf bsdf_;
  std::optional<RoughnessInputs> roughness_;   // set when textured
  const FloatTexture* eta_texture_ = nullptr;  // set when textured
  const TextureFootprint* footprint_ = nullptr;
};

std::unique_ptr<Material> create_dielectric_material(const MaterialContext& ctx);

}  // namespace ruleta::render
