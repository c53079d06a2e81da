// Trowbridge–Reitz distribution: normalisation ∫ D(ωm) cosθm dωm = 1 and of the visible
// normals ∫ D_ωo(ωm) dωm = 1 (which tests Smith's Λ), by deterministic quadrature; Λ against
// its closed form; chi-square of sample_visible against pdf_visible (false-alarm rate ≤ 1e−6
// per case); and the white furnace of the Smith G: ∫ D G / (4 cosθo) dωi over the upper
// hemisphere (the microfacet BRDF with F = 1) is ≤ 1, ≈ 1 at low roughness, decreases with
// roughness, and equals 1 − ln 2 at α = 1 and normal incidence.
#include "render/materials/microfacet.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "mc/rng.h"
#include "mc/warps.h"

#include "bsdf_test_util.h"
#include "support/param_name.h"

namespace ruleta::render {
namespace {

using namespace testing;

struct Alphas {
  double ax, ay;
};
const Alphas kAlphas[] = {{0.01, 0.01}, {0.05, 0.05}, {0.1, 0.1}, {0.3, 0.3},
                          {0.7, 0.7},   {1.0, 1.0},   {0.1, 0.4}, {0.5, 0.05}};

template <class F>
double integrate_sphere(Vec3 centre, double k, F&& f, std::size_t ns = 24, std::size_t nphi = 48) {
  test::ChiSquareResult r;
  test::integrate_cells(LobeDomain(centre, k, ns, nphi), f, r);
  EXPECT_EQ(r.bad_pdf_values, 0u);
  return r.pdf_integral;
}

TEST(TrowbridgeReitz, DistributionIsNormalised) {
  for (const Alphas a : kAlphas) {
    const TrowbridgeReitz d(a.ax, a.ay);
    const double k = lobe_exponent(std::min(a.ax, a.ay));
    const double I =
        integrate_sphere({0, 0, 1}, k, [&](Vec3 m) { return d.D(m) * std::max(0.0, m.z); });
    EXPECT_NEAR(I, 1.0, 1e-6) << a.ax << " x " << a.ay;
  }
}

class VisibleNormals : public ::testing::TestWithParam<Alphas> {};

TEST_P(VisibleNormals, AreNormalised) {
  const Alphas a = GetParam();
  const TrowbridgeReitz d(a.ax, a.ay);
  const double k = lobe_exponent(std::min(a.ax, a.ay));
  for (double deg : {0.0, 30.0, 60.0, 80.0, 89.0, 135.0}) {
    const Vec3 wo = spherical(radians(deg), 0.7);
    const double I = integrate_sphere({0, 0, 1}, k, [&](Vec3 m) { return d.pdf_visible(wo, m); });
    EXPECT_NEAR(I, 1.0, 1e-6) << a.ax << " x " << a.ay << " at " << deg << "°";
  }
}

INSTANTIATE_TEST_SUITE_P(All, VisibleNormals, ::testing::ValuesIn(kAlphas), [](const auto& info) {
  return test::name_parts("ax", info.param.ax, "ay", info.param.ay);
});

TEST(TrowbridgeReitz, SmithLambdaClosedForm) {
  // α = 1: Λ = (1/cosθ − 1)/2; anisotropic Λ along x uses αx, along y αy.
  const TrowbridgeReitz unit(1.0, 1.0), aniso(0.2, 0.6);
  for (double deg : {0.0, 20.0, 45.0, 70.0, 85.0}) {
    const double t = radians(deg);
    EXPECT_NEAR(unit.lambda(spherical(t, 1.0)), 0.5 * (1.0 / std::cos(t) - 1.0), 1e-13);
    const double tan2 = std::pow(std::tan(t), 2);
    EXPECT_NEAR(aniso.lambda(spherical(t, 0.0)), 0.5 * (std::sqrt(1.0 + 0.04 * tan2) - 1.0), 1e-13);
    EXPECT_NEAR(aniso.lambda(spherical(t, kPi / 2)), 0.5 * (std::sqrt(1.0 + 0.36 * tan2) - 1.0),
                1e-13);
    const Vec3 w = spherical(t, 0.3);
    EXPECT_EQ(aniso.lambda(w), aniso.lambda({w.x, w.y, -w.z}));  // both sides
  }
  EXPECT_EQ(unit.G1({0, 0, 1}), 1.0);
  EXPECT_EQ(unit.G1({1, 0, 0}), 0.0);
  EXPECT_NEAR(unit.G(spherical(0.5, 0), spherical(0.9, 2)),
              1.0 / (1.0 + unit.lambda(spherical(0.5, 0)) + unit.lambda(spherical(0.9, 2))), 1e-15);
}

// lambda_pair gives lambda()'s bits in both lanes (the header's promise, on which
// ConductorBsdf's f/pdf/evaluate equality rests), and inv_D is 1/D.
TEST(TrowbridgeReitz, PairedLambdaAndInverseD) {
  const TrowbridgeReitz d(0.15, 0.4);
  mc::RandomStream rng(3, 0);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 a = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const Vec3 b = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    double la, lb;
    d.lambda_pair(a, b, la, lb);
    ASSERT_EQ(la, d.lambda(a));
    ASSERT_EQ(lb, d.lambda(b));
    if (a.z > 0.0) {
      ASSERT_NEAR(d.inv_D(a) * d.D(a), 1.0, 1e-14);
    }
  }
  double la, lb;
  d.lambda_pair({1, 0, 0}, {0, 0, 1}, la, lb);
  EXPECT_EQ(la, kInfinity);
  EXPECT_EQ(lb, 0.0);
  EXPECT_EQ(d.inv_D({0, 0, -1}), kInfinity);
}

class VisibleNormalSampling : public ::testing::TestWithParam<std::tuple<Alphas, double>> {};

TEST_P(VisibleNormalSampling, ChiSquare) {
  const auto [a, deg] = GetParam();
  const TrowbridgeReitz d(a.ax, a.ay);
  const Vec3 wo = spherical(radians(deg), 0.7);
  const auto r = test::chi_square_test(
      LobeDomain({0, 0, 1}, lobe_exponent(std::min(a.ax, a.ay))),
      [&](Vec2 u) { return d.sample_visible(wo, u); },
      [&](Vec3 m) { return d.pdf_visible(wo, m); });
  EXPECT_TRUE(r.passed()) << r.report();
}

INSTANTIATE_TEST_SUITE_P(All, VisibleNormalSampling,
                         ::testing::Combine(::testing::ValuesIn(kAlphas),
                                            ::testing::Values(1.0, 45.0, 80.0, 150.0)),
                         [](const auto& info) {
                           const auto a = std::get<0>(info.param);
                           const auto deg = std::get<1>(info.param);
                           return test::name_parts("ax", a.ax, "ay", a.ay, "deg", deg);
                         });

// Single-scattering albedo of the microfacet BRDF with F = 1 from ωo (α = αx = αy).
double furnace(double alpha, double deg) {
  const TrowbridgeReitz d(alpha, alpha);
  const Vec3 wo = spherical(radians(deg), 0.3);
  return integrate_sphere(
      {-wo.x, -wo.y, wo.z}, lobe_exponent(alpha),
      [&](Vec3 wi) {
        if (!(wi.z > 0.0)) return 0.0;
        const Vec3 wm = normalize(wo + wi);
        return d.D(wm) * d.G(wo, wi) / (4.0 * wo.z);
      },
      12, 24);
}

class WhiteFurnace : public ::testing::TestWithParam<double> {};

TEST_P(WhiteFurnace, OfSmithG) {
  const double deg = GetParam();
  const double alphas[] = {0.01, 0.05, 0.1, 0.3, 0.5, 0.7, 1.0};
  double previous = 1.0 + 1e-6, first = 0.0, last = 0.0;
  for (double a : alphas) {
    const double E = furnace(a, deg);
    EXPECT_LE(E, previous) << "not monotone in roughness: α = " << a << " at " << deg << "°";
    if (a == alphas[0]) first = E;
    last = E;
    previous = E;
  }
  // At α = 0.01 the loss is GGX's tail: normals tilted so far that ωi goes below the horizon
  // (P(θm > 45°) = α²/(1 + α²) ≈ 1e−4 at normal incidence).
  EXPECT_GT(first, deg < 60 ? 0.9998 : 0.99) << deg;
  EXPECT_LT(last, 0.95) << deg;  // rough GGX loses energy to multiple scattering
  EXPECT_GT(last, 0.3) << deg;
  // Closed form at α = 1, normal incidence: D = 1/π, G = 2μi/(1 + μi), so
  // E = (1/4π) ∫ 2μ/(1 + μ) dω = (1/4π) 2π ∫₀¹ 2μ/(1 + μ) dμ = ∫₀¹ μ/(1 + μ) dμ = 1 − ln 2.
  if (deg == 0.0) {
    EXPECT_NEAR(last, 1.0 - std::log(2.0), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, WhiteFurnace, ::testing::Values(0.0, 45.0, 80.0),
                         [](const auto& info) { return test::name_parts("deg", info.param); });

TEST(TrowbridgeReitz, RoughnessMappingAndSmoothness) {
  EXPECT_DOUBLE_EQ(roughness_to_alpha(0.25, true), 0.5);
  EXPECT_DOUBLE_EQ(roughness_to_alpha(0.25, false), 0.25);
  EXPECT_EQ(roughness_to_alpha(0.0, true), 0.0);
  EXPECT_THROW(roughness_to_alpha(-0.1, true), std::invalid_argument);
  EXPECT_THROW(roughness_to_alpha(std::nan(""), false), std::invalid_argument);
  EXPECT_TRUE(TrowbridgeReitz(0.0, 0.0).effectively_smooth());
  EXPECT_TRUE(TrowbridgeReitz(0.0009, 0.0005).effectively_smooth());
  EXPECT_FALSE(TrowbridgeReitz(0.0009, 0.002).effectively_smooth());
  // remaproughness: roughness 1e−6 → α = 1e−3: not smooth; 9e−7 → smooth.
  EXPECT_FALSE(TrowbridgeReitz(roughness_to_alpha(1.1e-6, true), 0.0).effectively_smooth());
  EXPECT_TRUE(TrowbridgeReitz(roughness_to_alpha(0.9e-6, true), 0.0).effectively_smooth());
}

}  // namespace
}  // namespace ruleta::render
