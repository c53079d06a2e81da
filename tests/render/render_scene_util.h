// Renders a pbrt-v4 scene given as text (or a file) with a named integrator, for the
// renderer's statistical tests.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/pbrt/parser.h"
#include "mc/mis.h"
#include "mc/statistics.h"
#include "render/film.h"
#include "render/integrators/integrator.h"
#include "render/render_driver.h"
#include "render/scene_builder.h"

namespace ruleta::test {

struct Rendered {
  std::unique_ptr<render::Film> film;
  render::RenderStats stats;
};

inline std::unique_ptr<render::Scene> scene_from_text(const std::string& text, int w = 0,
                                                      int h = 0) {
  render::BuildOptions b;
  if (w > 0) b.resolution = std::make_pair(w, h);
  return render::build_scene(io::parse_pbrt_string(text, "test.pbrt", "."), b);
}

inline std::unique_ptr<render::Scene> scene_from_file(const std::string& path, int w = 0,
                                                      int h = 0) {
  render::BuildOptions b;
  if (w > 0) b.resolution = std::make_pair(w, h);
  return render::build_scene(io::parse_pbrt_file(path), b);
}

inline Rendered render_scene(const render::Scene& scene, const std::string& integrator, int spp,
                             render::IntegratorSettings settings, std::uint64_t seed = 1,
                             int threads = 0, int tile_size = 16) {
  const auto integ = render::make_integrator(integrator, scene, settings);
  Rendered r;
  r.film =
      std::make_unique<render::Film>(scene.camera->width(), scene.camera->height(), scene.sensor);
  render::RenderOptions o;
  o.spp = spp;
  o.seed = seed;
  o.threads = threads;
  o.tile_size = tile_size;
  r.stats = render::render(scene, *integ, *r.film, o);
  return r;
}

// Mean of channel-averaged pixel values over [x0, x1) × [y0, y1), with the standard error of
// that mean from the per-pixel variances (pixels are independent; channels are combined
// conservatively, as if perfectly correlated).
struct RegionMean {
  double mean = 0.0, standard_error = 0.0;
};
inline RegionMean region_mean(const render::Film& film, int x0, int y0, int x1, int y1) {
  const auto img = film.image();
  const auto var = film.variance_image();
  double s = 0.0, v = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = 3 * (std::size_t(y) * film.width() + x);
      s += (img[i] + img[i + 1] + img[i + 2]) / 3.0;
      const double sd = (std::sqrt(var[i]) + std::sqrt(var[i + 1]) + std::sqrt(var[i + 2])) / 3.0;
      v += sd * sd;
      ++n;
    }
  return {s / n, std::sqrt(v) / n};
}

// Every variant's region means against the reference variant's: two-sided z-tests of the
// differences (the variants are independent renders), Bonferroni-corrected over all
// (variants − 1) × regions comparisons so the family's false-alarm rate is `alpha`.
// regions[v][k] is region k of variant v; names[v] and region_name(k) label failures.
template <typename RegionName>
void expect_regions_agree(const std::vector<std::vector<RegionMean>>& regions,
                          std::size_t reference, const std::vector<std::string>& names,
                          RegionName region_name, double alpha = 1e-6) {
  ASSERT_GE(regions.size(), 2u);
  ASSERT_EQ(names.size(), regions.size());
  const std::size_t tests = (regions.size() - 1) * regions[reference].size();
  const double z = mc::normal_quantile(1.0 - 0.5 * alpha / double(tests));
  for (std::size_t v = 0; v < regions.size(); ++v) {
    if (v == reference) continue;
    ASSERT_EQ(regions[v].size(), regions[reference].size());
    for (std::size_t k = 0; k < regions[v].size(); ++k) {
      const RegionMean& a = regions[v][k];
      const RegionMean& b = regions[reference][k];
      EXPECT_LT(std::abs(a.mean - b.mean), z * std::hypot(a.standard_error, b.standard_error))
          << names[v] << " vs " << names[reference] << ", " << region_name(k) << ": " << a.mean
          << " ± " << a.standard_error << " vs " << b.mean << " ± " << b.standard_error;
    }
  }
}

}  // namespace ruleta::test
