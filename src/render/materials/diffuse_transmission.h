// Lambertian reflection and transmission (pbrt-v4's `diffusetransmission`):
//   f(ωo, ωi) = R/π when ωo and ωi lie on the same side of the surface, T/π otherwise.
// Sampling chooses reflection with probability P_R = max(R)/(max(R) + max(T)) (the channels'
// maxima) and transmission otherwise, then ωi by the cosine-weighted hemisphere on that side:
// p(ωi) = P_R |cosθi|/π or (1 − P_R) |cosθi|/π, weight R/P_R or T/(1 − P_R). No interface
// separates different media, so both transport modes see the same f (f is symmetric).
#pragma once

#include <memory>
#include <optional>

#include "render/bsdf.h"
#include "render/materials/material_factory.h"
#include "render/materials/material_inputs.h"

namespace ruleta::render {

class DiffuseTransmissionBsdf final : public Bsdf {
 public:
  // R, T: each channel finite and in [0, 1] (std::invalid_argument otherwise).
  DiffuseTransmissionBsdf(Rgb reflectance, Rgb transmittance);

  Rgb f(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  double pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u,
                                   TransportMode mode) const override;

 private:
  Rgb r_, t_;
  double p_reflect_;  // P_R (0 when R = T = 0: nothing is sampled)
};

// pbrt-v4's `diffusetransmission`: "reflectance" (0.25) and "transmittance" (0.25), textures or
// values, each multiplied by "scale" (1) and clamped to [0, 1].
class DiffuseTransmissionMaterial final : public Material {
 public:
  DiffuseTransmissionMaterial(ClampedSpectrum reflectance, ClampedSpectrum transmittance,
                              double scale, const TextureFootprint* footprint);

  const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const override;
  const char* name() const override { return "diffusetransmission"; }
  const DiffuseTransmissionBsdf& constant_bsdf() const { return bsdf_; }

 private:
  DiffuseTransmissionBsdf at(const TextureEvalContext& ctx) const;

  ClampedSpectrum r_, t_;
  double scale_;
  DiffuseTransmissionBsdf bsdf_;
  bool textured_;
  const TextureFootprint* footprint_;
};

std::unique_ptr<Material> create_diffuse_transmission_material(const MaterialContext& ctx);

}  // namespace ruleta::render
