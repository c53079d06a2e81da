// randomwalk, path --strategy bsdf, light and mis (power and balance heuristics) converge to
// the same image on a glossy scene: rough copper (GGX α = 0.2 on a sphere, α = 0.3 on a tilted
// plate) in a diffuse room corner, lit by a sphere light and a quad light just out of view,
// seen in the glossy reflections — the case where the MIS weights and the light pdfs matter;
// and the same scene with layered BSDFs (a coated conductor plate, a coated diffuse sphere).
//
// Each variant is rendered once (its own seed); the mean over the image and over a 3×3 grid
// of regions carries the standard error of render_scene_util.h's region_mean (per-pixel film
// variances; all the estimators here have bounded weights — α ≥ 0.2 and lights of finite
// solid angle — so the sample variance is a sound error bar). Every non-reference variant is
// compared with path mis (power) region by region: a two-sided z-test of the difference,
// Bonferroni-corrected so the whole test's false-alarm rate is 1e-6.
// The test can fail: each region's standard error is asserted below 1 % of its mean (2.5 %
// for BSDF sampling alone, which finds the lights from the diffuse walls rarely) and the
// image's below 0.3 %, so an error of ~9 % in a region (z ≈ 5.6 over σ_diff ≤ 1.4 %; ~16 % for
// bsdf and randomwalk) or ~3 % over the image is caught.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mc/statistics.h"
#include "render/render_scene_util.h"

namespace ruleta::test {
namespace {

// pbrt-v4 text: a diffuse floor and back wall; camera at (0, 2.2, −6) looking at (0, 0.9, 0); y up.
// A plate leaning back against the wall and a sphere on the floor, of the given materials.
std::string glossy_scene(const std::string& plate_material, const std::string& sphere_material) {
  return R"(
LookAt 0 2.2 -6   0 0.9 0   0 1 0
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 48 ] "integer yresolution" [ 32 ] "string filename" [ "glossy.exr" ]
PixelFilter "box"
WorldBegin
Material "diffuse" "rgb reflectance" [ 0.6 0.6 0.6 ]
Shape "trianglemesh" "point3 P" [ -12 0 -7   12 0 -7   12 0 4   -12 0 4 ] "integer indices" [ 0 1 2  0 2 3 ]
Shape "trianglemesh" "point3 P" [ -12 0 4   12 0 4   12 8 4   -12 8 4 ] "integer indices" [ 0 1 2  0 2 3 ]
)" + plate_material +
         R"(
Shape "trianglemesh" "point3 P" [ -2.5 0 1.5   2.5 0 1.5   2.5 2 3   -2.5 2 3 ] "integer indices" [ 0 1 2  0 2 3 ]
)" + sphere_material +
         R"(
AttributeBegin
  Translate -0.9 0.7 0
  Shape "sphere" "float radius" [ 0.7 ]
AttributeEnd
# A spherical light, just out of view above the camera's frustum (seen in the reflections).
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 6 6 6 ]
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  Translate 2.2 3.4 -2.5
  Shape "sphere" "float radius" [ 0.45 ]
AttributeEnd
# A quad light above, out of view (two-sided, so its winding does not matter).
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 3 3 3 ] "bool twosided" true
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  Shape "trianglemesh" "point3 P" [ -2.5 3.6 -2.5   1 3.6 -2.5   1 3.6 1   -2.5 3.6 1 ] "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
)";
}

// Rough copper: GGX α = 0.3 on the plate, 0.2 on the sphere.
std::string copper(double roughness) {
  return "Material \"conductor\" \"float roughness\" [ " + std::to_string(roughness) +
         " ] \"bool remaproughness\" false\n"
         "  \"rgb eta\" [ 0.200438 0.924033 1.102212 ] \"rgb k\" [ 3.912949 2.452848 2.142188 ]";
}

struct Variant {
  const char* integrator;
  render::Strategy strategy;
  bool balance;
  const char* name;
};

