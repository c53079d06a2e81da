// Shapes by name (pbrt-v4's `Shape "type" …`). A factory reads its parameters, adds its
// geometry to the scene's accelerator and, inside an `AreaLightSource "diffuse"` block, one
// DiffuseAreaLight per emitting primitive to the scene's lights; the scene builder then
// reports every parameter it did not read, at its location. The builder reads "alpha",
// which every shape takes, into the context.
//
// Adding a shape: its geometry, its sampling and `create_<name>` in one file of this folder,
// one line in registry.cpp, and its test (docs/architecture.md, "Adding a plugin").
#pragma once

#include <optional>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/scene_description.h"
#include "render/bsdf.h"
#include "render/lights/diffuse_area.h"
#include "render/plugin_registry.h"

namespace ruleta::render {

struct Scene;

struct ShapeContext {
  const io::ShapeDescription& shape;  // type, parameters, object_to_world, orientation, location
  const Material* material;
  std::optional<AreaEmission> emission;  // set inside an AreaLightSource block
  const io::Diagnostics& diag;
  Scene& scene;
  // The shape's "alpha" (render/alpha.h): nullptr when opaque. A factory stores it in its shape
  // for the accelerator (TriangleMeshShape::alpha, SphereShape::alpha, AnalyticShape::alpha)
  // and gives it to its
  // emitters (DiffuseAreaLight::set_alpha).
  const FloatTexture* alpha;
  // −1: the shape is in world space (object_to_world maps to the world); otherwise the Accel
  // object (accel.h, "Instancing") a triangle mesh goes into, object_to_world mapping to the
  // object's space. Only the triangle meshes (`trianglemesh`, `plymesh`, `loopsubdiv`) are built
  // into objects.
  int object = -1;
};

using ShapeFactory = void (*)(const ShapeContext&);

// sphere, trianglemesh, plymesh, disk, cylinder, loopsubdiv; pbrt-v4's other shapes
// (bilinearmesh, curve) are skipped (unsupported).
const PluginRegistry<ShapeFactory>& shape_registry();

}  // namespace ruleta::render
