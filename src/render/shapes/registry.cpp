// The shapes by name: one line each.
#include "render/shapes/bilinear_patch.h"
#include "render/shapes/cylinder.h"
#include "render/shapes/disk.h"
#include "render/shapes/loop_subdivision.h"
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
          {"disk", create_disk, "an annulus sector at 'height' (double-precision intersection)"},
          {"cylinder", create_cylinder, "an open tube from 'zmin' to 'zmax' (double precision)"},
          {"loopsubdiv", create_loop_subdivision, "a Loop subdivision surface, as triangles"},
          {"bilinearmesh", create_bilinear_mesh,
           "bilinear patches (double-precision intersection)"},
      },
      {"curve"});
  return registry;
}

}  // namespace ruleta::render
