// Graphics-state semantics of the pbrt-v4 parser: transforms, attribute blocks, materials,
// area lights, ReverseOrientation, named coordinate systems, Include, instancing.
#include "io/pbrt/parser.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io_test_util.h"

namespace ruleta::io {
namespace {

SceneDescription parse(const std::string& text, testing::Warnings* w = nullptr) {
  return parse_pbrt_string(text, "s.pbrt", "", w ? w->sink() : WarningSink{});
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

void expect_near(const Matrix4& a, const Matrix4& b, double tol = 1e-12) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a.m[i][j], b.m[i][j], tol) << i << "," << j;
}

TEST(Parser, DefaultsFollowPbrtV4) {
  SceneDescription s = parse("WorldBegin");
  EXPECT_EQ(s.camera.type, "perspective");
  EXPECT_FALSE(s.camera.specified());
  EXPECT_EQ(s.film.type, "rgb");
  EXPECT_EQ(s.sampler.type, "zsobol");
  EXPECT_EQ(s.filter.type, "gaussian");
  EXPECT_EQ(s.integrator.type, "volpath");
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].type, "diffuse");
  EXPECT_TRUE(s.shapes.empty());
}

TEST(Parser, TransformListsColumnsAndReplacesTheCtm) {
  SceneDescription s = parse(
      "Translate 100 0 0\n"
      "Transform [ 1 0 0 0  0 1 0 0  0 0 1 0  4 5 6 1 ]\n"
      "Camera \"perspective\"\nWorldBegin\n"
      "Translate 9 9 9\n"
      "Transform [ 2 0 0 0  0 2 0 0  0 0 2 0  1 2 3 1 ]\n"
      "Shape \"sphere\"\n");
  expect_near(s.camera.camera_from_world, Matrix4::translate(4, 5, 6));
  expect_near(s.camera.world_from_camera, Matrix4::translate(-4, -5, -6));
  expect_near(s.shapes.at(0).object_to_world,
              Matrix4::translate(1, 2, 3) * Matrix4::scale(2, 2, 2));
}

TEST(Parser, ConcatTransformAndFriendsPostMultiply) {
  SceneDescription s = parse(
      "WorldBegin\n"
      "Translate 1 0 0\n"
      "ConcatTransform [ 0 1 0 0  -1 0 0 0  0 0 1 0  0 0 0 1 ]\n"  // +90° about z
      "Scale 2 1 1\n"
      "Shape \"sphere\"\n"
      "Identity\nRotate 90 0 0 1\nTranslate 1 0 0\nShape \"sphere\"\n");
  const Matrix4& m = s.shapes.at(0).object_to_world;
  // p' = T · R · S p: (1,0,0) → S (2,0,0) → R (0,2,0) → T (1,2,0)
  const auto p = m.apply_point({1, 0, 0});
  EXPECT_NEAR(p[0], 1, 1e-12);
  EXPECT_NEAR(p[1], 2, 1e-12);
  EXPECT_NEAR(p[2], 0, 1e-12);
  // Rotate then Translate: the translation happens in the rotated frame.
  const auto q = s.shapes.at(1).object_to_world.apply_point({0, 0, 0});
  EXPECT_NEAR(q[0], 0, 1e-12);
  EXPECT_NEAR(q[1], 1, 1e-12);
}

