// The chi-square harness itself (tests/support/chi_square.h): it must accept correct samplers
// (every other chi-square test is evidence of that) and REJECT wrong ones, so no test built on
// it can pass vacuously. Each rejection below is by a wide margin (p ≪ 1e−30 or a hard
// failure), not at the edge of the significance level; the acceptance cases have the usual
// false-alarm rate ≤ 1e−6.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "mc/distribution1d.h"
#include "mc/warps.h"
#include "support/chi_square.h"

namespace ruleta::mc {
namespace {

using test::chi_square_discrete_test;
using test::chi_square_test;
using test::ChiSquareOptions;
using test::IntervalDomain;
using test::SphereDomain;
using test::SquareDomain;

bool has_failure_containing(const test::ChiSquareResult& r, const std::string& needle) {
  for (const std::string& f : r.failures)
    if (f.find(needle) != std::string::npos) return true;
  return false;
}

TEST(ChiSquareHarness, RejectsCosineSamplesClaimedUniform) {
  // The uniform pdf integrates to 1, so only the chi-square statistic can catch this.
  const auto r = chi_square_test(
      SphereDomain(16, 32, 0.0, 1.0), [](Vec2 u) { return square_to_cosine_hemisphere(u); },
      [](Vec3 w) { return uniform_hemisphere_pdf_solid_angle(w); });
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-6);
  EXPECT_LT(r.p_value, 1e-30) << r.report();
  EXPECT_TRUE(has_failure_containing(r, "chi-square rejects"));
  // The report shows the histogram.
  EXPECT_NE(r.report().find("largest deviations"), std::string::npos);
}

TEST(ChiSquareHarness, RejectsMisnormalisedDistribution1DPdf) {
  const std::vector<double> f = {1.0, 4.0, 2.0, 0.5, 3.0, 0.0, 2.0, 1.0};
  const Distribution1D d(f, 0.0, 2.0);
  double sum = 0.0;
  for (double v : f) sum += v;
  // The pmf used as a density (forgetting the bucket width): ∫ = Δ = 1/4.
  const auto r = chi_square_test(
      IntervalDomain(0.0, 2.0, 16), [&](Vec2 u) { return d.sample_continuous(u.x).x; },
      [&](double x) { return f[d.bucket(x)] / sum; });
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(r.pdf_integral, 0.25, 1e-9);
  EXPECT_TRUE(has_failure_containing(r, "integrates to"));
  EXPECT_LT(r.p_value, 1e-30) << r.report();
}

TEST(ChiSquareHarness, RejectsASlightlyWrongShape) {
  // Sampling f, claiming g = f with one bucket 10 % heavier (normalised): ∫g = 1, but the
  // bucket holding ~13 % of the mass is off by ~1.2 % of N = 10⁶, i.e. ~30 standard deviations.
  const std::vector<double> f = {1.0, 4.0, 2.0, 0.5, 3.0, 0.0, 2.0, 1.0};
  std::vector<double> g = f;
  g[2] *= 1.1;
  const Distribution1D df(f, 0.0, 1.0), dg(g, 0.0, 1.0);
  const auto r = chi_square_test(
      IntervalDomain(0.0, 1.0, 8), [&](Vec2 u) { return df.sample_continuous(u.x).x; },
      [&](double x) { return dg.pdf(x); });
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-9);
  EXPECT_LT(r.p_value, 1e-30) << r.report();
}

TEST(ChiSquareHarness, RejectsSamplesOutsideTheDomain) {
  const auto r = chi_square_test(
      SphereDomain(10, 20, 0.0, 1.0), [](Vec2 u) { return square_to_uniform_sphere(u); },
      [](Vec3 w) { return uniform_hemisphere_pdf_solid_angle(w); });
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.outside, 400000u);
  EXPECT_TRUE(has_failure_containing(r, "outside the domain"));
}

TEST(ChiSquareHarness, RejectsNonUnitDirectionsAndNaN) {
  const auto r = chi_square_test(
      SphereDomain(10, 20), [](Vec2 u) { return 1.01 * square_to_uniform_sphere(u); },
      [](Vec3 w) { return uniform_sphere_pdf_solid_angle(w); });
  EXPECT_EQ(r.outside, r.samples);
  EXPECT_FALSE(r.passed());
  const auto n = chi_square_test(
      IntervalDomain(0.0, 1.0, 10), [](Vec2 u) { return u.x < 0.01 ? std::nan("") : u.x; },
      [](double) { return 1.0; });
  EXPECT_GT(n.outside, 0u);
  EXPECT_FALSE(n.passed());
}

TEST(ChiSquareHarness, RejectsSamplesWhereThePdfIsZero) {
  // Samples from a wider cone than the pdf claims (normalised for the narrower one).
  const auto r = chi_square_test(
      SphereDomain(20, 40), [](Vec2 u) { return square_to_uniform_cone(u, 0.5); },
      [](Vec3 w) { return uniform_cone_pdf_solid_angle(w, 0.6); });
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.hits_in_empty_cells, 0u) << r.report();
}

