// pbrt-v4's `interface` material (materials/interface.h) and the integrators' rules for it
// (integrators/interface_crossing.h): a surface with no BSDF is crossed unchanged and counts no
// bounce; shadow rays of path and lighttracer stop at it, BDPT's connections cross it.
//
// Two scenes: a diffuse floor z = 0 seen from (0, 0, 4), lit by a two-sided area light beside
// the view (x ∈ [2, 4], z = 1), with an interface quad
//   A: between the camera and the floor (z = 2, covering the view), or
//   B: between the light and the floor (the plane x = 1.8), which every direct path from the
//      light to the visible floor crosses but no camera ray or camera connection does.
// Each renders as without the quad (region means, z-tests), at maxdepth 1 as well: a crossing
// that counted as a bounce would leave the floor unlit there.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/pbrt/parser.h"
#include "render/materials/interface.h"
#include "render/render_scene_util.h"
#include "render/replicates.h"
#include "render/scene_builder.h"

namespace ruleta::render {
namespace {

const std::string kHead = R"(
Film "rgb" "integer xresolution" 24 "integer yresolution" 24
LookAt 0 0 4  0 0 0  0 1 0
Camera "perspective" "float fov" 40
WorldBegin
AttributeBegin
  Material "diffuse" "rgb reflectance" [0.7 0.7 0.7]
  Shape "trianglemesh" "point3 P" [-3 -3 0  3 -3 0  3 3 0  -3 3 0]
    "integer indices" [0 1 2  0 2 3]
AttributeEnd
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [4 4 4] "bool twosided" true
  Shape "trianglemesh" "point3 P" [2 -1.5 1  4 -1.5 1  4 1.5 1  2 1.5 1]
    "integer indices" [0 1 2  0 2 3]
AttributeEnd
)";

// A quad of material `interface` with corners `corners` (four points).
std::string interface_quad(const std::string& corners) {
  return "AttributeBegin\n  Material \"interface\"\n  Shape \"trianglemesh\" \"point3 P\" [" +
         corners + "]\n    \"integer indices\" [0 1 2  0 2 3]\nAttributeEnd\n";
}
const std::string kInterfaceA = interface_quad("-1.5 -1.5 2  1.5 -1.5 2  1.5 1.5 2  -1.5 1.5 2");
const std::string kInterfaceB = interface_quad("1.8 -4 0.001  1.8 4 0.001  1.8 4 3  1.8 -4 3");

// Means of the four quadrants of the image, with error bars from 32 independent replicates
// (splats carry no per-pixel variance).
std::vector<test::RegionMean> render_regions(const std::string& world, const std::string& integ,
                                             int maxdepth, std::uint64_t seed) {
  const auto scene = test::scene_from_text(kHead + world);
  IntegratorSettings s;
  s.maxdepth = maxdepth;
  const auto r = test::replicate_regions(*scene, integ, s, 8, 32, 2, 2, seed);
  std::vector<test::RegionMean> out;
  for (int k = 0; k < 4; ++k) out.push_back({r.mean[k], r.standard_error[k]});
  return out;
}

// At maxdepth 5, and at maxdepth 1, where a crossing counted as a bounce would leave the floor
// unlit.
void expect_same_as_without(const std::string& interface_quad, const std::string& integ) {
  for (const int maxdepth : {5, 1}) {
    SCOPED_TRACE(integ + " maxdepth " + std::to_string(maxdepth));
    const auto with = render_regions(interface_quad, integ, maxdepth, 1000);
    const auto without = render_regions("", integ, maxdepth, 2000);
    for (const auto& r : without) ASSERT_GT(r.mean, 10.0 * r.standard_error);  // lit
    test::expect_regions_agree({without, with}, 0, {"without", "with interface"},
                               [](std::size_t k) { return "quadrant " + std::to_string(k); });
  }
}

TEST(InterfaceMaterial, IsRegisteredWithoutABsdf) {
  const auto scene = test::scene_from_text(kHead + kInterfaceA);
  EXPECT_TRUE(scene->has_interfaces);
  int interfaces = 0;
  for (const auto& m : scene->materials)
    if (!m->has_bsdf()) {
      ++interfaces;
      EXPECT_STREQ(m->name(), "interface");
    }
  EXPECT_EQ(interfaces, 1);
  EXPECT_FALSE(test::scene_from_text(kHead)->has_interfaces);
  // pbrt-v4's deprecated "none" is the same material.
  const auto none = test::scene_from_text(kHead + "Material \"none\"\nShape \"sphere\"\n");
  EXPECT_TRUE(none->has_interfaces);
}

TEST(InterfaceMaterial, SceneFileHasNoUnsupportedFinding) {
  int unsupported = 0;
  std::vector<std::string> notes;
  io::Diagnostics diag{[&](const io::SourceLocation&, const std::string& m) { notes.push_back(m); },
                       [&](const io::SourceLocation&, const std::string&) { ++unsupported; }};
  BuildOptions b;
  b.diag = diag;
  // An area light on an interface shape: pbrt-v4 ignores it with a warning; so do we (a note).
  const std::string lit_interface = R"(
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [100 100 100]
  Material "interface"
  Shape "sphere" "float radius" 0.2
AttributeEnd
)";
  const auto scene = build_scene(
      io::parse_pbrt_string(kHead + kInterfaceA + kInterfaceB + lit_interface, "t.pbrt", ".", diag),
      b);
  EXPECT_EQ(unsupported, 0);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("interface"), std::string::npos) << notes[0];
  EXPECT_EQ(scene->lights.size(), test::scene_from_text(kHead)->lights.size());  // kHead's only
}

