// Conductor BSDF: smooth (mirror) and rough (GGX, visible normals). For every roughness,
// incident angle (near normal, 45°, 80°, from below) and transport mode: chi-square of
// sample() against pdf_solid_angle() on a sphere domain focused on the specular direction
// (false-alarm rate ≤ 1e−6 per case), weight == f|cosθi|/pdf, albedo ≤ 1 + 5σ per channel, and
// for α ≥ 0.1 the sampled albedo against an independent uniform-sphere estimate (5σ).
#include "render/materials/conductor.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "bsdf_test_util.h"
#include "render/materials/conductor.h"
#include "render/materials/dielectric.h"
#include "render/materials/diffuse.h"
#include "render/materials/fresnel.h"
#include "render/materials/microfacet.h"
#include "support/param_name.h"

namespace ruleta::render {
namespace {

using namespace testing;

const Rgb kGoldEta{0.143119, 0.374957, 1.442479}, kGoldK{3.983160, 2.385721, 1.603215};

struct Roughness {
  double ax, ay;
};

class RoughConductor
    : public ::testing::TestWithParam<std::tuple<Roughness, double, TransportMode>> {};

TEST_P(RoughConductor, SampleMatchesPdfWeightAndEnergy) {
  const auto [rough, theta, mode] = GetParam();
  const ConductorBsdf bsdf(kGoldEta, kGoldK, TrowbridgeReitz(rough.ax, rough.ay));
  ASSERT_FALSE(bsdf.is_specular());
  const Vec3 wo = spherical(radians(theta), 0.4);
  const Vec3 mirror{-wo.x, -wo.y, wo.z};
  const double amin = std::min(rough.ax, rough.ay);
  const auto r = chi_square_bsdf(bsdf, wo, mode, lobe_domain(mirror, amin));
  EXPECT_TRUE(r.passed()) << r.report();
  expect_consistent_samples(bsdf, wo, mode);
  const Albedo a = albedo_by_sampling(bsdf, wo, mode, 200000);
  expect_albedo_at_most_one(a, describe("rough conductor", wo, mode));
  if (amin >= 0.1)
    expect_same_albedo(a, albedo_by_uniform_sphere(bsdf, wo, mode, 1000000),
                       describe("rough conductor", wo, mode));
}

INSTANTIATE_TEST_SUITE_P(
    All, RoughConductor,
    ::testing::Combine(::testing::Values(Roughness{0.01, 0.01}, Roughness{0.05, 0.05},
                                         Roughness{0.1, 0.1}, Roughness{0.3, 0.3},
                                         Roughness{0.7, 0.7}, Roughness{0.1, 0.4}),
                       ::testing::Values(1.0, 45.0, 80.0, 150.0),
                       ::testing::Values(TransportMode::radiance, TransportMode::importance)),
    [](const auto& info) {
      const auto r = std::get<0>(info.param);
      const auto deg = std::get<1>(info.param);
      const auto mode = std::get<2>(info.param);
      return test::name_parts("ax", r.ax, "ay", r.ay, "deg", deg,
                              mode == TransportMode::radiance ? "radiance" : "importance");
    });

TEST(RoughConductor, ReciprocityAndSides) {
  const ConductorBsdf bsdf(kGoldEta, kGoldK, TrowbridgeReitz(0.3, 0.15));
  mc::RandomStream rng(5, 0);
  int nonzero = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 a = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const Vec3 b = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    for (TransportMode m : {TransportMode::radiance, TransportMode::importance}) {
      const Rgb fab = bsdf.f(a, b, m), fba = bsdf.f(b, a, m);
      if (!same_hemisphere(a, b)) {
        EXPECT_TRUE(fab.is_black());
        EXPECT_EQ(bsdf.pdf_solid_angle(a, b, m), 0.0);
        continue;
      }
      if (fab.g > 0.0) ++nonzero;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(fab[c], fba[c], 1e-12 * std::max(1.0, fab[c]));
    }
    // Two-sided: mirroring both directions through the surface changes nothing.
    const Vec3 am{a.x, a.y, -a.z}, bm{b.x, b.y, -b.z};
    EXPECT_NEAR(bsdf.f(a, b, TransportMode::radiance).r, bsdf.f(am, bm, TransportMode::radiance).r,
                1e-12);
  }
  EXPECT_GT(nonzero, 10000);
}

class SmoothConductor : public ::testing::TestWithParam<double> {};

TEST_P(SmoothConductor, MirrorWithFresnelWeight) {
  const double theta = GetParam();
  const ConductorBsdf bsdf(kGoldEta, kGoldK, TrowbridgeReitz(0.0, 0.0));
  EXPECT_TRUE(bsdf.is_specular());
  EXPECT_FALSE(bsdf.has_smooth_part());
  const Vec3 wo = spherical(radians(theta), 1.1);
  for (TransportMode m : {TransportMode::radiance, TransportMode::importance}) {
    const auto s = bsdf.sample(wo, 0.3, {0.2, 0.7}, m);
    ASSERT_TRUE(s.has_value());
    EXPECT_TRUE(s->specular);
    EXPECT_FALSE(s->transmission);
    EXPECT_EQ(s->pdf_solid_angle, 1.0);
    EXPECT_DOUBLE_EQ(s->wi.x, -wo.x);
    EXPECT_DOUBLE_EQ(s->wi.y, -wo.y);
    EXPECT_DOUBLE_EQ(s->wi.z, wo.z);
    const Rgb F = fresnel_conductor(std::abs(wo.z), kGoldEta, kGoldK);
    EXPECT_DOUBLE_EQ(s->weight.r, F.r);
    EXPECT_DOUBLE_EQ(s->weight.b, F.b);
    EXPECT_TRUE(bsdf.f(wo, s->wi, m).is_black());
    EXPECT_EQ(bsdf.pdf_solid_angle(wo, s->wi, m), 0.0);
  }
  // Gold is yellow: red reflects more than blue at normal incidence.
  const auto s = bsdf.sample({0, 0, 1}, 0.5, {0.5, 0.5}, TransportMode::radiance);
  EXPECT_GT(s->weight.r, s->weight.b);
}

INSTANTIATE_TEST_SUITE_P(Angles, SmoothConductor,
                         ::testing::Values(0.0, 1.0, 45.0, 80.0, 150.0, 179.0));

// Just below pbrt-v4's 1e−3 threshold the conductor is a mirror; just above, a microfacet BRDF.
TEST(Conductor, EffectivelySmoothThreshold) {
  EXPECT_TRUE(ConductorBsdf(kGoldEta, kGoldK, TrowbridgeReitz(0.0009, 0.0009)).is_specular());
  EXPECT_FALSE(ConductorBsdf(kGoldEta, kGoldK, TrowbridgeReitz(0.0011, 0.0)).is_specular());
}

TEST(Conductor, RejectsInvalidParameters) {
  const TrowbridgeReitz d(0.1, 0.1);
  EXPECT_THROW(ConductorBsdf({0.0, 1.0, 1.0}, {1, 1, 1}, d), std::invalid_argument);
  EXPECT_THROW(ConductorBsdf({1.0, 1.0, 1.0}, {-1, 1, 1}, d), std::invalid_argument);
  EXPECT_THROW(ConductorBsdf({1.0, std::nan(""), 1.0}, {1, 1, 1}, d), std::invalid_argument);
  EXPECT_THROW(TrowbridgeReitz(-0.1, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::render
