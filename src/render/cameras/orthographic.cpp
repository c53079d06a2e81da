#include "render/cameras/orthographic.h"

#include "render/cameras/camera_factory.h"

namespace ruleta::render {

Camera create_orthographic_camera(const CameraContext& ctx) {
  return Camera(ctx.world_from_camera, ctx.width, ctx.height,
                projective_camera_model(ctx, Projection::orthographic));
}

}  // namespace ruleta::render
