// The third-party scenes of ../shared/scenes (skipped when the folder is absent):
// - the Cornell box at reduced resolution matches Bitterli's Tungsten render: image mean
//   and each of a 4×4 grid of region means within 3 % (the noise of our estimate is ~0.2 %
//   per region, so the comparison measures the renderer, not its noise);
// - randomwalk, path bsdf, light and mis agree with each other on every region: z-tests on
//   the differences with a Bonferroni-corrected false-alarm rate of 1e-6 over all of them;
// - Veach's MIS scene and the bidirectional scene load and render without NaNs.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/image.h"
#include "io/image_metrics.h"
#include "mc/statistics.h"
#include "render/render_scene_util.h"

namespace ruleta::test {
namespace {

const std::string kScenes = RULETA_SHARED_SCENES;

bool have(const std::string& rel) { return std::filesystem::exists(kScenes + "/" + rel); }

TEST(SharedScenes, CornellBoxMatchesTungstenReference) {
  if (!have("cornell-box/scene-v4.pbrt")) GTEST_SKIP() << "no ../shared/scenes";
  const int res = 64;
  const auto scene = scene_from_file(kScenes + "/cornell-box/scene-v4.pbrt", res, res);
  render::IntegratorSettings s;
  s.maxdepth = scene->settings.maxdepth;
  const auto r = render_scene(*scene, "path", 512, s);
  io::Image ours{res, res, r.film->image()};
  const io::Image ref = io::read_image(kScenes + "/cornell-box/TungstenRender.exr");
  ASSERT_EQ(ref.width % res, 0);
  const io::Image small = io::downsample_box(ref, ref.width / res);
  const auto a = io::region_means(ours, 4, 4), b = io::region_means(small, 4, 4);
  ASSERT_EQ(a.size(), b.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i] / b[i], 1.0, 0.03) << "region " << i % 4 << "," << i / 4 << " ours " << a[i] << " tungsten " << b[i];
    ma += a[i], mb += b[i];
  }
  EXPECT_NEAR(ma / mb, 1.0, 0.03);
}

TEST(SharedScenes, IntegratorsAgreeOnCornellBox) {
  if (!have("cornell-box/scene-v4.pbrt")) GTEST_SKIP() << "no ../shared/scenes";
  const auto scene = scene_from_file(kScenes + "/cornell-box/scene-v4.pbrt", 32, 32);
  struct Variant {
    const char* integrator;
    render::Strategy strategy;
  };
  const Variant variants[] = {{"randomwalk", render::Strategy::bsdf}, {"path", render::Strategy::bsdf},
                              {"path", render::Strategy::light}, {"path", render::Strategy::mis}};
  std::vector<std::vector<RegionMean>> regions;
  for (const Variant& v : variants) {
    render::IntegratorSettings s;
    s.maxdepth = 16;
    s.strategy = v.strategy;
    const auto r = render_scene(*scene, v.integrator, 256, s, 7);
    std::vector<RegionMean> rm;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) rm.push_back(region_mean(*r.film, i * 8, j * 8, i * 8 + 8, j * 8 + 8));
    rm.push_back(region_mean(*r.film, 0, 0, 32, 32));
    regions.push_back(rm);
  }
  // randomwalk, path bsdf and path light against path mis: 3 × 17 z-tests, 1e-6 in all.
  expect_regions_agree(regions, 3, {"randomwalk", "path bsdf", "path light", "path mis"}, [](std::size_t k) {
    return k == 16 ? std::string("whole image") : "region " + std::to_string(k % 4) + "," + std::to_string(k / 4);
  });
}

TEST(SharedScenes, VeachScenesRenderWithoutNaN) {
  for (const char* name : {"veach-mis", "veach-bidir"}) {
    if (!have(std::string(name) + "/scene-v4.pbrt")) GTEST_SKIP() << "no ../shared/scenes";
    const auto scene = scene_from_file(kScenes + "/" + name + "/scene-v4.pbrt", 48, 27);
    render::IntegratorSettings s;
    s.maxdepth = scene->settings.maxdepth;
    const auto r = render_scene(*scene, "path", 4, s);
    EXPECT_EQ(r.stats.nan_samples, 0u) << name;
    const RegionMean m = region_mean(*r.film, 0, 0, 48, 27);
    EXPECT_GT(m.mean, 0.0) << name;
  }
}

}  // namespace
}  // namespace ruleta::test
