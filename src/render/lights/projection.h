// ProjectionLight (pbrt `LightSource "projection"`): a point light at the light transform's
// origin that projects an image like a slide projector: a pinhole looking down the light's +z
// with field of view `fov` across the image's shorter side. In projection space
// p = (l.x, −l.y, l.z), l = normalize(M⁻¹ω) with M the whole linear part of the light
// transform (LightDirections: rotation, scale and shear) (pbrt-v4 flips y, so the image's top
// row lies toward the light's +y and its left column toward −x), a direction with p.z ≥ 10⁻³ meets
// the plane z = 1 at (X, Y) = (p.x, p.y)/p.z; the image covers X ∈ t·[−a, a], Y ∈ t·[−1, 1] (a =
// width/height ≥ 1; for a portrait image X ∈ t·[−1, 1], Y ∈ t·[−1/a, 1/a]), t = tan(fov/2), row 0
// at the smallest Y. Nearest pixel, negative channels clamped to 0:
//   I(ω) = scale · rgb(pixel(X, Y))   (0 outside the image)
//   emission   the pixel by luminance × its solid angle (mc::Distribution2D over (u, v)),
//              uniform in the plane within it: pdf = p(u, v) / (A cos³θ), A the image's area
//              on the plane, cos θ = p.z (dω = cos³θ dX dY), times dω_light/dω_world
//   power      Φ = scale · Σ rgb_ij Ω_ij, Ω_ij the pixel's exact solid angle in light space
//              (pbrt-v4's Φ and `power` normalisation, exact unless M scales non-uniformly)
//              (Ω of [x0, x1]×[y0, y1] on z = 1 is F(x1,y1) − F(x0,y1) − F(x1,y0) + F(x0,y0),
//              F(x, y) = atan(xy/√(1 + x² + y²)))
#pragma once

#include <memory>
#include <vector>

#include "io/image.h"
#include "mc/distribution2d.h"
#include "render/lights/light_factory.h"
#include "render/lights/positional.h"

namespace ruleta::render {

class ProjectionLight final : public PositionalLight {
 public:
  // Throws std::invalid_argument for an empty or non-finite image, or fov outside (0, 180).
  ProjectionLight(Vec3 position, const LightDirections& light_to_world, const io::Image& image,
                  double scale, double fov_degrees);

  Rgb intensity(Vec3 w) const override;
  std::optional<DirectionSample> sample_direction(Vec2 u) const override;
  double direction_pdf(Vec3 w) const override;
  Rgb power() const override;

  // The image's rectangle on the plane z = 1 of projection space.
  double x0() const { return x0_; }
  double x1() const { return x1_; }
  double y0() const { return y0_; }
  double y1() const { return y1_; }
  Vec3 to_projection(Vec3 w) const;    // world → projection space
  Vec3 from_projection(Vec3 p) const;  // projection space → world (unit)

 private:
  // (u, v) ∈ [0, 1]² of a projection-space direction, or nullopt outside the image.
  std::optional<Vec2> to_uv(Vec3 p) const;
  Rgb pixel(Vec2 uv) const;

  LightDirections dirs_;
  int width_, height_;
  std::vector<Rgb> pixels_;  // scaled
  double x0_, x1_, y0_, y1_;
  Rgb power_;
  std::unique_ptr<mc::Distribution2D> distribution_;  // null for a black image
};

// Σ luminance(rgb_ij) Ω_ij of an image at unit scale: k_e for "power".
double projection_luminous_power(const io::Image& image, double fov_degrees);

// pbrt-v4's `projection`: "filename" (required), "fov" (default 90°), "scale", "power"
// (k_e = the image's Σ Y Ω at unit scale, light_factory.h). Position and orientation are the
// light transform's.
std::unique_ptr<Light> create_projection_light(const LightContext& ctx);

}  // namespace ruleta::render