TEST(Parser, LookAtGivesCameraFromWorld) {
  SceneDescription s =
      parse("LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" 30\nWorldBegin\n");
  // The eye maps to the camera origin, the look point to +z.
  const auto e = s.camera.camera_from_world.apply_point({0, 0, -5});
  const auto l = s.camera.camera_from_world.apply_point({0, 0, 0});
  EXPECT_NEAR(std::abs(e[0]) + std::abs(e[1]) + std::abs(e[2]), 0, 1e-12);
  EXPECT_NEAR(l[2], 5, 1e-12);
  // right = cross(up, dir) = cross(+y, +z) = +x: world +x is camera +x (left-handed camera).
  const auto r = s.camera.world_from_camera.apply_vector({1, 0, 0});
  EXPECT_NEAR(r[0], 1, 1e-12);
  EXPECT_DOUBLE_EQ(s.camera.params.get_float("fov", 90), 30);
  EXPECT_EQ(error_of("LookAt 0 0 0  0 1 0  0 1 0\n")
                .rfind("s.pbrt:1:1: LookAt: the up vector is parallel", 0),
            0u);
}

TEST(Parser, AttributeBlocksRestoreTheGraphicsState) {
  SceneDescription s = parse(
      "WorldBegin\n"
      "Material \"conductor\"\n"
      "Translate 1 0 0\n"
      "AttributeBegin\n"
      "  Translate 0 1 0\n"
      "  Material \"dielectric\"\n"
      "  AreaLightSource \"diffuse\" \"rgb L\" [1 2 3]\n"
      "  ReverseOrientation\n"
      "  Shape \"sphere\"\n"
      "  Shape \"disk\"\n"
      "AttributeEnd\n"
      "Shape \"sphere\"\n"
      "TransformBegin\nTranslate 0 0 5\nTransformEnd\n"
      "Shape \"cylinder\"\n");
  ASSERT_EQ(s.shapes.size(), 4u);
  const auto& in = s.shapes[0];
  const auto& out = s.shapes[2];
  expect_near(in.object_to_world, Matrix4::translate(1, 1, 0));
  expect_near(out.object_to_world, Matrix4::translate(1, 0, 0));
  EXPECT_EQ(s.materials.at(in.material).type, "dielectric");
  EXPECT_EQ(s.materials.at(out.material).type, "conductor");
  EXPECT_TRUE(in.reverse_orientation);
  EXPECT_FALSE(out.reverse_orientation);
  ASSERT_EQ(s.area_lights.size(), 1u);
  EXPECT_EQ(in.area_light, 0);
  EXPECT_EQ(s.shapes[1].area_light, 0);  // the same light for every shape of the block
  EXPECT_EQ(out.area_light, -1);
  EXPECT_EQ(*s.area_lights[0].params.get_rgb("L"), (Double3{1, 2, 3}));
  EXPECT_EQ(s.area_lights[0].loc.str(), "s.pbrt:7:3");
  expect_near(s.shapes[3].object_to_world, Matrix4::translate(1, 0, 0));
}

TEST(Parser, NamedMaterialsResolveAtTheEnd) {
  SceneDescription s = parse(
      "WorldBegin\n"
      "MakeNamedMaterial \"red\" \"string type\" \"diffuse\" \"rgb reflectance\" [.8 0 0]\n"
      "NamedMaterial \"later\"\n"
      "Shape \"sphere\"\n"
      "MakeNamedMaterial \"later\" \"string type\" \"conductor\"\n"
      "NamedMaterial \"red\"\n"
      "Shape \"sphere\"\n"
      "Material \"dielectric\"\n"
      "Shape \"sphere\"\n");
  ASSERT_EQ(s.shapes.size(), 3u);
  EXPECT_EQ(s.materials.at(s.shapes[0].material).name, "later");
  EXPECT_EQ(s.materials.at(s.shapes[0].material).type, "conductor");
  EXPECT_EQ(s.materials.at(s.shapes[1].material).name, "red");
  EXPECT_EQ(*s.materials.at(s.shapes[1].material).params.get_rgb("reflectance"),
            (Double3{.8, 0, 0}));
  EXPECT_EQ(s.materials.at(s.shapes[2].material).name, "");
  EXPECT_EQ(s.materials.at(s.shapes[2].material).type, "dielectric");
  EXPECT_EQ(s.named_materials.size(), 2u);
  EXPECT_EQ(error_of("WorldBegin\nNamedMaterial \"nope\"\nShape \"sphere\"\n")
                .rfind("s.pbrt:2:1: named material 'nope' is not defined", 0),
            0u);
  EXPECT_EQ(error_of("WorldBegin\nMakeNamedMaterial \"a\" \"string type\" \"diffuse\"\n"
                     "MakeNamedMaterial \"a\" \"string type\" \"diffuse\"\n")
                .rfind("s.pbrt:3:1: named material 'a' redefined (first at s.pbrt:2:1)", 0),
            0u);
  EXPECT_EQ(error_of("WorldBegin\nMakeNamedMaterial \"a\" \"rgb reflectance\" [1 1 1]\n")
                .rfind("s.pbrt:2:1: named material 'a' has no \"string type\"", 0),
            0u);
}

TEST(Parser, CoordinateSystemsAndTheCameraSystem) {
  SceneDescription s = parse(
      "Translate 0 0 7\nCoordinateSystem \"pre\"\n"
      "Camera \"perspective\"\n"
      "WorldBegin\n"
      "Translate 3 0 0\nCoordinateSystem \"mine\"\n"
      "Identity\nCoordSysTransform \"mine\"\nShape \"sphere\"\n"
      "CoordSysTransform \"camera\"\nShape \"sphere\"\n"
      "CoordSysTransform \"world\"\nShape \"sphere\"\n");
  ASSERT_EQ(s.shapes.size(), 3u);
  expect_near(s.shapes[0].object_to_world, Matrix4::translate(3, 0, 0));
  // "camera" is world-from-camera: a shape at the camera-space origin sits at the eye.
  expect_near(s.shapes[1].object_to_world, Matrix4::translate(0, 0, -7));
  expect_near(s.shapes[1].object_to_world, s.camera.world_from_camera);
  expect_near(s.shapes[2].object_to_world, Matrix4::identity());
  expect_near(s.named_coordinate_systems.at("pre"), Matrix4::translate(0, 0, 7));
  testing::Warnings w;
  parse("WorldBegin\nCoordSysTransform \"nowhere\"\n", &w);
  EXPECT_TRUE(w.contains("s.pbrt:2:1: warning: unknown coordinate system 'nowhere'"));
}

TEST(Parser, AttributeDefaultsMergeWithoutBeingUnused) {
  SceneDescription s = parse(
      "WorldBegin\nAttribute \"shape\" \"float radius\" 3 \"float alpha\" 1\n"
      "Shape \"sphere\" \"float radius\" 2\nShape \"sphere\"\n");
  EXPECT_DOUBLE_EQ(s.shapes[0].params.get_float("radius", 1), 2);
  EXPECT_DOUBLE_EQ(s.shapes[1].params.get_float("radius", 1), 3);
  testing::Warnings w;
  s.shapes[1].params.report_unused(w.sink(), "shape 'sphere'");
  EXPECT_TRUE(w.lines.empty());
}

TEST(Parser, IncludeIsTextualAndRelativeToTheSceneFolder) {
  testing::ScratchDir dir;
  dir.write("parts/mats.pbrt",
            "MakeNamedMaterial \"m\" \"string type\" \"diffuse\"\n"
            "Translate 0 5 0\n");
  dir.write("main.pbrt",
            "WorldBegin\nInclude \"parts/mats.pbrt\"\nNamedMaterial \"m\"\n"
            "Shape \"sphere\"\n");
  SceneDescription s = parse_pbrt_file(dir.file("main.pbrt"));
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.materials.at(s.shapes[0].material).name, "m");
  expect_near(s.shapes[0].object_to_world, Matrix4::translate(0, 5, 0));  // textual: CTM leaks
  EXPECT_EQ(s.materials.at(s.shapes[0].material).loc.str(), dir.file("parts/mats.pbrt") + ":1:1");
  // Import keeps its graphics-state changes to itself.
  dir.write("main2.pbrt", "WorldBegin\nImport \"parts/mats.pbrt\"\nShape \"sphere\"\n");
  SceneDescription t = parse_pbrt_file(dir.file("main2.pbrt"));
  expect_near(t.shapes.at(0).object_to_world, Matrix4::identity());
  EXPECT_EQ(t.named_materials.count("m"), 1u);
}

