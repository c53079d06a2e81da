// PointLight (pbrt `LightSource "point"`): intensity I·scale (W/sr) from one point, the same in
// every direction. The builder passes the world position (light transform applied to `from`).
//   emission     directions uniform on the sphere, pdf 1/(4π) (PositionalLight does the rest)
//   power        Φ = 4π I·scale
#pragma once

#include "render/lights/light_factory.h"
#include "render/lights/positional.h"

namespace ruleta::render {

class PointLight final : public PositionalLight {
 public:
  PointLight(Vec3 position, Rgb I, double scale = 1.0);

  Rgb intensity(Vec3) const override { return I_; }
  std::optional<DirectionSample> sample_direction(Vec2 u) const override;
  double direction_pdf(Vec3 w) const override;
  Rgb power() const override;

  Rgb intensity() const { return I_; }

 private:
  Rgb I_;
};

// pbrt-v4's `point`: "I" (default 1), "from" (default the origin), "scale", "power" (the
// emitted power Φ the light is normalised to: scale × power / (4π); light_factory.h).
std::unique_ptr<Light> create_point_light(const LightContext& ctx);

}  // namespace ruleta::render
