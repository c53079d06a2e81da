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

#include "render/bsdf.h"
#include "render/materials/fresnel.h"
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
  std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u, TransportMode mode) const override;
  bool is_specular() const override { return distribution_.effectively_smooth(); }

  const Rgb& eta() const { return eta_; }
  const Rgb& k() const { return k_; }
  const TrowbridgeReitz& distribution() const { return distribution_; }

 private:
  Rgb eta_, k_;
  ConductorFresnel fresnel_;
  TrowbridgeReitz distribution_;
};

}  // namespace ruleta::render