TEST(Parser, ObjectsKeepTheirShapesAndInstancesTheirTransforms) {
  testing::Warnings w;
  SceneDescription s = parse(
      "WorldBegin\n"
      "ObjectInstance \"early\"\n"
      "ObjectBegin \"pair\"\n"
      "  Material \"conductor\"\n"
      "  Translate 1 0 0\n"
      "  Shape \"sphere\"\n"
      "  Translate 1 0 0\n"
      "  Shape \"disk\"\n"
      "ObjectEnd\n"
      "Shape \"cone\"\n"  // after ObjectEnd: state restored
      "ObjectBegin \"early\"\nShape \"sphere\"\nObjectEnd\n"
      "Translate 0 10 0\n"
      "ObjectInstance \"pair\"\n"
      "Scale 2 2 2\n"
      "ObjectInstance \"pair\"\n",
      &w);
  ASSERT_EQ(s.shapes.size(), 1u);  // the cone; the objects' shapes are theirs
  EXPECT_EQ(s.shapes[0].type, "cone");
  EXPECT_EQ(s.materials.at(s.shapes[0].material).type, "diffuse");
  expect_near(s.shapes[0].object_to_world, Matrix4::identity());
  ASSERT_EQ(s.objects.size(), 2u);  // in the order of their ObjectBegin
  EXPECT_EQ(s.objects[0].name, "pair");
  EXPECT_EQ(s.objects[1].name, "early");
  EXPECT_EQ(s.objects[0].loc.str(), "s.pbrt:3:1");
  ASSERT_EQ(s.objects[0].shapes.size(), 2u);
  EXPECT_EQ(s.objects[0].shapes[0].instance, "pair");
  EXPECT_EQ(s.materials.at(s.objects[0].shapes[0].material).type, "conductor");
  expect_near(s.objects[0].shapes[0].object_to_world, Matrix4::translate(1, 0, 0));
  expect_near(s.objects[0].shapes[1].object_to_world, Matrix4::translate(2, 0, 0));
  ASSERT_EQ(s.instances.size(), 3u);  // in file order
  EXPECT_EQ(s.instances[0].object, 1);
  EXPECT_EQ(s.instances[1].object, 0);
  expect_near(s.instances[1].world_from_instance, Matrix4::translate(0, 10, 0));
  expect_near(s.instances[2].world_from_instance,
              Matrix4::translate(0, 10, 0) * Matrix4::scale(2, 2, 2));
  EXPECT_EQ(s.instances[2].loc.str(), "s.pbrt:17:1");
  EXPECT_EQ(s.objects[0].shapes[1].params.params().size(), 0u);
  EXPECT_EQ(error_of("WorldBegin\nObjectInstance \"x\"\n")
                .rfind("s.pbrt:2:1: object 'x' is not defined", 0),
            0u);
  EXPECT_EQ(error_of("WorldBegin\nObjectBegin \"a\"\nObjectBegin \"b\"\n")
                .rfind("s.pbrt:3:1: ObjectBegin inside", 0),
            0u);
  EXPECT_EQ(error_of("WorldBegin\nObjectEnd\n").rfind("s.pbrt:2:1: ObjectEnd without", 0), 0u);
  EXPECT_EQ(error_of("WorldBegin\nObjectBegin \"a\"\n")
                .rfind("s.pbrt:2:1: ObjectBegin without a matching ObjectEnd", 0),
            0u);
  EXPECT_EQ(error_of("WorldBegin\nObjectBegin \"a\"\nAttributeBegin\nObjectEnd\n")
                .rfind("s.pbrt:4:1: ObjectEnd while the AttributeBegin at s.pbrt:3:1", 0),
            0u);
  testing::Warnings w2;
  SceneDescription l = parse(
      "WorldBegin\nAreaLightSource \"diffuse\"\nObjectBegin \"a\"\nShape "
      "\"sphere\"\nObjectEnd\nObjectInstance \"a\"\n",
      &w2);
  EXPECT_EQ(l.objects.at(0).shapes.at(0).area_light, -1);
  EXPECT_TRUE(
      w2.contains("s.pbrt:4:1: warning: area lights are not supported with object instancing"));
}

