// A seed gives a bit-identical image with 1 and with 2 threads.
#include <gtest/gtest.h>

#include "render/render_scene_util.h"

namespace ruleta::test {
namespace {

TEST(Determinism, SameImageWithOneAndTwoThreads) {
  const std::string scene_text =
      "LookAt 0 1 -4  0 1 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 45 ]\n"
      "Film \"rgb\" \"integer xresolution\" [ 40 ] \"integer yresolution\" [ 30 ]\nWorldBegin\n"
      "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [ 4 4 4 ]\nTranslate 0 3 0\n"
      "Shape \"sphere\" \"float radius\" [ 0.5 ]\nAttributeEnd\n"
      "Material \"conductor\" \"float roughness\" [ 0.2 ]\n"
      "Shape \"trianglemesh\" \"point3 P\" [ -3 0 -3  3 0 -3  3 0 3  -3 0 3 ] \"integer indices\" "
      "[ 0 1 2 0 2 3 ]\n"
      "Material \"diffuse\"\nShape \"sphere\" \"float radius\" [ 0.7 ]\n";
  const auto scene = scene_from_text(scene_text);
  for (const char* integrator : {"path", "randomwalk"}) {
    render::IntegratorSettings s;
    s.maxdepth = 6;
    const auto a = render_scene(*scene, integrator, 8, s, 42, 1);
    const auto b = render_scene(*scene, integrator, 8, s, 42, 2);
    EXPECT_EQ(a.film->image(), b.film->image()) << integrator;
    EXPECT_EQ(a.film->variance_image(), b.film->variance_image()) << integrator;
    const auto c = render_scene(*scene, integrator, 8, s, 43, 2);
    EXPECT_NE(a.film->image(), c.film->image()) << "the seed must matter";
  }
}

}  // namespace
}  // namespace ruleta::test
