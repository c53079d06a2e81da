#include "render/cameras/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/matrix3.h"

namespace ruleta::render {

namespace {
// Inverse of an affine transform (3×3 block by the adjugate; translation −A⁻¹t).
Transform inverse(const Transform& t) {
  const auto& m = t.m;
  const double det = t.determinant();
  if (!(std::abs(det) > 0.0)) throw std::invalid_argument("camera transform is singular");
  Transform r;
  auto& o = r.m;
  o[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  o[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  o[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  o[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
  o[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  o[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  o[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
  o[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  o[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  for (int i = 0; i < 3; ++i)
    o[i][3] = -(o[i][0] * m[0][3] + o[i][1] * m[1][3] + o[i][2] * m[2][3]);
  return r;
}

CameraModel pinhole(double fov_degrees) {
  CameraModel m;
  m.fov_degrees = fov_degrees;
  return m;
}
}  // namespace

ScreenWindow default_screen_window(double frame_aspect_ratio) {
  const double a = frame_aspect_ratio;
  if (a > 1.0) return {-a, a, -1.0, 1.0};
  return {-1.0, 1.0, -1.0 / a, 1.0 / a};
}

Camera::Camera(const Transform& world_from_camera, int width, int height, double fov_degrees)
    : Camera(world_from_camera, width, height, pinhole(fov_degrees)) {}

Camera::Camera(const Transform& world_from_camera, int width, int height, const CameraModel& model)
    : world_from_camera_(world_from_camera),
      camera_from_world_(inverse(world_from_camera)),
      width_(width),
      height_(height),
      projection_(model.projection) {
  if (width < 1 || height < 1) throw std::invalid_argument("resolution must be positive");
  const bool perspective = projection_ == Projection::perspective;
  if (perspective && !(model.fov_degrees > 0.0 && model.fov_degrees < 180.0))
    throw std::invalid_argument("fov must lie in (0, 180)");
  if (!(model.lens_radius >= 0.0 && std::isfinite(model.lens_radius)))
    throw std::invalid_argument("the lens radius must be finite and at least 0");
  if (!(model.focal_distance > 0.0 && std::isfinite(model.focal_distance)))
    throw std::invalid_argument("the focal distance must be finite and positive");
  exposure_time_ = model.shutter_close - model.shutter_open;
  if (!(exposure_time_ > 0.0 && std::isfinite(exposure_time_)))
    throw std::invalid_argument("the shutter times imply that the shutter does not open");
  const ScreenWindow s =
      model.screen ? *model.screen : default_screen_window(double(width) / double(height));
  for (double v : {s.x0, s.x1, s.y0, s.y1})
    if (!std::isfinite(v)) throw std::invalid_argument("the screen window is not finite");
  if (s.x0 == s.x1 || s.y0 == s.y1) throw std::invalid_argument("the screen window is empty");
  sx0_ = s.x0, sx1_ = s.x1, sy0_ = s.y0, sy1_ = s.y1;
  tan_half_ = perspective ? std::tan(model.fov_degrees * kPi / 360.0) : 1.0;
  image_area_ = std::abs((sx1_ - sx0_) * (sy1_ - sy0_) * tan_half_ * tan_half_);
  // W_e = 1/(A L cos⁴θ) must stay finite (light tracing, BDPT).
  if (perspective && !(image_area_ >= 1e-200 && image_area_ <= 1e200))
    throw std::invalid_argument(
        "the image spans too small or too large a field of view (fov, screenwindow)");
  x0_ = sx0_ * tan_half_, kx_ = (sx1_ - sx0_) * tan_half_ / width_;
  y0_ = sy1_ * tan_half_, ky_ = (sy1_ - sy0_) * tan_half_ / height_;
  lens_radius_ = model.lens_radius;
  focal_distance_ = model.focal_distance;
  lens_area_ = lens_radius_ > 0.0 ? kPi * lens_radius_ * lens_radius_ : 1.0;
  pinhole_perspective_ = perspective && lens_radius_ == 0.0;
  origin_ = world_from_camera_.point({0, 0, 0});
  forward_ = normalize(world_from_camera_.vector({0, 0, 1}));
  find_minimum_differentials();
}

double Camera::importance(Vec3 p_lens, Vec3 w, Vec2 margin) const {
  const auto r = importance_of(p_lens, w, margin);
  return r ? r->importance : 0.0;
}

double Camera::pdf_direction(Vec3 p_lens, Vec3 w, Vec2 margin) const {
  const auto r = importance_of(p_lens, w, margin);
  return r ? r->pdf_direction : 0.0;
}

double Camera::pdf_wi(Vec3 p, Vec3 wi) const {
  if (!has_lens() || !supports_importance()) return 0.0;
  // Where the ray (p, wi) meets the lens plane z = 0 (camera space).
  const Vec3 pc = camera_from_world_.point(p), dc = camera_from_world_.vector(wi);
  if (!(std::abs(dc.z) > 0.0)) return 0.0;
  const double t = -pc.z / dc.z;
  if (!(t > 0.0)) return 0.0;
  const Vec3 q = pc + dc * t;
  if (!(q.x * q.x + q.y * q.y <= lens_radius_ * lens_radius_)) return 0.0;
  const Vec3 on_lens = world_from_camera_.point({q.x, q.y, 0.0});
  const double d2 = length_squared(on_lens - p);
  return d2 / (std::abs(dot(wi, forward_)) * lens_area_);
}

void Camera::find_minimum_differentials() {
  if (projection_ == Projection::orthographic) {
    // One pixel moves the ray's origin by the raster step and leaves its direction alone.
    min_pos_dx_ = {kx_, 0.0, 0.0};
    min_pos_dy_ = {0.0, -ky_, 0.0};
    min_dir_dx_ = min_dir_dy_ = {0.0, 0.0, 0.0};
    return;
  }
  // Perspective: rays through n points along the image diagonal, at the lens centre, against
  // rays one pixel to the right and one pixel down; the direction offsets are measured in the
  // frame of the camera-space ray. (pbrt-v4 measures them in the frame of the ray in its
  // rendering space, whose axes are the world's, and applies them in camera space: its
  // differentials turn about the ray with the camera's orientation in the world. In camera
  // space they do not; both agree for a camera aligned with the world axes.)
  const Vec3 far{kInfinity, kInfinity, kInfinity};
  min_pos_dx_ = min_pos_dy_ = min_dir_dx_ = min_dir_dy_ = far;
  constexpr int n = 512;
  for (int i = 0; i < n; ++i) {
    const Vec2 r{double(i) / (n - 1) * width_, double(i) / (n - 1) * height_};
    const Ray ray = generate_ray(r), rx = generate_ray({r.x + 1.0, r.y}),
              ry = generate_ray({r.x, r.y + 1.0});
    const Vec3 dox = camera_from_world_.vector(rx.o - ray.o),
               doy = camera_from_world_.vector(ry.o - ray.o);
    if (length(dox) < length(min_pos_dx_)) min_pos_dx_ = dox;
    if (length(doy) < length(min_pos_dy_)) min_pos_dy_ = doy;
    const Vec3 d = normalize(camera_from_world_.vector(ray.d));
    const Frame f = Frame::from_normal(d);
    const Vec3 df = f.to_local(d);
    const Vec3 dxf = normalize(f.to_local(camera_from_world_.vector(rx.d))) - df,
               dyf = normalize(f.to_local(camera_from_world_.vector(ry.d))) - df;
    if (length(dxf) < length(min_dir_dx_)) min_dir_dx_ = dxf;
    if (length(dyf) < length(min_dir_dy_)) min_dir_dy_ = dyf;
  }
}

PositionDifferentials Camera::approximate_dp_dxy(Vec3 p, Vec3 n, int samples_per_pixel) const {
  // The tangent plane at p in a camera frame rotated so that p lies on +z ("down z"): there the
  // differential rays leave the origin (offset by the position differential) along +z (offset by
  // the direction differential), and meet the plane n·x = n·p.
  const Vec3 pc = camera_from_world_.point(p);
  const double distance = length(pc);
  if (!(distance > 0.0)) return {};
  const Mat3 down_z = rotate_from_to(pc / distance, {0.0, 0.0, 1.0});
  const Vec3 pz = down_z * pc;
  const Vec3 nz = down_z * world_from_camera_.transpose_vector(n);  // normals: inverse transpose
  const double plane = nz.z * pz.z;
  const Mat3 back = down_z.transposed();
  const double scale = std::max(0.125, 1.0 / std::sqrt(double(std::max(1, samples_per_pixel))));
  auto offset = [&](Vec3 o, Vec3 d) {
    const double t = -(dot(nz, o) - plane) / dot(nz, d);
    return world_from_camera_.vector(back * (o + d * t - pz)) * scale;
  };
  PositionDifferentials r{offset(min_pos_dx_, Vec3{0, 0, 1} + min_dir_dx_),
                          offset(min_pos_dy_, Vec3{0, 0, 1} + min_dir_dy_)};
  const auto finite = [](Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  if (!finite(r.dpdx) || !finite(r.dpdy)) return {};
  return r;
}

}  // namespace ruleta::render
