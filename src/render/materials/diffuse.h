// Lambertian reflection, two-sided: f(ωo, ωi) = R/π when ωo and ωi lie on the same side of
// the surface, 0 otherwise; sampled by the cosine-weighted hemisphere on ωo's side
// (p = |cosθi|/π), so the weight f|cosθi|/p is R.
#pragma once

#include <memory>

#include "render/bsdf.h"
#include "render/materials/material_factory.h"

namespace ruleta::render {

class DiffuseBsdf final : public Bsdf {
 public:
  // reflectance: each channel finite and in [0, 1] (std::invalid_argument otherwise).
  explicit DiffuseBsdf(Rgb reflectance);

  Rgb f(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  BsdfEval evaluate(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  double pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u,
                                   TransportMode mode) const override;

  const Rgb& reflectance() const { return reflectance_; }

 private:
  Rgb reflectance_;
};

// pbrt-v4's `diffuse`: a DiffuseBsdf of "reflectance" (default 0.5).
class DiffuseMaterial final : public Material {
 public:
  explicit DiffuseMaterial(Rgb reflectance = Rgb(0.5)) : bsdf_(reflectance) {}
  const Bsdf& bsdf() const override { return bsdf_; }
  const char* name() const override { return "diffuse"; }

 private:
  DiffuseBsdf bsdf_;
};

std::unique_ptr<Material> create_diffuse_material(const MaterialContext& ctx);

}  // namespace ruleta::render
