// Lights by name (pbrt-v4's `LightSource "type" …`). A factory reads its parameters from the
// context; the scene builder then reports every parameter it did not read, at its location.
// Area lights (`AreaLightSource "diffuse"`) belong to shapes: shapes/shape_factory.h.
//
// Adding a light: its class and `create_<name>_light` in one file of this folder, one line in
// registry.cpp, and its test (docs/architecture.md, "Adding a plugin").
#pragma once

#include <memory>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/light.h"
#include "render/plugin_registry.h"
#include "render/transform.h"

namespace ruleta::render {

struct LightContext {
  const io::ParamSet& params;
  const io::SourceLocation& loc;  // the LightSource directive
  const Transform& light_to_world;
  const io::Diagnostics& diag;
};

using LightFactory = std::unique_ptr<Light> (*)(const LightContext&);

// point, distant, infinite; pbrt-v4's spot, goniometric and projection lights are skipped
// (unsupported).
const PluginRegistry<LightFactory>& light_registry();

// "scale" (default 1); a "power" is unsupported (pbrt-v4 normalises the light to it).
double light_scale_param(const LightContext& ctx);

}  // namespace ruleta::render
