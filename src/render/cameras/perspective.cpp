#include "render/cameras/perspective.h"

#include <cmath>
#include <stdexcept>

#include "render/cameras/camera_factory.h"
#include "render/factory_support.h"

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
}  // namespace

PerspectiveCamera::PerspectiveCamera(const Transform& world_from_camera, int width, int height,
                                     double fov_degrees)
    : world_from_camera_(world_from_camera),
      camera_from_world_(inverse(world_from_camera)),
      width_(width),
      height_(height) {
  if (width < 1 || height < 1) throw std::invalid_argument("camera: resolution must be positive");
  if (!(fov_degrees > 0.0 && fov_degrees < 180.0))
    throw std::invalid_argument("camera: fov must lie in (0, 180)");
  tan_half_ = std::tan(fov_degrees * kPi / 360.0);
  const double aspect = double(width) / double(height);
  if (aspect >= 1.0) {
    sx0_ = -aspect, sx1_ = aspect, sy0_ = -1.0, sy1_ = 1.0;
  } else {
    sx0_ = -1.0, sx1_ = 1.0, sy0_ = -1.0 / aspect, sy1_ = 1.0 / aspect;
  }
  image_area_ = (sx1_ - sx0_) * (sy1_ - sy0_) * tan_half_ * tan_half_;
  x0_ = sx0_ * tan_half_, kx_ = (sx1_ - sx0_) * tan_half_ / width_;
  y0_ = sy1_ * tan_half_, ky_ = (sy1_ - sy0_) * tan_half_ / height_;
  origin_ = world_from_camera_.point({0, 0, 0});
  forward_ = normalize(world_from_camera_.vector({0, 0, 1}));
}

std::optional<Vec2> PerspectiveCamera::raster_of_direction(Vec3 w, Vec2 margin) const {
  const Vec3 d = camera_from_world_.vector(w);
  if (!(d.z > 0.0)) return std::nullopt;
  const double sx = d.x / (d.z * tan_half_), sy = d.y / (d.z * tan_half_);
  const double x = (sx - sx0_) / (sx1_ - sx0_) * width_, y = (sy1_ - sy) / (sy1_ - sy0_) * height_;
  if (!(x >= -margin.x && x < width_ + margin.x && y >= -margin.y && y < height_ + margin.y))
    return std::nullopt;
  return Vec2{x, y};
}

double PerspectiveCamera::importance(Vec3 w, Vec2 margin) const {
  if (!raster_of_direction(w, margin)) return 0.0;
  const double c = dot(normalize(w), forward_);
  return 1.0 / (image_area_ * c * c * c * c);
}

double PerspectiveCamera::pdf_direction(Vec3 w, Vec2 margin) const {
  if (!raster_of_direction(w, margin)) return 0.0;
  const double c = dot(normalize(w), forward_);
  return 1.0 / (image_area_ * c * c * c);
}

PerspectiveCamera create_perspective_camera(const CameraContext& ctx) {
  const double fov = ctx.params.get_float("fov", 90.0);
  if (!(fov > 0.0 && fov < 180.0)) throw io::ParseError(ctx.loc, "fov must lie in (0, 180)");
  if (ctx.params.get_float("lensradius", 0.0) > 0.0)
    ctx.diag.not_supported(ctx.loc, "depth of field (lensradius) is not supported");
  check_traceable(ctx.world_from_camera.point({0, 0, 0}), ctx.loc, "camera: its position");
  return PerspectiveCamera(ctx.world_from_camera, ctx.width, ctx.height, fov);
}

}  // namespace ruleta::render