TEST(Parser, LightsCarryTheirTransform) {
  SceneDescription s = parse(
      "WorldBegin\nTranslate 1 2 3\nLightSource \"point\" \"rgb I\" [1 1 1]\n"
      "LightSource \"infinite\" \"rgb L\" [.5 .5 .5]\n");
  ASSERT_EQ(s.lights.size(), 2u);
  expect_near(s.lights[0].light_to_world, Matrix4::translate(1, 2, 3));
  EXPECT_EQ(s.lights[1].type, "infinite");
  EXPECT_EQ(s.lights[1].loc.str(), "s.pbrt:4:1");
}

TEST(Parser, TexturesAreStored) {
  SceneDescription s = parse(
      "WorldBegin\nTexture \"c\" \"spectrum\" \"checkerboard\" \"float uscale\" 4\n"
      "Material \"diffuse\" \"texture reflectance\" \"c\"\n");
  ASSERT_EQ(s.textures.size(), 1u);
  ASSERT_NE(s.find_texture("c", "spectrum"), nullptr);
  EXPECT_EQ(s.find_texture("c", "float"), nullptr);
  EXPECT_EQ(s.textures[0].type, "checkerboard");
  EXPECT_EQ(error_of("WorldBegin\nTexture \"c\" \"color\" \"imagemap\"\n")
                .rfind("s.pbrt:2:1: texture 'c': value type 'color'", 0),
            0u);
}

TEST(Parser, WarnsAndGoesOn) {
  testing::Warnings w;
  SceneDescription s = parse(
      "#\n"
      "TransformTimes 0 2\n"
      "WorldBegin\n"
      "MakeNamedMedium \"fog\" \"string type\" \"homogeneous\"\n"
      "MediumInterface \"fog\" \"\"\n"
      "Shape \"sphere\"\n"
      "WorldEnd\n",
      &w);
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.shapes[0].inside_medium, "fog");
  EXPECT_EQ(s.shapes[0].outside_medium, "");
  EXPECT_TRUE(w.contains("s.pbrt:2:1: warning: TransformTimes"));
  EXPECT_TRUE(w.contains("s.pbrt:4:1: warning: participating media are not supported"));
  EXPECT_TRUE(w.contains("s.pbrt:7:1: warning: WorldEnd"));
}

