// Light tracing as BDPT's strategies (s, t = 1): lighttracer's recorded image of strategy
// (s, 1) estimates what bdpt's *unweighted* (s, 1) image estimates — the contribution of the
// paths y_0 … y_{s−1}, camera that this one strategy can make. The two estimators differ by
// construction (bdpt's s = 1 samples its light point by next-event estimation from the camera,
// lighttracer's by emission; the sub-paths consume the sampler differently), so only the
// expectations agree, and that is what is tested. Depth 0 (the emitter seen directly): bdpt
// makes it by (0, 2) only, for area lights (bdpt_mis.h), so lighttracer's (1, 1) is compared
// with bdpt's unweighted (0, 2) — two strategies for the same paths. Per scene, region means (2×2
// regions and the whole image) of each strategy s = 1 … maxdepth + 1 over 40 independent replicate
// renders of each integrator (disjoint seeds), compared by a two-sample t-test with 39 degrees of
// freedom (t = 6.7), Bonferroni-corrected over the 4 strategies × 5 regions at a total false-alarm
// rate of 1e-6 per test case. The standard error of each whole-image difference is asserted below
// 2 % of the mean (measured 0.04–0.9 %), so a bias of a few percent in either integrator's
// strategy is caught. The floor's tilted shading normals make the adjoint shading-normal
// correction part of what must agree: without it in lighttracer's connection (a 3 % bias of
// s = 2) both cases fail, at 17σ and 12σ.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <ostream>
#include <utility>
#include <vector>

#include "render/bidir_scenes.h"
#include "render/integrators/bdpt_recorder.h"
#include "render/replicates.h"

namespace ruleta::test {
namespace {

constexpr int kMaxdepth = 3;  // strategies s = 1 … 4 (t = 1)
constexpr int kStrategies = kMaxdepth + 1;
constexpr int kGrid = 2;  // 2×2 regions + the whole image
constexpr int kRegions = kGrid * kGrid + 1;
constexpr int kReplicates = 40;

#if defined(__SANITIZE_ADDRESS__)
constexpr int kSpp = 4;               // 1/8 of the samples: standard errors ×2.8 …
constexpr double kBoundFactor = 3.0;  // … and the precision bound with them
#else
constexpr int kSpp = 32;  // per replicate: 6144 light paths (16×12 pixels)
constexpr double kBoundFactor = 1.0;
#endif

// Region means of the (s, 1) images of one render: [s − 1][region], channels averaged.
// lighttracer: its images (weighted = unweighted, weight 1); bdpt: the unweighted ones, with
// (0, 2) in the place of (1, 1).
std::vector<std::vector<double>> strategy_regions(const render::Scene& scene,
                                                  const std::string& integrator, int spp,
                                                  std::uint64_t seed) {
  const int w = scene.camera->width(), h = scene.camera->height();
  render::StrategyImages images(w, h, scene.filter);
  render::IntegratorSettings s;
  s.maxdepth = kMaxdepth;
  s.recorder = &images;
  const auto out = render_scene(scene, integrator, spp, s, seed);
  std::vector<std::vector<double>> reg(kStrategies, std::vector<double>(kRegions, 0.0));
  const double paths_per_pixel = double(out.stats.camera_samples) / (double(w) * h);
  const bool bdpt = integrator == "bdpt";
  for (auto& [key, im] : images.images(paths_per_pixel)) {
    const auto [sv, tv] = key;
    // bdpt leaves depth-0 paths of non-delta lights (both scenes here) to (0, 2), never (1, 1).
    if (bdpt) {
      EXPECT_FALSE(sv == 1 && tv == 1) << "bdpt ran (1, 1) for an area light";
    }
    int slot = -1;
    if (tv == 1)
      slot = sv - 1;
    else if (bdpt && sv == 0 && tv == 2)
      slot = 0;
    else
      continue;
    EXPECT_GE(slot, 0) << integrator;
    EXPECT_LT(slot, kStrategies) << integrator;
    if (slot < 0 || slot >= kStrategies) continue;
    const auto img = im.unweighted->image();
    std::vector<double>& r = reg[std::size_t(slot)];
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = 3 * (std::size_t(y) * w + x);
        const double v = (img[i] + img[i + 1] + img[i + 2]) / 3.0;
        r[std::size_t((y * kGrid / h) * kGrid + x * kGrid / w)] += v;
        r[kRegions - 1] += v;
      }
    const double pixels_per_region = double(w) * h / (kGrid * kGrid);
    for (int k = 0; k + 1 < kRegions; ++k) r[std::size_t(k)] /= pixels_per_region;
    r[kRegions - 1] /= double(w) * h;
  }
  return reg;
}

struct Replicated {
  std::vector<std::vector<double>> mean, standard_error;  // [s − 1][region]
};

Replicated replicate_strategies(const render::Scene& scene, const std::string& integrator,
                                std::uint64_t seed0) {
  std::vector<std::vector<double>> sum(kStrategies, std::vector<double>(kRegions, 0.0)), sum2 = sum;
  for (int r = 0; r < kReplicates; ++r) {
    const auto reg = strategy_regions(scene, integrator, kSpp, seed0 + std::uint64_t(r));
    for (int s = 0; s < kStrategies; ++s)
      for (int k = 0; k < kRegions; ++k)
        sum[s][k] += reg[s][k], sum2[s][k] += reg[s][k] * reg[s][k];
  }
  Replicated out{sum, sum};
  for (int s = 0; s < kStrategies; ++s)
    for (int k = 0; k < kRegions; ++k) {
      const double m = sum[s][k] / kReplicates;
      const double var = std::max(0.0, (sum2[s][k] - kReplicates * m * m) / (kReplicates - 1));
      out.mean[s][k] = m;
      out.standard_error[s][k] = std::sqrt(var / kReplicates);
    }
  return out;
}

struct SceneCase {
  BidirLight light;
  BidirObject object;
  const char* name;
};

void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.name; }