// A: the camera sees the floor through the quad. Path, randomwalk and bdpt render it as without;
// the light tracer's connections to the camera are occluded by it (pbrt-v4's Unoccluded).
TEST(InterfaceMaterial, BetweenCameraAndFloorPath) { expect_same_as_without(kInterfaceA, "path"); }
TEST(InterfaceMaterial, BetweenCameraAndFloorRandomWalk) {
  expect_same_as_without(kInterfaceA, "randomwalk");
}
TEST(InterfaceMaterial, BetweenCameraAndFloorBdpt) { expect_same_as_without(kInterfaceA, "bdpt"); }
TEST(InterfaceMaterial, OccludesTheLightTracersCameraConnections) {
  for (const auto& r : render_regions(kInterfaceA, "lighttracer", 5, 3)) EXPECT_EQ(r.mean, 0.0);
}

// B: light reaches the floor only through the quad. The path tracer's light samples are
// occluded there; its BSDF samples through the quad carry the light with MIS weight 1.
TEST(InterfaceMaterial, BetweenLightAndFloorPath) { expect_same_as_without(kInterfaceB, "path"); }
TEST(InterfaceMaterial, BetweenLightAndFloorRandomWalk) {
  expect_same_as_without(kInterfaceB, "randomwalk");
}
TEST(InterfaceMaterial, BetweenLightAndFloorLightTracer) {
  expect_same_as_without(kInterfaceB, "lighttracer");
}
TEST(InterfaceMaterial, BetweenLightAndFloorBdpt) { expect_same_as_without(kInterfaceB, "bdpt"); }

// A `mix` that chooses the interface is crossed too (pbrt-v4 resolves the mix before GetBSDF).
TEST(InterfaceMaterial, MixChoosingTheInterfaceIsCrossed) {
  const std::string mixed = R"(
MakeNamedMaterial "gate" "string type" "interface"
MakeNamedMaterial "paint" "string type" "diffuse"
AttributeBegin
  Material "mix" "string materials" ["paint" "gate"] "float amount" 1
  Shape "trianglemesh" "point3 P" [-1.5 -1.5 2  1.5 -1.5 2  1.5 1.5 2  -1.5 1.5 2]
    "integer indices" [0 1 2  0 2 3]
AttributeEnd
)";
  expect_same_as_without(mixed, "path");
}

// pbrt-v4 gives an interface hit no BSDF; one that is not skipped scatters nothing.
TEST(InterfaceMaterial, BsdfScattersNothing) {
  InterfaceMaterial m;
  SurfaceInteraction si;
  BsdfArena& arena = BsdfArena::for_this_thread();
  const Bsdf& b = m.bsdf(si, arena);
  EXPECT_TRUE(b.f({0, 0, 1}, {0, 0, 1}, TransportMode::radiance).is_black());
  EXPECT_FALSE(b.sample({0, 0, 1}, 0.5, {0.5, 0.5}, TransportMode::radiance));
  EXPECT_FALSE(b.has_smooth_part());
}

}  // namespace
}  // namespace ruleta::render
