// Camera: pbrt-v4's projective cameras (ProjectiveCamera) — the perspective and the orthographic
// projection, each with an optional thin lens — and what light tracing and BDPT need of a camera
// as an emitter of importance (perspective only, as in pbrt-v4). docs/cameras.md has the model,
// the parameters and the formulas; in short:
//
// Camera space is left-handed (+x right, +y up, +z forward). The screen window [x0, x1] × [y0, y1]
// covers the image: raster (x, y) ∈ [0, W] × [0, H] (top-left origin, +y down) maps to screen
//   s = (x0 + (x/W)(x1 − x0), y1 − (y/H)(y1 − y0)).
// Perspective: screen s is the camera-space point (s tan(fov/2), 1) on the plane z = 1 and the
// pinhole ray runs from the origin through it. Orthographic: screen s is the camera-space point
// (s, 0) and the ray runs along +z from it (so the screen window is the view's extent).
// Thin lens (radius r > 0, focal distance f): a lens sample u gives the lens point
// (r · concentric_disk(u), 0); the ray leaves it toward the point where the pinhole ray meets
// the plane z = f, so that plane is in focus.
//
// Importance (perspective): a ray leaving lens point p in unit direction ω at angle θ to the
// optical axis lands on raster point of its focus point; with A the area of the image on z = 1
// and L = π r² the lens area (L = 1 for a pinhole, as pbrt-v4 writes it)
//   W_e(p, ω) = 1 / (A L cos⁴θ),  p_lens = 1/L (per area),  p_dir(ω) = 1 / (A cos³θ) (per sr),
// inside the image (widened by a margin), 0 outside. So W_e = p_lens p_dir / cos θ and the camera
// ray generated from a uniform raster point and lens point carries weight 1.
#pragma once

#include <cmath>
#include <optional>

#include "mc/warps.h"
#include "render/geometry.h"
#include "render/transform.h"

namespace ruleta::render {

enum class Projection { perspective, orthographic };

// The part of screen space the image covers: x0 at its left edge, y1 at its top.
struct ScreenWindow {
  double x0 = -1.0, x1 = 1.0, y0 = -1.0, y1 = 1.0;
};
// pbrt-v4's default for a frame aspect ratio a: [−a, a] × [−1, 1] when a > 1, else
// [−1, 1] × [−1/a, 1/a] — the field of view spans the shorter side.
ScreenWindow default_screen_window(double frame_aspect_ratio);

// What a camera directive describes (the factories fill it in with pbrt-v4's defaults).
struct CameraModel {
  Projection projection = Projection::perspective;
  double fov_degrees = 90.0;           // perspective: the angle screen [−1, 1] spans
  std::optional<ScreenWindow> screen;  // none: default_screen_window(W/H)
  double lens_radius = 0.0;            // 0: a pinhole
  double focal_distance = 1e6;         // camera-space z of the plane in focus
  double shutter_open = 0.0, shutter_close = 1.0;
};

// A ray (p_lens, ω) leaving the camera, as the importance emitter sees it: pbrt-v4's We and
// PDF_We in one call.
struct CameraImportance {
  Vec2 raster;                 // where the ray lands on the film
  double importance = 0.0;     // W_e = 1/(A L cos⁴θ)
  double pdf_direction = 0.0;  // 1/(A cos³θ), per solid angle
  double cos_theta = 0.0;      // with the optical axis
};

// A point on the lens sampled toward a reference point (pbrt-v4's SampleWi).
struct CameraWiSample {
  Vec3 p_lens;              // on the lens (the pinhole for a pinhole camera), world space
  Vec3 wi;                  // unit, from the reference point toward p_lens
  double distance = 0.0;    // |p_lens − reference point|
  CameraImportance camera;  // of the ray from p_lens toward the reference point (−wi)
  double lens_area = 1.0;   // L

  // The solid-angle density at the reference point, d²/(cos θ · L) (on demand: light tracing
  // does not need it).
  double pdf() const { return distance * distance / (std::abs(camera.cos_theta) * lens_area); }
};

// How far a surface point moves for one pixel step in x and in y (pbrt-v4's dp/dx, dp/dy).
struct PositionDifferentials {
  Vec3 dpdx, dpdy;
};

class Camera {
 public:
  Camera(const Transform& world_from_camera, int width, int height, const CameraModel& model);
  // A pinhole perspective camera of field of view `fov_degrees` with the default screen window.
  Camera(const Transform& world_from_camera, int width, int height, double fov_degrees);

