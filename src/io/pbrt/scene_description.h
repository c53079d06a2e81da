// SceneDescription: what a pbrt-v4 scene file says, with pbrt-v4's graphics-state semantics
// already applied, and nothing built yet. The renderer's scene builder turns it into
// geometry, materials and lights.
//
// What the parser has done for you:
// - Transforms are composed. Every shape, light, texture and medium carries the current
//   transformation matrix (CTM) of its directive as `object_to_world` (pbrt's
//   render-from-object with render space = world space). The camera carries
//   `camera_from_world` (the CTM at `Camera`) and its inverse.
// - Attribute blocks are resolved: each shape has its material (an index into `materials`),
//   its area light (an index into `area_lights`, or −1), and its ReverseOrientation flag as
//   they were where the shape appeared. `Attribute "shape"|"light"|"material"|"texture"`
//   defaults are merged into the parameter lists (marked, so never reported as unused).
// - Named materials are resolved at the end of the file, so `NamedMaterial` may precede its
//   `MakeNamedMaterial` as in pbrt-v4; an undefined name is a ParseError at the NamedMaterial.
// - Object instancing is kept: the shapes between `ObjectBegin "name"` and `ObjectEnd` form
//   one ObjectDescription (their object_to_world is the CTM at the shape, in the object's
//   space; `instance` is the object's name), and every `ObjectInstance "name"` is one
//   InstanceDescription with the CTM at the directive (world_from_instance), so an instance
//   costs O(1) whatever its object holds. An instance's shape lies at
//   world_from_instance · object_to_world. An undefined object name is a ParseError at the
//   ObjectInstance (also when the ObjectBegin comes later; pbrt-v4 resolves names at the end
//   too). Area lights inside an object are dropped with an unsupported finding, as pbrt-v4
//   does ("area lights not supported with object instancing").
// - Entities keep their parameters un-interpreted (ParamSet) except where the parser needs
//   them: MakeNamedMaterial's "string type" becomes MaterialDescription::type.
//
// What is left to the builder: interpreting parameters (with defaults), loading meshes
// (see shape_mesh.h and ply.h), orientation rules (pbrt flips a triangle's geometric normal
// when reverse_orientation XOR object_to_world.swaps_handedness(), unless "N" is given),
// and calling ParamSet::report_unused() on what it built.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/matrix4.h"
#include "io/pbrt/param_set.h"

namespace ruleta::io {

// A directive with a type name and parameters: `Film "rgb" ...`, `Sampler "sobol" ...`.
// `loc` is unknown (line 0) when the directive was absent and the entry holds pbrt-v4's
// default type with no parameters.
struct Entity {
  std::string type;
  ParamSet params;
  SourceLocation loc;
  bool specified() const { return loc.known(); }
};

struct CameraDescription : Entity {
  Matrix4 camera_from_world = Matrix4::identity();  // the CTM at `Camera`
  Matrix4 world_from_camera = Matrix4::identity();  // its inverse (also the "camera" system)
  std::string medium;                               // outside medium name ("" = none)
};

struct MaterialDescription {
  std::string name;  // "" for an anonymous `Material` (and for the default material 0)
  std::string type;  // "diffuse", "conductor", ... ("" when MakeNamedMaterial lacks it)
  ParamSet params;
  SourceLocation loc;
};

struct TextureDescription {
  std::string name;
  std::string value_type;  // "float" or "spectrum"
  std::string type;        // texture class: "imagemap", "checkerboard", "scale", ...
  ParamSet params;
  Matrix4 object_to_world = Matrix4::identity();
  SourceLocation loc;
};

// One AreaLightSource directive; shared by all shapes that follow it in its attribute block.
struct AreaLightDescription {
  std::string type;  // "diffuse"
  ParamSet params;
  SourceLocation loc;
};

struct ShapeDescription {
  std::string type;  // "trianglemesh", "plymesh", "sphere", ...
  ParamSet params;
  Matrix4 object_to_world = Matrix4::identity();
  bool reverse_orientation = false;
  int material = 0;     // index into SceneDescription::materials (always valid)
  int area_light = -1;  // index into SceneDescription::area_lights, or −1
  std::string inside_medium, outside_medium;  // MediumInterface names ("" = none)
  std::string instance;                       // prototype name when made by ObjectInstance
  SourceLocation loc;
};

// ObjectBegin "name" … ObjectEnd.
struct ObjectDescription {
  std::string name;
  std::vector<ShapeDescription> shapes;  // object space (object_to_world = CTM at the shape)
  SourceLocation loc;                    // of the ObjectBegin
};

// ObjectInstance "name".
struct InstanceDescription {
  int object = 0;  // index into SceneDescription::objects (always valid)
  Matrix4 world_from_instance = Matrix4::identity();
  SourceLocation loc;
};

struct LightDescription {
  std::string type;  // "point", "distant", "infinite", "spot", ...
  ParamSet params;
  Matrix4 light_to_world = Matrix4::identity();
  std::string medium;  // outside medium name
  SourceLocation loc;
};

struct MediumDescription {  // parsed and stored; Ruleta does not render media
  std::string name;
  ParamSet params;
  Matrix4 object_to_world = Matrix4::identity();
  SourceLocation loc;
};

struct OptionDescription {  // `Option "name" value`
  std::string name, value;
  SourceLocation loc;
};

struct SceneDescription {
  // Rendering options, with pbrt-v4's default types when absent.
  CameraDescription camera;          // default "perspective"
  Entity film;                       // default "rgb"
  Entity sampler;                    // default "zsobol"
  Entity filter;                     // default "gaussian"
  Entity integrator;                 // default "volpath"
  Entity accelerator;                // default "bvh"
  std::string color_space = "srgb";  // the last ColorSpace directive
  std::vector<OptionDescription> options;

  // materials[0] is pbrt-v4's default material: anonymous "diffuse", no parameters.
  std::vector<MaterialDescription> materials;
  std::map<std::string, int> named_materials;  // name -> index into materials
  std::vector<TextureDescription> textures;    // in file order
  std::vector<AreaLightDescription> area_lights;
  std::vector<ShapeDescription> shapes;        // file order, outside objects
  std::vector<ObjectDescription> objects;      // in the order of their ObjectBegin
  std::vector<InstanceDescription> instances;  // in file order
  std::vector<LightDescription> lights;
  std::vector<MediumDescription> media;
  std::map<std::string, Matrix4> named_coordinate_systems;  // incl. "camera", "world"

  std::string main_file;   // the top-level file (or virtual name)
  std::string search_dir;  // folder relative file names resolve against

  // The texture of that name and value type ("float" or "spectrum"), or nullptr.
  const TextureDescription* find_texture(const std::string& name,
                                         const std::string& value_type) const;
};

}  // namespace ruleta::io
