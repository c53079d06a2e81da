// pbrt-v4's photometric parameters through the scene route: "power" (point, diffuse area —
// per emitting primitive: a triangle, a PLY quad — and, in positional_lights_test.cpp, spot,
// goniometric, projection), "illuminance" (distant, infinite constant and image) and "scale". Each
// target is checked exactly against the light's own power or radiance, and against an independent
// Monte Carlo estimate of the emitted power or of the illuminance (z-tests at 5σ, two-sided
// false-alarm rate 5.7e-7 each, their relative standard error asserted below 1 % first).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io/image.h"
#include "io/io_test_util.h"
#include "light_test_util.h"
#include "mc/rng.h"
#include "mc/warps.h"
#include "render/lights/diffuse_area.h"
#include "render/lights/distant.h"
#include "render/lights/infinite.h"
#include "render/lights/point.h"
#include "render/render_scene_util.h"

namespace ruleta::test {
namespace {

using render::Rgb;
using render::Vec3;
constexpr double kPi = 3.14159265358979323846;

const std::string kHead =
    "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\"\n"
    "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n";
const std::string kTriangle = "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n";

TEST(LightPower, PointLightPowerAndScale) {
  for (const auto& [params, phi] : std::vector<std::pair<std::string, double>>{
           {"\"float power\" [ 12 ]", 12.0},
           {"\"float power\" [ 12 ] \"float scale\" [ 0.5 ]", 6.0},
           {"\"float power\" [ 12 ] \"rgb I\" [ 0.5 1 2 ]", 12.0 * Rgb{0.5, 1, 2}.luminance()},
           {"\"float power\" [ -1 ] \"rgb I\" [ 2 2 2 ]", 8 * kPi},  // pbrt-v4: ≤ 0 is none
           {"\"float scale\" [ 3 ]", 12 * kPi}}) {
    const auto scene =
        scene_from_text(kHead + "LightSource \"point\" " + params + "\n" + kTriangle);
    EXPECT_NEAR(scene->lights.at(0)->power().luminance(), phi, 1e-9 * phi) << params;
  }
}

// Uniform points and uniform hemisphere directions: Φ = ∫∫ L cos dω dA, independent of the
// light's own (cosine) emission sampling.
Estimate area_power(const render::DiffuseAreaLight& light, Vec3 p0, Vec3 p1, Vec3 p2, int n,
                    std::uint64_t seed) {
  const Vec3 ng = normalize(cross(p1 - p0, p2 - p0));
  return estimate(n, seed, [&](mc::RandomStream& rng) {
    const Vec3 w = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const double c = dot(w, ng);
    return 4 * kPi * light.area() * light.emitted(ng, w).luminance() * std::abs(c);
  });
}

TEST(LightPower, AreaLightPowerIsPerEmittingPrimitive) {
  for (bool twosided : {false, true}) {
    // Two triangles of different areas: pbrt-v4 makes one light per triangle, each of `power`.
    const auto scene = scene_from_text(
        kHead + "AttributeBegin\nAreaLightSource \"diffuse\" \"float power\" [ 5 ] " +
        "\"float scale\" [ 2 ] \"bool twosided\" " + (twosided ? "true" : "false") +
        "\nShape \"trianglemesh\" \"point3 P\" [ 0 0 0  1 0 0  1 1 0  0 3 0 ] \"integer "
        "indices\" [ 0 1 2  0 2 3 ]\nAttributeEnd\n" +
        "AttributeBegin\nAreaLightSource \"diffuse\" \"float power\" [ 5 ] \"rgb L\" [ 2 2 2 ]\n" +
        "Translate 0 0 4\nShape \"sphere\" \"float radius\" [ 0.5 ]\nAttributeEnd\n");
    ASSERT_EQ(scene->lights.size(), 3u);
    for (int i = 0; i < 2; ++i) {
      const auto& l = dynamic_cast<const render::DiffuseAreaLight&>(*scene->lights[i]);
      EXPECT_NEAR(l.power().luminance(), 10.0, 1e-9) << "triangle " << i;
      const Vec3 p1 = i == 0 ? Vec3{1, 0, 0} : Vec3{1, 1, 0},
                 p2 = i == 0 ? Vec3{1, 1, 0} : Vec3{0, 3, 0};
      ASSERT_NEAR(l.area(), 0.5 * length(cross(p1, p2)), 1e-12);
      expect_z(area_power(l, {0, 0, 0}, p1, p2, 300'000, 21 + i), 10.0, 0.01, "area light power");
    }
    EXPECT_NEAR(scene->lights[2]->power().luminance(), 10.0, 1e-9);  // 5 × Y(2, 2, 2)
  }
}

// A PLY quad is one emitting primitive in pbrt-v4 (a bilinear patch, its own area light): its
// two triangles here share `power` by area, the quad emits `power` once; a PLY triangle emits
// `power`. A trianglemesh has no quads: each of its triangles emits `power` (test above).
TEST(LightPower, PlyQuadEmitsPowerOnce) {
  io::testing::ScratchDir dir;
  const std::string ply = dir.file("quad.ply");
  {
    // A planar convex quad split into triangles of areas 1 and 3, and a triangle of area 1/2.
    std::ofstream out(ply);
    out << "ply\nformat ascii 1.0\nelement vertex 7\nproperty float x\nproperty float y\n"
           "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
           "end_header\n0 0 0\n2 0 0\n2 1 0\n0 3 0\n0 0 1\n1 0 1\n0 1 1\n"
           "4 0 1 2 3\n3 4 5 6\n";
  }
  const auto scene = scene_from_text(
      kHead + "AttributeBegin\nAreaLightSource \"diffuse\" \"float power\" [ 5 ]\n" +
      "Shape \"plymesh\" \"string filename\" \"" + ply + "\"\nAttributeEnd\n");
  ASSERT_EQ(scene->lights.size(), 3u);
  const Vec3 tri[3][3] = {{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}},
                          {{0, 0, 0}, {2, 1, 0}, {0, 3, 0}},
                          {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}};
  const double areas[3] = {1.0, 3.0, 0.5};
  const double expected[3] = {5.0 * 1.0 / 4.0, 5.0 * 3.0 / 4.0, 5.0};
  Estimate quad;
  for (int i = 0; i < 3; ++i) {
    const auto& l = dynamic_cast<const render::DiffuseAreaLight&>(*scene->lights[i]);
    ASSERT_NEAR(l.area(), areas[i], 1e-6) << i;
    EXPECT_NEAR(l.power().luminance(), expected[i], 1e-6 * expected[i]) << "triangle " << i;
    const Estimate e = area_power(l, tri[i][0], tri[i][1], tri[i][2], 300'000, 41 + i);
    if (i < 2) {
      quad.mean += e.mean;
      quad.se = std::hypot(quad.se, e.se);
    } else {
      expect_z(e, 5.0, 0.01, "PLY triangle power");
    }
  }
  expect_z(quad, 5.0, 0.01, "PLY quad power");
}

TEST(LightPower, DistantIlluminanceAndScale) {
  const auto scene = scene_from_text(kHead +
                                     "LightSource \"distant\" \"float illuminance\" [ 7 ] "
                                     "\"float scale\" [ 2 ] \"blackbody L\" [ 3000 ]\n" +
                                     kTriangle);
  const auto s = scene->lights.at(0)->sample_li({{0, 0, 0}, {}, {}}, {0.5, 0.5});
  ASSERT_TRUE(s);
  // A blackbody has unit luminance: the illuminance on a surface facing the light is 7 · 2
  // (Rgb::luminance's rounded Rec. 709 weights are within 1e-4 of Y).
  EXPECT_NEAR(s->radiance.luminance(), 14.0, 14e-4);
  EXPECT_GT(s->radiance.r, s->radiance.b);  // 3000 K is warm
}

// Illuminance on the patch facing light-space +z, estimated with the light's own sample_li.
Estimate upward_illuminance(const render::Light& light, int n, std::uint64_t seed) {
  return estimate(n, seed, [&](mc::RandomStream& rng) {
    const auto s =
        light.sample_li({{0, 0, 0}, {0, 0, 1}, {0, 0, 1}}, {rng.uniform(), rng.uniform()});
    if (!s || s->wi.z <= 0) return 0.0;
    return s->radiance.luminance() * s->wi.z / s->pdf_solid_angle;
  });
}

TEST(LightPower, InfiniteIlluminance) {
  {  // Constant: L = E/π, so an upward patch receives E.
    auto scene = scene_from_text(kHead + "LightSource \"infinite\" \"float illuminance\" [ 3 ]\n" +
                                 kTriangle);
    const auto& sky = dynamic_cast<const render::InfiniteLight&>(*scene->lights.at(0));
    EXPECT_NEAR(sky.radiance_from({0, 1, 0}).luminance(), 3.0 / kPi, 1e-12);
    expect_z(upward_illuminance(sky, 200'000, 31), 3.0, 0.01, "constant sky illuminance");
  }
  // An equal-area map: pbrt-v4's k_e weighs each pixel by 2π/(w h) where it covers 4π/(w h),
  // so the map's upper hemisphere ends up at twice the illuminance asked for. Ruleta matches.
  io::testing::ScratchDir dir;
  const std::string file = dir.file("sky.pfm");
  io::Image img = io::make_image(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      img.at(x, y, 0) = float(0.2 + x / 32.0);
      img.at(x, y, 1) = float(0.5 + 0.3 * std::sin(y));
      img.at(x, y, 2) = float(1.0 + (x + y) % 3);
    }
  io::write_image(file, img);
  auto scene = scene_from_text(kHead + "LightSource \"infinite\" \"string filename\" \"" + file +
                               "\" \"float illuminance\" [ 4 ]\n" + kTriangle);
  const auto& map = dynamic_cast<const render::InfiniteLight&>(*scene->lights.at(0));
  expect_z(upward_illuminance(map, 400'000, 33), 2.0 * 4.0, 0.01,
           "image sky illuminance (pbrt-v4: 2E)");
}

TEST(LightPower, BadTargetsAreLocatedErrors) {
  for (const std::string& bad : {std::string("LightSource \"point\" \"float scale\" [ -2 ]")}) {
    try {
      scene_from_text(kHead + bad + "\n" + kTriangle);
      ADD_FAILURE() << bad << " built";
    } catch (const io::ParseError& e) {
      EXPECT_NE(std::string(e.what()).find("test.pbrt:5:21"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ruleta::test