  int width() const { return width_; }
  int height() const { return height_; }
  Projection projection() const { return projection_; }
  bool has_lens() const { return lens_radius_ > 0.0; }
  double lens_radius() const { return lens_radius_; }
  double focal_distance() const { return focal_distance_; }
  // shutterclose − shutteropen: what the film's exposure scales with (sensor.h).
  double exposure_time() const { return exposure_time_; }
  // The centre of the lens (the pinhole) and the optical axis, world space.
  Vec3 position() const { return origin_; }
  Vec3 forward() const { return forward_; }

  // The camera ray through raster point (x, y) ∈ [0, W] × [0, H] and lens sample u ∈ [0, 1)²
  // (ignored without a lens); unit direction. Inline, like Filter::sample, so the raster point
  // stays in registers from the filter to here; the pinhole perspective camera keeps its own
  // branch (no lens, no origin to transform).
  Ray generate_ray(Vec2 raster, Vec2 u_lens = {0.5, 0.5}) const {
    const Vec3 pc{x0_ + raster.x * kx_, y0_ - raster.y * ky_, 1.0};
    if (pinhole_perspective_) [[likely]] {
      const Vec3 d = world_from_camera_.vector(pc);
      return Ray{origin_, d * (1.0 / std::sqrt(dot(d, d))), kInfinity};
    }
    // Camera space: perspective rays leave the origin toward pc (pc.z = 1), orthographic ones
    // leave (pc.x, pc.y, 0) along +z; a lens moves the origin to the lens point and aims the ray
    // at the point the lens-centre ray reaches on the plane z = f.
    const bool ortho = projection_ == Projection::orthographic;
    Vec3 o = ortho ? Vec3{pc.x, pc.y, 0.0} : Vec3{0.0, 0.0, 0.0};
    Vec3 d = ortho ? Vec3{0.0, 0.0, 1.0} : pc;
    if (lens_radius_ > 0.0) {
      const Vec2 l = mc::square_to_uniform_disk_concentric(u_lens) * lens_radius_;
      const Vec3 focus = o + d * focal_distance_;
      o = {l.x, l.y, 0.0};
      d = focus - o;
    }
    const Vec3 dw = world_from_camera_.vector(d);
    return Ray{world_from_camera_.point(o), dw * (1.0 / std::sqrt(dot(dw, dw))), kInfinity};
  }
  // The lens point of lens sample u, world space (the pinhole itself without a lens).
  Vec3 lens_point(Vec2 u) const {
    if (!has_lens()) return origin_;
    const Vec2 l = mc::square_to_uniform_disk_concentric(u) * lens_radius_;
    return world_from_camera_.point({l.x, l.y, 0.0});
  }

  // ---- The camera as an emitter of importance (perspective only) ---------------------------
  // pbrt-v4 defines W_e only for the perspective camera: for an orthographic one every function
  // below finds nothing (the bidirectional integrators refuse it, camera_connection.h). `margin`
  // (raster pixels) widens the image on every side: a splat that far outside still reaches edge
  // pixels through the pixel filter (margin = filter radius − ½, pbrt-v4's film sample bounds).
  bool supports_importance() const { return projection_ == Projection::perspective; }
  // The ray leaving lens point p_lens in direction w (need not be unit): where it lands, W_e,
  // its direction density and cos θ; nullopt when it misses the (widened) image.
  std::optional<CameraImportance> importance_of(Vec3 p_lens, Vec3 w, Vec2 margin = {0, 0}) const;
  std::optional<Vec2> raster_of_ray(Vec3 p_lens, Vec3 w, Vec2 margin = {0, 0}) const;
  double importance(Vec3 p_lens, Vec3 w, Vec2 margin = {0, 0}) const;
  double pdf_direction(Vec3 p_lens, Vec3 w, Vec2 margin = {0, 0}) const;
  // Density of the lens point, per area: 1/L (1 for a pinhole, whose position is a delta).
  double pdf_lens() const { return 1.0 / lens_area_; }
  double lens_area() const { return lens_area_; }
  // Area A of the image on the plane z = 1.
  double image_plane_area() const { return image_area_; }
  // A lens point chosen uniformly by u, seen from the reference point p; nullopt when the ray
  // from it toward p misses the widened image (or p is on the lens).
  std::optional<CameraWiSample> sample_wi(Vec3 p, Vec2 u, Vec2 margin = {0, 0}) const;
  // The solid-angle density at p with which sample_wi chooses direction wi (unit): d²/(cos θ L)
  // where the ray (p, wi) meets the lens disk, 0 where it does not (and for a pinhole).
  double pdf_wi(Vec3 p, Vec3 wi) const;

