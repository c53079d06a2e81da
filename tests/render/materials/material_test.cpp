// Materials: the pbrt-v4 parameterisations (defaults, conductor `reflectance` mapping whose
// normal-incidence Fresnel reflectance equals r, roughness → smooth/rough), names, validation.
#include "render/materials/conductor.h"
#include "render/materials/dielectric.h"
#include "render/materials/diffuse.h"
#include "render/materials/microfacet.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "render/materials/fresnel.h"
#include "render/spectra/spectrum.h"

namespace ruleta::render {
namespace {

TEST(Materials, Diffuse) {
  const DiffuseMaterial m({0.1, 0.2, 0.3});
  EXPECT_STREQ(m.name(), "diffuse");
  EXPECT_NEAR(m.constant_bsdf().f({0, 0, 1}, {0, 0, 1}, TransportMode::radiance).b, 0.3 / kPi,
              1e-15);
  EXPECT_NEAR(DiffuseMaterial().constant_bsdf().f({0, 0, 1}, {0, 0, 1}, TransportMode::radiance).g,
              0.5 / kPi, 1e-15);
}

TEST(Materials, ConductorDefaultsToCopperMirror) {
  const ConductorMaterial m;
  EXPECT_STREQ(m.name(), "conductor");
  EXPECT_TRUE(m.constant_bsdf().is_specular());
  const auto s = m.constant_bsdf().sample({0, 0, 1}, 0.5, {0.5, 0.5}, TransportMode::radiance);
  ASSERT_TRUE(s.has_value());
  const Rgb F =
      fresnel_conductor(1.0, ConductorMaterial::copper_eta(), ConductorMaterial::copper_k());
  EXPECT_DOUBLE_EQ(s->weight.r, F.r);
  EXPECT_GT(s->weight.r, s->weight.b);
  EXPECT_FALSE(
      ConductorMaterial(ConductorMaterial::copper_eta(), ConductorMaterial::copper_k(), 0.1, 0.2)
          .constant_bsdf()
          .is_specular());
}

// The default is pbrt-v4's: copper's named spectra, converted as a scene's named η and k are;
// its normal-incidence reflectance lies within 0.015 of the spectral Fresnel reflectance
// projected to RGB (0.9553, 0.6376, 0.5382 from metal-Cu-eta/k at every nanometre).
TEST(Materials, ConductorDefaultIsCoppersNamedSpectra) {
  const auto eta = spectra::find_named_spectrum("metal-Cu-eta");
  const auto k = spectra::find_named_spectrum("metal-Cu-k");
  ASSERT_TRUE(eta && k);
  const Rgb e = spectra::unbounded_to_rgb([&](double nm) { return eta->spectrum->clamped(nm); });
  const Rgb kk = spectra::unbounded_to_rgb([&](double nm) { return k->spectrum->clamped(nm); });
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(ConductorMaterial::copper_eta()[c], e[c]);
    EXPECT_EQ(ConductorMaterial::copper_k()[c], kk[c]);
  }
  const Rgb spectral = spectra::albedo_to_rgb([&](double nm) {
    return fresnel_complex(1.0, {eta->spectrum->clamped(nm), k->spectrum->clamped(nm)});
  });
  const Rgb F = fresnel_conductor(1.0, e, kk);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(F[c], spectral[c], 0.015) << c;
}

TEST(Materials, ConductorFromReflectance) {
  const Rgb r{0.9, 0.5, 0.0};
  const ConductorMaterial m = ConductorMaterial::from_reflectance(r);
  const auto s = m.constant_bsdf().sample({0, 0, 1}, 0.5, {0.5, 0.5}, TransportMode::radiance);
  ASSERT_TRUE(s.has_value());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(s->weight[c], r[c], 1e-12) << c;
  // r = 1 is clamped to 0.9999 (finite k), as pbrt-v4 does.
  const auto s1 = ConductorMaterial::from_reflectance(Rgb(1.0)).constant_bsdf().sample(
      {0, 0, 1}, 0.5, {0.5, 0.5}, TransportMode::radiance);
  EXPECT_NEAR(s1->weight.g, 0.9999, 1e-12);
  // At oblique incidence an η = 1 conductor still reflects more towards grazing.
  const auto g =
      m.constant_bsdf().sample({std::sqrt(0.99), 0, 0.1}, 0.5, {0.5, 0.5}, TransportMode::radiance);
  EXPECT_GT(g->weight.g, 0.5);
  EXPECT_THROW(ConductorMaterial::from_reflectance({std::nan(""), 0.5, 0.5}),
               std::invalid_argument);
  EXPECT_FALSE(ConductorMaterial::from_reflectance(r, 0.3, 0.3).constant_bsdf().is_specular());
}

TEST(Materials, Dielectric) {
  const DielectricMaterial glass;
  EXPECT_STREQ(glass.name(), "dielectric");
  EXPECT_TRUE(glass.constant_bsdf().is_specular());
  const auto s = glass.constant_bsdf().sample({0, 0, 1}, 0.0, {0.5, 0.5}, TransportMode::radiance);
  EXPECT_NEAR(s->pdf_solid_angle, 0.04, 1e-15);  // η = 1.5 by default
  EXPECT_FALSE(
      DielectricMaterial(1.5, roughness_to_alpha(0.01, true), 0.1).constant_bsdf().is_specular());
  EXPECT_THROW(DielectricMaterial(-1.0), std::invalid_argument);
  EXPECT_THROW(DielectricMaterial(1.5, -0.1, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::render
