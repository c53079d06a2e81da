#include "render/materials/diffuse.h"

#include <cmath>
#include <stdexcept>

#include "mc/warps.h"
#include "render/materials/material_params.h"

namespace ruleta::render {

DiffuseBsdf::DiffuseBsdf(Rgb reflectance) : reflectance_(reflectance) {
  for (int c = 0; c < 3; ++c)
    if (!(reflectance[c] >= 0.0 && reflectance[c] <= 1.0))
      throw std::invalid_argument("diffuse reflectance must lie in [0, 1] in every channel");
}

Rgb DiffuseBsdf::f(Vec3 wo, Vec3 wi, TransportMode) const {
  return same_hemisphere(wo, wi) ? reflectance_ * kInvPi : Rgb{};
}

double DiffuseBsdf::pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode) const {
  return same_hemisphere(wo, wi) ? abs_cos_theta(wi) * kInvPi : 0.0;
}

BsdfEval DiffuseBsdf::evaluate(Vec3 wo, Vec3 wi, TransportMode) const {
  if (!same_hemisphere(wo, wi)) return {};
  return {reflectance_ * kInvPi, abs_cos_theta(wi) * kInvPi, abs_cos_theta(wo) * kInvPi};
}

std::optional<BsdfSample> DiffuseBsdf::sample(Vec3 wo, double, Vec2 u, TransportMode) const {
  if (wo.z == 0.0) return std::nullopt;
  Vec3 wi = mc::square_to_cosine_hemisphere_polar(u);  // no division on the path's chain (warps.h)
  if (wo.z < 0.0) wi.z = -wi.z;
  BsdfSample s;
  s.wi = wi;
  s.weight = reflectance_;  // (R/π)|cosθi| / (|cosθi|/π)
  s.pdf_solid_angle = abs_cos_theta(wi) * kInvPi;
  return s;
}

DiffuseMaterial::DiffuseMaterial(ClampedSpectrum reflectance, const TextureFootprint* footprint)
    : bsdf_(reflectance.at(constant_context())), footprint_(footprint) {
  if (!reflectance.constant()) reflectance_ = reflectance;
}

const Bsdf& DiffuseMaterial::bsdf(const SurfaceInteraction& si, BsdfArena& arena) const {
  if (!reflectance_) return bsdf_;
  return arena.make<DiffuseBsdf>(reflectance_->at(texture_context(si, footprint_)));
}

std::unique_ptr<Material> create_diffuse_material(const MaterialContext& ctx) {
  const auto r = reflectance_input(ctx, 1.0);
  return std::make_unique<DiffuseMaterial>(
      r ? *r : ClampedSpectrum{ctx.textures.constant(Rgb(0.5)), 1.0}, ctx.textures.footprint);
}

}  // namespace ruleta::render