void expect_strategies_agree(const std::string& scene_text) {
  const auto scene = scene_from_text(scene_text);
  const int w = scene->camera->width(), h = scene->camera->height();
  const Variant variants[] = {{"path", render::Strategy::mis, false, "path mis power"},
                              {"path", render::Strategy::mis, true, "path mis balance"},
                              {"path", render::Strategy::bsdf, false, "path bsdf"},
                              {"path", render::Strategy::light, false, "path light"},
                              {"randomwalk", render::Strategy::bsdf, false, "randomwalk"}};
  constexpr int grid = 3;
  std::vector<std::vector<RegionMean>> regions;
  std::uint64_t seed = 11;
  for (const Variant& v : variants) {
    render::IntegratorSettings s;
    s.maxdepth = 4;
    s.strategy = v.strategy;
    if (v.balance) s.heuristic = mc::mis::balance();
    const int spp =
        std::string(v.integrator) == "randomwalk" || v.strategy == render::Strategy::bsdf ? 1024
                                                                                          : 512;
    const auto r = render_scene(*scene, v.integrator, spp, s, seed++);
    EXPECT_EQ(r.stats.nan_samples, 0u) << v.name;
    std::vector<RegionMean> rm;
    for (int j = 0; j < grid; ++j)
      for (int i = 0; i < grid; ++i)
        rm.push_back(region_mean(*r.film, i * w / grid, j * h / grid, (i + 1) * w / grid,
                                 (j + 1) * h / grid));
    rm.push_back(region_mean(*r.film, 0, 0, w, h));
    // Power: BSDF sampling alone finds the lights from the diffuse wall rarely, so it may be
    // 2.5× noisier than the strategies with light sampling.
    const double max_relative_se = v.strategy == render::Strategy::bsdf ? 0.025 : 0.01;
    for (std::size_t k = 0; k < rm.size(); ++k) {
      ASSERT_GT(rm[k].mean, 0.0) << v.name << " region " << k;
      EXPECT_LT(rm[k].standard_error, max_relative_se * rm[k].mean)
          << v.name << " region " << k << ": too noisy to test";
    }
    EXPECT_LT(rm.back().standard_error, 0.003 * rm.back().mean) << v.name << " whole image";
    regions.push_back(rm);
  }
  // Bonferroni over (variants − 1) × (9 regions + the image) = 40 tests, z ≈ 5.6: two-sided 1e-6 in
  // all.
  std::vector<std::string> names;
  for (const auto& v : variants) names.push_back(v.name);
  expect_regions_agree(regions, 0, names, [&](std::size_t k) {
    return k == regions[0].size() - 1
               ? std::string("whole image")
               : "region " + std::to_string(k % grid) + "," + std::to_string(k / grid);
  });
}

TEST(GlossyAgreement, AllIntegratorsAndStrategiesConvergeToTheSameImage) {
  expect_strategies_agree(glossy_scene(copper(0.3), copper(0.2)));
}

// The same with layered BSDFs, whose f and density are random walks: the path tracer weighs
// them with a closed-form MIS density (Bsdf::mis_density) and evaluates a light sample only
// once it is unoccluded; randomwalk samples them with their full density estimate. A coated
// conductor plate (rough coat over rough copper) and an orange coated-diffuse sphere (rough
// coat; the base's spectral power colours).
TEST(GlossyAgreement, LayeredBsdfsConvergeToTheSameImage) {
  expect_strategies_agree(
      glossy_scene("Material \"coatedconductor\" \"float interface.roughness\" [ 0.15 ]\n"
                   "  \"float conductor.roughness\" [ 0.3 ] \"bool remaproughness\" false",
                   "Material \"coateddiffuse\" \"rgb reflectance\" [ 1 0.38 0.013 ]\n"
                   "  \"float roughness\" [ 0.2 ] \"bool remaproughness\" false"));
}

}  // namespace
}  // namespace ruleta::test
