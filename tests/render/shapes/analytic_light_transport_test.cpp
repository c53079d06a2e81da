// Disk and cylinder lights through every integrator: a floor lit by a downward disk light and a
// two-sided partial cylinder light, with a diffuse cylinder and a subdivided blob in between.
// Next-event estimation (sample_li, pdf_li), BSDF-sampled hits (radiance), emission
// (sample_le, pdf_le) and the MIS weights that combine them must give the same image: region
// means of path (mis), path (bsdf), lighttracer and bdpt agree by z-tests, Bonferroni-corrected
// to a false-alarm rate of 1e-6 over all comparisons.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/integrators/integrator.h"
#include "render/render_scene_util.h"
#include "render/shapes/shape_test_util.h"

namespace ruleta::test {
namespace {

const std::string kScene =
    std::string(kAgreementCamera) +
    "AttributeBegin\n"
    "  AreaLightSource \"diffuse\" \"rgb L\" [ 3 3 3 ]\n"
    "  Translate 0.5 0 3.5\n"
    "  ReverseOrientation\n"
    "  Shape \"disk\" \"float radius\" [ 1 ] \"float innerradius\" [ 0.3 ]\n"
    "AttributeEnd\n"
    "AttributeBegin\n"
    "  AreaLightSource \"diffuse\" \"rgb L\" [ 0.8 0.6 0.4 ] \"bool twosided\" true\n"
    "  Translate 2 1 0\n"
    "  Shape \"cylinder\" \"float radius\" [ 0.3 ] \"float zmin\" [ 0 ] \"float zmax\" [ 2 ]\n"
    "    \"float phimax\" [ 200 ]\n"
    "AttributeEnd\n"
    "Material \"diffuse\" \"rgb reflectance\" [ 0.6 0.6 0.6 ]\n"
    "Shape \"disk\" \"float radius\" [ 6 ]\n"
    "Material \"diffuse\" \"rgb reflectance\" [ 0.3 0.5 0.7 ]\n"
    "AttributeBegin\n"
    "  Translate -1.5 0.5 0\n"
    "  Shape \"cylinder\" \"float radius\" [ 0.6 ] \"float zmin\" [ 0 ] \"float zmax\" [ 1.5 ]\n"
    "AttributeEnd\n"
    "AttributeBegin\n"
    "  Translate 0.3 -0.5 0.8\n"
    "  Shape \"loopsubdiv\" \"integer levels\" [ 2 ]\n"
    "    \"point3 P\" [ 0.6 0.6 0.6  0.6 -0.6 -0.6  -0.6 0.6 -0.6  -0.6 -0.6 0.6 ]\n"
    "    \"integer indices\" [ 0 1 2  0 3 1  0 2 3  1 3 2 ]\n"
    "AttributeEnd\n";

TEST(AnalyticLights, IntegratorsAgree) {
  const auto scene = scene_from_text(kScene);
  ASSERT_EQ(scene->lights.size(), 2u);
  const std::vector<IntegratorVariant> variants = {
      {"path mis", "path", render::Strategy::mis, 256},
      {"path bsdf", "path", render::Strategy::bsdf, 512},
      {"lighttracer", "lighttracer", render::Strategy::mis, 256},
      {"bdpt", "bdpt", render::Strategy::mis, 128}};
  std::vector<std::string> names;
  const auto regions = variant_cell_means(*scene, variants, 3, 11, 16, 12, names);
  expect_regions_agree(regions, 0, names, [](std::size_t k) { return cell_name(k, 4); });
}

// pbrt-v4's invisible area light (a constant alpha of 0): no ray hits it, so its light is found
// only through the strategies that sample it; bdpt must leave out those that would hit it and
// keep its light samples' densities per area. path (mis) and bdpt agree by region (the light
// tracer's splats carry no per-pixel variance for a z-test).
TEST(AnalyticLights, InvisibleLightThroughPathAndBdpt) {
  const auto scene = scene_from_text(
      std::string(kAgreementCamera) +
      "AttributeBegin\n"
      "  AreaLightSource \"diffuse\" \"rgb L\" [ 3 3 3 ]\n"
      "  Shape \"trianglemesh\" \"point3 P\" [ -1 -1 2.5  -1 1 2.5  1 1 2.5  1 -1 2.5 ]\n"
      "    \"integer indices\" [ 0 1 2  0 2 3 ] \"float alpha\" 0\n"
      "AttributeEnd\n"
      "Material \"diffuse\" \"rgb reflectance\" [ 0.6 0.6 0.6 ]\n"
      "Shape \"disk\" \"float radius\" [ 6 ]\n");
  const std::vector<IntegratorVariant> variants = {{"path", "path", render::Strategy::mis, 256},
                                                   {"bdpt", "bdpt", render::Strategy::mis, 128}};
  std::vector<std::string> names;
  const auto regions = variant_cell_means(*scene, variants, 3, 31, 16, 12, names);
  expect_regions_agree(regions, 0, names, [](std::size_t k) { return cell_name(k, 4); });
}

}  // namespace
}  // namespace ruleta::test
