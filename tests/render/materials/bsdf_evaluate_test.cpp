// Bsdf::evaluate — f and the two densities a bidirectional connection needs from one call —
// returns exactly the values of the separate calls f(wo, wi), pdf_solid_angle(wo, wi, mode)
// and pdf_solid_angle(wi, wo, adjoint(mode)), for the overriding diffuse and conductor BSDFs and
// the default of the dielectric, on directions on both sides of the surface (deterministic:
// exact equality).
#include <gtest/gtest.h>

#include "bsdf_test_util.h"
#include "mc/rng.h"
#include "mc/warps.h"
#include "render/materials/conductor.h"
#include "render/materials/dielectric.h"
#include "render/materials/diffuse.h"
#include "render/materials/layered_bsdf.h"
#include "render/materials/microfacet.h"

namespace ruleta::render::testing {
namespace {

void expect_evaluate_matches(const Bsdf& bsdf, const char* name) {
  mc::RandomStream rng(7, 0);
  int nonzero = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 wo = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const Vec3 wi = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    for (TransportMode mode : {TransportMode::radiance, TransportMode::importance}) {
      const BsdfEval e = bsdf.evaluate(wo, wi, mode);
      const Rgb f = bsdf.f(wo, wi, mode);
      EXPECT_TRUE(e.f.r == f.r && e.f.g == f.g && e.f.b == f.b) << name << " " << mode_name(mode);
      EXPECT_EQ(e.pdf, bsdf.pdf_solid_angle(wo, wi, mode)) << name << " " << mode_name(mode);
      EXPECT_EQ(e.pdf_reverse, bsdf.pdf_solid_angle(wi, wo, adjoint(mode)))
          << name << " " << mode_name(mode);
      const BsdfEval forward = bsdf.evaluate_forward(wo, wi, mode);
      EXPECT_TRUE(forward.f.r == f.r && forward.f.g == f.g && forward.f.b == f.b) << name;
      if (!f.is_black()) {
        EXPECT_EQ(forward.pdf, e.pdf) << name << " " << mode_name(mode);
      }
      nonzero += e.pdf > 0.0;
    }
  }
  EXPECT_GT(nonzero, 500) << name << ": the directions must reach the lobes";
}

TEST(BsdfEvaluate, EqualsTheSeparateCalls) {
  expect_evaluate_matches(DiffuseMaterial({0.2, 0.5, 0.8}).constant_bsdf(), "diffuse");
  expect_evaluate_matches(
      ConductorMaterial(ConductorMaterial::kCopperEta, ConductorMaterial::kCopperK, 0.3, 0.2)
          .constant_bsdf(),
      "rough conductor");
  expect_evaluate_matches(DielectricMaterial(1.5, 0.3, 0.3).constant_bsdf(), "rough dielectric");
  CoatedDiffuseParams coated;
  coated.alpha_x = coated.alpha_y = 0.2;
  expect_evaluate_matches(CoatedDiffuseBsdf(coated), "rough coated diffuse");
}

TEST(BsdfEvaluate, AdjointSwapsTheModes) {
  EXPECT_EQ(adjoint(TransportMode::radiance), TransportMode::importance);
  EXPECT_EQ(adjoint(TransportMode::importance), TransportMode::radiance);
}

}  // namespace
}  // namespace ruleta::render::testing
