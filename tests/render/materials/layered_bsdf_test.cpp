// Layered BSDFs (coated diffuse, coated conductor): the estimators against closed forms, energy,
// reciprocity, determinism and degenerate input. Statistical checks are z-tests of means of
// independent estimates (a BSDF per seed: the per-call streams are keyed by LayerParams::seed)
// with their own standard errors, at a false-alarm rate ≤ 1e−6 per test case (Bonferroni over
// the comparisons of the case, stated at each); each also bounds the standard error so that it
// cannot pass by noise alone. layered_sampling_test.cpp compares sample() with f and pdf.
#include "render/materials/layered_bsdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "bsdf_test_util.h"
#include "layered_test_util.h"
#include "mc/accumulator.h"
#include "mc/warps.h"
#include "render/materials/fresnel.h"
#include "render/spectra/albedo_spectrum.h"
#include "render/spectra/spectrum.h"
#include "support/chi_square.h"
#include "support/param_name.h"

namespace ruleta::render {
namespace {

using namespace testing;

constexpr TransportMode kModes[] = {TransportMode::radiance, TransportMode::importance};

// Mean and standard error of f(wo, wi) over n independent estimates (seeds first, …).
struct MeanF {
  mc::Accumulator c[3];
};
MeanF mean_f(const LayeredCase& c, Vec3 wo, Vec3 wi, TransportMode mode, int n,
             std::uint64_t first_seed) {
  MeanF m;
  for (int i = 0; i < n; ++i) {
    const Rgb f = c.make(first_seed + i)->f(wo, wi, mode);
    for (int ch = 0; ch < 3; ++ch) m.c[ch].add(f[ch]);
  }
  return m;
}

// ---- Closed forms ---------------------------------------------------------------------------

// A smooth coat over a Lambertian base of reflectance R, no scattering (albedo 0: the slab only
// absorbs, Tr(μ) = exp(−t/μ)): light refracts in (T(ωo)), crosses the slab, is reflected
// diffusely, and each time it meets the interface from below leaves with T or returns with
// the internal Fresnel reflectance. The base re-emits diffusely whatever reaches it, so
//   f = T(ωo) T(ωi) Tr(μo') Tr(μi') R / (π η²) · Σ_{k=0}^{K} (R r)^k,
//   r = 2 ∫₀¹ F_in(μ) Tr(μ)² μ dμ   (one round trip from the base, cosine-weighted),
// μ' the cosines inside (Snell), K = ⌊(maxdepth − 1)/2⌋: the first path has one event (the
// base), each round trip two more.
double internal_round_trip(double eta, double t) {
  test::chi_square_detail::Simpson simpson;
  const auto g = [&](double mu) {
    return mu > 0.0 ? fresnel_dielectric(-mu, eta) * std::exp(-2.0 * t / mu) * mu : 0.0;
  };
  const double critical = eta > 1.0 ? std::sqrt(1.0 - 1.0 / (eta * eta)) : 0.0;  // TIR below
  double r = simpson.integrate(g, critical, 1.0, 1e-14);
  if (critical > 0.0) r += simpson.integrate(g, 0.0, critical, 1e-14);
  return 2.0 * r;
}

double coated_lambertian(double eta, double t, double R, int maxdepth, Vec3 wo, Vec3 wi) {
  if (maxdepth < 1 || wo.z * wi.z <= 0.0) return 0.0;
  const auto inner = [&](double c) { return std::sqrt(1.0 - (1.0 - c * c) / (eta * eta)); };
  const double co = std::abs(wo.z), ci = std::abs(wi.z);
  if ((1.0 - co * co) >= eta * eta || (1.0 - ci * ci) >= eta * eta) return 0.0;  // no entry
  const double To = 1.0 - fresnel_dielectric(co, eta), Ti = 1.0 - fresnel_dielectric(ci, eta);
  const double tr = std::exp(-t / inner(co)) * std::exp(-t / inner(ci));
  const double r = internal_round_trip(eta, t);
  double series = 0.0, term = 1.0;
  for (int k = 0; k <= (maxdepth - 1) / 2; ++k, term *= R * r) series += term;
  return To * Ti * tr * R / (kPi * eta * eta) * series;
}

// The same smooth coat over a saturated orange base (coffee's plastic) with the base's power
// colours P_n (render/spectra/albedo_spectrum.h): the mean f must equal pbrt-v4's spectral
// result — the closed form evaluated per wavelength with the base spectrum s(λ) and projected
// to RGB, albedo_to_rgb(λ ↦ f(s(λ))) — and not the RGB series with rgbⁿ, which lies 15 % above
// it in red. Red and green, 4 direction pairs, two-sided at z = 5.3 (1e−6 over the 8 checks);
// blue is left out: sRGB blue of a red spectrum is negative and P_n is clamped at 0.
TEST(LayeredSpectralBase, SaturatedReflectanceMatchesTheSpectralSeries) {
  const Rgb orange(1.0, 0.378676, 0.013473);
  const double eta = 1.5, thickness = 0.0;
  const int maxdepth = 60;
  const auto s = spectra::fit_albedo_spectrum(orange);
  ASSERT_TRUE(s.has_value());
  const std::vector<Rgb> powers = spectra::albedo_powers(orange, maxdepth + 2);
  CoatedDiffuseParams params =
      coated_diffuse(orange, 0.0, 0.0, thickness, Rgb(0.0), 0.0, eta, maxdepth);
  params.reflectance_powers = powers.data();
  const LayeredCase c{"orange", params};
  const Vec3 pairs[][2] = {{spherical(radians(10.0), 0.2), spherical(radians(30.0), 2.0)},
                           {spherical(radians(60.0), 1.0), spherical(radians(20.0), 4.0)},
                           {spherical(radians(45.0), 0.0), spherical(radians(70.0), 0.3)},
                           {spherical(radians(25.0), 0.5), spherical(radians(55.0), 3.0)}};
  const double z = z_threshold(1e-6, 8);
  std::uint64_t seed = 90000;
  for (const auto& p : pairs) {
    const Rgb spectral = spectra::albedo_to_rgb([&](double nm) {
      return coated_lambertian(eta, thickness, (*s)(nm), maxdepth, p[0], p[1]);
    });
    const MeanF m = mean_f(c, p[0], p[1], TransportMode::radiance, 20000, seed);
    seed += 20000;
    for (int ch = 0; ch < 2; ++ch) {
      const double mean = m.c[ch].mean(), se = m.c[ch].standard_error();
      const std::string what =
          describe("orange", p[0], TransportMode::radiance) + " channel " + std::to_string(ch);
      EXPECT_LT(se, 0.01 * spectral[ch]) << what;
      EXPECT_LE(std::abs(mean - spectral[ch]), z * se)
          << what << ": mean f " << mean << " ± " << se << ", spectral " << spectral[ch];
    }
    // The RGB series is rejected: the test tells the two apart.
    const double rgb_red = coated_lambertian(eta, thickness, orange.r, maxdepth, p[0], p[1]);
    EXPECT_GT(rgb_red - m.c[0].mean(), 10.0 * m.c[0].standard_error());
  }
}

struct LambertianCase {
  double eta, thickness, R;
  int maxdepth;
};

class LayeredClosedForm : public ::testing::TestWithParam<LambertianCase> {};

// 8 comparisons (4 direction pairs × 2 modes), each two-sided at z = 5.3 (1e−6 in all); the
// standard error must be below 1 % of the value.
TEST_P(LayeredClosedForm, SmoothCoatOnLambertianMatchesTheSeries) {
  const LambertianCase k = GetParam();
  const LayeredCase c{"coated_lambertian", coated_diffuse(Rgb(k.R), 0.0, 0.0, k.thickness, Rgb(0.0),
                                                          0.0, k.eta, k.maxdepth)};
  const Vec3 pairs[][2] = {{spherical(radians(10.0), 0.2), spherical(radians(30.0), 2.0)},
                           {spherical(radians(60.0), 1.0), spherical(radians(20.0), 4.0)},
                           {spherical(radians(85.0), 0.0), spherical(radians(70.0), 0.3)},
                           {spherical(radians(140.0), 0.5), spherical(radians(115.0), 3.0)}};
  const double z = z_threshold(1e-6, 8);
  std::uint64_t seed = 1000;
  for (const auto& p : pairs)
    for (const TransportMode mode : kModes) {
      const double expected = coated_lambertian(k.eta, k.thickness, k.R, k.maxdepth, p[0], p[1]);
      const MeanF m = mean_f(c, p[0], p[1], mode, 20000, seed);
      seed += 20000;
      const double mean = m.c[1].mean(), se = m.c[1].standard_error();
      const std::string what = describe("coated lambertian", p[0], mode);
      if (expected == 0.0) {
        EXPECT_EQ(mean, 0.0) << what;
        continue;
      }
      if (std::getenv("RULETA_CHI2_VERBOSE"))
        std::fprintf(stderr, "[layered] %s: f %.6g ± %.2g, closed form %.6g, z = %.2f\n",
                     what.c_str(), mean, se, expected, se > 0.0 ? (mean - expected) / se : 0.0);
      EXPECT_LT(se, 0.01 * expected) << what;
      EXPECT_LE(std::abs(mean - expected), z * se + 1e-12 * expected)  // + rounding (maxdepth 1)
          << what << ": mean f " << mean << " ± " << se << ", closed form " << expected;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Layered, LayeredClosedForm,
    ::testing::Values(LambertianCase{1.5, 0.01, 0.5, 10}, LambertianCase{1.5, 0.5, 1.0, 10},
                      LambertianCase{1.33, 0.0, 1.0, 40}, LambertianCase{2.0, 0.2, 0.8, 1},
                      LambertianCase{1.5, 0.1, 0.9, 5}, LambertianCase{0.8, 0.05, 0.7, 10}),
    [](const auto& info) {
      const LambertianCase k = info.param;
      return test::name_parts("eta", k.eta, "t", k.thickness, "R", k.R, "maxdepth", k.maxdepth);
    });

// A smooth coat over a smooth conductor, no scattering: every path is a mirror reflection, with
// weights (the η² of entering and leaving cancel in either mode)
//   E[weight] = R + T² Tr² F Σ_{k=0}^{K} (R Tr² F)^k,   Tr = exp(−t/μ'), F = F_cond(μ'),
// R = F_dielectric(μ) (= the internal reflectance at μ'), K = ⌊(maxdepth − 1)/2⌋. 3 channels ×
// 2 modes × 2 angles = 12 comparisons at z = 5.5 (1e−6 in all).
TEST(LayeredClosedForm, SmoothCoatOnMirrorIsASpecularSeries) {
  CoatedConductorParams p = coated_conductor(0.0, 0.0, 0.1, Rgb(0.0), 0.0);
  p.conductor_eta = {0.143119, 0.374957, 1.442479};  // gold
  p.conductor_k = {3.983160, 2.385721, 1.603215};
  p.layer.maxdepth = 5;
  const CoatedConductorBsdf bsdf(p);
  EXPECT_TRUE(bsdf.is_specular());
  EXPECT_FALSE(bsdf.has_smooth_part());
  const double z = z_threshold(1e-6, 12);
  for (const double theta : {20.0, 75.0}) {
    const Vec3 wo = spherical(radians(theta), 0.8);
    const double R = fresnel_dielectric(wo.z, 1.5), T = 1.0 - R;
    const double inner = std::sqrt(1.0 - (1.0 - wo.z * wo.z) / (1.5 * 1.5));
    const double tr2 = std::exp(-2.0 * 0.1 / inner);
    const Rgb F = fresnel_conductor(inner, p.conductor_eta, p.conductor_k);
    for (const TransportMode mode : kModes) {
      mc::Accumulator w[3];
      mc::RandomStream rng(31, 0);
      for (int i = 0; i < 40000; ++i) {
        const double ul = rng.uniform(), u0 = rng.uniform(), u1 = rng.uniform();
        const auto s = bsdf.sample(wo, ul, {u0, u1}, mode);
        if (s) {
          ASSERT_TRUE(s->specular);
          ASSERT_GT(s->pdf_solid_angle, 0.0);
          ASSERT_NEAR(s->wi.x, -wo.x, 1e-12);
          ASSERT_NEAR(s->wi.y, -wo.y, 1e-12);
          ASSERT_NEAR(s->wi.z, wo.z, 1e-12);
          EXPECT_TRUE(bsdf.f(wo, s->wi, mode).is_black());
          EXPECT_EQ(bsdf.pdf_solid_angle(wo, s->wi, mode), 0.0);
        }
        const Rgb v = s ? s->weight : Rgb{};
        for (int ch = 0; ch < 3; ++ch) w[ch].add(v[ch]);
      }
      for (int ch = 0; ch < 3; ++ch) {
        double series = 0.0, term = 1.0;
        for (int k = 0; k <= (p.layer.maxdepth - 1) / 2; ++k, term *= R * tr2 * F[ch])
          series += term;
        const double expected = R + T * T * tr2 * F[ch] * series;
        EXPECT_LT(w[ch].standard_error(), 0.005);
        EXPECT_LE(std::abs(w[ch].mean() - expected), z * w[ch].standard_error())
            << describe("coated mirror", wo, mode) << " channel " << ch << ": " << w[ch].mean()
            << " ± " << w[ch].standard_error() << " vs " << expected;
      }
    }
  }
}

// ---- Energy ---------------------------------------------------------------------------------

std::vector<LayeredCase> furnace_cases() {
  std::vector<LayeredCase> c = layered_cases();
  c.push_back({"white_very_rough_thick_forward",
               coated_diffuse(Rgb(1.0), 0.8, 0.5, 2.0, Rgb(1.0), 0.9, 1.5, 50)});
  CoatedConductorParams m = coated_conductor(0.0, 0.05, 1.0, Rgb(1.0), -0.9);
  m.reflectance = Rgb(1.0);
  m.layer.maxdepth = 50;
  c.push_back({"white_mirrorlike_conductor_backward_medium", m});
  c.push_back({"index_matched_clear_coat",
               coated_diffuse(Rgb(1.0), 0.0, 0.0, 0.001, Rgb(1.0), 0.0, 1.01, 50)});
  c.push_back({"dense_rough_coat", coated_diffuse(Rgb(0.9), 0.1, 0.1, 0.02, Rgb(0.0), 0.0, 3.0)});
  c.push_back({"maxdepth_0", coated_diffuse(Rgb(1.0), 0.3, 0.3, 0.1, Rgb(0.5), 0.0, 1.5, 0)});
  return c;
}

class LayeredFurnace : public ::testing::TestWithParam<LayeredCase> {};

// For 4 incident angles × 2 modes × 3 channels: the albedo by sample() (all its samples,
// specular ones too) and ∫ f |cosθi| dωi (cosine-weighted ωi) are each ≤ 1 (one-sided), and the
// non-specular part of the first equals the second (two-sided): 72 comparisons at z = 5.6
// (1e−6 in all).
TEST_P(LayeredFurnace, AlbedoAtMostOneAndSampleAgreesWithF) {
  const LayeredCase& c = GetParam();
  const auto bsdf = c.make();
  const double z_one = mc::normal_quantile(1.0 - 1e-6 / 72.0), z_two = z_threshold(1e-6, 72);
  for (const double theta : {0.0, 45.0, 80.0, 135.0})
    for (const TransportMode mode : kModes) {
      const Vec3 wo = spherical(radians(theta), 0.6);
      mc::Accumulator all[3], smooth[3], integral[3];
      mc::RandomStream rng(41, 0);
      for (int i = 0; i < 10000; ++i) {
        const double ul = rng.uniform(), u0 = rng.uniform(), u1 = rng.uniform();
        const auto s = bsdf->sample(wo, ul, {u0, u1}, mode);
        Vec3 wi = mc::square_to_cosine_hemisphere({rng.uniform(), rng.uniform()});
        if (wo.z < 0.0) wi.z = -wi.z;
        const Rgb f = bsdf->f(wo, wi, mode) * kPi;  // f |cosθ| / (|cosθ|/π)
        for (int ch = 0; ch < 3; ++ch) {
          const double w = s ? s->weight[ch] : 0.0;
          ASSERT_TRUE(std::isfinite(w) && w >= 0.0);
          all[ch].add(w);
          smooth[ch].add(s && !s->specular ? w : 0.0);
          integral[ch].add(f[ch]);
        }
      }
      for (int ch = 0; ch < 3; ++ch) {
        const std::string what =
            describe(c.name.c_str(), wo, mode) + " channel " + std::to_string(ch);
        EXPECT_LE(all[ch].mean(), 1.0 + z_one * all[ch].standard_error()) << what;
        EXPECT_LE(integral[ch].mean(), 1.0 + z_one * integral[ch].standard_error()) << what;
        const double se = std::hypot(smooth[ch].standard_error(), integral[ch].standard_error());
        EXPECT_LE(std::abs(smooth[ch].mean() - integral[ch].mean()), z_two * se + 1e-12)
            << what << ": sampled " << smooth[ch].mean() << " ± " << smooth[ch].standard_error()
            << ", ∫ f cos " << integral[ch].mean() << " ± " << integral[ch].standard_error();
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Layered, LayeredFurnace, ::testing::ValuesIn(furnace_cases()),
                         [](const auto& info) { return info.param.name; });

// A white base under a smooth coat over a slab that scatters without absorbing (albedo 1: σ_s =
// σ_t; albedo 0 would absorb through Tr) reflects everything that enters, up to the event
// budget (1000, far beyond the paths that matter): ∫ f |cosθi| dωi + R(θo) = 1, R the coat's
// specular reflection. ∫ f cos by 10⁵ cosine-weighted directions (each f an independent
// one-walk estimate); 4 slabs × 2 angles = 8 two-sided comparisons at z = 5.3 (1e−6 in all);
// the standard error must be below 0.004, so a loss of 2 % fails.
TEST(LayeredFurnace, NonAbsorbingSlabOnWhiteBaseConservesEnergy) {
  struct Case {
    double eta, thickness, g;
  };
  const double z = z_threshold(1e-6, 8);
  for (const Case k :
       {Case{1.5, 0.5, 0.0}, Case{1.2, 0.05, -0.5}, Case{1.5, 1.0, 0.8}, Case{1.33, 0.0, 0.0}}) {
    const LayeredCase c{
        "white", coated_diffuse(Rgb(1.0), 0.0, 0.0, k.thickness, Rgb(k.thickness > 0.0 ? 1.0 : 0.0),
                                k.g, k.eta, 1000)};
    const auto bsdf = c.make();
    for (const double theta : {0.0, 70.0}) {
      const Vec3 wo = spherical(radians(theta), 0.0);
      mc::Accumulator a;
      mc::RandomStream rng(43, 0);
      for (int i = 0; i < 100000; ++i) {
        const Vec3 wi = mc::square_to_cosine_hemisphere({rng.uniform(), rng.uniform()});
        a.add(bsdf->f(wo, wi, TransportMode::radiance).g * kPi);
      }
      const double total = a.mean() + fresnel_dielectric(wo.z, k.eta);
      char what[160];
      std::snprintf(what, sizeof what, "white furnace θo %.0f eta %g thickness %g g %g", theta,
                    k.eta, k.thickness, k.g);
      if (std::getenv("RULETA_CHI2_VERBOSE"))
        std::fprintf(stderr, "[layered] %s: %.5f ± %.5f\n", what, total, a.standard_error());
      EXPECT_LT(a.standard_error(), 0.004) << what;
      EXPECT_LE(std::abs(total - 1.0), z * a.standard_error())
          << what << ": " << total << " ± " << a.standard_error();
    }
  }
}

// pbrt-v4's convention: albedo 0 is not a clear coat but an absorber of unit σ_t, so a thick
// slab over a white base loses energy (one-sided 5σ: 2.9e−7).
TEST(LayeredFurnace, AlbedoZeroSlabAbsorbs) {
  const LayeredCase c{"absorbing",
                      coated_diffuse(Rgb(1.0), 0.0, 0.0, 0.5, Rgb(0.0), 0.0, 1.5, 1000)};
  const auto bsdf = c.make();
  const Vec3 wo = spherical(radians(30.0), 0.0);
  mc::Accumulator a;
  mc::RandomStream rng(47, 0);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 wi = mc::square_to_cosine_hemisphere({rng.uniform(), rng.uniform()});
    a.add(bsdf->f(wo, wi, TransportMode::radiance).g * kPi);
  }
  EXPECT_LT(a.mean() + fresnel_dielectric(wo.z, 1.5), 0.9 - 5.0 * a.standard_error());
}

// ---- Reciprocity ----------------------------------------------------------------------------

class LayeredReciprocity : public ::testing::TestWithParam<LayeredCase> {};

// For 6 direction pairs: f(ωo, ωi) = f(ωi, ωo) in radiance mode, and the adjoint
// f_importance(ωo, ωi) = f_radiance(ωi, ωo), per channel — 36 two-sided comparisons of means
// of 16000 independent estimates at z = 5.5 (1e−6 in all). The standard error must be below
// 10 % of the mean (plus 1e−4 for tiny values), so the equality is not vacuous.
TEST_P(LayeredReciprocity, MeanFIsSymmetric) {
  const LayeredCase& c = GetParam();
  const Vec3 pairs[][2] = {{spherical(radians(20.0), 0.1), spherical(radians(50.0), 1.7)},
                           {spherical(radians(5.0), 0.0), spherical(radians(75.0), 3.0)},
                           {spherical(radians(60.0), 2.0), spherical(radians(60.0), 2.5)},
                           {spherical(radians(80.0), 0.5), spherical(radians(30.0), 4.5)},
                           {spherical(radians(40.0), 1.0), spherical(radians(45.0), 1.0 + kPi)},
                           {spherical(radians(120.0), 0.3), spherical(radians(160.0), 2.0)}};
  const double z = z_threshold(1e-6, 36);
  std::uint64_t seed = 5000;
  const int n = 16000;
  for (const auto& p : pairs) {
    const MeanF ab = mean_f(c, p[0], p[1], TransportMode::radiance, n, seed);
    const MeanF ba = mean_f(c, p[1], p[0], TransportMode::radiance, n, seed + n);
    const MeanF ab_adjoint = mean_f(c, p[0], p[1], TransportMode::importance, n, seed + 2 * n);
    seed += 3 * n;
    for (int ch = 0; ch < 3; ++ch) {
      const std::string what = describe(c.name.c_str(), p[0], TransportMode::radiance) +
                               " channel " + std::to_string(ch);
      EXPECT_LT(ab.c[ch].standard_error(), 0.1 * ab.c[ch].mean() + 1e-4) << what;
      const auto check = [&](const MeanF& x, const MeanF& y, const char* name) {
        const double se = std::hypot(x.c[ch].standard_error(), y.c[ch].standard_error());
        EXPECT_LE(std::abs(x.c[ch].mean() - y.c[ch].mean()), z * se + 1e-300)
            << what << " " << name << ": " << x.c[ch].mean() << " vs " << y.c[ch].mean() << " (± "
            << se << ")";
      };
      check(ab, ba, "f(wo, wi) vs f(wi, wo)");
      check(ab_adjoint, ba, "f_importance(wo, wi) vs f_radiance(wi, wo)");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Layered, LayeredReciprocity, ::testing::ValuesIn(layered_cases()),
                         [](const auto& info) { return info.param.name; });

// nsamples walks per call are independent walks: the mean of 4000 one-walk estimates equals the
// mean of 40 estimates of 4000 walks each (per channel, 2 cases × 2 pairs × 3 channels = 12
// two-sided comparisons at z = 5.5).
TEST(LayeredEstimator, OneWalkMeanMatchesManyWalkEstimates) {
  const double z = z_threshold(1e-6, 12);
  for (const int which : {2, 5}) {
    LayeredCase one = layered_cases()[which], many = one;
    std::visit([](auto& p) { p.layer.nsamples = 4000; }, many.params);
    for (const auto& p :
         {std::pair{spherical(radians(30.0), 0.0), spherical(radians(40.0), 2.0)},
          std::pair{spherical(radians(70.0), 1.0), spherical(radians(10.0), 0.5)}}) {
      const MeanF a = mean_f(one, p.first, p.second, TransportMode::radiance, 4000, 1);
      const MeanF b = mean_f(many, p.first, p.second, TransportMode::radiance, 40, 90000);
      for (int ch = 0; ch < 3; ++ch) {
        const double se = std::hypot(a.c[ch].standard_error(), b.c[ch].standard_error());
        EXPECT_LT(se, 0.05 * a.c[ch].mean());
        EXPECT_LE(std::abs(a.c[ch].mean() - b.c[ch].mean()), z * se)
            << one.name << " channel " << ch << ": " << a.c[ch].mean() << " vs " << b.c[ch].mean();
      }
    }
  }
}

// ---- Determinism and degenerate input (exact checks) ----------------------------------------

TEST(LayeredBsdf, DeterministicTwoSidedAndEvaluateEqualsTheSeparateCalls) {
  mc::RandomStream rng(51, 0);
  for (const LayeredCase& c : layered_cases()) {
    const auto bsdf = c.make(7);
    const auto other_seed = c.make(8);
    int differ = 0;
    for (int i = 0; i < 200; ++i) {
      const Vec3 wo = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
      Vec3 wi = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
      if (i % 4 != 0 && wi.z * wo.z < 0.0) wi.z = -wi.z;  // mostly reflection pairs
      for (const TransportMode mode : kModes) {
        const Rgb f = bsdf->f(wo, wi, mode);
        const double p = bsdf->pdf_solid_angle(wo, wi, mode);
        const BsdfEval e = bsdf->evaluate(wo, wi, mode);
        EXPECT_EQ(e.f.r, f.r);
        EXPECT_EQ(e.f.g, f.g);
        EXPECT_EQ(e.f.b, f.b);
        EXPECT_EQ(e.pdf, p);
        EXPECT_EQ(e.pdf_reverse, bsdf->pdf_solid_angle(wi, wo, adjoint(mode)));
        EXPECT_EQ(bsdf->f(wo, wi, mode).g, f.g);    // the same bits again
        EXPECT_EQ(bsdf->f(-wo, -wi, mode).g, f.g);  // two-sided
        EXPECT_EQ(bsdf->pdf_solid_angle(-wo, -wi, mode), p);
        if (wo.z * wi.z < 0.0) {
          EXPECT_TRUE(f.is_black() && p == 0.0) << "transmission";
        }
        if (other_seed->f(wo, wi, mode).g != f.g) ++differ;
        const double ul = rng.uniform(), u0 = rng.uniform(), u1 = rng.uniform();
        const auto s1 = bsdf->sample(wo, ul, {u0, u1}, mode),
                   s2 = bsdf->sample(wo, ul, {u0, u1}, mode);
        ASSERT_EQ(s1.has_value(), s2.has_value());
        if (s1) {
          EXPECT_EQ(s1->wi.x, s2->wi.x);
          EXPECT_EQ(s1->weight.g, s2->weight.g);
          EXPECT_EQ(s1->pdf_solid_angle, s2->pdf_solid_angle);
          EXPECT_FALSE(s1->transmission);
          EXPECT_GT(s1->wi.z * wo.z, 0.0);
          // The density MIS needs: the one evaluate() gives next-event estimation.
          if (!s1->specular) {
            EXPECT_EQ(s1->pdf_solid_angle, bsdf->evaluate(wo, s1->wi, mode).pdf);
          }
        }
      }
    }
    EXPECT_GT(differ, 100) << c.name << ": the seed changes the estimates";
  }
}

std::vector<LayeredCase> extreme_cases() {
  std::vector<LayeredCase> c = furnace_cases();
  c.push_back({"thickness_0_albedo_1", coated_diffuse(Rgb(1.0), 0.2, 0.2, 0.0, Rgb(1.0), 0.0)});
  c.push_back({"thickness_50_medium", coated_diffuse(Rgb(0.5), 0.2, 0.2, 50.0, Rgb(0.9), 0.5)});
  c.push_back({"g_plus_one", coated_diffuse(Rgb(0.5), 0.0, 0.0, 0.3, Rgb(1.0), 1.0)});
  c.push_back({"g_minus_one", coated_diffuse(Rgb(0.5), 0.3, 0.3, 0.3, Rgb(1.0), -1.0)});
  c.push_back({"eta_1", coated_diffuse(Rgb(0.5), 0.3, 0.3, 0.1, Rgb(0.5), 0.0, 1.0)});
  c.push_back({"alpha_1e-4_and_1", coated_diffuse(Rgb(0.5), 1e-4, 1.0, 0.1, Rgb(0.5), 0.0)});
  CoatedDiffuseParams many = coated_diffuse(Rgb(0.5), 0.3, 0.3, 0.1, Rgb(0.5), 0.0);
  many.layer.nsamples = 3;
  c.push_back({"nsamples_3", many});
  c.push_back({"conductor_defaults", CoatedConductorParams{}});
  return c;
}

TEST(LayeredBsdf, DegenerateAndExtremeInputGiveFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Vec3> dirs = {{0, 0, 1},      {0, 0, -1},    {1, 0, 0},      {0, -1, 0},
                            {1e-12, 0, 1},  {1, 0, 1e-12}, {1, 0, -1e-12}, {0.6, 0, 0.8},
                            {-0.6, 0, 0.8}, {nan, 0, 1},   {0, 0, nan}};
  for (Vec3& d : dirs)
    if (std::isfinite(d.x) && std::isfinite(d.z)) d = normalize(d);
  for (const LayeredCase& c : extreme_cases()) {
    const auto bsdf = c.make();
    for (const Vec3 wo : dirs) {
      for (const Vec3 wi : dirs)
        for (const TransportMode mode : kModes) {
          const Rgb f = bsdf->f(wo, wi, mode);
          const double p = bsdf->pdf_solid_angle(wo, wi, mode);
          EXPECT_TRUE(f.is_finite() && f.r >= 0.0 && f.g >= 0.0 && f.b >= 0.0)
              << c.name << " wo " << wo.x << " " << wo.y << " " << wo.z << " wi " << wi.x << " "
              << wi.y << " " << wi.z;
          EXPECT_TRUE(std::isfinite(p) && p >= 0.0) << c.name;
          if (!(wo.z != 0.0) || !(wi.z != 0.0)) {
            EXPECT_TRUE(f.is_black() && p == 0.0) << c.name;
          }
        }
      mc::RandomStream rng(53, 0);
      for (int i = 0; i < 50; ++i) {
        const double ul = rng.uniform(), u0 = rng.uniform(), u1 = rng.uniform();
        const auto s = bsdf->sample(wo, ul, {u0, u1}, TransportMode::radiance);
        if (!(wo.z != 0.0)) {
          EXPECT_FALSE(s.has_value()) << c.name;
          continue;
        }
        if (!s) continue;
        EXPECT_TRUE(s->weight.is_finite() && s->weight.r >= 0.0) << c.name;
        EXPECT_NEAR(length(s->wi), 1.0, 1e-9) << c.name;
        EXPECT_TRUE(std::isfinite(s->pdf_solid_angle) && s->pdf_solid_angle >= 0.0) << c.name;
        if (s->specular) {
          EXPECT_GT(s->pdf_solid_angle, 0.0) << c.name;
        }
      }
    }
  }
}

// maxdepth 0 leaves only the interface's own reflection.
TEST(LayeredBsdf, MaxdepthZeroIsTheInterfaceAlone) {
  const CoatedDiffuseBsdf rough(coated_diffuse(Rgb(0.5), 0.3, 0.2, 0.1, Rgb(0.5), 0.0, 1.5, 0));
  const CoatedDiffuseBsdf smooth(coated_diffuse(Rgb(0.5), 0.0, 0.0, 0.1, Rgb(0.5), 0.0, 1.5, 0));
  const Vec3 wo = spherical(radians(40.0), 0.0), wi = spherical(radians(30.0), 2.9);
  for (const TransportMode mode : kModes) {
    EXPECT_EQ(rough.f(wo, wi, mode).g, rough.coat().f(wo, wi, mode).g);
    EXPECT_EQ(rough.pdf_solid_angle(wo, wi, mode), rough.coat().pdf_solid_angle(wo, wi, mode));
    EXPECT_TRUE(smooth.f(wo, wi, mode).is_black());
    EXPECT_EQ(smooth.pdf_solid_angle(wo, wi, mode), 0.0);
  }
}

TEST(LayeredBsdf, SpecularOnlyWithoutScatteringOverSmoothInterfaceAndMirror) {
  EXPECT_TRUE(CoatedConductorBsdf(CoatedConductorParams{}).is_specular());
  EXPECT_FALSE(CoatedConductorBsdf(coated_conductor(0.0, 0.0, 0.1, Rgb(0.1), 0.0)).is_specular());
  EXPECT_FALSE(CoatedConductorBsdf(coated_conductor(0.1, 0.0, 0.1, Rgb(0.0), 0.0)).is_specular());
  EXPECT_FALSE(CoatedConductorBsdf(coated_conductor(0.0, 0.1, 0.1, Rgb(0.0), 0.0)).is_specular());
  EXPECT_FALSE(CoatedDiffuseBsdf(CoatedDiffuseParams{}).is_specular());
  EXPECT_TRUE(CoatedDiffuseBsdf(CoatedDiffuseParams{}).has_smooth_part());
}

TEST(LayeredBsdf, RejectsInvalidParameters) {
  const auto with = [](auto change) {
    CoatedDiffuseParams p;
    change(p);
    return p;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(CoatedDiffuseBsdf{with([](auto& p) { p.layer.thickness = -0.1; })},
               std::invalid_argument);
  EXPECT_THROW(CoatedDiffuseBsdf{with([&](auto& p) { p.layer.thickness = nan; })},
               std::invalid_argument);
  EXPECT_THROW(CoatedDiffuseBsdf{with([](auto& p) { p.layer.thickness = kInfinity; })},
               std::invalid_argument);
  EXPECT_THROW(CoatedDiffuseBsdf{with([](auto& p) { p.layer.albedo = Rgb(1.1); })},
               std::invalid_argument);
  EXPECT_THROW(CoatedDiffuseBsdf{with([&](auto& p) {
                 p.layer.albedo = {0.5, nan, 0.5};
               })},
               std::invalid_argument);
  EXPECT_THROW(CoatedDiffuseBsdf{with([](auto& p) { p.layer.nsamples = 0; })},
               std::invalid_argument);
  EXPECT_THROW(CoatedDiffuseBsdf{with([](auto& p) { p.layer.maxdepth = -1; })},
               std::invalid_argument);
  EXPECT_THROW(CoatedDiffuseBsdf{with([&](auto& p) { p.layer.g = nan; })}, std::invalid_argument);
  EXPECT_THROW(CoatedDiffuseBsdf{with([](auto& p) { p.eta = 0.0; })}, std::invalid_argument);
  EXPECT_THROW(CoatedDiffuseBsdf{with([](auto& p) { p.reflectance = Rgb(2.0); })},
               std::invalid_argument);
  CoatedConductorParams c;
  c.reflectance = Rgb(nan);
  EXPECT_THROW(CoatedConductorBsdf{c}, std::invalid_argument);
  c.reflectance.reset();
  c.conductor_k = Rgb(-1.0);
  EXPECT_THROW(CoatedConductorBsdf{c}, std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::render
