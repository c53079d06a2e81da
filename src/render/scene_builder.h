// build_scene: a pbrt-v4 SceneDescription (what the file says) → a Scene (what the renderer
// draws). Each directive goes to the factory its type names in its kind's registry
// (plugin_registry.h: materials/, shapes/, lights/, cameras/, filters/, integrators/), which
// reads its parameters with pbrt-v4's defaults; every parameter no factory read is then reported
// at its location. A type pbrt-v4 knows but Ruleta does not implement gets a stand-in and an
// "unsupported" diagnostic (io::Diagnostics); any other type name is a ParseError naming the
// closest known one. Errors in the input (a bad mesh, an impossible value) throw ParseError at
// the directive or parameter.
//
// The kinds without a registry yet are checked against pbrt-v4's names here: films ("rgb"),
// samplers (Ruleta samples independently), accelerators (always Embree), textures and media
// (unsupported), and `Option` names.
#pragma once

#include <memory>
#include <optional>
#include <utility>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/scene_description.h"
#include "render/scene.h"

namespace ruleta::render {

struct BuildOptions {
  std::optional<std::pair<int, int>> resolution;  // overrides the Film's
  io::Diagnostics diag;
};

std::unique_ptr<Scene> build_scene(const io::SceneDescription& description,
                                   const BuildOptions& options);

}  // namespace ruleta::render
