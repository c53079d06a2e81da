// DistantLight (pbrt `LightSource "distant"`): radiance L·scale arriving from one direction,
// travelling from `from` to `to`. The builder passes the world direction *toward the light*,
// w = normalize(from − to) under the light transform.
//   sample_li    wi = w, radiance L, pdf 1 and `delta`; p_light = ref + 2r·w lies outside the
//                scene's bounding sphere (radius r, set by preprocess), distance = ∞
//   sample_le    origin uniform on the disk of radius r perpendicular to w, centred at
//                center + r·w (pdf 1/(πr²)), direction −w (delta direction, pdf reported as 1)
//   power        Φ = π r² L·scale — call preprocess(center, radius) before selecting lights
#pragma once

#include "render/light.h"
#include "render/lights/light_factory.h"

namespace ruleta::render {

class DistantLight final : public Light {
 public:
  DistantLight(Vec3 direction_to_light, Rgb L, double scale = 1.0);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ref, Vec2 u) const override;
  double pdf_li(const LightSampleContext&, Vec3, const SurfaceInteraction&) const override {
    return 0.0;
  }
  std::optional<LightLeSample> sample_le(Vec2 u_position, Vec2 u_direction) const override;
  LightLePdf pdf_le(const Ray& ray, Vec3 n_light) const override;
  Rgb power() const override;
  bool is_delta() const override { return true; }
  void preprocess(Vec3 scene_center, double scene_radius) override;

  Vec3 direction() const { return w_; }

 private:
  Vec3 w_;
  Rgb L_;
  Vec3 center_;
  double radius_ = 0.0;
};

// pbrt-v4's `distant`: "L" (default 1), light arriving along "from" → "to" (default (0,0,0) →
// (0,0,1)), "scale", "illuminance" (E_v: the scale is multiplied by E_v, the illuminance of a
// unit light on a surface facing it; light_factory.h).
std::unique_ptr<Light> create_distant_light(const LightContext& ctx);

}  // namespace ruleta::render
