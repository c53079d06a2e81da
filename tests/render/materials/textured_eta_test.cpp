// η from a float texture (pbrt-v4's "texture eta" / "texture interface.eta"): dielectric,
// thindielectric, coateddiffuse and coatedconductor build their interface per hit with the
// texture's value there; a non-positive value becomes 1 (pbrt-v4); a spectrum texture as η is
// a located error; a scene with textured η has no unsupported finding.
#include <gtest/gtest.h>

#include <string>

#include "io/pbrt/parser.h"
#include "render/materials/coated_conductor.h"
#include "render/materials/coated_diffuse.h"
#include "render/materials/dielectric.h"
#include "render/materials/fresnel.h"
#include "render/materials/thin_dielectric.h"
#include "render/scene_builder.h"
#include "render/textures/texture_test_util.h"

namespace ruleta::render {
namespace {

// η 1.2 on u < 0.5, 2.0 on u ≥ 0.5 (a 2×1 checkerboard over the unit quad), then `material`.
std::unique_ptr<Scene> scene_with(const std::string& material, int* unsupported) {
  const std::string text =
      "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 45 ]\nWorldBegin\n"
      "Texture \"e\" \"float\" \"checkerboard\" \"float tex1\" [ 1.2 ] \"float tex2\" [ 2.0 ]\n"
      "  \"float uscale\" [ 2 ] \"float vscale\" [ 1 ]\n" +
      material + "\n" + test::kUnitQuad;
  return test::build_counting(text, ".", unsupported);
}

const Bsdf& bsdf_at(const Scene& scene, double u, BsdfArena& arena) {
  const auto hit = scene.intersect(Ray{{u, 0.5, -1.0}, {0, 0, 1}, kInfinity});
  EXPECT_TRUE(hit.has_value());
  return hit->material->bsdf(*hit, arena);
}

TEST(TexturedEta, DielectricTakesTheTexturesValuePerHit) {
  int unsupported = 0;
  const auto s = scene_with("Material \"dielectric\" \"texture eta\" \"e\"", &unsupported);
  EXPECT_EQ(unsupported, 0);
  BsdfArena arena;
  EXPECT_DOUBLE_EQ(dynamic_cast<const DielectricBsdf&>(bsdf_at(*s, 0.25, arena)).eta(), 1.2);
  EXPECT_DOUBLE_EQ(dynamic_cast<const DielectricBsdf&>(bsdf_at(*s, 0.75, arena)).eta(), 2.0);
}

TEST(TexturedEta, ThinDielectricReflectsWithTheTexturesEta) {
  int unsupported = 0;
  const auto s = scene_with("Material \"thindielectric\" \"texture eta\" \"e\"", &unsupported);
  EXPECT_EQ(unsupported, 0);
  BsdfArena arena;
  for (const auto& [u, eta] : {std::pair{0.25, 1.2}, std::pair{0.75, 2.0}}) {
    const double r0 = fresnel_dielectric(1.0, eta);
    EXPECT_NEAR(dynamic_cast<const ThinDielectricBsdf&>(bsdf_at(*s, u, arena)).reflectance(1.0),
                2.0 * r0 / (1.0 + r0), 1e-12)
        << u;
  }
}

TEST(TexturedEta, CoatedMaterialsTakeTheTexturesEtaForTheirInterface) {
  int unsupported = 0;
  const auto d = scene_with("Material \"coateddiffuse\" \"texture eta\" \"e\"", &unsupported);
  const auto c =
      scene_with("Material \"coatedconductor\" \"texture interface.eta\" \"e\"", &unsupported);
  EXPECT_EQ(unsupported, 0);
  BsdfArena arena;
  for (const auto& [u, eta] : {std::pair{0.25, 1.2}, std::pair{0.75, 2.0}}) {
    EXPECT_DOUBLE_EQ(dynamic_cast<const CoatedDiffuseBsdf&>(bsdf_at(*d, u, arena)).coat().eta(),
                     eta);
    EXPECT_DOUBLE_EQ(dynamic_cast<const CoatedConductorBsdf&>(bsdf_at(*c, u, arena)).coat().eta(),
                     eta);
  }
}

TEST(TexturedEta, ZeroBecomesOne) {
  int unsupported = 0;
  const auto s = test::build_counting(
      "Camera \"perspective\"\nWorldBegin\nTexture \"z\" \"float\" \"constant\" \"float value\" "
      "[ 0 ]\nTexture \"e\" \"float\" \"scale\" \"texture tex\" \"z\" \"float scale\" [ 1 ]\n"
      "Material \"dielectric\" \"texture eta\" \"e\"\n" +
          std::string(test::kUnitQuad),
      ".", &unsupported);
  BsdfArena arena;
  const auto hit = s->intersect(Ray{{0.5, 0.5, -1.0}, {0, 0, 1}, kInfinity});
  ASSERT_TRUE(hit.has_value());
  EXPECT_DOUBLE_EQ(dynamic_cast<const DielectricBsdf&>(hit->material->bsdf(*hit, arena)).eta(),
                   1.0);
}

TEST(TexturedEta, ASpectrumTextureIsALocatedError) {
  const std::string text =
      "Camera \"perspective\"\nWorldBegin\n"
      "Texture \"s\" \"spectrum\" \"constant\" \"rgb value\" [ 1 1 1 ]\n"
      "Material \"dielectric\" \"texture eta\" \"s\"\n";
  test::expect_parse_error(
      [&] {
        BuildOptions b;
        build_scene(io::parse_pbrt_string(text, "eta.pbrt", "."), b);
      },
      "eta.pbrt:4:", "float");
}

}  // namespace
}  // namespace ruleta::render
