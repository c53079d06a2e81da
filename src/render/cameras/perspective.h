// Perspective (pinhole) camera with pbrt-v4's conventions (pbrt-v4 PerspectiveCamera,
// pbrt.org/fileformat-v4): camera space is left-handed (+x right, +y up, +z forward); `fov` spans
// the shorter image axis; raster (0,0) is the top-left corner and raster +y runs down the image.
//
// Screen window: [−a, a] × [−1, 1] for aspect a = W/H ≥ 1 (else [−1, 1] × [−1/a, 1/a]); a raster
// point (x, y) maps to screen s = (s_x0 + (x/W)(s_x1 − s_x0), s_y1 − (y/H)(s_y1 − s_y0)) and to
// the camera-space direction (s_x tan(fov/2), s_y tan(fov/2), 1).
//
// For light tracing the camera is also a "light" of importance: with the image plane at z = 1
// of area A = (s_x1 − s_x0)(s_y1 − s_y0) tan²(fov/2), a pinhole's importance is
//   W_e(ω) = 1 / (A cos⁴θ)   (per pixel-sum normalisation, pbrt-v4 / Veach §10.2.2)
// for directions ω through the image, θ the angle to the optical axis, and the density of
// generating ω from a uniform image point is pdf_dir(ω) = 1/(A cos³θ).
#pragma once

#include <cmath>
#include <optional>

#include "render/geometry.h"
#include "render/spectrum.h"
#include "render/transform.h"

namespace ruleta::render {

class PerspectiveCamera {
 public:
  PerspectiveCamera(const Transform& world_from_camera, int width, int height, double fov_degrees);

  int width() const { return width_; }
  int height() const { return height_; }
  Vec3 position() const { return origin_; }
  Vec3 forward() const { return forward_; }

  // The primary ray through raster point (x, y) ∈ [0, W] × [0, H] (unit direction).
  // Inline, like Filter::sample, so the raster point stays in registers from the filter to here.
  Ray generate_ray(Vec2 raster) const {
    const Vec3 d = world_from_camera_.vector({x0_ + raster.x * kx_, y0_ - raster.y * ky_, 1.0});
    return Ray{origin_, d * (1.0 / std::sqrt(dot(d, d))), kInfinity};
  }

  // Light tracing: the raster point a world-space direction from the pinhole reaches, or
  // nullopt when it leaves the image (or points backwards). `margin` (raster pixels) widens
  // the image on every side: a splat that far outside still reaches edge pixels through the
  // pixel filter (margin = filter radius − ½), as camera samples of edge pixels do.
  std::optional<Vec2> raster_of_direction(Vec3 w, Vec2 margin = {0, 0}) const;
  // W_e of the direction w (leaving the camera), 0 outside the (widened) image.
  double importance(Vec3 w, Vec2 margin = {0, 0}) const;
  // pdf (per solid angle) that generate_ray of a uniform raster point has direction w.
  double pdf_direction(Vec3 w, Vec2 margin = {0, 0}) const;
  // Area of the image plane at unit distance, A above.
  double image_plane_area() const { return image_area_; }

 private:
  Transform world_from_camera_, camera_from_world_;
  int width_, height_;
  double tan_half_;
  double sx0_, sx1_, sy0_, sy1_;
  // The camera-space direction of raster (x, y) is (x0 + x·kx, y0 − y·ky, 1): the screen window
  // scaled by tan(fov/2), so generate_ray needs no division before the normalisation.
  double x0_, kx_, y0_, ky_;
  double image_area_;
  Vec3 origin_, forward_;
};

struct CameraContext;
// pbrt-v4's `perspective`: "fov" (degrees, default 90, spanning the shorter image axis); a
// "lensradius" above 0 is unsupported (no depth of field).
PerspectiveCamera create_perspective_camera(const CameraContext& ctx);

}  // namespace ruleta::render
