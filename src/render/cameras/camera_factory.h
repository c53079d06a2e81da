// Cameras by name (pbrt-v4's `Camera "type" …`). A factory reads its parameters from the
// context; the scene builder then reports every parameter it did not read, at its location.
//
// Adding a camera: its class and `create_<name>_camera` in one file of this folder, one line in
// registry.cpp, and its test (docs/architecture.md, "Adding a plugin").
#pragma once

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/cameras/perspective.h"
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

using CameraFactory = PerspectiveCamera (*)(const CameraContext&);

// perspective; pbrt-v4's orthographic, realistic and spherical cameras are rendered as a
// perspective camera (unsupported).
const PluginRegistry<CameraFactory>& camera_registry();

}  // namespace ruleta::render
