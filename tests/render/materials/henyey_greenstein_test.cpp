// Henyey–Greenstein phase function: for g from −0.99 to 0.99, chi-square of sample() against
// p on a sphere domain crowded about the lobe's peak (false-alarm rate ≤ 1e−6 per case; the
// harness also checks ∫p dω = 1 by its quadrature to 1e−5); by 1-D quadrature to 1e−10,
// ∫p dω = 1 and the mean cosine ∫ μ p dω = g; the inverse CDF against the closed-form CDF;
// symmetry, clamping and the rejection of a non-finite g. Deterministic checks otherwise.
#include "render/materials/henyey_greenstein.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "bsdf_test_util.h"
#include "support/chi_square.h"
#include "support/param_name.h"

namespace ruleta::render {
namespace {

using namespace testing;

// 2π ∫_{−1}^{1} h(μ) p(μ) dμ with μ = ±(1 − 2 s⁴), s ∈ [0, 1], crowding the points at the
// peak (μ = 1 for g ≥ 0, μ = −1 for g < 0): dμ = 8 s³ ds.
template <class H>
double integrate_mu(double g, H&& h) {
  const double sign = g >= 0.0 ? 1.0 : -1.0;
  test::chi_square_detail::Simpson simpson;
  simpson.budget = 4'000'000;
  const auto integrand = [&](double s) {
    const double s2 = s * s;
    const double mu = sign * (1.0 - 2.0 * s2 * s2);
    return h(mu) * henyey_greenstein(mu, g) * 8.0 * s2 * s;
  };
  return 2.0 * kPi * simpson.integrate(integrand, 0.0, 1.0, 1e-13);
}

class HenyeyGreensteinSampling : public ::testing::TestWithParam<double> {};

TEST_P(HenyeyGreensteinSampling, FollowsItsPdf) {
  const double g = GetParam();
  const HenyeyGreenstein hg(g);
  const Vec3 wo = spherical(radians(50.0), 0.7);
  // The peak: straight on (−wo) forwards, back along wo backwards; ~(1 − |g|) wide.
  const Vec3 peak = g >= 0.0 ? -wo : wo;
  const double width = 1.0 - std::abs(hg.g());
  const LobeDomain domain =
      width >= 0.3 ? LobeDomain(peak, 1.0) : LobeDomain(peak, lobe_exponent(width));
  const auto r = test::chi_square_test(
      domain, [&](Vec2 u) { return hg.sample(wo, u); }, [&](Vec3 wi) { return hg.pdf(wo, wi); }, {},
      "henyey-greenstein g=" + test::name_part(g));
  EXPECT_TRUE(r.passed()) << r.report();
}

INSTANTIATE_TEST_SUITE_P(HenyeyGreenstein, HenyeyGreensteinSampling,
                         ::testing::Values(-0.99, -0.7, -0.2, 0.0, 1e-4, 0.3, 0.8, 0.95, 0.99),
                         [](const auto& info) { return "g_" + test::name_part(info.param); });

TEST(HenyeyGreenstein, NormalisedWithMeanCosineG) {
  for (const double g : {-0.99, -0.9, -0.5, -1e-3, 0.0, 1e-6, 0.25, 0.6, 0.9, 0.99}) {
    EXPECT_NEAR(integrate_mu(g, [](double) { return 1.0; }), 1.0, 1e-10) << "g = " << g;
    EXPECT_NEAR(integrate_mu(g, [](double mu) { return mu; }), g, 1e-10) << "g = " << g;
  }
}

// P(μ(u)) = u for the CDF P(μ) = (1 − g²)/(2g) ((1 + g² − 2gμ)^{−1/2} − 1/(1 + g)), written
// without the division by g as (1 − g)(1 + μ)/(√x (1 + g + √x)), x = 1 + g² − 2gμ; to a few
// ulp of μ times P's slope 2π p(μ) (the reference in long double). The ends map to −1 and 1
// exactly, g = 0 to 2u − 1.
TEST(HenyeyGreenstein, InverseCdfIsExact) {
  for (const double g : {-0.99, -0.5, -0.01, -1e-3, -1e-9, 0.0, 1e-9, 1e-3, 0.01, 0.5, 0.9, 0.99}) {
    for (int i = 0; i <= 64; ++i) {
      const double u = i / 64.0;
      const double mu = sample_henyey_greenstein_cosine(u, g);
      const long double G = g, M = mu;  // the reference in extended precision
      const long double r = std::sqrt(1.0L + G * G - 2.0L * G * M);
      const double cdf = static_cast<double>((1.0L - G) * (1.0L + M) / (r * (1.0L + G + r)));
      const double slope = 2.0 * kPi * henyey_greenstein(mu, g);
      EXPECT_NEAR(cdf, u, 1e-15 + 1e-15 * slope) << "g = " << g << " u = " << u;
    }
    EXPECT_EQ(sample_henyey_greenstein_cosine(0.0, g), -1.0);
    EXPECT_EQ(sample_henyey_greenstein_cosine(1.0, g), 1.0);
  }
  for (int i = 0; i <= 16; ++i)
    EXPECT_DOUBLE_EQ(sample_henyey_greenstein_cosine(i / 16.0, 0.0), 2.0 * (i / 16.0) - 1.0);
}

TEST(HenyeyGreenstein, SymmetricRotationInvariantAndClamped) {
  const HenyeyGreenstein hg(0.6);
  mc::RandomStream rng(3, 0);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const Vec3 b = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    EXPECT_DOUBLE_EQ(hg.p(a, b), hg.p(b, a));
    EXPECT_NEAR(hg.p(a, b), henyey_greenstein(-dot(a, b), 0.6), 1e-12);
    const Vec3 wi = hg.sample(a, {rng.uniform(), rng.uniform()});
    EXPECT_NEAR(length(wi), 1.0, 1e-12);
    EXPECT_GT(hg.pdf(a, wi), 0.0);
  }
  // Forward scattering for g > 0: the peak is straight on (wi = −wo).
  const Vec3 wo{0.0, 0.0, 1.0};
  EXPECT_GT(hg.p(wo, -wo), hg.p(wo, wo));
  EXPECT_NEAR(HenyeyGreenstein(0.0).p(wo, {1.0, 0.0, 0.0}), 0.25 / kPi, 1e-15);
  EXPECT_EQ(HenyeyGreenstein(1.5).g(), HenyeyGreenstein::kMaxAbsG);
  EXPECT_EQ(HenyeyGreenstein(-1.0).g(), -HenyeyGreenstein::kMaxAbsG);
  EXPECT_THROW(HenyeyGreenstein{std::nan("")}, std::invalid_argument);
  EXPECT_THROW(HenyeyGreenstein{kInfinity}, std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::render
