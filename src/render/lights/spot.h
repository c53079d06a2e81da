// SpotLight (pbrt `LightSource "spot"`): a point light at `from` shining toward `to`, its
// intensity a smooth step across the cone's edge:
//   I(ω) = I·scale · S(cos θ),  θ the angle between ω and the axis a = normalize(to − from),
//   S(c) = smoothstep((c − cos θ_e)/(cos θ_s − cos θ_e)), smoothstep(t) = 3t² − 2t³ on [0, 1],
// with θ_e = coneangle (the total width) and θ_s = coneangle − conedeltaangle (where the
// falloff starts): full intensity inside θ_s, none outside θ_e (a hard edge when they meet).
//   emission   ∝ I(ω) exactly: the inner cap (probability ∝ 1 − cos θ_s) uniformly, else the
//              falloff ring with cos θ from the density ∝ smoothstep, φ uniform
//              (pdf = S(cos θ) / (2π k)); PositionalLight does the rest
//   power      Φ = I·scale · 2π k,  k = (1 − cos θ_s) + (cos θ_s − cos θ_e)/2
//              (∫ smoothstep = ½)
#pragma once

#include "render/lights/light_factory.h"
#include "render/lights/positional.h"

namespace ruleta::render {

class SpotLight final : public PositionalLight {
 public:
  // Angles in degrees; throws std::invalid_argument unless 0 < coneangle ≤ 180 and
  // 0 ≤ conedelta ≤ coneangle, or for a zero axis.
  SpotLight(Vec3 position, Vec3 axis, Rgb I, double scale, double coneangle, double conedelta);

  Rgb intensity(Vec3 w) const override;
  std::optional<DirectionSample> sample_direction(Vec2 u) const override;
  double direction_pdf(Vec3 w) const override;
  Rgb power() const override;

  Vec3 axis() const { return frame_.n; }
  double cos_falloff_start() const { return cos_start_; }
  double cos_falloff_end() const { return cos_end_; }
  // S(cos θ) and 2π k (the solid-angle integral of S).
  double falloff(double cos_theta) const;
  double falloff_integral() const;

 private:
  Frame frame_;  // n = the axis
  Rgb I_;
  double cos_start_, cos_end_;
};

// pbrt-v4's `spot`: "I" (default 1), "from" (0,0,0), "to" (0,0,1), "coneangle" (30°),
// "conedeltaangle" (5°), "scale", "power" (k_e = 2π k, light_factory.h).
std::unique_ptr<Light> create_spot_light(const LightContext& ctx);

}  // namespace ruleta::render
