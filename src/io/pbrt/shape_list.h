// The shapes of a scene in file order, as the parser collects them: shapes of their own, and
// uses of object prototypes (ObjectBegin … ObjectEnd, then ObjectInstance) that are flattened
// at the end of the file — every use appends copies of the prototype's shapes with
// object_to_world = (CTM at ObjectInstance) · (CTM at the shape), sharing their parameter
// values. Named materials are resolved then too, so a NamedMaterial may precede its
// MakeNamedMaterial as in pbrt-v4.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/matrix4.h"
#include "io/pbrt/scene_description.h"

namespace ruleta::io {

struct PendingShape {
  ShapeDescription shape;
  std::string material_name;  // "" = shape.material is final
  SourceLocation material_loc;
};

class ShapeList {
 public:
  // More shapes than this made by ObjectInstance is an error (hostile input stays finite).
  static constexpr std::size_t kMaxInstancedShapes = 2'000'000;

  void add(PendingShape shape);
  // ObjectBegin: throws ParseError when `name` is already defined.
  void begin_prototype(const std::string& name, const SourceLocation& loc);
  void add_to_prototype(const std::string& name, PendingShape shape);
  // ObjectInstance (the prototype may be defined later).
  void instance(const std::string& name, const Matrix4& world_from_instance,
                const SourceLocation& loc);

  // Appends every shape, prototypes copied in place, to scene.shapes with its material
  // resolved; throws ParseError for an undefined object or named material, or when instancing
  // would make more than kMaxInstancedShapes shapes (counted before anything is copied).
  void flatten_into(SceneDescription& scene);

 private:
  struct InstanceUse {
    std::string name;
    Matrix4 world_from_instance;
    SourceLocation loc;
  };
  std::vector<std::variant<PendingShape, InstanceUse>> items_;
  std::map<std::string, std::vector<PendingShape>> prototypes_;
  std::map<std::string, SourceLocation> prototype_locs_;
};

}  // namespace ruleta::io
