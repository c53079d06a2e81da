// path --strategy mis, lighttracer and bdpt converge to the same image: on small Cornell-like
// scenes (bidir_scenes.h) with an area, a point and a sphere light, a glossy conductor
// (roughness 0.3) and a smooth dielectric, the 4×4 region means and the image mean of bdpt and
// of lighttracer agree with path's. Error bars from 20 replicate renders each; Welch t-tests
// (conservative degrees of freedom) with a Bonferroni correction over all comparisons of a
// test case, false-alarm rate 1e-6 per test case. Light tracing cannot see a point through a
// specular vertex next to the camera: on the dielectric scene it is compared only on pixels
// whose filter footprint does not see the glass. bdpt with s ≤ 1 (a path tracer with NEE and
// MIS) is compared with path the same way. A point light in view is imaged by light tracing and
// by BDPT's s = 1, t = 1 (a delta light seen by a pinhole gives a finite pixel value), never by
// a path tracer: pixels within the filter radius of its image are left out of the comparisons.
// A spot light (smooth falloff, emission sampled ∝ its intensity) is compared the same way, on
// the glossy sphere. Infinite and distant lights start light sub-paths too: on the scenes lit by
// them (an area light plus a constant sky, a constant sky alone through the open front of the box,
// a distant light) the strategies s ≥ 2 from the light vertex at infinity are shown to contribute
// (a strategy recorder), so the agreement covers their MIS weights; and bdpt's image on the sky
// scene is bit-identical across thread counts.
#include <gtest/gtest.h>

#include <mutex>

#include "render/bidir_scenes.h"
#include "render/integrators/bdpt_recorder.h"
#include "render/render_scene_util.h"
#include "render/replicates.h"
#include "support/param_name.h"

namespace ruleta::test {
namespace {

constexpr int kRes = 16, kGrid = 4, kReplicates = 20, kSpp = 8;

// Pixels whose filter footprint (a 7×7 grid of camera rays over the pixel ± its filter radius)
// does not see a specular surface directly.
std::vector<char> no_specular_in_view(const render::Scene& scene) {
  std::vector<char> mask(std::size_t(kRes * kRes), 1);
  const render::Vec2 r = scene.filter.radius();
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x)
      for (int j = 0; j < 7; ++j)
        for (int i = 0; i < 7; ++i) {
          const render::Vec2 p{x + 0.5 + r.x * (i / 3.0 - 1.0), y + 0.5 + r.y * (j / 3.0 - 1.0)};
          const auto hit = scene.intersect(scene.camera->generate_ray(p));
          if (hit && hit->material->bsdf(*hit, render::BsdfArena::for_this_thread()).is_specular())
            mask[std::size_t(y) * kRes + x] = 0;
        }
  return mask;
}

// Leaves out the pixels whose filter footprint covers the raster point of world point p.
void mask_point_image(const render::Scene& scene, render::Vec3 p, std::vector<char>& mask) {
  const render::Vec3 eye = scene.camera->position();
  const auto raster = scene.camera->raster_of_ray(eye, p - eye, {2, 2});
  if (!raster) return;
  const render::Vec2 r = scene.filter.radius();
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x)
      if (std::abs(x + 0.5 - raster->x) <= r.x + 0.5 && std::abs(y + 0.5 - raster->y) <= r.y + 0.5)
        mask[std::size_t(y) * kRes + x] = 0;
}

// bidir_scene with its distant light replaced by a constant infinite light (the sky).
std::string sky_scene(BidirObject object, int w, int h) {
  std::string s = bidir_scene(BidirLight::distant, object, w, h);
  const auto at = s.find("LightSource \"distant\"");
  return s.replace(at, s.find('\n', at) - at, "LightSource \"infinite\" \"rgb L\" [ 0.5 0.6 0.8 ]");
}

struct ConsistencyCase {
  BidirLight light;
  BidirObject object;
  const char* label;
  bool sky = false;  // sky_scene(object) instead of bidir_scene(light, object)
};

// Sums the MIS-weighted contributions (channel mean) of the strategies s ≥ 2 whose light vertex
// is at infinity, and counts them.
class FromInfinity final : public render::BdptRecorder {
 public:
  void record(const render::StrategyRecord& r) override {
    if (r.s < 2 || !r.path[0].at_infinity() || !(r.weight > 0.0)) return;
    const double v = (r.unweighted.r + r.unweighted.g + r.unweighted.b) / 3.0 * r.weight;
    std::lock_guard<std::mutex> lock(m_);
    ++count;
    weighted += v;
  }
  long count = 0;
  double weighted = 0.0;

 private:
  std::mutex m_;
};

class BidirConsistency : public ::testing::TestWithParam<ConsistencyCase> {};

