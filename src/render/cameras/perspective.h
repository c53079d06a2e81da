// pbrt-v4's `perspective` camera: a pinhole, or a thin lens, behind a screen window.
//   "fov"  degrees, default 90: the angle screen [−1, 1] spans — with the default screen window
//          the shorter image axis; must lie in (0, 180)
// and the projective cameras' "lensradius", "focaldistance", "frameaspectratio",
// "screenwindow", "shutteropen", "shutterclose" (camera_factory.h). The camera emits importance
// for light tracing and BDPT (camera.h).
#pragma once

#include "render/cameras/camera.h"

namespace ruleta::render {

struct CameraContext;
Camera create_perspective_camera(const CameraContext& ctx);

}  // namespace ruleta::render
