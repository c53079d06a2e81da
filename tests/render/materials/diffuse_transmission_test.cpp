// Lambertian reflection and transmission: chi-square of the sampling on the full sphere from
// both sides (false-alarm rate ≤ 1e−6 each, support/chi_square.h), the sampled albedo R + T
// against the uniform-sphere estimate of ∫ f |cos|, reciprocity, and the scene route with
// pbrt-v4's defaults and `scale`.
#include "render/materials/diffuse_transmission.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "bsdf_test_util.h"
#include "render/render_scene_util.h"
#include "support/param_name.h"

namespace ruleta::render {
namespace {

using namespace testing;

class DiffuseTransmissionAngles
    : public ::testing::TestWithParam<std::tuple<double, TransportMode>> {};

TEST_P(DiffuseTransmissionAngles, SampleMatchesPdfAndWeight) {
  const auto [theta, mode] = GetParam();
  const DiffuseTransmissionBsdf bsdf({0.2, 0.5, 0.6}, {0.7, 0.1, 0.3});
  const Vec3 wo = spherical(radians(theta), 0.3);
  const auto r = chi_square_bsdf(bsdf, wo, mode, test::SphereDomain(20, 40));
  EXPECT_TRUE(r.passed()) << r.report();
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-5) << r.report();
  expect_consistent_samples(bsdf, wo, mode);
  // E[weight] = R + T per channel; the uniform-sphere estimate of ∫ f |cos| agrees.
  const Albedo a = albedo_by_sampling(bsdf, wo, mode, 200000);
  expect_same_albedo(a, albedo_by_uniform_sphere(bsdf, wo, mode, 200000), "diffuse transmission");
  for (int c = 0; c < 3; ++c)
    EXPECT_LT(std::abs(a.c[c].mean() - (Rgb{0.2, 0.5, 0.6}[c] + Rgb{0.7, 0.1, 0.3}[c])),
              5.3 * a.c[c].standard_error() + 1e-12)
        << c;
}

INSTANTIATE_TEST_SUITE_P(Angles, DiffuseTransmissionAngles,
                         ::testing::Combine(::testing::Values(1.0, 45.0, 80.0, 150.0),
                                            ::testing::Values(TransportMode::radiance,
                                                              TransportMode::importance)),
                         [](const auto& info) {
                           return test::name_parts(
                               "deg", std::get<0>(info.param),
                               std::get<1>(info.param) == TransportMode::radiance ? "radiance"
                                                                                  : "importance");
                         });

TEST(DiffuseTransmission, ValueReciprocityAndSides) {
  const DiffuseTransmissionBsdf bsdf({0.25, 0.5, 0.75}, {0.5, 0.0, 0.1});
  mc::RandomStream rng(3, 1);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const Vec3 b = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const Rgb fab = bsdf.f(a, b, TransportMode::radiance),
              fba = bsdf.f(b, a, TransportMode::importance);
    EXPECT_EQ(fab.r, fba.r);
    EXPECT_DOUBLE_EQ(fab.r, (same_hemisphere(a, b) ? 0.25 : 0.5) / kPi);
  }
  // A lobe of zero weight is never sampled: R = 0 transmits only.
  const DiffuseTransmissionBsdf only_t(Rgb(0.0), Rgb(0.4));
  for (double u : {0.0, 0.3, 0.99}) {
    const auto s = only_t.sample({0, 0, 1}, u, {0.3, 0.6}, TransportMode::radiance);
    ASSERT_TRUE(s.has_value());
    EXPECT_LT(s->wi.z, 0.0);
    EXPECT_TRUE(s->transmission);
    EXPECT_DOUBLE_EQ(s->weight.g, 0.4);
  }
  EXPECT_FALSE(DiffuseTransmissionBsdf(Rgb(0.0), Rgb(0.0))
                   .sample({0, 0, 1}, 0.5, {0.5, 0.5}, TransportMode::radiance)
                   .has_value());
  EXPECT_THROW(DiffuseTransmissionBsdf(Rgb(1.5), Rgb(0.1)), std::invalid_argument);
}

TEST(DiffuseTransmission, SceneDefaultsAndScale) {
  const std::string head =
      "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 45 ]\n"
      "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n";
  const std::string quad = "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n";
  const auto value_of = [&](const std::string& material) {
    const auto scene = test::scene_from_text(head + material + quad);
    const auto* m = dynamic_cast<const DiffuseTransmissionMaterial*>(scene->materials.back().get());
    EXPECT_NE(m, nullptr);
    const auto& b = m->constant_bsdf();
    return std::pair{b.f({0, 0, 1}, {0, 0, 1}, TransportMode::radiance) * kPi,
                     b.f({0, 0, 1}, {0, 0, -1}, TransportMode::radiance) * kPi};
  };
  const auto [r0, t0] = value_of("Material \"diffusetransmission\"\n");
  EXPECT_DOUBLE_EQ(r0.g, 0.25);
  EXPECT_DOUBLE_EQ(t0.g, 0.25);
  const auto [r1, t1] = value_of(
      "Material \"diffusetransmission\" \"rgb reflectance\" [ 0.2 0.4 0.6 ] "
      "\"rgb transmittance\" [ 0.3 0.3 0.3 ] \"float scale\" 2\n");
  EXPECT_DOUBLE_EQ(r1.r, 0.4);
  EXPECT_DOUBLE_EQ(r1.b, 1.0);  // 1.2 clamped
  EXPECT_DOUBLE_EQ(t1.g, 0.6);
}

}  // namespace
}  // namespace ruleta::render
