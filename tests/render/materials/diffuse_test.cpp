// Lambertian BSDF: chi-square of the cosine sampling on the full sphere from both sides, the
// weight = R, albedo = R exactly, reciprocity, no light through the surface. Chi-square cases
// have a false-alarm rate ≤ 1e−6 each (see support/chi_square.h).
#include "render/materials/diffuse.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "bsdf_test_util.h"
#include "support/param_name.h"

namespace ruleta::render {
namespace {

using namespace testing;

class DiffuseAngles : public ::testing::TestWithParam<std::tuple<double, TransportMode>> {};

TEST_P(DiffuseAngles, SampleMatchesPdfAndWeight) {
  const auto [theta, mode] = GetParam();
  const DiffuseBsdf bsdf({0.2, 0.5, 0.9});
  const Vec3 wo = spherical(radians(theta), 0.3);
  const auto r = chi_square_bsdf(bsdf, wo, mode, test::SphereDomain(20, 40));
  EXPECT_TRUE(r.passed()) << r.report();
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-5) << r.report();
  expect_consistent_samples(bsdf, wo, mode);
  // Every weight is R, so the sampled albedo is R with zero variance.
  const Albedo a = albedo_by_sampling(bsdf, wo, mode, 1000);
  EXPECT_DOUBLE_EQ(a.c[0].mean(), 0.2);
  EXPECT_DOUBLE_EQ(a.c[2].mean(), 0.9);
  EXPECT_EQ(a.c[1].standard_error(), 0.0);
  // And the uniform-sphere estimate of ∫ f |cos| agrees with it.
  expect_same_albedo(a, albedo_by_uniform_sphere(bsdf, wo, mode, 200000), "diffuse");
}

INSTANTIATE_TEST_SUITE_P(Angles, DiffuseAngles,
                         ::testing::Combine(::testing::Values(1.0, 45.0, 80.0, 150.0),
                                            ::testing::Values(TransportMode::radiance,
                                                              TransportMode::importance)),
                         [](const auto& info) {
                           const auto deg = std::get<0>(info.param);
                           const auto mode = std::get<1>(info.param);
                           return test::name_parts(
                               "deg", deg,
                               mode == TransportMode::radiance ? "radiance" : "importance");
                         });

TEST(Diffuse, ValueReciprocityAndSides) {
  const DiffuseBsdf bsdf({0.25, 0.5, 0.75});
  mc::RandomStream rng(3, 0);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const Vec3 b = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    for (TransportMode m : {TransportMode::radiance, TransportMode::importance}) {
      const Rgb fab = bsdf.f(a, b, m), fba = bsdf.f(b, a, m);
      EXPECT_EQ(fab.g, fba.g);
      EXPECT_DOUBLE_EQ(fab.g, same_hemisphere(a, b) ? 0.5 / kPi : 0.0);
      EXPECT_EQ(bsdf.pdf_solid_angle(a, b, m) > 0.0, same_hemisphere(a, b));
    }
  }
  EXPECT_FALSE(bsdf.is_specular());
  EXPECT_TRUE(bsdf.has_smooth_part());
  EXPECT_FALSE(bsdf.sample({1.0, 0.0, 0.0}, 0.5, {0.5, 0.5}, TransportMode::radiance).has_value());
}

TEST(Diffuse, RejectsInvalidReflectance) {
  EXPECT_THROW(DiffuseBsdf({-0.1, 0.5, 0.5}), std::invalid_argument);
  EXPECT_THROW(DiffuseBsdf({0.5, 1.5, 0.5}), std::invalid_argument);
  EXPECT_THROW(DiffuseBsdf({0.5, 0.5, std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::render
