// Materials by name (pbrt-v4's `Material "type" …` and MakeNamedMaterial's "string type"). A
// factory reads its parameters from the context; the scene builder then reports every
// parameter it did not read, at its location.
//
// Adding a material: its class and `create_<name>_material` in one file of this folder, one line
// in registry.cpp, and its test (docs/architecture.md, "Adding a plugin").
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/material.h"
#include "render/plugin_registry.h"
#include "render/textures/texture_inputs.h"

namespace ruleta::render {

struct MaterialContext {
  const io::ParamSet& params;
  const io::SourceLocation& loc;  // the Material or MakeNamedMaterial directive
  const std::string& what;        // "material 'name'", for messages
  const io::Diagnostics& diag;
  TextureInputs& textures;  // named textures, constants, and the footprint textures filter over
  // The materials made before this one (for `mix`): by name, nullptr when there is none.
  std::function<const Material*(const std::string&)> named_material = {};
  std::function<std::vector<std::string>()> material_names = {};
};

using MaterialFactory = std::unique_ptr<Material> (*)(const MaterialContext&);

// The materials of registry.cpp; pbrt-v4's other materials are rendered with a
// diffuse stand-in (unsupported).
const PluginRegistry<MaterialFactory>& material_registry();

}  // namespace ruleta::render
