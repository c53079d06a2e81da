// The thin dielectric slab: its reflectance is the sum of the slab's interreflections
// R₀ + T₀² R₀ Σ R₀^{2k} = 2R₀/(1 + R₀), transmission goes straight through, the lobes are chosen
// in proportion to R and T with unit weights (energy is conserved exactly), and the scene route
// reads "eta" without an unsupported warning.
#include "render/materials/thin_dielectric.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/materials/fresnel.h"
#include "render/render_scene_util.h"

namespace ruleta::render {
namespace {

TEST(ThinDielectric, ReflectanceSumsTheInterreflections) {
  for (double eta : {1.33, 1.5, 2.4, 1.0 / 1.5})
    for (double c : {1.0, 0.7, 0.3, 0.05}) {
      const double r0 = fresnel_dielectric(c, eta), t0 = 1.0 - r0;
      double series = r0, bounce = t0 * t0 * r0;
      for (int k = 0; k < 2000 && bounce > 1e-18; ++k, bounce *= r0 * r0) series += bounce;
      const ThinDielectricBsdf slab(eta);
      EXPECT_NEAR(slab.reflectance(c), series, 1e-12) << eta << " " << c;
      if (r0 < 1.0) {
        EXPECT_NEAR(slab.reflectance(c), 2.0 * r0 / (1.0 + r0), 1e-12);
      }
    }
  EXPECT_NEAR(ThinDielectricBsdf(1.5).reflectance(1.0), 0.08 / 1.04, 1e-12);  // R₀ = 0.04
}

TEST(ThinDielectric, SamplesMirrorOrStraightThroughWithUnitWeight) {
  const ThinDielectricBsdf slab(1.5);
  const Vec3 wo = normalize(Vec3{0.3, -0.4, 0.6});
  const double r = slab.reflectance(wo.z);
  for (TransportMode mode : {TransportMode::radiance, TransportMode::importance}) {
    const auto refl = slab.sample(wo, 0.5 * r, {0.2, 0.7}, mode);
    ASSERT_TRUE(refl.has_value());
    EXPECT_DOUBLE_EQ(refl->wi.x, -wo.x);
    EXPECT_DOUBLE_EQ(refl->wi.z, wo.z);
    EXPECT_DOUBLE_EQ(refl->pdf_solid_angle, r);
    EXPECT_EQ(refl->weight.g, 1.0);
    const auto trans = slab.sample(wo, 0.5 * (1.0 + r), {0.2, 0.7}, mode);
    ASSERT_TRUE(trans.has_value());
    EXPECT_TRUE(trans->transmission);
    EXPECT_DOUBLE_EQ(trans->wi.x, -wo.x);
    EXPECT_DOUBLE_EQ(trans->wi.z, -wo.z);
    EXPECT_DOUBLE_EQ(trans->pdf_solid_angle, 1.0 - r);
    EXPECT_EQ(trans->weight.r, 1.0);  // no η² scaling: the light leaves into its own medium
    EXPECT_EQ(trans->eta, 1.0);
  }
  EXPECT_TRUE(slab.is_specular());
  EXPECT_THROW(ThinDielectricBsdf(-1.0), std::invalid_argument);
}

TEST(ThinDielectric, SceneReadsEtaWithoutUnsupportedWarning) {
  int unsupported = 0;
  io::Diagnostics diag{[](const io::SourceLocation&, const std::string&) {},
                       [&](const io::SourceLocation&, const std::string&) { ++unsupported; }};
  const std::string text =
      "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 45 ]\n"
      "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n"
      "Material \"thindielectric\" \"float eta\" 1.33\n"
      "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n";
  BuildOptions b;
  b.diag = diag;
  const auto scene = build_scene(io::parse_pbrt_string(text, "test.pbrt", ".", diag), b);
  EXPECT_EQ(unsupported, 0);
  const auto* m = dynamic_cast<const ThinDielectricMaterial*>(scene->materials.back().get());
  ASSERT_NE(m, nullptr);
  EXPECT_NEAR(m->constant_bsdf().reflectance(1.0), 2 * 0.0200593 / 1.0200593, 1e-6);
}

}  // namespace
}  // namespace ruleta::render
