#include "render/materials/thin_dielectric.h"

#include <cmath>
#include <stdexcept>

#include "render/materials/fresnel.h"
#include "render/materials/material_inputs.h"
#include "render/materials/material_params.h"

namespace ruleta::render {

ThinDielectricBsdf::ThinDielectricBsdf(double eta) : eta_(eta) {
  if (!(eta > 0.0) || !std::isfinite(eta))
    throw std::invalid_argument("thin dielectric eta must be finite and > 0");
}

double ThinDielectricBsdf::reflectance(double abs_cos) const {
  const double r0 = fresnel_dielectric(abs_cos, eta_), t0 = 1.0 - r0;
  return r0 < 1.0 ? r0 + t0 * t0 * r0 / (1.0 - r0 * r0) : 1.0;
}

std::optional<BsdfSample> ThinDielectricBsdf::sample(Vec3 wo, double u_lobe, Vec2,
                                                     TransportMode) const {
  if (wo.z == 0.0) return std::nullopt;
  const double r = reflectance(std::abs(wo.z)), t = 1.0 - r;
  BsdfSample s;
  s.specular = true;
  s.weight = Rgb(1.0);
  if (u_lobe < r || !(t > 0.0)) {
    s.wi = {-wo.x, -wo.y, wo.z};
    s.pdf_solid_angle = r;
  } else {
    s.wi = -wo;
    s.pdf_solid_angle = t;
    s.transmission = true;
  }
  if (!(s.pdf_solid_angle > 0.0)) return std::nullopt;
  return s;
}

ThinDielectricMaterial::ThinDielectricMaterial(const FloatTexture* eta,
                                               const TextureFootprint* footprint)
    : bsdf_(eta_at(*eta, constant_context())),
      eta_texture_(eta->constant() ? nullptr : eta),
      footprint_(footprint) {}

const Bsdf& ThinDielectricMaterial::bsdf(const SurfaceInteraction& si, BsdfArena& arena) const {
  if (!eta_texture_) return bsdf_;
  return arena.make<ThinDielectricBsdf>(eta_at(*eta_texture_, texture_context(si, footprint_)));
}

std::unique_ptr<Material> create_thin_dielectric_material(const MaterialContext& ctx) {
  return std::make_unique<ThinDielectricMaterial>(eta_input(ctx), ctx.textures.footprint);
}

}  // namespace ruleta::render
