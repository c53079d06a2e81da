// pbrt-v4's `mix`: the second material is chosen with probability `amount` over the points of a
// surface (a binomial z-test, false-alarm rate < 1.2e-7), the choice is fixed per hit, amounts 0
// and 1 pick one material, and a misnamed material is a located error.
#include "render/materials/mix.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mc/rng.h"
#include "render/render_scene_util.h"

namespace ruleta::render {
namespace {

const std::string kHead =
    "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 45 ]\n"
    "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n";
const std::string kMaterials =
    "MakeNamedMaterial \"dark\" \"string type\" \"diffuse\" \"rgb reflectance\" [ 0.2 0.2 0.2 ]\n"
    "MakeNamedMaterial \"light\" \"string type\" \"diffuse\" \"rgb reflectance\" [ 0.8 0.8 0.8 ]\n";
const std::string kQuad =
    "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  1 1 0  -1 1 0 ] "
    "\"integer indices\" [ 0 1 2  0 2 3 ]\n";

std::unique_ptr<Scene> mix_scene(const std::string& amount) {
  return test::scene_from_text(kHead + kMaterials +
                               "Material \"mix\" \"string materials\" [ \"dark\" \"light\" ] " +
                               amount + "\n" + kQuad);
}

// The fraction of n random hits on the quad whose BSDF is the light material.
double light_fraction(const Scene& scene, int n, std::uint64_t seed) {
  mc::RandomStream rng(seed, 0);
  BsdfArena arena;
  int light = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 o{1.8 * rng.uniform() - 0.9, 1.8 * rng.uniform() - 0.9, -1.0};
    const auto hit = scene.intersect(Ray{o, {0, 0, 1}, kInfinity});
    EXPECT_TRUE(hit.has_value());
    if (!hit) continue;
    arena.reset();
    const double r =
        hit->material->bsdf(*hit, arena).f({0, 0, 1}, {0, 0, 1}, TransportMode::radiance).g * kPi;
    light += r > 0.5;
    // The same hit chooses the same material again.
    EXPECT_EQ(
        hit->material->bsdf(*hit, arena).f({0, 0, 1}, {0, 0, 1}, TransportMode::radiance).g * kPi >
            0.5,
        r > 0.5);
  }
  return double(light) / n;
}

TEST(MixMaterial, ChoosesTheSecondWithProbabilityAmount) {
  const int n = 20000;
  for (double a : {0.25, 0.5, 0.9}) {
    const auto scene = mix_scene("\"float amount\" " + std::to_string(a));
    const double f = light_fraction(*scene, n, 11);
    const double z = (f - a) / std::sqrt(a * (1 - a) / n);
    EXPECT_LT(std::abs(z), 5.3) << "amount " << a << ": fraction " << f;
  }
  EXPECT_EQ(light_fraction(*mix_scene("\"float amount\" 0"), 200, 1), 0.0);
  EXPECT_EQ(light_fraction(*mix_scene("\"float amount\" 1"), 200, 1), 1.0);
}

TEST(MixMaterial, NamesAreCheckedAtTheParameter) {
  try {
    test::scene_from_text(kHead + kMaterials +
                          "Material \"mix\" \"string materials\" [ \"dark\" \"ligth\" ]\n" + kQuad);
    FAIL() << "accepted a misnamed material";
  } catch (const io::ParseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("test.pbrt:7:16"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'light'"), std::string::npos) << msg;
  }
  EXPECT_THROW(
      test::scene_from_text(kHead + kMaterials +
                            "Material \"mix\" \"string materials\" [ \"dark\" ]\n" + kQuad),
      io::ParseError);
}

}  // namespace
}  // namespace ruleta::render
