// Light tracing and BDPT against answers:
// - white furnace (a closed diffuse sphere of albedo ρ emitting L_e; every pixel sees
//   L_e/(1 − ρ)): the image mean of R replicate renders agrees with the exact value by a
//   t-test (R − 1 degrees of freedom) at a false-alarm rate of 1e-6, and its standard error is
//   asserted below a bound b so that the t-test's band t·b lies within the 0.5 %.
//   R = 40 (t = 5.8), b = 0.08 %: lighttracer at ρ = 0.5 and 0.9 (a vertex reaches the image
//   with probability ~1/6 and carries 1/cos³θ, hence 216 and 225 spp per replicate on
//   32×32 pixels — four tiles, so two threads share a render; measured standard errors 0.052 %
//   and 0.056 %), bdpt at ρ = 0.5 with both heuristics
//   (630 spp; 0.055 %). bdpt at ρ = 0.9, power heuristic: ~100 connections per camera sample,
//   and a relative standard deviation per sample of ~0.85 — the random path lengths of the
//   Russian roulette (the same at a 45°, 90° or 140° field of view) — so 1.1 M camera samples:
//   R = 200 (t = 5.05), b = 0.098 % (band 0.495 %), 9 spp on 25×25 pixels (four tiles, so two
//   threads share a render); measured standard error 0.079 %, ~21 s of CPU (12 s on two
//   cores). Under AddressSanitizer (~10× slower) every case runs 1/9 of the samples against a
//   3× wider bound — the same test of unbiasedness, a weaker one of precision;
// - brightness does not depend on spp (splats are normalised per light path per pixel);
// - bit-identical images with 1 and 2 threads, splats included.
#include <gtest/gtest.h>

#include <cstdio>

#include "render/bidir_scenes.h"
#include "render/replicates.h"
#include "support/param_name.h"

namespace ruleta::test {
namespace {

std::string furnace_scene(double albedo, double Le) {
  const std::string a = std::to_string(albedo), l = std::to_string(Le);
  // A wide field of view: a light path's vertices then reach the image more often.
  return "LookAt 0 0 0  0 0 1  0 1 0\nCamera \"perspective\" \"float fov\" [ 90 ]\n"
         "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\n"
         "PixelFilter \"box\"\nWorldBegin\n"
         "Material \"diffuse\" \"rgb reflectance\" [ " +
         a + " " + a + " " + a +
         " ]\n"
         "AreaLightSource \"diffuse\" \"rgb L\" [ " +
         l + " " + l + " " + l +
         " ] \"bool twosided\" true\n"
         "Shape \"sphere\" \"float radius\" [ 3 ]\n";
}

#if defined(__SANITIZE_ADDRESS__)
constexpr int kSampleDivisor = 9;     // standard error × 3 …
constexpr double kBoundFactor = 3.0;  // … and the bound with it
#else
constexpr int kSampleDivisor = 1;
constexpr double kBoundFactor = 1.0;
#endif

struct FurnaceCase {
  const char* integrator;
  double albedo;
  int spp;  // per replicate (a multiple of kSampleDivisor)
  mc::mis::Heuristic heuristic;
  double max_relative_error;  // asserted bound on the standard error / exact
  int resolution = 4;         // square image; up to 16×16 pixels are one render tile (one thread)
  int replicates = 40;
};

void PrintTo(const FurnaceCase& c, std::ostream* os) {
  *os << c.integrator << " rho " << c.albedo << " spp " << c.spp;
}

class BidirFurnace : public ::testing::TestWithParam<FurnaceCase> {};

TEST_P(BidirFurnace, SeesLeOverOneMinusRho) {
  const FurnaceCase c = GetParam();
  const double Le = 0.7, exact = Le / (1.0 - c.albedo);
  const auto scene = scene_from_text(furnace_scene(c.albedo, Le), c.resolution, c.resolution);
  render::IntegratorSettings s;
  s.maxdepth = 400;  // ρ^401 < 1e-18
  s.heuristic = c.heuristic;
  const int replicates = c.replicates;
  const auto r =
      replicate_regions(*scene, c.integrator, s, c.spp / kSampleDivisor, replicates, 1, 1);
  const double t = mc::student_t_quantile(1.0 - 0.5e-6, replicates - 1);
  EXPECT_LT(std::abs(r.mean.back() - exact), t * r.standard_error.back())
      << c.integrator << " ρ=" << c.albedo << ": " << r.mean.back() << " ± "
      << r.standard_error.back();
  std::printf("  furnace %s rho %.1f: mean %.5f (exact %.5f), relative standard error %.4f %%\n",
              c.integrator, c.albedo, r.mean.back(), exact,
              100.0 * r.standard_error.back() / exact);
  EXPECT_LT(r.standard_error.back(), kBoundFactor * c.max_relative_error * exact)
      << c.integrator << " ρ=" << c.albedo;
}

INSTANTIATE_TEST_SUITE_P(
    Integrators, BidirFurnace,
    ::testing::Values(FurnaceCase{"lighttracer", 0.5, 216, mc::mis::power(), 0.0008, 32},
                      FurnaceCase{"lighttracer", 0.9, 225, mc::mis::power(), 0.0008, 32},
                      FurnaceCase{"bdpt", 0.5, 630, mc::mis::power(), 0.0008},
                      FurnaceCase{"bdpt", 0.5, 630, mc::mis::balance(), 0.0008},
                      FurnaceCase{"bdpt", 0.9, 9, mc::mis::power(), 0.00098, 25, 200}),
    [](const auto& info) {
      const FurnaceCase& c = info.param;
      return test::name_parts(c.integrator, "rho", c.albedo,
                              c.heuristic.kind == mc::mis::Kind::balance ? "balance" : "power");
    });

TEST(LightTracer, BrightnessDoesNotDependOnSpp) {
  // The same total light paths as 2 spp × 24 replicates and 16 spp × 3: the means agree
  // within a Bonferroni t-test over the 5 regions at 1e-6.
  const auto scene = scene_from_text(bidir_scene(BidirLight::area, BidirObject::diffuse, 16, 16));
  render::IntegratorSettings s;
  const auto a = replicate_regions(*scene, "lighttracer", s, 2, 24, 2, 2, 300);
  const auto b = replicate_regions(*scene, "lighttracer", s, 16, 12, 2, 2, 400);
  const double z = replicate_critical_value(1e-6, 5, a.replicates, b.replicates);
  for (std::size_t k = 0; k < a.mean.size(); ++k)
    EXPECT_LT(std::abs(a.mean[k] - b.mean[k]),
              z * std::hypot(a.standard_error[k], b.standard_error[k]))
        << "region " << k << ": " << a.mean[k] << " vs " << b.mean[k];
  EXPECT_GT(a.mean.back(), 0.0);
}

TEST(Bidirectional, SameImageWithOneAndTwoThreads) {
  const auto scene = scene_from_text(bidir_scene(BidirLight::sphere, BidirObject::glass, 40, 30));
  for (const char* integrator : {"lighttracer", "bdpt"}) {
    render::IntegratorSettings s;
    s.maxdepth = 6;
    const auto a = render_scene(*scene, integrator, 3, s, 42, 1);
    const auto b = render_scene(*scene, integrator, 3, s, 42, 2);
    EXPECT_EQ(a.film->image(), b.film->image()) << integrator;
    const auto d = render_scene(*scene, integrator, 3, s, 43, 2);
    EXPECT_NE(a.film->image(), d.film->image()) << "the seed must matter";
  }
}

}  // namespace
}  // namespace ruleta::test
