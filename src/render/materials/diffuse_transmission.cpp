#include "render/materials/diffuse_transmission.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mc/warps.h"
#include "render/factory_support.h"

namespace ruleta::render {

DiffuseTransmissionBsdf::DiffuseTransmissionBsdf(Rgb reflectance, Rgb transmittance)
    : r_(reflectance), t_(transmittance) {
  for (int c = 0; c < 3; ++c)
    if (!(reflectance[c] >= 0.0 && reflectance[c] <= 1.0 && transmittance[c] >= 0.0 &&
          transmittance[c] <= 1.0))
      throw std::invalid_argument(
          "diffuse transmission: reflectance and transmittance must lie in [0, 1]");
  const double pr = r_.max_component(), pt = t_.max_component();
  p_reflect_ = pr + pt > 0.0 ? pr / (pr + pt) : 0.0;
}

Rgb DiffuseTransmissionBsdf::f(Vec3 wo, Vec3 wi, TransportMode) const {
  return (same_hemisphere(wo, wi) ? r_ : t_) * kInvPi;
}

double DiffuseTransmissionBsdf::pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode) const {
  if (r_.is_black() && t_.is_black()) return 0.0;
  return (same_hemisphere(wo, wi) ? p_reflect_ : 1.0 - p_reflect_) * abs_cos_theta(wi) * kInvPi;
}

std::optional<BsdfSample> DiffuseTransmissionBsdf::sample(Vec3 wo, double u_lobe, Vec2 u,
                                                          TransportMode) const {
  if (wo.z == 0.0 || (r_.is_black() && t_.is_black())) return std::nullopt;
  const bool reflect = u_lobe < p_reflect_;
  Vec3 wi = mc::square_to_cosine_hemisphere_polar(u);
  // On ωo's side for a reflection, the other side for a transmission.
  if ((wo.z < 0.0) == reflect) wi.z = -wi.z;
  const double p = reflect ? p_reflect_ : 1.0 - p_reflect_;
  BsdfSample s;
  s.wi = wi;
  s.weight = (reflect ? r_ : t_) * (1.0 / p);  // (X/π)|cosθi| / (p |cosθi|/π)
  s.pdf_solid_angle = p * abs_cos_theta(wi) * kInvPi;
  s.transmission = !reflect;
  if (!(s.pdf_solid_angle > 0.0)) return std::nullopt;
  return s;
}

DiffuseTransmissionMaterial::DiffuseTransmissionMaterial(ClampedSpectrum reflectance,
                                                         ClampedSpectrum transmittance,
                                                         double scale,
                                                         const TextureFootprint* footprint)
    : r_(reflectance),
      t_(transmittance),
      scale_(scale),
      bsdf_(at(constant_context())),
      textured_(!reflectance.constant() || !transmittance.constant()),
      footprint_(footprint) {}

DiffuseTransmissionBsdf DiffuseTransmissionMaterial::at(const TextureEvalContext& ctx) const {
  const auto scaled = [&](const ClampedSpectrum& x) {
    const Rgb v = x.at(ctx) * scale_;
    return Rgb{std::min(v.r, 1.0), std::min(v.g, 1.0), std::min(v.b, 1.0)};
  };
  return DiffuseTransmissionBsdf(scaled(r_), scaled(t_));
}

const Bsdf& DiffuseTransmissionMaterial::bsdf(const SurfaceInteraction& si,
                                              BsdfArena& arena) const {
  if (!textured_) return bsdf_;
  return arena.make<DiffuseTransmissionBsdf>(at(texture_context(si, footprint_)));
}

std::unique_ptr<Material> create_diffuse_transmission_material(const MaterialContext& ctx) {
  const auto input = [&](const char* name) {
    const auto v = reflectance_input(ctx, 1.0, name);
    return v ? *v : ClampedSpectrum{ctx.textures.constant(Rgb(0.25)), 1.0};
  };
  const double scale = ctx.params.get_float("scale", 1.0);
  if (!(scale >= 0.0 && std::isfinite(scale)))
    throw io::ParseError(
        ctx.params.find("scale")->loc,
        ctx.what + ": scale must be finite and non-negative, got " + format_number(scale));
  return std::make_unique<DiffuseTransmissionMaterial>(input("reflectance"), input("transmittance"),
                                                       scale, ctx.textures.footprint);
}

}  // namespace ruleta::render