  // ---- Texture filtering -----------------------------------------------------------------
  // pbrt-v4's CameraBase::Approximate_dp_dxy: the footprint of one pixel at the surface point p
  // (world space) with normal n, for a render of `samples_per_pixel` samples. The smallest
  // position and direction differentials of one-pixel steps over the image (found once, along
  // its diagonal, at the lens centre: pbrt-v4's FindMinimumDifferentials) are given to rays
  // from the camera toward p, intersected with p's tangent plane, and scaled by
  // max(1/8, 1/√spp) — samples that close together filter that much less. Zero vectors where
  // that breaks down (p at the camera's position, a ray parallel to the tangent plane).
  // For texture filtering at every intersection: a few dozen multiplications, no allocation.
  PositionDifferentials approximate_dp_dxy(Vec3 p, Vec3 n, int samples_per_pixel) const;
  // The smallest differentials themselves (camera-space position offsets; direction offsets in
  // the frame of the ray, +z along it), for tests.
  Vec3 min_position_differential_x() const { return min_pos_dx_; }
  Vec3 min_position_differential_y() const { return min_pos_dy_; }
  Vec3 min_direction_differential_x() const { return min_dir_dx_; }
  Vec3 min_direction_differential_y() const { return min_dir_dy_; }

 private:
  void find_minimum_differentials();

  Transform world_from_camera_, camera_from_world_;
  int width_, height_;
  Projection projection_;
  bool pinhole_perspective_;
  double tan_half_;  // tan(fov/2) for perspective, 1 for orthographic
  double sx0_, sx1_, sy0_, sy1_;
  // Raster (x, y) maps to the camera-space point (x0 + x·kx, y0 − y·ky, ·): the screen window
  // scaled by tan(fov/2), so generate_ray needs no division before the normalisation.
  double x0_, kx_, y0_, ky_;
  double image_area_;
  double lens_radius_, focal_distance_, lens_area_;
  double exposure_time_;
  Vec3 origin_, forward_;
  Vec3 min_pos_dx_, min_pos_dy_, min_dir_dx_, min_dir_dy_;
};

// Inline, as the connection to the camera of every light-tracing vertex is made of them.
inline std::optional<Vec2> Camera::raster_of_ray(Vec3 p_lens, Vec3 w, Vec2 margin) const {
  if (!supports_importance()) return std::nullopt;
  const Vec3 d = camera_from_world_.vector(w);
  if (!(d.z > 0.0)) return std::nullopt;
  double sx, sy;
  if (lens_radius_ > 0.0) {
    // Every ray through the focus point f lands where the lens-centre ray through f does.
    const Vec3 f = camera_from_world_.point(p_lens) + d * (focal_distance_ / d.z);
    sx = f.x / (f.z * tan_half_), sy = f.y / (f.z * tan_half_);
  } else {
    sx = d.x / (d.z * tan_half_), sy = d.y / (d.z * tan_half_);
  }
  const double x = (sx - sx0_) / (sx1_ - sx0_) * width_, y = (sy1_ - sy) / (sy1_ - sy0_) * height_;
  if (!(x >= -margin.x && x < width_ + margin.x && y >= -margin.y && y < height_ + margin.y))
    return std::nullopt;
  return Vec2{x, y};
}

inline std::optional<CameraImportance> Camera::importance_of(Vec3 p_lens, Vec3 w,
                                                             Vec2 margin) const {
  const auto raster = raster_of_ray(p_lens, w, margin);
  if (!raster) return std::nullopt;
  CameraImportance r;
  r.raster = *raster;
  const double c = dot(normalize(w), forward_);
  r.cos_theta = c;
  r.importance = 1.0 / (image_area_ * lens_area_ * c * c * c * c);
  r.pdf_direction = 1.0 / (image_area_ * c * c * c);
  return r;
}

inline std::optional<CameraWiSample> Camera::sample_wi(Vec3 p, Vec2 u, Vec2 margin) const {
  if (!supports_importance()) return std::nullopt;
  CameraWiSample s;
  s.p_lens = lens_point(u);
  const Vec3 d = s.p_lens - p;
  s.distance = length(d);
  if (!(s.distance > 0.0)) return std::nullopt;
  s.wi = d / s.distance;
  const auto c = importance_of(s.p_lens, -s.wi, margin);
  if (!c) return std::nullopt;
  s.camera = *c;
  s.lens_area = lens_area_;
  return s;
}

}  // namespace ruleta::render
