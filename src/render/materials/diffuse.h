// Lambertian reflection, two-sided: f(ωo, ωi) = R/π when ωo and ωi lie on the same side of
// the surface, 0 otherwise; sampled by the cosine-weighted hemisphere on ωo's side
// (p = |cosθi|/π), so the weight f|cosθi|/p is R.
#pragma once

#include <memory>
#include <optional>

#include "render/bsdf.h"
#include "render/materials/material_factory.h"
#include "render/materials/material_inputs.h"

namespace ruleta::render {

class DiffuseBsdf final : public Bsdf {
 public:
  // reflectance: each channel finite and in [0, 1] (std::invalid_argument otherwise).
  explicit DiffuseBsdf(Rgb reflectance);

  Rgb f(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  BsdfEval evaluate(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  BsdfEval evaluate_forward(Vec3 wo, Vec3 wi, TransportMode mode) const override {
    return DiffuseBsdf::evaluate(wo, wi, mode);
  }
  double pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u,
                                   TransportMode mode) const override;

  const Rgb& reflectance() const { return reflectance_; }

 private:
  Rgb reflectance_;
};

// pbrt-v4's `diffuse`: a DiffuseBsdf of "reflectance" (default 0.5; a texture or a value,
// clamped to [0, 1]).
class DiffuseMaterial final : public Material {
 public:
  explicit DiffuseMaterial(Rgb reflectance = Rgb(0.5)) : bsdf_(reflectance) {}
  // A textured reflectance (a constant one is built once).
  DiffuseMaterial(ClampedSpectrum reflectance, const TextureFootprint* footprint);

  const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const override;
  const char* name() const override { return "diffuse"; }
  // The BSDF of a material with constant inputs (what bsdf() returns at every hit).
  const DiffuseBsdf& constant_bsdf() const { return bsdf_; }

 private:
  DiffuseBsdf bsdf_;
  std::optional<ClampedSpectrum> reflectance_;  // set when textured
  const TextureFootprint* footprint_ = nullptr;
};

std::unique_ptr<Material> create_diffuse_material(const MaterialContext& ctx);

}  // namespace ruleta::render
