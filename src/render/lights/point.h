// PointLight (pbrt `LightSource "point"`): intensity I·scale (W/sr) from one point, the same in
// every direction. The builder passes the world position (light transform applied to `from`).
//   sample_li    wi toward the point, radiance I/d², pdf 1 and `delta` (a BSDF sample never
//                finds it: pdf_li = 0)
//   sample_le    from the point (delta position, pdf_area reported as 1), direction uniform on
//                the sphere, pdf 1/(4π)
//   pdf_le       {1 (delta position, as sample_le reports it), 1/(4π)}
//   power        Φ = 4π I·scale
#pragma once

#include "render/light.h"
#include "render/lights/light_factory.h"

namespace ruleta::render {

class PointLight final : public Light {
 public:
  PointLight(Vec3 position, Rgb I, double scale = 1.0);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ref, Vec2 u) const override;
  double pdf_li(const LightSampleContext&, Vec3, const SurfaceInteraction&) const override {
    return 0.0;
  }
  std::optional<LightLeSample> sample_le(Vec2 u_position, Vec2 u_direction) const override;
  LightLePdf pdf_le(const Ray& ray, Vec3 n_light) const override;
  Rgb power() const override;
  bool is_delta() const override { return true; }

  Vec3 position() const { return position_; }
  Rgb intensity() const { return I_; }

 private:
  Vec3 position_;
  Rgb I_;
};

// pbrt-v4's `point`: "I" (default 1), "from" (default the origin), "scale".
std::unique_ptr<Light> create_point_light(const LightContext& ctx);

}  // namespace ruleta::render
