// White furnace: the camera inside a closed diffuse sphere of albedo ρ that emits L_e
// everywhere sees L = L_e/(1 − ρ) in every pixel (the Neumann series Σ ρᵏ L_e), for every
// integrator and strategy. Two checks per case: the image mean within 0.5 % of the exact
// value (its standard error is below 0.1 %, asserted, so this is a 5σ test), and every pixel within
// a z-test at a Bonferroni-corrected false-alarm rate of 1e-6 for the whole image.
#include <gtest/gtest.h>

#include <cmath>

#include "mc/statistics.h"
#include "render/render_scene_util.h"

namespace ruleta::test {
namespace {

std::string furnace_scene(double albedo, double Le) {
  return "LookAt 0 0 0  0 0 1  0 1 0\nCamera \"perspective\" \"float fov\" [ 60 ]\n"
         "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\n"
         "PixelFilter \"box\"\nWorldBegin\n"
         "Material \"diffuse\" \"rgb reflectance\" [ " +
         std::to_string(albedo) + " " + std::to_string(albedo) + " " + std::to_string(albedo) +
         " ]\n"
         "AreaLightSource \"diffuse\" \"rgb L\" [ " +
         std::to_string(Le) + " " + std::to_string(Le) + " " + std::to_string(Le) +
         " ] \"bool twosided\" true\n"
         "Shape \"sphere\" \"float radius\" [ 3 ]\n";
}

struct Case {
  const char* integrator;
  render::Strategy strategy;
  mc::mis::Heuristic heuristic;
  const char* label;
};

class SceneFurnace : public ::testing::TestWithParam<double> {};

TEST_P(SceneFurnace, EveryIntegratorSeesLeOverOneMinusRho) {
  const Case cases[] = {
      {"randomwalk", render::Strategy::bsdf, mc::mis::power(), "randomwalk"},
      {"path", render::Strategy::bsdf, mc::mis::power(), "path bsdf"},
      {"path", render::Strategy::light, mc::mis::power(), "path light"},
      {"path", render::Strategy::mis, mc::mis::power(), "path mis power"},
      {"path", render::Strategy::mis, mc::mis::balance(), "path mis balance"},
  };
  {
    const double albedo = GetParam();
    const double Le = 0.7, exact = Le / (1.0 - albedo);
    const auto scene = scene_from_text(furnace_scene(albedo, Le));
    for (const Case& c : cases) {
      render::IntegratorSettings s;
      s.maxdepth = 400;  // ρ^401 < 1e-18: the truncation is invisible
      s.strategy = c.strategy;
      s.heuristic = c.heuristic;
      // Paths have a relative spread of ~55 % (ρ = 0.5) and ~95 % (ρ = 0.9) per sample; these
      // counts put the image mean's standard error below 0.1 %, so the 0.5 % band is a 5σ test.
      const int spp = albedo < 0.7 ? 20000 : 56000;
      const auto r = render_scene(*scene, c.integrator, spp, s, 1, 0, /*tile_size=*/1);
      const auto& film = *r.film;
      const RegionMean all = region_mean(film, 0, 0, film.width(), film.height());
      EXPECT_NEAR(all.mean, exact, 0.005 * exact) << c.label << " ρ=" << albedo;
      EXPECT_LT(all.standard_error, 0.001 * exact) << c.label;
      const double z = mc::normal_quantile(1.0 - 0.5e-6 / (film.width() * film.height()));
      for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
          const RegionMean p = region_mean(film, x, y, x + 1, y + 1);
          ASSERT_LT(std::abs(p.mean - exact), z * p.standard_error + 1e-12)
              << c.label << " ρ=" << albedo << " pixel " << x << "," << y;
        }
      EXPECT_EQ(r.stats.nan_samples, 0u);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Albedo, SceneFurnace, ::testing::Values(0.5, 0.9));

}  // namespace
}  // namespace ruleta::test
