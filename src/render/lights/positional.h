// PositionalLight: the lights that emit from one point (pbrt-v4's DeltaPosition lights:
// point, spot, goniometric, projection). Each gives its radiant intensity I(ω) (W/sr) toward a
// world direction ω and a density for sampling emitted directions; the rest is shared:
//   sample_li    wi toward the light, radiance I(−wi)/d², pdf 1 and `delta` (nullopt where
//                I(−wi) = 0); pdf_li = 0 (a BSDF sample never finds it)
//   sample_le    from the point (delta position, pdf_area reported as 1), the direction by
//                sample_direction with its solid-angle pdf
//   pdf_le       {1, direction_pdf(ω)}
// light_frame: the orthonormal frame a light transform rotates light space to — its +z axis,
// +x made orthogonal to it, +y their cross product (negated when the transform mirrors):
// scale and shear are dropped, so the sampling densities stay exact.
#pragma once

#include <optional>

#include "render/light.h"
#include "render/transform.h"

namespace ruleta::render {

Frame light_frame(const Transform& light_to_world);

class PositionalLight : public Light {
 public:
  // Throws std::invalid_argument unless the position is finite.
  explicit PositionalLight(Vec3 position);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ref, Vec2 u) const final;
  double pdf_li(const LightSampleContext&, Vec3, const SurfaceInteraction&) const final {
    return 0.0;
  }
  std::optional<LightLeSample> sample_le(Vec2 u_position, Vec2 u_direction) const final;
  LightLePdf pdf_le(const Ray& ray, Vec3 n_light) const final;
  bool is_delta() const final { return true; }

  Vec3 position() const { return position_; }
  // Radiant intensity toward the unit world direction w.
  virtual Rgb intensity(Vec3 w) const = 0;
  struct DirectionSample {
    Vec3 w;  // unit, world space
    double pdf;
  };
  virtual std::optional<DirectionSample> sample_direction(Vec2 u) const = 0;
  virtual double direction_pdf(Vec3 w) const = 0;

 private:
  Vec3 position_;
};

// Throws std::invalid_argument naming `what` unless c is finite and non-negative.
Rgb checked_emission(Rgb c, const char* what);

}  // namespace ruleta::render
