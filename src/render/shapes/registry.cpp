// The shapes by name: one line each.
#include "render/shapes/shape_factory.h"
#include "render/shapes/sphere.h"
#include "render/shapes/triangle_mesh.h"

namespace ruleta::render {

const PluginRegistry<ShapeFactory>& shape_registry() {
  static const PluginRegistry<ShapeFactory> registry(
      "shape",
      {
          {"sphere", create_sphere, "a whole sphere of 'radius' (double-precision intersection)"},
          {"trianglemesh", create_triangle_mesh, "triangles from P, indices, N, uv"},
          {"plymesh", create_triangle_mesh, "triangles and quads from a PLY file"},
      },
      {"bilinearmesh", "curve", "cylinder", "disk", "loopsubdiv"});
  return registry;
}

}  // namespace ruleta::render
