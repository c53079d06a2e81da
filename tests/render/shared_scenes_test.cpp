// The third-party scenes of ../shared/scenes (skipped when the folder is absent):
// - the Cornell box at reduced resolution matches Bitterli's Tungsten render: image mean
//   and each of a 4×4 grid of region means within 3 % at convergence (z-tests against the
//   band, below);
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

// "Within 3 % at convergence" as a test that can fail and does not flake: each region's ratio
// r̂ = ours/Tungsten carries the standard error of our 4096-spp estimate (per-pixel variances;
// Tungsten's 1024² image, box-filtered 16×, is taken as exact), and a region fails when its
// deviation is beyond 3 % by more than z = 5.3 standard errors (one-sided, Bonferroni over the
// 17 checks: false-alarm rate 1e-6 for the whole test). It must be able to fail: every standard
// error is asserted below 0.4 % of the region's mean (measured 0.06–0.15 % in 15 of the 17,
// 0.24–0.32 % in the two below the light and in (2,3)), so no region passes with a converged
// deviation above 3 % + 5.3·σ (3.3–3.8 % for most, ≤ 5.1 % at worst). Converged (8192 spp): image
// 0.998, regions 0.972–1.000; the lowest, (2,3), the floor in front of the short box, lies
// 0.3 % inside the band — a plain 3 % check on one 512-spp render (σ ≈ 0.9 % there) passed or
// failed by seed.
TEST(SharedScenes, CornellBoxMatchesTungstenReference) {
  if (!have("cornell-box/scene-v4.pbrt")) GTEST_SKIP() << "no ../shared/scenes";
  const int res = 64;
  const auto scene = scene_from_file(kScenes + "/cornell-box/scene-v4.pbrt", res, res);
  render::IntegratorSettings s;
  s.maxdepth = scene->settings.maxdepth;
  const auto r = render_scene(*scene, "path", 4096, s);
  const io::Image ref = io::read_image(kScenes + "/cornell-box/TungstenRender.exr");
  ASSERT_EQ(ref.width % res, 0);
  const io::Image small = io::downsample_box(ref, ref.width / res);
  const auto b = io::region_means(small, 4, 4);
  ASSERT_EQ(b.size(), 16u);
  const double z = mc::normal_quantile(1.0 - 1e-6 / 17.0);
  auto check = [&](const RegionMean& a, double reference, const std::string& what) {
    const double ratio = a.mean / reference, se = a.standard_error / reference;
    EXPECT_LT(se, 0.004) << what << ": too noisy to test";
    EXPECT_LT(std::abs(ratio - 1.0) - 0.03, z * se)
        << what << " ours " << a.mean << " ± " << a.standard_error << " tungsten " << reference;
  };
  double mb = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      check(region_mean(*r.film, i * 16, j * 16, i * 16 + 16, j * 16 + 16), b[j * 4 + i],
            "region " + std::to_string(i) + "," + std::to_string(j));
      mb += b[j * 4 + i];
    }
  check(region_mean(*r.film, 0, 0, res, res), mb / 16.0, "image");
}

TEST(SharedScenes, IntegratorsAgreeOnCornellBox) {
  if (!have("cornell-box/scene-v4.pbrt")) GTEST_SKIP() << "no ../shared/scenes";
  const auto scene = scene_from_file(kScenes + "/cornell-box/scene-v4.pbrt", 32, 32);
  struct Variant {
    const char* integrator;
    render::Strategy strategy;
  };
  const Variant variants[] = {{"randomwalk", render::Strategy::bsdf},
                              {"path", render::Strategy::bsdf},
                              {"path", render::Strategy::light},
                              {"path", render::Strategy::mis}};
  std::vector<std::vector<RegionMean>> regions;
  for (const Variant& v : variants) {
    render::IntegratorSettings s;
    s.maxdepth = 16;
    s.strategy = v.strategy;
    const auto r = render_scene(*scene, v.integrator, 256, s, 7);
    std::vector<RegionMean> rm;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        rm.push_back(region_mean(*r.film, i * 8, j * 8, i * 8 + 8, j * 8 + 8));
    rm.push_back(region_mean(*r.film, 0, 0, 32, 32));
    regions.push_back(rm);
  }
  // randomwalk, path bsdf and path light against path mis: 3 × 17 z-tests, 1e-6 in all.
  expect_regions_agree(
      regions, 3, {"randomwalk", "path bsdf", "path light", "path mis"}, [](std::size_t k) {
        return k == 16 ? std::string("whole image")
                       : "region " + std::to_string(k % 4) + "," + std::to_string(k / 4);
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
