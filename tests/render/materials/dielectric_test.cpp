// Dielectric BSDF (eta = 1.5; +z outside). Rough (GGX, Walter et al. 2007): for every
// roughness, incident angle (near normal, 45°, 80° from outside; 150° from inside below the
// critical angle, 120° from inside beyond it) and transport mode:
//   - chi-square of sample() against pdf_solid_angle() on sphere domains focused on the
//     reflected direction (reflections only) and on the refracted direction (refractions only;
//     the other side is the discrete part): two runs, Šidák-corrected, false-alarm rate ≤ 1e−6
//     per case;
//   - weight == f|cosθi|/pdf at each sampled direction;
//   - energy: importance-mode albedo ≤ 1 + 5σ (the physical bound, ∫ f*(ωo,ωi)|cosθi| dωi
//     = ∫ f(ωi,ωo)|cosθi| dωi ≤ 1), and every importance weight G/G1 ≤ 1; radiance-mode weights
//     equal importance weights divided by η'² exactly on refraction (same random numbers) and
//     equal them on reflection; for α ≥ 0.1 the sampled albedo agrees with an independent
//     uniform-sphere estimate (5σ).
// Smooth: lobe frequencies R, T = 1 − R by a discrete chi-square, exact mirror and Snell
// directions, and the lobe sum R·1 + T·1 = 1 (importance), R + T/η'² (radiance).
// Reciprocity (f(ωo, ωi): light arriving along ωi leaving along ωo; η_o, η_i the indices on
// ωo's and ωi's sides):
//   reflection, both modes:  f(ωo, ωi) = f(ωi, ωo)
//   refraction, radiance:    f(ωo, ωi)/η_o² = f(ωi, ωo)/η_i²     (Veach 1997, eq. 5.14)
//   refraction, importance:  f*(ωo, ωi) = f(ωi, ωo) (the adjoint), so f*(ωo, ωi)/η_i² = f*(ωi,
//   ωo)/η_o².
#include "render/materials/dielectric.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "bsdf_test_util.h"
#include "render/materials/fresnel.h"
#include "support/param_name.h"