// An unknown directive is an error, as in pbrt-v4, with the closest directive name when it is
// one typo away.
TEST(Parser, UnknownDirectivesAreErrorsWithASuggestion) {
  EXPECT_EQ(error_of("WorldBegin\nShpe \"sphere\"\n"),
            "s.pbrt:2:1: unknown directive 'Shpe' (did you mean 'Shape'?)");
  EXPECT_EQ(error_of("LookAt 0 0 1 0 0 0 0 1 0\nCamrea \"perspective\"\nWorldBegin\n"),
            "s.pbrt:2:1: unknown directive 'Camrea' (did you mean 'Camera'?)");
  EXPECT_EQ(error_of("Frobnicate \"x\" [ 1 ]\nWorldBegin\n"),
            "s.pbrt:1:1: unknown directive 'Frobnicate'");
  EXPECT_EQ(error_of("ColorSpace \"srbg\"\nWorldBegin\n")
                .rfind("s.pbrt:1:1: unknown color space 'srbg' (did you mean 'srgb'?)", 0),
            0u);
}

TEST(Parser, ActiveTransformKeepsTheStartTransform) {
  testing::Warnings w;
  SceneDescription s = parse(
      "WorldBegin\nActiveTransform EndTime\nTranslate 1 0 0\n"
      "ActiveTransform All\nShape \"sphere\"\n",
      &w);
  expect_near(s.shapes.at(0).object_to_world, Matrix4::identity());
  EXPECT_TRUE(w.contains("s.pbrt:2:1: warning: ActiveTransform EndTime"));
  EXPECT_TRUE(w.contains("s.pbrt:5:1: warning: animated transforms are not supported"));
}

TEST(Parser, BlockRules) {
  EXPECT_EQ(
      error_of("Shape \"sphere\"\n")
          .rfind("s.pbrt:1:1: 'Shape' is scene description and must come after WorldBegin", 0),
      0u);
  EXPECT_EQ(error_of("AttributeBegin\n").rfind("s.pbrt:1:1: 'AttributeBegin' is scene", 0), 0u);
  EXPECT_EQ(error_of("WorldBegin\n  Film \"rgb\"\n")
                .rfind("s.pbrt:2:3: options cannot be set inside the world block", 0),
            0u);
  EXPECT_EQ(error_of("WorldBegin\nWorldBegin\n").rfind("s.pbrt:2:1: options cannot", 0), 0u);
  EXPECT_EQ(
      error_of("Camera \"perspective\"\n").rfind("s.pbrt:2:1: end of file before WorldBegin", 0),
      0u);
  EXPECT_EQ(error_of("WorldBegin\nAttributeBegin\nAttributeBegin\nAttributeEnd\n")
                .rfind("s.pbrt:2:1: AttributeBegin without a matching AttributeEnd", 0),
            0u);
  EXPECT_EQ(error_of("Scale 0 0 0\nCamera \"perspective\"\nWorldBegin\n")
                .rfind("s.pbrt:2:1: the camera transform", 0),
            0u);
}

TEST(Parser, IncludeCyclesAndDepthAreCaught) {
  testing::ScratchDir dir;
  dir.write("self.pbrt", "WorldBegin\nInclude \"self.pbrt\"\n");
  try {
    parse_pbrt_file(dir.file("self.pbrt"));
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.file("self.pbrt") + ":2:1: include cycle: 'self.pbrt' is already being read");
  }
  // A chain longer than the depth limit (distinct files, no cycle).
  for (int i = 0; i < 70; ++i)
    dir.write("c" + std::to_string(i) + ".pbrt",
              "Include \"c" + std::to_string(i + 1) + ".pbrt\"\n");
  dir.write("c70.pbrt", "WorldBegin\n");
  EXPECT_THROW(parse_pbrt_file(dir.file("c0.pbrt")), ParseError);
  EXPECT_NO_THROW(parse_pbrt_file(dir.file("c20.pbrt")));
}

TEST(Parser, UnreadableMainFile) {
  try {
    parse_pbrt_file("/nonexistent/dir/scene.pbrt");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("/nonexistent/dir/scene.pbrt:1:1: cannot read scene file", 0),
        0u)
        << e.what();
  }
  testing::ScratchDir dir;
  EXPECT_THROW(parse_pbrt_file(dir.path().string()), ParseError);  // a directory
}

TEST(Parser, DeepNestingIsBounded) {
  std::string text = "WorldBegin\n";
  for (int i = 0; i < 20000; ++i) text += "AttributeBegin\n";
  const std::string e = error_of(text);
  EXPECT_EQ(e.rfind("s.pbrt:10002:1: attribute blocks nested deeper than 10000", 0), 0u) << e;
}

}  // namespace
}  // namespace ruleta::io
