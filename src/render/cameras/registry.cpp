// The cameras by name: one line each.
#include "render/cameras/camera_factory.h"
#include "render/cameras/orthographic.h"
#include "render/cameras/perspective.h"

namespace ruleta::render {

const PluginRegistry<CameraFactory>& camera_registry() {
  static const PluginRegistry<CameraFactory> registry(
      "camera",
      {{"perspective", create_perspective_camera,
        "pinhole or thin-lens camera of a field of view 'fov'"},
       {"orthographic", create_orthographic_camera,
        "parallel projection of the screen window, pinhole or thin lens"}},
      {"realistic", "spherical"});
  return registry;
}

}  // namespace ruleta::render
