// Depth of field in light transport: with a thin-lens camera (radius 0.5, focused at 1.5, in
// front of the box, so the box is blurred by several pixels) light tracing and BDPT — which
// reach the camera through its importance W_e and sample_wi's lens points — converge to the
// path tracer's image, which only generates camera rays. On small Cornell-like scenes
// (bidir_scenes.h), 4×4 region means and the image mean from 40 replicate renders of 16 spp each;
// Welch t-tests (conservative degrees of freedom) with a Bonferroni correction over all comparisons
// of a case, false-alarm rate 1e-6 per case (as bidirectional_consistency_test.cpp). The agreement
// is not vacuous: the pinhole image differs from the lens image in some region beyond the same
// critical value. And renders with a lens are bit-identical with one and two threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "render/bidir_scenes.h"
#include "render/render_scene_util.h"
#include "render/replicates.h"
#include "support/param_name.h"

namespace ruleta::test {
namespace {

constexpr int kRes = 16, kGrid = 4, kReplicates = 40, kSpp = 16;

std::string lens_scene(BidirLight light, BidirObject object) {
  std::string s = bidir_scene(light, object, kRes, kRes);
  const std::string camera = "Camera \"perspective\" \"float fov\" [ 40 ]";
  s.replace(s.find(camera), camera.size(),
            camera + " \"float lensradius\" [ 0.5 ] \"float focaldistance\" [ 1.5 ]");
  return s;
}

struct LensCase {
  BidirLight light;
  BidirObject object;
  const char* label;
};

class LensAgreement : public ::testing::TestWithParam<LensCase> {};

TEST_P(LensAgreement, LightTracerAndBdptAgreeWithPath) {
  const LensCase c = GetParam();
  const auto scene = scene_from_text(lens_scene(c.light, c.object));
  ASSERT_TRUE(scene->camera->has_lens());
  render::IntegratorSettings s;
  s.maxdepth = 5;
  const auto path = replicate_regions(*scene, "path", s, kSpp, kReplicates, kGrid, kGrid, 1000);
  const auto bdpt = replicate_regions(*scene, "bdpt", s, kSpp, kReplicates, kGrid, kGrid, 2000);
  const auto light =
      replicate_regions(*scene, "lighttracer", s, kSpp, kReplicates, kGrid, kGrid, 3000);
  const int tests = 2 * int(path.mean.size());
  const double z = replicate_critical_value(1e-6, tests, kReplicates, kReplicates);
  auto check = [&](const ReplicateRegions& a, const char* name) {
    double worst = 0.0;
    for (std::size_t k = 0; k < a.mean.size(); ++k)
      worst = std::max(worst, std::abs(a.mean[k] - path.mean[k]) /
                                  std::hypot(a.standard_error[k], path.standard_error[k]));
    std::printf("  %s: %s against path, largest region difference %.2f sigma\n", c.label, name,
                worst);
    for (std::size_t k = 0; k < a.mean.size(); ++k)
      EXPECT_LT(std::abs(a.mean[k] - path.mean[k]),
                z * std::hypot(a.standard_error[k], path.standard_error[k]))
          << c.label << ": " << name << " region " << k << ": " << a.mean[k] << " ± "
          << a.standard_error[k] << " vs path " << path.mean[k] << " ± " << path.standard_error[k];
  };
  check(bdpt, "bdpt");
  check(light, "lighttracer");
  EXPECT_GT(path.mean.back(), 0.01);

  // The lens changes the image: some region of the pinhole render differs beyond z.
  const auto pinhole = scene_from_text(bidir_scene(c.light, c.object, kRes, kRes));
  const auto sharp = replicate_regions(*pinhole, "path", s, kSpp, kReplicates, kGrid, kGrid, 5000);
  double largest = 0.0;
  for (std::size_t k = 0; k < sharp.mean.size(); ++k)
    largest = std::max(largest, std::abs(sharp.mean[k] - path.mean[k]) /
                                    std::hypot(sharp.standard_error[k], path.standard_error[k]));
  EXPECT_GT(largest, z) << c.label << ": the lens should blur the image measurably";
  std::printf("  %s: lens against pinhole, largest region difference %.1f sigma (z = %.2f)\n",
              c.label, largest, z);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, LensAgreement,
    ::testing::Values(LensCase{BidirLight::area, BidirObject::diffuse, "area light"},
                      LensCase{BidirLight::sphere, BidirObject::glossy, "sphere light glossy"}),
    [](const auto& info) { return test::name_part(info.param.label); });

TEST(LensDeterminism, IdenticalAcrossThreadsAndDifferentFromThePinhole) {
  const auto scene = scene_from_text(lens_scene(BidirLight::area, BidirObject::glass));
  const auto pinhole =
      scene_from_text(bidir_scene(BidirLight::area, BidirObject::glass, kRes, kRes));
  render::IntegratorSettings s;
  s.maxdepth = 5;
  for (const char* integrator : {"path", "lighttracer", "bdpt"}) {
    const auto one = render_scene(*scene, integrator, 3, s, 77, 1, 4);
    const auto two = render_scene(*scene, integrator, 3, s, 77, 2, 4);
    EXPECT_EQ(one.film->image(), two.film->image()) << integrator;
    const auto sharp = render_scene(*pinhole, integrator, 3, s, 77, 2, 4);
    EXPECT_NE(one.film->image(), sharp.film->image()) << integrator;
  }
}

}  // namespace
}  // namespace ruleta::test
