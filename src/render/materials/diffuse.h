// Lambertian reflection, two-sided: f(ωo, ωi) = R/π when ωo and ωi lie on the same side of
// the surface, 0 otherwise; sampled by the cosine-weighted hemisphere on ωo's side
// (p = |cosθi|/π), so the weight f|cosθi|/p is R.
#pragma once

#include "render/bsdf.h"

namespace ruleta::render {

class DiffuseBsdf final : public Bsdf {
 public:
  // reflectance: each channel finite and in [0, 1] (std::invalid_argument otherwise).
  explicit DiffuseBsdf(Rgb reflectance);

  Rgb f(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  BsdfEval evaluate(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  double pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u, TransportMode mode) const override;

  const Rgb& reflectance() const { return reflectance_; }

 private:
  Rgb reflectance_;
};

}  // namespace ruleta::render
