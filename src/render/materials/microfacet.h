// The Trowbridge–Reitz (GGX) microfacet distribution, anisotropic, in the local shading frame
// (n = +z; αx along s = x, αy along t = y), with Smith's masking and visible-normal sampling.
//
//   D(ωm)   = 1 / (π αx αy cos⁴θm (1 + tan²θm (cos²φm/αx² + sin²φm/αy²))²),  ∫ D cosθm dωm = 1
//   Λ(ω)    = (√(1 + α(φ)² tan²θ) − 1)/2,  α(φ)² = αx² cos²φ + αy² sin²φ
//   G1(ω)   = 1/(1 + Λ(ω));   G(ωo, ωi) = 1/(1 + Λ(ωo) + Λ(ωi))  (height-correlated, as pbrt-v4)
//   D_ω(ωm) = G1(ω) max(0, ω·ωm) D(ωm) / cosθ      the distribution of normals visible from ω,
//                                                    ∫ D_ω dωm = 1 (Heitz 2014)
// sample_visible draws ωm ~ D_ω exactly (Heitz 2018, "Sampling the GGX Distribution of Visible
// Normals", JCGT 7(4), by the spherical caps of Dupuy & Benyoub 2023). Directions below the surface
// are mirrored to the upper side first, so ωm always has z > 0 and D_ω = D_{−ω}.
//
// Roughness mapping of pbrt-v4 (`remaproughness`): α = √r when true, α = r when false; a
// distribution is "effectively smooth" (treated as a perfect mirror/refractor) when
// max(αx, αy) < 1e−3.
#pragma once

#include "render/geometry.h"

namespace ruleta::render {

// pbrt-v4's roughness → α mapping: √r with remap, r without. Throws std::invalid_argument for
// a negative or non-finite roughness.
double roughness_to_alpha(double roughness, bool remap);

class TrowbridgeReitz {
 public:
  // αx, αy ≥ 0 and finite (std::invalid_argument otherwise). Values below 1e−4 are raised to
  // 1e−4 for evaluation, so D stays finite; effectively_smooth() still reports the original.
  TrowbridgeReitz(double alpha_x, double alpha_y);

  double alpha_x() const { return ax_; }
  double alpha_y() const { return ay_; }
  bool effectively_smooth() const { return smooth_; }

  // D(ωm) per unit solid angle of ωm (0 for ωm.z ≤ 0). ωm is a unit vector.
  double D(Vec3 wm) const;
  // Smith Λ(ω), symmetric in ω.z ↦ −ω.z; +∞ at the horizon.
  double lambda(Vec3 w) const;
  double G1(Vec3 w) const { return 1.0 / (1.0 + lambda(w)); }
  double G(Vec3 wo, Vec3 wi) const { return 1.0 / (1.0 + lambda(wo) + lambda(wi)); }
  // Λ(a) and Λ(b) together, as the two lanes of one division and one root (the same bits as
  // lambda() of each: IEEE division and root are exact per lane).
  void lambda_pair(Vec3 a, Vec3 b, double& lambda_a, double& lambda_b) const;
  // 1/D(ωm) = π αx αy (z² + x²/αx² + y²/αy²)², without a division (∞ for ωm.z ≤ 0).
  double inv_D(Vec3 wm) const;

  // D_ω(ωm) = G1(ω) max(0, ω⁺·ωm) D(ωm)/|cosθ| with ω⁺ = ω mirrored to z ≥ 0; per unit solid
  // angle of ωm. This is the density sample_visible draws ωm with.
  double pdf_visible(Vec3 w, Vec3 wm) const;
  // The same from D(ωm) and Λ(ω) already at hand (ConductorBsdf::evaluate); the same bits.
  static double pdf_visible(Vec3 w, Vec3 wm, double D_wm, double lambda_w);
  // ωm ~ D_ω (u ∈ [0,1)²). ω must not lie in the tangent plane (then the pdf is 0).
  Vec3 sample_visible(Vec3 w, Vec2 u) const;

 private:
  double stretched(Vec3 wm) const;  // z² + x²/αx² + y²/αy², the term of D and inv_D

  double ax_, ay_;
  double inv_ax_, inv_ay_, inv_pi_axay_, pi_axay_;  // 1/αx, 1/αy, 1/(π αx αy), π αx αy
  bool smooth_;
};

}  // namespace ruleta::render
