#include "io/pbrt/shape_list.h"

namespace ruleta::io {

namespace {

int resolve_material(const PendingShape& p, const SceneDescription& scene) {
  if (p.material_name.empty()) return p.shape.material;
  const auto it = scene.named_materials.find(p.material_name);
  if (it == scene.named_materials.end())
    throw ParseError(p.material_loc,
                     "named material '" + quote_for_message(p.material_name) + "' is not defined");
  return it->second;
}

}  // namespace

void ShapeList::add(PendingShape shape) { items_.push_back(std::move(shape)); }

void ShapeList::begin_prototype(const std::string& name, const SourceLocation& loc) {
  if (const auto it = prototypes_.find(name); it != prototypes_.end())
    throw ParseError(loc, "object '" + quote_for_message(name) + "' redefined (first at " +
                              it->second.loc.str() + ")");
  prototypes_[name] = Prototype{{}, loc, int(prototypes_.size())};
}

void ShapeList::add_to_prototype(const std::string& name, PendingShape shape) {
  prototypes_[name].shapes.push_back(std::move(shape));
}

void ShapeList::instance(const std::string& name, const Matrix4& world_from_instance,
                         const SourceLocation& loc) {
  items_.push_back(InstanceUse{name, world_from_instance, loc});
}

void ShapeList::resolve_into(SceneDescription& scene) {
  std::size_t instanced = 0;
  for (const auto& item : items_) {
    const auto* use = std::get_if<InstanceUse>(&item);
    if (!use) continue;
    const auto it = prototypes_.find(use->name);
    if (it == prototypes_.end())
      throw ParseError(use->loc, "object '" + quote_for_message(use->name) + "' is not defined");
    instanced += it->second.shapes.size();
    if (instanced > kMaxInstancedShapes)
      throw ParseError(use->loc, "object instancing makes more than " +
                                     std::to_string(kMaxInstancedShapes) + " shapes");
  }
  scene.objects.resize(prototypes_.size());
  for (auto& [name, proto] : prototypes_) {
    ObjectDescription& o = scene.objects[std::size_t(proto.index)];
    o.name = name;
    o.loc = proto.loc;
    for (PendingShape& p : proto.shapes) {
      p.shape.material = resolve_material(p, scene);
      o.shapes.push_back(std::move(p.shape));
    }
  }
  for (auto& item : items_) {
    if (auto* p = std::get_if<PendingShape>(&item)) {
      p->shape.material = resolve_material(*p, scene);
      scene.shapes.push_back(std::move(p->shape));
      continue;
    }
    const InstanceUse& use = std::get<InstanceUse>(item);
    scene.instances.push_back(
        {prototypes_.find(use.name)->second.index, use.world_from_instance, use.loc});
  }
}

}  // namespace ruleta::io