TEST(ChiSquareHarness, RejectsNegativePdf) {
  const auto r = chi_square_test(
      IntervalDomain(0.0, 1.0, 10), [](Vec2 u) { return u.x; },
      [](double x) { return x < 0.5 ? 1.2 : (x < 0.9 ? 1.0 : -0.5); });
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.bad_pdf_values, 0u);
}

TEST(ChiSquareHarness, RejectsWrongDiscreteFrequencies) {
  const std::vector<double> w = {1.0, 2.0, 3.0, 4.0};
  const AliasTable t(w);
  // Claimed pmf swaps the first two outcomes.
  const std::vector<double> claimed = {0.2, 0.1, 0.3, 0.4};
  const auto r = chi_square_discrete_test(
      4, [&](double u) { return t.sample(u).index; }, [&](std::size_t i) { return claimed[i]; });
  EXPECT_FALSE(r.passed());
  EXPECT_LT(r.p_value, 1e-30) << r.report();
  // A pmf that does not sum to 1.
  const auto s = chi_square_discrete_test(
      4, [&](double u) { return t.sample(u).index; },
      [&](std::size_t i) { return t.pmf(i) * 0.999; });
  EXPECT_TRUE(has_failure_containing(s, "integrates to")) << s.report();
}

TEST(ChiSquareHarness, DiscretePartIsCountedSeparately) {
  // With probability 0.3 the sampler takes a "delta" (nullopt); otherwise x is uniform on
  // [0,1], so the continuous pdf is 0.7 and integrates to 0.7.
  auto sample = [](Vec2 u) -> std::optional<double> {
    if (u.y < 0.3) return std::nullopt;
    return u.x;
  };
  ChiSquareOptions with_delta;
  with_delta.discrete_part = true;
  with_delta.subtests = 2;
  const auto ok = chi_square_test(
      IntervalDomain(0.0, 1.0, 20), sample, [](double) { return 0.7; }, with_delta);
  EXPECT_TRUE(ok.passed()) << ok.report();
  EXPECT_TRUE(ok.residual_cell);
  EXPECT_NEAR(ok.observed.back() / 1e6, 0.3, 0.003);
  // The same sampler with a pdf that claims a delta mass of 0.25 instead of 0.3.
  with_delta.seed = 2;
  const auto wrong = chi_square_test(
      IntervalDomain(0.0, 1.0, 20), sample, [](double) { return 0.75; }, with_delta);
  EXPECT_FALSE(wrong.passed());
  EXPECT_LT(wrong.p_value, 1e-30) << wrong.report();
  // Without discrete_part, nullopt samples and a pdf integrating to 0.7 are failures.
  const auto strict =
      chi_square_test(IntervalDomain(0.0, 1.0, 20), sample, [](double) { return 0.7; });
  EXPECT_FALSE(strict.passed());
  EXPECT_TRUE(has_failure_containing(strict, "returned no point"));
  EXPECT_TRUE(has_failure_containing(strict, "integrates to"));
}

TEST(ChiSquareHarness, QuadratureIsAccurateOnSmoothAndDiscontinuousPdfs) {
  // p(x) = 2x on [0,1]: cell masses x₁² − x₀² exactly.
  test::ChiSquareResult r;
  test::integrate_cells(
      IntervalDomain(0.0, 1.0, 10), [](double x) { return 2.0 * x; }, r);
  for (std::size_t i = 0; i < 10; ++i) {
    const double x0 = 0.1 * static_cast<double>(i), x1 = 0.1 * static_cast<double>(i + 1);
    EXPECT_NEAR(r.expected[i], x1 * x1 - x0 * x0, 1e-13);
  }
  // The indicator of the unit disk over π on a square grid that the circle cuts.
  test::ChiSquareResult d;
  test::integrate_cells(
      SquareDomain({-1, -1}, {1, 1}, 10, 10), [](Vec2 p) { return uniform_disk_pdf_area(p); }, d);
  EXPECT_NEAR(d.pdf_integral, 1.0, 1e-7);
  // A cell entirely outside the disk integrates to exactly 0.
  EXPECT_EQ(d.expected[0], 0.0);
}

TEST(ChiSquareHarness, AcceptsCorrectSamplersOverSeveralSeeds) {
  // A correct sampler passes for every seed (10 runs: Šidák-corrected, false alarm ≤ 1e−6).
  const Distribution1D d(std::vector<double>{1.0, 4.0, 2.0, 0.5, 3.0, 0.0, 2.0, 1.0}, 0.0, 1.0);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    ChiSquareOptions o;
    o.seed = seed;
    o.subtests = 10;
    o.samples = 200000;
    const auto r = chi_square_test(
        IntervalDomain(0.0, 1.0, 30), [&](Vec2 u) { return d.sample_continuous(u.x).x; },
        [&](double x) { return d.pdf(x); }, o);
    EXPECT_TRUE(r.passed()) << r.report();
  }
}

}  // namespace
}  // namespace ruleta::mc
