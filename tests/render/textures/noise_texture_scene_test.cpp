// The noise textures from scene files: each of dots, fbm, wrinkled, windy and marble is read
// with its parameters and no unsupported finding and drives a material input (a wrinkled bump
// map among them); a kind pbrt-v4 does not have, and a bad parameter, are located errors.
#include <gtest/gtest.h>

#include <string>

#include "render/material.h"
#include "render/render_scene_util.h"
#include "render/textures/noise_textures.h"
#include "render/textures/texture_test_util.h"

namespace ruleta::render {
namespace {

const std::string kQuad = test::kUnitQuad;

std::unique_ptr<Scene> build(const std::string& world, int& unsupported) {
  return test::build_counting(test::quad_camera(8, 30) + world, ".", &unsupported);
}

// The reflectance and shading normal of the quad at (u, v).
std::pair<Rgb, Vec3> shade(const Scene& scene, double u, double v) {
  auto hit = scene.intersect(Ray{{u, v, -1.0}, {0, 0, 1}, kInfinity});
  EXPECT_TRUE(hit.has_value());
  if (!hit) return {};
  BsdfArena arena;
  const Bsdf& bsdf = surface_bsdf(*hit, arena);
  return {bsdf.f({0, 0, 1}, {0, 0, 1}, TransportMode::radiance) * kPi, hit->ns};
}

TEST(NoiseTextureScene, EachTextureParsesAndDrivesAnInput) {
  int unsupported = 0;
  const auto scene = build(
      "Texture \"d\" \"spectrum\" \"dots\" \"rgb inside\" [ 0.9 0.1 0.1 ] "
      "\"rgb outside\" [ 0.1 0.1 0.9 ] \"float uscale\" 8 \"float vscale\" 8\n"
      "Texture \"f\" \"float\" \"fbm\" \"integer octaves\" 4 \"float roughness\" 0.6\n"
      "Texture \"w\" \"float\" \"wrinkled\" \"integer octaves\" 5 \"float roughness\" 0.4\n"
      "Texture \"y\" \"float\" \"windy\"\n"
      "Texture \"m\" \"spectrum\" \"marble\" \"integer octaves\" 6 \"float roughness\" 0.5 "
      "\"float scale\" 4 \"float variation\" 0.3\n"
      "Texture \"fd\" \"float\" \"dots\" \"float inside\" 0.7 \"float outside\" 0.2\n"
      "Texture \"bumps\" \"float\" \"scale\" \"texture tex\" \"w\" \"float scale\" 0.05\n"
      "MakeNamedMaterial \"a\" \"string type\" \"diffuse\" \"texture reflectance\" \"d\"\n"
      "MakeNamedMaterial \"b\" \"string type\" \"diffuse\" \"texture reflectance\" \"m\" "
      "\"texture displacement\" \"bumps\"\n"
      "MakeNamedMaterial \"c\" \"string type\" \"conductor\" \"texture roughness\" \"f\"\n"
      "MakeNamedMaterial \"e\" \"string type\" \"dielectric\" \"texture roughness\" \"y\"\n"
      "MakeNamedMaterial \"g\" \"string type\" \"diffuse\" \"texture displacement\" \"fd\"\n"
      "NamedMaterial \"b\"\n" +
          kQuad,
      unsupported);
  EXPECT_EQ(unsupported, 0);
  // Marble's colours are grey-blue in [0.3, 0.9]; the wrinkled bumps tilt the normal a little.
  double tilt = 0.0;
  for (int i = 0; i < 50; ++i) {
    const auto [r, n] = shade(*scene, 0.1 + 0.016 * i, 0.3 + 0.01 * i);
    EXPECT_GE(r.b, 0.3 - 1e-9);
    EXPECT_LE(r.b, 0.9 + 1e-9);
    EXPECT_GT(n.z, 0.5);
    tilt = std::max(tilt, 1.0 - n.z);
  }
  EXPECT_GT(tilt, 1e-6);
}

TEST(NoiseTextureScene, WrongKindAndBadParametersAreLocatedErrors) {
  const auto expect_error = [](const std::string& world, const std::string& where,
                               const std::string& what) {
    int unsupported = 0;
    test::expect_parse_error([&] { build(world, unsupported); }, where, what);
  };
  expect_error("Texture \"m\" \"float\" \"marble\"\n", "test.pbrt:5:1", "no float kind");
  expect_error("Texture \"f\" \"spectrum\" \"fbm\"\n", "test.pbrt:5:1", "no spectrum kind");
  expect_error("Texture \"w\" \"spectrum\" \"wrinkled\"\n", "test.pbrt:5:1", "no spectrum kind");
  expect_error("Texture \"y\" \"spectrum\" \"windy\"\n", "test.pbrt:5:1", "no spectrum kind");
  expect_error("Texture \"f\" \"float\" \"fbm\" \"integer octaves\" -2\n",
               "test.pbrt:5:", "octaves");
  expect_error(
      "Texture \"m\" \"spectrum\" \"marble\"\n"
      "Material \"diffuse\" \"texture displacement\" \"m\"\n",
      "test.pbrt:6:20", "'m' is a spectrum texture");
}

}  // namespace
}  // namespace ruleta::render
