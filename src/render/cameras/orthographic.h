// pbrt-v4's `orthographic` camera: parallel rays along the optical axis from the screen window,
// which is the view's extent in camera-space units (default [−W/H, W/H] × [−1, 1] for a wide
// image), with an optional thin lens. Parameters: the projective cameras' "lensradius",
// "focaldistance", "frameaspectratio", "screenwindow", "shutteropen", "shutterclose"
// (camera_factory.h). pbrt-v4 defines no importance for it, so light tracing and BDPT refuse it
// (camera_connection.h); path and randomwalk render it.
#pragma once

#include "render/cameras/camera.h"

namespace ruleta::render {

struct CameraContext;
Camera create_orthographic_camera(const CameraContext& ctx);

}  // namespace ruleta::render
