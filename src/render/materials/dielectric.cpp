#include "render/materials/dielectric.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "render/materials/fresnel.h"
#include "render/materials/material_params.h"

namespace ruleta::render {

DielectricBsdf::DielectricBsdf(double eta, TrowbridgeReitz distribution)
    : eta_(eta), distribution_(distribution) {
  if (!(eta > 0.0) || !std::isfinite(eta))
    throw std::invalid_argument("dielectric eta must be finite and > 0");
}

bool DielectricBsdf::half_vector(Vec3 wo, Vec3 wi, Vec3& wm, double& etap) const {
  const double cos_o = wo.z, cos_i = wi.z;
  if (cos_o == 0.0 || cos_i == 0.0) return false;
  const bool reflection = cos_o * cos_i > 0.0;
  etap = reflection ? 1.0 : (cos_o > 0.0 ? eta_ : 1.0 / eta_);
  const Vec3 h = wi * etap + wo;
  if (length_squared(h) == 0.0) return false;
  wm = normalize(h);
  if (wm.z < 0.0) wm = -wm;
  if (wm.z == 0.0) return false;
  // Back-facing microfacets: ωo and ωi must each lie on the side of ωm they lie on of n.
  return dot(wm, wi) * cos_i > 0.0 && dot(wm, wo) * cos_o > 0.0;
}

Rgb DielectricBsdf::f(Vec3 wo, Vec3 wi, TransportMode mode) const {
  if (smooth()) return {};
  Vec3 wm;
  double etap;
  if (!half_vector(wo, wi, wm, etap)) return {};
  const double F = fresnel_dielectric(dot(wo, wm), eta_);
  const double D = distribution_.D(wm), G = distribution_.G(wo, wi);
  const double cos_oi = std::abs(wo.z * wi.z);
  if (etap == 1.0 && wo.z * wi.z > 0.0) return Rgb(D * G * F / (4.0 * cos_oi));
  const double dot_i = dot(wi, wm), dot_o = dot(wo, wm);
  const double s = dot_i + dot_o / etap;
  double ft = D * G * (1.0 - F) * std::abs(dot_i * dot_o) / (cos_oi * s * s);
  if (mode == TransportMode::radiance) ft /= etap * etap;
  return Rgb(ft);
}

double DielectricBsdf::pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode) const {
  if (smooth()) return 0.0;
  Vec3 wm;
  double etap;
  if (!half_vector(wo, wi, wm, etap)) return 0.0;
  const double dot_o = dot(wo, wm);
  const double R = fresnel_dielectric(dot_o, eta_), T = 1.0 - R;
  const double p_wm = distribution_.pdf_visible(wo, wm);
  if (wo.z * wi.z > 0.0) return p_wm * R / (4.0 * std::abs(dot_o));
  const double dot_i = dot(wi, wm);
  const double s = dot_i + dot_o / etap;
  return p_wm * T * std::abs(dot_i) / (s * s);
}

std::optional<BsdfSample> DielectricBsdf::sample(Vec3 wo, double u_lobe, Vec2 u,
                                                 TransportMode mode) const {
  return sample_lobe<true>(wo, u_lobe, u, mode);
}

std::optional<BsdfSample> DielectricBsdf::sample_weight_only(Vec3 wo, double u_lobe, Vec2 u,
                                                             TransportMode mode) const {
  return sample_lobe<false>(wo, u_lobe, u, mode);
}

