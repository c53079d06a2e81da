// The shapes of a scene in file order, as the parser collects them: shapes of their own,
// object prototypes (ObjectBegin … ObjectEnd) and their uses (ObjectInstance), resolved at the
// end of the file into SceneDescription's shapes, objects and instances (an instance refers to
// its object by index; nothing is copied). Named materials are resolved then too, so a
// NamedMaterial may precede its MakeNamedMaterial as in pbrt-v4.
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
  // More instanced shapes than this (the sum over instances of their object's shape count) is
  // an error: hostile input stays finite for consumers that place shapes per instance.
  static constexpr std::size_t kMaxInstancedShapes = 2'000'000;

  void add(PendingShape shape);
  // ObjectBegin: throws ParseError when `name` is already defined.
  void begin_prototype(const std::string& name, const SourceLocation& loc);
  void add_to_prototype(const std::string& name, PendingShape shape);
  // ObjectInstance (the prototype may be defined later).
  void instance(const std::string& name, const Matrix4& world_from_instance,
                const SourceLocation& loc);

  // Moves the shapes to scene.shapes and the objects and instances to scene.objects and
  // scene.instances, every material resolved; throws ParseError for an undefined object or
  // named material, or when the instances hold more than kMaxInstancedShapes shapes.
  void resolve_into(SceneDescription& scene);

 private:
  struct InstanceUse {
    std::string name;
    Matrix4 world_from_instance;
    SourceLocation loc;
  };
  std::vector<std::variant<PendingShape, InstanceUse>> items_;
  struct Prototype {
    std::vector<PendingShape> shapes;
    SourceLocation loc;
    int index;  // definition order
  };
  std::map<std::string, Prototype> prototypes_;
};

}  // namespace ruleta::io
