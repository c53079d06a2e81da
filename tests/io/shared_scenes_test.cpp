// The three third-party scenes in ../shared/scenes load with the right content. Skipped when
// that folder is absent (it is not part of the repository).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/pbrt/parser.h"
#include "io/pbrt/shape_mesh.h"
#include "io_test_util.h"

namespace ruleta::io {
namespace {

std::string shared_scene(const std::string& name) {
  return std::string(RULETA_SHARED_SCENES) + "/" + name + "/scene-v4.pbrt";
}

#define REQUIRE_SHARED_SCENE(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no shared scenes at " << (path)

void expect_matrix(const Matrix4& m, const double (&pbrt_list)[16]) {
  const Matrix4 want = Matrix4::from_pbrt_list(pbrt_list);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(m.m[i][j], want.m[i][j]) << i << "," << j;
}

// Loads every mesh as a builder would and checks that every parameter was understood.
std::size_t load_all_meshes(const SceneDescription& s, testing::Warnings& w) {
  std::size_t triangles = 0;
  for (const auto& shape : s.shapes) {
    if (is_mesh_shape(shape.type))
      triangles += shape_triangle_mesh(shape, w.sink()).triangle_count();
    else
      (void)shape.params.get_float("radius", 1.0);
    shape.params.report_unused(w.sink(), "shape '" + shape.type + "'");
  }
  return triangles;
}

TEST(SharedScenes, CornellBox) {
  const std::string path = shared_scene("cornell-box");
  REQUIRE_SHARED_SCENE(path);
  testing::Warnings w;
  SceneDescription s = parse_pbrt_file(path, w.sink());
  EXPECT_TRUE(w.lines.empty()) << w.lines.front();
  EXPECT_EQ(s.shapes.size(), 8u);
  EXPECT_EQ(s.named_materials.size(), 8u);
  EXPECT_EQ(s.area_lights.size(), 1u);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.film.params.get_int("xresolution", 0), 1024);
  EXPECT_EQ(s.film.params.get_int("yresolution", 0), 1024);
  EXPECT_EQ(s.film.params.get_string("filename", ""), "cornell-box.png");
  EXPECT_DOUBLE_EQ(s.camera.params.get_float("fov", 90), 19.5);
  EXPECT_EQ(s.integrator.type, "path");
  EXPECT_EQ(s.integrator.params.get_int("maxdepth", 5), 65);
  EXPECT_EQ(s.sampler.params.get_int("pixelsamples", 16), 64);
  EXPECT_EQ(s.filter.type, "triangle");
  EXPECT_DOUBLE_EQ(s.filter.params.get_float("xradius", 2), 1.0);
  expect_matrix(s.camera.camera_from_world,
                {1, -0., -0., -0., -0., 1, -0., -0., -0., -0., -1, -0., -0., -1, 6.8, 1});
  EXPECT_NEAR(s.camera.camera_from_world.determinant(), -1.0, 1e-12);
  // The eye sits at world (0, 1, 6.8).
  const auto eye = s.camera.world_from_camera.apply_point({0, 0, 0});
  EXPECT_NEAR(eye[0], 0, 1e-12);
  EXPECT_NEAR(eye[1], 1, 1e-12);
  EXPECT_NEAR(eye[2], 6.8, 1e-12);
  const ShapeDescription& light = s.shapes.back();
  EXPECT_EQ(light.area_light, 0);
  EXPECT_EQ(s.materials.at(light.material).name, "Light");
  EXPECT_EQ(*s.area_lights[0].params.get_rgb("L"), (Double3{17, 12, 4}));
  EXPECT_EQ(s.materials.at(s.shapes[0].material).name, "Floor");
  for (std::size_t i = 0; i + 1 < s.shapes.size(); ++i) EXPECT_EQ(s.shapes[i].area_light, -1);
  EXPECT_EQ(load_all_meshes(s, w), 5u * 2 + 2 * 12 + 2);
  EXPECT_TRUE(w.lines.empty()) << w.lines.front();
}

TEST(SharedScenes, VeachMis) {
  const std::string path = shared_scene("veach-mis");
  REQUIRE_SHARED_SCENE(path);
  testing::Warnings w;
  SceneDescription s = parse_pbrt_file(path, w.sink());
  EXPECT_TRUE(w.lines.empty()) << w.lines.front();
  EXPECT_EQ(s.shapes.size(), 9u);  // 4 plates, floor, wall, 3 spheres
  EXPECT_EQ(s.named_materials.size(), 6u);
  EXPECT_EQ(s.area_lights.size(), 3u);
  EXPECT_EQ(s.film.params.get_int("xresolution", 0), 1280);
  EXPECT_EQ(s.film.params.get_int("yresolution", 0), 720);
  EXPECT_NEAR(s.camera.params.get_float("fov", 90), 20.114292, 1e-12);
  EXPECT_EQ(s.integrator.params.get_int("maxdepth", 5), 3);
  expect_matrix(s.camera.camera_from_world, {4.37113e-8, -0., -1, -0., -0., 1, -0., -0., -1, -0.,
                                             -4.37113e-8, -0., -0., -3.5, 28.2792, 1});
  int spheres = 0;
  for (const auto& sh : s.shapes) {
    if (sh.type != "sphere") continue;
    ++spheres;
    EXPECT_GE(sh.area_light, 0);
    EXPECT_EQ(s.materials.at(sh.material).name, "Null");
    EXPECT_EQ(sh.object_to_world.m[1][3], 6.5);  // Transform inside nested attribute blocks
  }
  EXPECT_EQ(spheres, 3);
  EXPECT_DOUBLE_EQ(s.shapes[5].params.get_float("radius", 0), 1.0);
  EXPECT_DOUBLE_EQ(s.shapes[7].object_to_world.m[2][3], 2.7);
  EXPECT_EQ(s.area_lights[2].params.get_rgb("L")->at(0), 3039.6353);
  const MaterialDescription& smooth = s.materials.at(s.named_materials.at("Smooth"));
  EXPECT_EQ(smooth.type, "conductor");
  EXPECT_FALSE(smooth.params.get_bool("remaproughness", true));
  EXPECT_DOUBLE_EQ(smooth.params.get_float("uroughness", 0), 0.01);
  EXPECT_EQ(s.materials.at(s.shapes.back().material).name, "SuperRough");
  EXPECT_EQ(load_all_meshes(s, w), 4u * 12 + 2 * 2);
  EXPECT_TRUE(w.lines.empty()) << w.lines.front();
}

TEST(SharedScenes, VeachBidirWithBinaryPly) {
  const std::string path = shared_scene("veach-bidir");
  REQUIRE_SHARED_SCENE(path);
  testing::Warnings w;
  SceneDescription s = parse_pbrt_file(path, w.sink());
  EXPECT_TRUE(w.lines.empty()) << w.lines.front();
  EXPECT_EQ(s.shapes.size(), 14u);
  EXPECT_EQ(s.area_lights.size(), 2u);
  EXPECT_EQ(s.named_materials.size(), 4u);
  EXPECT_EQ(s.integrator.type, "bdpt");
  EXPECT_EQ(s.integrator.params.get_int("maxdepth", 5), 7);
  EXPECT_DOUBLE_EQ(s.camera.params.get_float("fov", 90), 35);
  EXPECT_EQ(s.film.params.get_int("xresolution", 0), 1024);
  expect_matrix(s.camera.camera_from_world,
                {0.00502469, -0.00467005, -0.999977, -0., -0., 0.999989, -0.00467011, -0.,
                 -0.999987, -0.0000233837, -0.00500703, -0., -0.0699916, -3.9759, 16.2341, 1});
  EXPECT_EQ(s.materials.at(s.named_materials.at("Glass")).type, "dielectric");
  EXPECT_EQ(s.materials.at(s.shapes[0].material).name, "Lamp");
  // Triangle counts from the PLY headers (quads split in two).
  std::size_t plys = 0;
  for (const auto& sh : s.shapes) {
    if (sh.type != "plymesh") continue;
    ++plys;
    TriangleMesh m = shape_triangle_mesh(sh, w.sink());
    EXPECT_GE(m.triangle_count(), 10u);
    if (sh.params.get_string("filename", "") == "models/Mesh002.ply") {
      EXPECT_EQ(m.positions.size(), 3970u);
      EXPECT_EQ(m.normals.size(), 3970u);
      EXPECT_EQ(m.uvs.size(), 3970u);
    }
    if (sh.params.get_string("filename", "") == "models/Mesh000.ply") {
      EXPECT_EQ(m.positions.size(), 24u);
      EXPECT_TRUE(m.normals.empty());
    }
  }
  EXPECT_EQ(plys, 12u);
  EXPECT_TRUE(w.lines.empty()) << w.lines.front();
}

}  // namespace
}  // namespace ruleta::io