class LightTracerStrategies : public ::testing::TestWithParam<SceneCase> {};

TEST_P(LightTracerStrategies, AgreeWithBdptUnweightedStrategies) {
  const SceneCase c = GetParam();
  // The image-wide box filter keeps every splat inside the image (no mass lost at the border
  // is part of either estimate) and makes regions sharp.
  const auto scene = scene_from_text(bidir_scene(c.light, c.object, 16, 12, "\"box\""));
  const Replicated lt = replicate_strategies(*scene, "lighttracer", 1000);
  const Replicated bd = replicate_strategies(*scene, "bdpt", 5000);
  const double crit =
      replicate_critical_value(1e-6, kStrategies * kRegions, kReplicates, kReplicates);
  for (int s = 0; s < kStrategies; ++s) {
    for (int k = 0; k < kRegions; ++k) {
      const double se = std::hypot(lt.standard_error[s][k], bd.standard_error[s][k]);
      // ≤: a region neither strategy reaches is 0 ± 0 in both.
      EXPECT_LE(std::abs(lt.mean[s][k] - bd.mean[s][k]), crit * se)
          << c.name << " strategy (" << s + 1 << ", 1)" << (s == 0 ? " vs bdpt (0, 2)" : "")
          << ", region " << k << ": lighttracer " << lt.mean[s][k] << " ± "
          << lt.standard_error[s][k] << ", bdpt unweighted " << bd.mean[s][k] << " ± "
          << bd.standard_error[s][k];
    }
    const double whole = bd.mean[s][kRegions - 1];
    EXPECT_GT(lt.mean[s][kRegions - 1], 0.0) << c.name << " s=" << s + 1;
    EXPECT_GT(whole, 0.0) << c.name << " s=" << s + 1;
    EXPECT_LT(std::hypot(lt.standard_error[s][kRegions - 1], bd.standard_error[s][kRegions - 1]),
              kBoundFactor * 0.02 * whole)
        << c.name << " s=" << s + 1 << ": the test must be able to see a few percent";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, LightTracerStrategies,
    ::testing::Values(SceneCase{BidirLight::area, BidirObject::diffuse, "area_diffuse"},
                      SceneCase{BidirLight::sphere, BidirObject::glossy, "sphere_glossy"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ruleta::test
