// GoniometricLight (pbrt `LightSource "goniometric"`): a point light at the light transform's
// origin whose intensity in each direction is read from a square image in pbrt-v4's
// equal-area octahedral parameterisation (infinite.h), nearest pixel:
//   I(ω) = I·scale · Y(pixel at equal_area_sphere_to_square(g)),
// Y the mean of the pixel's three channels (pbrt-v4 averages R, G and B; a grey image is its
// value), negative values clamped to 0. g is ω in the image's frame: pbrt-v4 swaps the light
// space's y and z, g = (l.x, l.z, l.y) with l = normalize(M⁻¹ω) in light space, M the whole
// linear part of the light transform (LightDirections: rotation, scale and shear), so the
// image's centre is the light's +y axis and its corners −y.
//   emission   the pixel by Y (mc::Distribution2D), uniform within it: pdf = p(u, v)/(4π) per
//              light-space steradian, times dω_light/dω_world
//   power      Φ = 4π · I·scale · mean(Y) (every pixel covers 4π/(w·h) sr of light space;
//              pbrt-v4's Φ and `power` normalisation, exact unless M scales non-uniformly)
#pragma once

#include <memory>
#include <vector>

#include "io/image.h"
#include "mc/distribution2d.h"
#include "render/lights/light_factory.h"
#include "render/lights/positional.h"

namespace ruleta::render {

class GoniometricLight final : public PositionalLight {
 public:
  // Throws std::invalid_argument unless the image is square, non-empty and finite.
  GoniometricLight(Vec3 position, const LightDirections& light_to_world, Rgb I, double scale,
                   const io::Image& image);

  Rgb intensity(Vec3 w) const override;
  std::optional<DirectionSample> sample_direction(Vec2 u) const override;
  double direction_pdf(Vec3 w) const override;
  Rgb power() const override;

  // The mean of Y over the image (k_e = 4π mean_y() at unit I and scale).
  double mean_y() const { return mean_y_; }
  // ω (world) ↔ g (the image's frame).
  Vec3 to_image_frame(Vec3 w) const;
  Vec3 from_image_frame(Vec3 g) const;

 private:
  double y_at(Vec3 g) const;

  LightDirections dirs_;
  Rgb I_;
  int size_;
  std::vector<double> y_;
  double mean_y_ = 0.0;
  std::unique_ptr<mc::Distribution2D> distribution_;  // null for a black image
};

// The mean of each pixel's channels, clamped to ≥ 0 (pbrt-v4's goniometric image).
std::vector<double> goniometric_y(const io::Image& image);

// pbrt-v4's `goniometric`: "filename" (required: a square equal-area image), "I" (default 1),
// "scale", "power" (k_e = 4π mean(Y), light_factory.h). Its position and orientation are the
// light transform's (there is no "from").
std::unique_ptr<Light> create_goniometric_light(const LightContext& ctx);

}  // namespace ruleta::render
