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
// scale and shear are dropped.
// LightDirections: the whole linear part M of a light transform (light → world), as pbrt-v4
// uses it for the goniometric and projection lights: a world direction ω is looked up in light
// space at l = normalize(M⁻¹ω), and a light-space direction l leaves along normalize(M l). A
// rotation (or mirror) keeps angles; a uniform scale changes nothing; a non-uniform scale or a
// shear bends the emission, and a density over light-space directions becomes one over world
// directions by dω_light/dω_world = |det M⁻¹| / |M⁻¹ω|³ (1 for a rotation).
#pragma once

#include <optional>
#include <string>

#include "render/light.h"
#include "render/lights/light_factory.h"
#include "render/matrix3.h"
#include "render/transform.h"

namespace ruleta::render {

Frame light_frame(const Transform& light_to_world);

class LightDirections {
 public:
  // A rotation (or mirror): the frame's axes are light space's x, y, z in world space.
  LightDirections(const Frame& f);  // NOLINT(google-explicit-constructor): a rotation is one
  // Throws std::invalid_argument when the linear part is singular or not finite.
  explicit LightDirections(const Transform& light_to_world);

  Vec3 to_light(Vec3 w) const;  // normalize(M⁻¹ w)
  Vec3 to_world(Vec3 l) const;  // normalize(M l)
  // dω_light/dω_world at the unit world direction w.
  double light_per_world(Vec3 w) const;

 private:
  Mat3 m_, inv_;
  double abs_det_inv_ = 1.0;
};
// The light transform's LightDirections; a singular one is an error at the LightSource naming
// `what`.
LightDirections light_directions(const LightContext& ctx, const std::string& what);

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
