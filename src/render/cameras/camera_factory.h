// Cameras by name (pbrt-v4's `Camera "type" …`). A factory reads its parameters from the
// context; the scene builder then reports every parameter it did not read, at its location.
//
// Adding a camera: its factory `create_<name>_camera` in one file of this folder, one line in
// registry.cpp, and its test (docs/architecture.md, "Adding a plugin"). docs/cameras.md
// describes the models and their parameters.
#pragma once

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/cameras/camera.h"
#include "render/plugin_registry.h"
#include "render/transform.h"

namespace ruleta::render {

struct CameraContext {
  const io::ParamSet& params;
  const io::SourceLocation& loc;  // the Camera directive
  const Transform& world_from_camera;
  int width, height;  // the film's resolution
  const io::Diagnostics& diag;
};

using CameraFactory = Camera (*)(const CameraContext&);

// perspective and orthographic; pbrt-v4's realistic and spherical cameras are rendered as a
// perspective camera (unsupported).
const PluginRegistry<CameraFactory>& camera_registry();

// The parameters every pbrt-v4 projective camera reads, with pbrt-v4's defaults (CameraBase and
// ProjectiveCamera): "shutteropen" 0 and "shutterclose" 1 (their difference is the exposure
// time; it must be positive), "lensradius" 0, "focaldistance" 1e6, "frameaspectratio" W/H and
// "screenwindow" (four numbers x0 x1 y0 y1; default from the frame aspect ratio). Impossible
// values are ParseErrors at the parameter; a lens or (orthographic) screen window beyond the
// traceable range is one at the directive.
CameraModel projective_camera_model(const CameraContext& ctx, Projection projection);

}  // namespace ruleta::render
