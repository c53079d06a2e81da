// InfiniteLight (pbrt `LightSource "infinite"`): radiance arriving from infinitely far away in
// every direction — a constant L·scale, or an environment image ·scale.
//
// Image maps, told apart by aspect ratio:
//   2:1  lat-long (equirectangular, pbrt-v3 style): in light space, θ from +z, φ from +x to
//        +y, u = φ/2π (columns), v = θ/π (rows from the top: row 0 is +z)
//   1:1  pbrt-v4's equal-area octahedral square (Clarberg 2008): the image center is +z, the
//        corners −z; every pixel covers the same solid angle 4π/(w h)
// Pixels are looked up nearest (piecewise constant), so the sampling density below is exactly
// proportional to luminance where it matters.
//
// Light space → world: `light_to_world` (the light transform's rotation, from the builder).
//
// Sampling: constant → uniform sphere, pdf 1/(4π). Image → mc::Distribution2D over the pixel
// grid on [0,1]² with weights luminance (× sin θ_pixel-center for lat-long), so
//   lat-long    p_ω = p(u, v) / (2π² sin θ)     (dω = 2π² sin θ du dv)
//   equal-area  p_ω = p(u, v) / (4π)
// sample_le: the direction w toward the light as above, then the origin uniform on the disk of
// radius r perpendicular to w at center + r·w (pdf 1/(πr²)), travelling −w.
// Power Φ = π r² ∫ L dω (call preprocess before selecting lights).
#pragma once

#include <memory>
#include <string>

#include "io/image.h"
#include "mc/distribution2d.h"
#include "render/light.h"
#include "render/lights/light_factory.h"

namespace ruleta::render {

// pbrt-v4's equal-area map between the unit square and the unit sphere (z up at the center).
Vec3 equal_area_square_to_sphere(Vec2 u);
Vec2 equal_area_sphere_to_square(Vec3 w);

class InfiniteLight final : public Light {
 public:
  enum class Mapping { constant, lat_long, equal_area };
  static constexpr Frame identity_frame() { return Frame{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; }

  InfiniteLight(Rgb L, double scale = 1.0, Frame light_to_world = identity_frame());
  // Throws std::invalid_argument unless the image is 2:1 or 1:1 and non-empty.
  InfiniteLight(const io::Image& image, double scale = 1.0,
                Frame light_to_world = identity_frame());
  // Reads the map with io::read_image (inline, so only programs that load files need ruleta_io).
  static std::unique_ptr<InfiniteLight> from_file(const std::string& path, double scale = 1.0,
                                                  Frame light_to_world = identity_frame()) {
    return std::make_unique<InfiniteLight>(io::read_image(path), scale, light_to_world);
  }

  std::optional<LightLiSample> sample_li(const LightSampleContext& ref, Vec2 u) const override;
  double pdf_li(const LightSampleContext&, Vec3, const SurfaceInteraction&) const override {
    return 0.0;
  }
  Rgb escaped_radiance(const Ray& ray) const override;
  double pdf_li_escaped(const LightSampleContext& ref, Vec3 wi) const override;
  std::optional<LightLeSample> sample_le(Vec2 u_position, Vec2 u_direction) const override;
  LightLePdf pdf_le(const Ray& ray, Vec3 n_light) const override;
  Rgb power() const override;
  bool is_infinite() const override { return true; }
  void preprocess(Vec3 scene_center, double scene_radius) override;

  Mapping mapping() const { return mapping_; }
  // Radiance arriving from world direction w (unit), and the density sample_li draws w with.
  Rgb radiance_from(Vec3 w) const;
  double pdf_direction(Vec3 w) const;

 private:
  // A unit world direction toward the light with its solid-angle pdf.
  struct DirectionSample {
    Vec3 w;
    double pdf;
  };
  std::optional<DirectionSample> sample_direction(Vec2 u) const;
  Vec2 to_square(Vec3 w_light) const;  // (u, v) ∈ [0,1]² of a light-space direction
  Rgb pixel(Vec2 uv) const;

  Mapping mapping_;
  Rgb L_;  // constant radiance (Mapping::constant)
  int width_ = 0, height_ = 0;
  std::vector<Rgb> pixels_;                           // scaled, clamped ≥ 0
  std::unique_ptr<mc::Distribution2D> distribution_;  // null when the map is black
  Rgb integral_;                                      // ∫ L dω over the sphere
  Frame frame_;
  Vec3 center_;
  double radius_ = 0.0;
};

// pbrt-v4's k_e for "illuminance" with an image map: the upper hemisphere's (light-space +z)
// illuminance Σ_{z > 0} Y(pixel) cos θ · 2π/(w h) over the pixel centres — pbrt-v4 weighs each
// pixel by 2π/(w h) although it covers 4π/(w h), so this is half the map's true illuminance
// and the rendered illuminance comes out at twice "illuminance". Ruleta reproduces pbrt-v4's
// renders; a lat-long map gets the same half (its pixels' exact solid angles, halved).
double map_illuminance_normalisation(const io::Image& image);

// pbrt-v4's `infinite`: "filename" (an equal-area or lat-long image) or "L" (default 1; not
// both: an error), "scale", "illuminance" (E_v: the scale is multiplied by E_v/k_e, k_e = π for
// a constant L — the illuminance of a unit sky on an upward-facing patch — and
// map_illuminance_normalisation for a map; light_factory.h). "portal" is unsupported.
std::unique_ptr<Light> create_infinite_light(const LightContext& ctx);

}  // namespace ruleta::render