template <bool kDensity>
std::optional<BsdfSample> DielectricBsdf::sample_lobe(Vec3 wo, double u_lobe, Vec2 u,
                                                      TransportMode mode) const {
  if (wo.z == 0.0) return std::nullopt;
  const bool entering = wo.z > 0.0;
  const double eta_rel = entering ? eta_ : 1.0 / eta_;  // η' of a refraction of ωo
  BsdfSample s;
  if (smooth()) {
    const double R = fresnel_dielectric(wo.z, eta_), T = 1.0 - R;
    if (u_lobe < R) {
      s.wi = {-wo.x, -wo.y, wo.z};
      s.weight = Rgb(1.0);  // (R/|cosθi|)|cosθi| / R
      s.pdf_solid_angle = R;
    } else {
      const Vec3 n{0.0, 0.0, entering ? 1.0 : -1.0};
      const std::optional<Vec3> wt = refract(wo, n, eta_rel);
      if (!wt || wt->z == 0.0) return std::nullopt;
      s.wi = *wt;
      s.weight = Rgb(mode == TransportMode::radiance ? 1.0 / (eta_rel * eta_rel) : 1.0);
      s.pdf_solid_angle = T;
      s.transmission = true;
      s.eta = eta_rel;
    }
    s.specular = true;
    return s;
  }

  const Vec3 wm = distribution_.sample_visible(wo, u);
  const double dot_o = dot(wo, wm);
  if (!(dot_o * wo.z > 0.0)) return std::nullopt;
  const double R = fresnel_dielectric(dot_o, eta_), T = 1.0 - R;
  double jacobian;  // |dωm/dωi| times the lobe's probability
  if (u_lobe < R) {
    const Vec3 wi = reflect(wo, wm);
    if (!same_hemisphere(wo, wi)) return std::nullopt;
    s.wi = wi;
    jacobian = R / (4.0 * std::abs(dot_o));
  } else {
    const Vec3 n = dot_o > 0.0 ? wm : -wm;  // on ωo's side
    const std::optional<Vec3> wt = refract(wo, n, eta_rel);
    if (!wt) return std::nullopt;  // cannot happen when T > 0, up to rounding
    const Vec3 wi = *wt;
    if (!(wi.z * wo.z < 0.0)) return std::nullopt;  // refracted to ωo's own side
    const double dot_i = dot(wi, wm);
    const double d = dot_i + dot_o / eta_rel;
    s.wi = wi;
    jacobian = T * std::abs(dot_i) / (d * d);
    s.transmission = true;
    s.eta = eta_rel;
  }
  // D G F/(4|cosθo cosθi|) |cosθi| / p = G/G1(ωo) = (1 + Λo)/(1 + Λo + Λi), likewise for the
  // refraction (over η'² in radiance mode).
  double lambda_o, lambda_i;
  distribution_.lambda_pair(wo, s.wi, lambda_o, lambda_i);
  double w = (1.0 + lambda_o) / (1.0 + lambda_o + lambda_i);
  if (s.transmission && mode == TransportMode::radiance) w /= eta_rel * eta_rel;
  if (!(w > 0.0)) return std::nullopt;
  s.weight = Rgb(w);
  if constexpr (kDensity) {
    const Vec3 up = entering ? wo : -wo;
    s.pdf_solid_angle =
        TrowbridgeReitz::pdf_visible(up, wm, distribution_.D(wm), lambda_o) * jacobian;
    if (!(s.pdf_solid_angle > 0.0)) return std::nullopt;
  } else {
    if (!(jacobian > 0.0)) return std::nullopt;
    s.pdf_solid_angle = std::numeric_limits<double>::quiet_NaN();
  }
  return s;
}

DielectricMaterial::DielectricMaterial(double eta, RoughnessInputs roughness,
                                       const TextureFootprint* footprint,
                                       const FloatTexture* eta_texture)
    : bsdf_(eta,
            [&] {
              const Roughness a = roughness.at(constant_context());
              return TrowbridgeReitz(a.alpha_x, a.alpha_y);
            }()),
      footprint_(footprint) {
  if (!roughness.constant()) roughness_ = roughness;
  if (eta_texture && !eta_texture->constant()) eta_texture_ = eta_texture;
}

const Bsdf& DielectricMaterial::bsdf(const SurfaceInteraction& si, BsdfArena& arena) const {
  if (!roughness_ && !eta_texture_) return bsdf_;
  const TextureEvalContext ctx = texture_context(si, footprint_);
  const double eta = eta_texture_ ? eta_at(*eta_texture_, ctx) : bsdf_.eta();
  if (!roughness_) return arena.make<DielectricBsdf>(eta, bsdf_.distribution());
  const Roughness a = roughness_->at(ctx);
  return arena.make<DielectricBsdf>(eta, TrowbridgeReitz(a.alpha_x, a.alpha_y));
}

std::unique_ptr<Material> create_dielectric_material(const MaterialContext& ctx) {
  const FloatTexture* eta = eta_input(ctx);
  return std::make_unique<DielectricMaterial>(eta_at(*eta, constant_context()),
                                              roughness_inputs(ctx), ctx.textures.footprint, eta);
}

}  // namespace ruleta::render
