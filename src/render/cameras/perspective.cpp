#include "render/cameras/perspective.h"

#include "render/cameras/camera_factory.h"

namespace ruleta::render {

Camera create_perspective_camera(const CameraContext& ctx) {
  CameraModel m = projective_camera_model(ctx, Projection::perspective);
  m.fov_degrees = ctx.params.get_float("fov", 90.0);
  if (!(m.fov_degrees > 0.0 && m.fov_degrees < 180.0))
    throw io::ParseError(ctx.params.find("fov")->loc, "fov must lie in (0, 180)");
  return Camera(ctx.world_from_camera, ctx.width, ctx.height, m);
}

}  // namespace ruleta::render
