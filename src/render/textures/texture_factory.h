// Textures by name (pbrt-v4's `Texture "name" "float"|"spectrum" "class" …`). Each class has a
// float and a spectrum factory (either may be null: pbrt-v4's `directionmix` is spectrum-only
// … none here); a factory reads its parameters from the context, and the scene builder reports
// every parameter it did not read, at its location.
//
// Adding a texture: its classes and `create_<name>_{float,spectrum}_texture` in one file of this
// folder, one line in registry.cpp, and its test (docs/architecture.md, "Adding a plugin").
#pragma once

#include <memory>
#include <string>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/plugin_registry.h"
#include "render/textures/image_file.h"
#include "render/textures/texture.h"
#include "render/textures/texture_inputs.h"
#include "render/transform.h"

namespace ruleta::render {

struct TextureContext {
  const io::ParamSet& params;
  const io::SourceLocation& loc;  // the Texture directive
  const std::string& what;        // "texture 'name'", for messages
  const io::Diagnostics& diag;
  TextureInputs& inputs;                // textures named before this one, and constants
  const Transform& texture_from_world;  // the inverse of the directive's CTM
  ImageCache& images;
};

struct TextureFactory {
  std::unique_ptr<FloatTexture> (*make_float)(const TextureContext&) = nullptr;
  std::unique_ptr<SpectrumTexture> (*make_spectrum)(const TextureContext&) = nullptr;
};

const PluginRegistry<TextureFactory>& texture_registry();

}  // namespace ruleta::render