TEST_P(BidirConsistency, PathLightTracerAndBdptAgree) {
  const ConsistencyCase c = GetParam();
  const auto scene = scene_from_text(c.sky ? sky_scene(c.object, kRes, kRes)
                                           : bidir_scene(c.light, c.object, kRes, kRes));
  render::IntegratorSettings s;
  s.maxdepth = 5;
  const bool specular = c.object == BidirObject::glass || c.object == BidirObject::mirror;
  std::vector<char> all(kRes * kRes, 1);
  if (c.light == BidirLight::point || c.light == BidirLight::spot)
    mask_point_image(*scene, {0.2, 1.7, -0.1}, all);  // bidir_scenes.h
  std::vector<char> mask = specular ? no_specular_in_view(*scene) : all;
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] && all[i];
  const auto path =
      replicate_regions(*scene, "path", s, kSpp, kReplicates, kGrid, kGrid, 1000, &all);
  const auto path_masked =
      replicate_regions(*scene, "path", s, kSpp, kReplicates, kGrid, kGrid, 1000, &mask);
  const auto bdpt =
      replicate_regions(*scene, "bdpt", s, kSpp, kReplicates, kGrid, kGrid, 2000, &all);
  const auto light =
      replicate_regions(*scene, "lighttracer", s, kSpp, kReplicates, kGrid, kGrid, 3000, &mask);
  render::IntegratorSettings s1 = s;
  s1.max_light_vertices = 1;
  const auto bdpt1 =
      replicate_regions(*scene, "bdpt", s1, kSpp, kReplicates, kGrid, kGrid, 4000, &all);
  const int tests = 3 * int(path.mean.size());
  const double z = replicate_critical_value(1e-6, tests, kReplicates, kReplicates);
  auto check = [&](const ReplicateRegions& a, const ReplicateRegions& ref, const char* name) {
    int compared = 0;
    for (std::size_t k = 0; k < a.mean.size(); ++k) {
      if (std::isnan(a.mean[k]) || std::isnan(ref.mean[k])) continue;
      ++compared;
      EXPECT_LT(std::abs(a.mean[k] - ref.mean[k]),
                z * std::hypot(a.standard_error[k], ref.standard_error[k]))
          << c.label << ": " << name << " region " << k << ": " << a.mean[k] << " ± "
          << a.standard_error[k] << " vs path " << ref.mean[k] << " ± " << ref.standard_error[k];
    }
    EXPECT_GE(compared, 5) << c.label << " " << name;
  };
  check(bdpt, path, "bdpt");
  check(light, path_masked, "lighttracer");
  check(bdpt1, path, "bdpt s≤1");
  EXPECT_GT(path.mean.back(), 0.01);
  if (c.sky || c.light == BidirLight::area_and_infinite || c.light == BidirLight::distant) {
    // Light sub-paths from the light at infinity take part: their s ≥ 2 strategies make a
    // sizeable share of the image (not a vacuous agreement). Deterministic (fixed seed).
    FromInfinity rec;
    render::IntegratorSettings sr = s;
    sr.recorder = &rec;
    const auto r = render_scene(*scene, "bdpt", 2, sr, 5000, 1);
    const double total =
        region_mean(*r.film, 0, 0, kRes, kRes).mean * kRes * kRes * 2;  // Σ over samples
    EXPECT_GT(rec.count, 100) << c.label;
    EXPECT_GT(rec.weighted, 0.01 * total)
        << c.label << ": s ≥ 2 from infinity " << rec.weighted << " of " << total;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, BidirConsistency,
    ::testing::Values(ConsistencyCase{BidirLight::area, BidirObject::diffuse, "area light"},
                      ConsistencyCase{BidirLight::point, BidirObject::diffuse, "point light"},
                      ConsistencyCase{BidirLight::spot, BidirObject::glossy, "spot light"},
                      ConsistencyCase{BidirLight::sphere, BidirObject::diffuse, "sphere light"},
                      ConsistencyCase{BidirLight::area, BidirObject::glossy, "glossy"},
                      ConsistencyCase{BidirLight::area, BidirObject::glass, "dielectric"},
                      ConsistencyCase{BidirLight::area_and_infinite, BidirObject::diffuse,
                                      "infinite light"},
                      ConsistencyCase{BidirLight::area, BidirObject::glossy, "sky alone", true},
                      ConsistencyCase{BidirLight::distant, BidirObject::diffuse, "distant light"}),
    [](const auto& info) { return test::name_part(info.param.label); });

// bdpt with light sub-paths from the sky (splats included) is bit-identical across thread counts.
TEST(BidirDeterminism, SkyBdptIdenticalAcrossThreads) {
  const auto scene = scene_from_text(sky_scene(BidirObject::glass, kRes, kRes));
  render::IntegratorSettings s;
  s.maxdepth = 5;
  const auto one = render_scene(*scene, "bdpt", 4, s, 77, 1, 4);
  const auto two = render_scene(*scene, "bdpt", 4, s, 77, 2, 4);
  const auto a = one.film->image(), b = two.film->image();
  ASSERT_EQ(a.size(), b.size());
  int differ = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i], sum += a[i];
  EXPECT_EQ(differ, 0);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace ruleta::test