namespace ruleta::render {
namespace {

using namespace testing;

constexpr double kEta = 1.5;

struct Roughness {
  double ax, ay;
};

class RoughDielectric
    : public ::testing::TestWithParam<std::tuple<Roughness, double, TransportMode>> {};

TEST_P(RoughDielectric, SampleMatchesPdfWeightAndEnergy) {
  const auto [rough, theta, mode] = GetParam();
  const DielectricBsdf bsdf(kEta, TrowbridgeReitz(rough.ax, rough.ay));
  ASSERT_FALSE(bsdf.is_specular());
  const Vec3 wo = spherical(radians(theta), 0.4);
  const double amin = std::min(rough.ax, rough.ay);

  // Chi-square around the mirror direction and around the refracted one (if any).
  const Vec3 mirror{-wo.x, -wo.y, wo.z};
  const std::optional<Vec3> refracted =
      refract(wo, {0.0, 0.0, wo.z > 0 ? 1.0 : -1.0}, wo.z > 0 ? kEta : 1.0 / kEta);
  test::ChiSquareOptions opt;
  opt.subtests = refracted ? 2 : 1;
  const auto r1 = chi_square_bsdf(bsdf, wo, mode, lobe_domain(mirror, amin), opt, Side::reflection);
  EXPECT_TRUE(r1.passed()) << r1.report();
  if (refracted) {
    const auto r2 = chi_square_bsdf(bsdf, wo, mode, LobeDomain(*refracted, lobe_exponent(amin)),
                                    opt, Side::transmission);
    EXPECT_TRUE(r2.passed()) << r2.report();
  }
  expect_consistent_samples(bsdf, wo, mode);

  // Transport modes: identical directions and pdfs; weights differ by 1/η'² on refraction only;
  // importance weights are G/G1(ωo) ≤ 1.
  mc::RandomStream rng(17, 0);
  int refractions = 0;
  for (int i = 0; i < 20000; ++i) {
    const double ul = rng.uniform(), u0 = rng.uniform(), u1 = rng.uniform();
    const auto sr = bsdf.sample(wo, ul, {u0, u1}, TransportMode::radiance);
    const auto si = bsdf.sample(wo, ul, {u0, u1}, TransportMode::importance);
    ASSERT_EQ(sr.has_value(), si.has_value());
    if (!sr) continue;
    ASSERT_TRUE(sr->wi == si->wi);
    ASSERT_EQ(sr->pdf_solid_angle, si->pdf_solid_angle);
    ASSERT_EQ(sr->transmission, si->transmission);
    EXPECT_LE(si->weight.g, 1.0 + 1e-12);
    if (sr->transmission) {
      ++refractions;
      const double etap = wo.z > 0 ? kEta : 1.0 / kEta;
      EXPECT_DOUBLE_EQ(sr->eta, etap);
      EXPECT_DOUBLE_EQ(sr->weight.g, si->weight.g / (etap * etap));
    } else {
      EXPECT_EQ(sr->eta, 1.0);
      EXPECT_EQ(sr->weight.g, si->weight.g);
    }
  }
  if (refracted) {
    EXPECT_GT(refractions, 1000);
  }

  const Albedo a = albedo_by_sampling(bsdf, wo, mode, 200000);
  if (mode == TransportMode::importance ||
      wo.z > 0.0) {  // radiance from inside may exceed 1 (η'² < 1)
    expect_albedo_at_most_one(a, describe("rough dielectric", wo, mode));
  }
  if (amin >= 0.1)
    expect_same_albedo(a, albedo_by_uniform_sphere(bsdf, wo, mode, 600000),
                       describe("rough dielectric", wo, mode));
}

INSTANTIATE_TEST_SUITE_P(
    All, RoughDielectric,
    ::testing::Combine(::testing::Values(Roughness{0.01, 0.01}, Roughness{0.05, 0.05},
                                         Roughness{0.1, 0.1}, Roughness{0.3, 0.3},
                                         Roughness{0.7, 0.7}, Roughness{0.1, 0.4}),
                       ::testing::Values(1.0, 45.0, 80.0, 150.0, 120.0),
                       ::testing::Values(TransportMode::radiance, TransportMode::importance)),
    [](const auto& info) {
      const auto r = std::get<0>(info.param);
      const auto deg = std::get<1>(info.param);
      const auto mode = std::get<2>(info.param);
      return test::name_parts("ax", r.ax, "ay", r.ay, "deg", deg,
                              mode == TransportMode::radiance ? "radiance" : "importance");
    });

TEST(RoughDielectric, Reciprocity) {
  for (const Roughness rough : {Roughness{0.3, 0.3}, Roughness{0.1, 0.4}, Roughness{0.7, 0.7}}) {
    const DielectricBsdf bsdf(kEta, TrowbridgeReitz(rough.ax, rough.ay));
    mc::RandomStream rng(19, 0);
    int reflections = 0, refractions = 0;
    auto index = [](Vec3 w) { return w.z > 0 ? 1.0 : kEta; };
    // Rounding: 1 − F loses digits where F → 1 (the tiny values of f), so relative 1e−8 plus
    // absolute 1e−10 (f is O(1) here).
    auto near = [](double x, double y) {
      return std::abs(x - y) <= 1e-8 * std::max(std::abs(x), std::abs(y)) + 1e-10;
    };
    for (int i = 0; i < 20000; ++i) {
      const Vec3 a = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
      const Vec3 b = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
      const double rab = bsdf.f(a, b, TransportMode::radiance).g,
                   rba = bsdf.f(b, a, TransportMode::radiance).g;
      const double iab = bsdf.f(a, b, TransportMode::importance).g,
                   iba = bsdf.f(b, a, TransportMode::importance).g;
      if (same_hemisphere(a, b)) {
        if (rab > 0) ++reflections;
        EXPECT_TRUE(near(rab, rba)) << rab << " vs " << rba;
        EXPECT_TRUE(near(iab, iba)) << iab << " vs " << iba;
        EXPECT_EQ(rab, iab);
      } else {
        if (rab > 0) ++refractions;
        const double ea = index(a), eb = index(b);
        EXPECT_TRUE(near(rab / (ea * ea), rba / (eb * eb))) << rab << " vs " << rba;
        EXPECT_TRUE(near(iab, rba)) << "adjoint: " << iab << " vs " << rba;
        EXPECT_TRUE(near(iab / (eb * eb), iba / (ea * ea))) << iab << " vs " << iba;
      }
    }
    EXPECT_GT(reflections, 2000);
    EXPECT_GT(refractions, 2000);
  }
}

class SmoothDielectric : public ::testing::TestWithParam<double> {};

TEST_P(SmoothDielectric, FresnelLobesDirectionsAndWeights) {
  const double theta = GetParam();
  const DielectricBsdf bsdf(kEta, TrowbridgeReitz(0.0, 0.0));
  ASSERT_TRUE(bsdf.is_specular());
  EXPECT_FALSE(bsdf.has_smooth_part());
  const Vec3 wo = spherical(radians(theta), 0.7);
  const bool entering = wo.z > 0;
  const double eta_o = entering ? 1.0 : kEta, eta_i = entering ? kEta : 1.0;
  const double etap = eta_i / eta_o;
  const double R = fresnel_dielectric(std::abs(wo.z), eta_i / eta_o);
  const double T = 1.0 - R;

  for (TransportMode mode : {TransportMode::radiance, TransportMode::importance}) {
    // Lobe frequencies: reflection with probability R (discrete chi-square, α = 1e−6 each; two
    // modes share the random numbers, so the second is the same test).
    auto lobe = [&](mc::RandomStream& rng) -> std::size_t {
      const double ul = rng.uniform(), u0 = rng.uniform(), u1 = rng.uniform();
      const auto s = bsdf.sample(wo, ul, {u0, u1}, mode);
      if (!s) return 2;
      return s->transmission ? 1 : 0;
    };
    test::ChiSquareOptions opt;
    opt.samples = 200000;
    if (T > 0.0) {
      const auto r = test::chi_square_discrete_test(
          2, lobe, [&](std::size_t i) { return i == 0 ? R : T; }, opt, "dielectric lobes");
      EXPECT_TRUE(r.passed()) << r.report();
    }

    // The two lobes exactly: u_lobe just below R picks reflection, at R refraction.
    const auto sr = bsdf.sample(wo, std::nextafter(R, 0.0), {0.3, 0.3}, mode);
    ASSERT_TRUE(sr.has_value());
    EXPECT_TRUE(sr->specular);
    EXPECT_FALSE(sr->transmission);
    EXPECT_DOUBLE_EQ(sr->wi.x, -wo.x);
    EXPECT_DOUBLE_EQ(sr->wi.z, wo.z);
    EXPECT_DOUBLE_EQ(sr->pdf_solid_angle, R);
    EXPECT_DOUBLE_EQ(sr->weight.g, 1.0);
    double albedo = sr->pdf_solid_angle * sr->weight.g;
    if (T > 0.0) {
      const auto st = bsdf.sample(wo, R, {0.3, 0.3}, mode);
      ASSERT_TRUE(st.has_value());
      EXPECT_TRUE(st->specular);
      EXPECT_TRUE(st->transmission);
      EXPECT_DOUBLE_EQ(st->eta, etap);
      EXPECT_NEAR(length(st->wi), 1.0, 1e-12);
      EXPECT_LT(st->wi.z * wo.z, 0.0);
      // Snell: η_o sinθo = η_i sinθi, in the plane of incidence on the other side.
      const double sin_o = std::hypot(wo.x, wo.y), sin_i = std::hypot(st->wi.x, st->wi.y);
      EXPECT_NEAR(eta_o * sin_o, eta_i * sin_i, 1e-12);
      EXPECT_NEAR(st->wi.x * sin_o, -wo.x * sin_i, 1e-12);
      EXPECT_NEAR(st->wi.y * sin_o, -wo.y * sin_i, 1e-12);
      EXPECT_DOUBLE_EQ(st->pdf_solid_angle, T);
      EXPECT_DOUBLE_EQ(st->weight.g, mode == TransportMode::radiance ? 1.0 / (etap * etap) : 1.0);
      albedo += st->pdf_solid_angle * st->weight.g;
      EXPECT_TRUE(bsdf.f(wo, st->wi, mode).is_black());
      EXPECT_EQ(bsdf.pdf_solid_angle(wo, st->wi, mode), 0.0);
    } else {
      EXPECT_EQ(R, 1.0);  // total internal reflection
    }
    if (mode == TransportMode::importance) {
      EXPECT_NEAR(albedo, 1.0, 1e-15);  // R + T = 1
    } else {
      EXPECT_NEAR(albedo, R + T / (etap * etap), 1e-15);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, SmoothDielectric,
                         ::testing::Values(0.0, 1.0, 30.0, 45.0, 80.0, 89.0, 150.0, 135.0, 120.0,
                                           179.0));

TEST(SmoothDielectric, KnownAlbedosAtNormalIncidence) {
  const DielectricBsdf bsdf(kEta, TrowbridgeReitz(0.0, 0.0));
  // From outside: R = 0.04, T/η² = 0.96/2.25; from inside: T·η² = 0.96·2.25.
  const double r_out = bsdf.sample({0, 0, 1}, 0.0, {}, TransportMode::radiance)->pdf_solid_angle;
  EXPECT_NEAR(r_out, 0.04, 1e-15);
  EXPECT_NEAR(bsdf.sample({0, 0, 1}, 0.5, {}, TransportMode::radiance)->weight.g, 1.0 / 2.25,
              1e-15);
  EXPECT_NEAR(bsdf.sample({0, 0, -1}, 0.5, {}, TransportMode::radiance)->weight.g, 2.25, 1e-14);
  EXPECT_EQ(bsdf.sample({0, 0, -1}, 0.5, {}, TransportMode::importance)->weight.g, 1.0);
}

TEST(Dielectric, IndexOneIsAPassThrough) {
  const DielectricBsdf bsdf(1.0, TrowbridgeReitz(0.3, 0.3));
  EXPECT_TRUE(bsdf.is_specular());
  const Vec3 wo = spherical(radians(40.0), 0.2);
  const auto s = bsdf.sample(wo, 0.5, {0.1, 0.9}, TransportMode::radiance);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->transmission);
  EXPECT_NEAR(s->wi.x, -wo.x, 1e-15);
  EXPECT_NEAR(s->wi.z, -wo.z, 1e-15);
  EXPECT_DOUBLE_EQ(s->weight.g, 1.0);
  EXPECT_DOUBLE_EQ(s->pdf_solid_angle, 1.0);
}

TEST(Dielectric, RejectsInvalidEta) {
  EXPECT_THROW(DielectricBsdf(0.0, TrowbridgeReitz(0, 0)), std::invalid_argument);
  EXPECT_THROW(DielectricBsdf(-1.5, TrowbridgeReitz(0, 0)), std::invalid_argument);
  EXPECT_THROW(DielectricBsdf(std::nan(""), TrowbridgeReitz(0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::render
