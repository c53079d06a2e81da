// Conductor: Fresnel reflection with a complex index η + i k per RGB channel, on a smooth or a
// Trowbridge–Reitz (GGX) rough surface (pbrt-v4's `conductor`).
//   smooth (max α < 1e−3): a perfect mirror ωi = (−ωo.x, −ωo.y, ωo.z), a delta lobe with
//     weight F(|cosθo|), probability 1;
//   rough: the Torrance–Sparrow microfacet BRDF
//     f(ωo, ωi) = D(ωm) G(ωo, ωi) F(ωo·ωm) / (4 |cosθo cosθi|),  ωm = normalize(ωo + ωi),
//     sampled through the visible normals: ωm ~ D_ωo, ωi = reflect(ωo, ωm), with
//     p(ωi) = D_ωo(ωm) / (4 |ωo·ωm|)  (dωm/dωi = 1/(4|ωo·ωi|)), weight F G/G1(ωo).
// Two-sided: for ωo below the surface the local frame is mirrored (z ↦ −z). Reflection only,
// so the transport mode does not matter.
#pragma once

#include <memory>
#include <optional>

#include "render/bsdf.h"
#include "render/materials/fresnel.h"
#include "render/materials/material_factory.h"
#include "render/materials/material_inputs.h"
#include "render/materials/microfacet.h"

namespace ruleta::render {

class ConductorBsdf final : public Bsdf {
 public:
  // eta > 0 and k ≥ 0 per channel, finite (std::invalid_argument otherwise).
  ConductorBsdf(Rgb eta, Rgb k, TrowbridgeReitz distribution);

  Rgb f(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  double pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  // f and both densities with one D(ωm) and one Λ per direction (the separate calls evaluate
  // D three times and Λ four times); the same expressions, so the same bits.
  BsdfEval evaluate(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  BsdfEval evaluate_forward(Vec3 wo, Vec3 wi, TransportMode mode) const override {
    return ConductorBsdf::evaluate(wo, wi, mode);
  }
  std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u,
                                   TransportMode mode) const override;
  bool is_specular() const override { return distribution_.effectively_smooth(); }

  const Rgb& eta() const { return eta_; }
  const Rgb& k() const { return k_; }
  const TrowbridgeReitz& distribution() const { return distribution_; }

 private:
  Rgb eta_, k_;
  ConductorFresnel fresnel_;
  TrowbridgeReitz distribution_;
};

// pbrt-v4's `reflectance` parameterisation of a conductor (η = 1): k = 2√r/√(1 − r) with r
// clamped to [0, 0.9999] per channel, so that the normal-incidence reflectance is r
// (std::invalid_argument for a NaN channel).
Rgb conductor_k_from_reflectance(Rgb reflectance);

// pbrt-v4's `conductor`: η and k ("eta", "k": rgb, metal-*-eta/k or textures; default copper)
// or "reflectance" (a value or a texture), with the roughness inputs (material_inputs.h).
class ConductorMaterial final : public Material {
 public:
  // pbrt-v4's default conductor, copper's measured spectra "metal-Cu-eta" and "metal-Cu-k",
  // in RGB as any named η or k is converted (render/spectra/spectrum.h, "unbounded"):
  // (0.1045, 0.9782, 1.2047) and (3.2733, 2.5924, 2.3692).
  static Rgb copper_eta();
  static Rgb copper_k();

  // α from roughness_to_alpha; smooth (mirror) when max(αx, αy) < 1e−3.
  ConductorMaterial(Rgb eta = copper_eta(), Rgb k = copper_k(), double alpha_x = 0.0,
                    double alpha_y = 0.0);
  // pbrt-v4's `reflectance` parameterisation: r clamped to [0, 0.9999] per channel, η = 1 and
  // k = 2√r/√(1 − r), so that the normal-incidence reflectance ((η−1)² + k²)/((η+1)² + k²)
  // equals r.
  static ConductorMaterial from_reflectance(Rgb reflectance, double alpha_x = 0.0,
                                            double alpha_y = 0.0);

  // Textured inputs: either `reflectance` or (eta, k); the BSDF is built once when all are
  // constant.
  struct Inputs {
    std::optional<ClampedSpectrum> reflectance;
    const SpectrumTexture* eta = nullptr;
    const SpectrumTexture* k = nullptr;
    RoughnessInputs roughness;
    bool constant() const;
    ConductorBsdf at(const TextureEvalContext& ctx) const;
  };
  ConductorMaterial(Inputs inputs, const TextureFootprint* footprint);

  const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const override;
  const char* name() const override { return "conductor"; }
  const ConductorBsdf& constant_bsdf() const { return bsdf_; }

 private:
  ConductorBsdf bsdf_;
  std::optional<Inputs> inputs_;  // set when textured
  const TextureFootprint* footprint_ = nullptr;
};

std::unique_ptr<Material> create_conductor_material(const MaterialContext& ctx);

}  // namespace ruleta::render
