// Layered BSDFs against their own analog random walk, for every configuration of
// layered_cases() at two incident angles (one from below the surface; both transport modes at
// the other), on 8 × 16 equal-solid-angle cells of ωo's hemisphere. From N = 10⁵ calls of sample()
// (its non-specular samples) and M = 600 uniform points per cell:
//   density  the histogram of sample() against N Ω_c × the mean of pdf_solid_angle estimates
//            in the cell: pdf_solid_angle is, in expectation, the density sample() draws with;
//   value    per channel, the mean of weight · 1[ωi ∈ c] against Ω_c × the mean of
//            f(ωo, ωi)|cosθi| estimates: f is, in expectation, the BSDF whose integrals the
//            sample weights estimate (the walks of f use next-event estimation and MIS, sample()
//            none: independent code paths).
// Each is a two-sample chi-square over the cells pooled to ≥ 200 (density) or 1000 (value)
// hits (compare_cells in
// layered_test_util.h: its variances bound the covariance, so X² is stochastically below
// χ²(groups)); the four sub-tests share the false-alarm rate 1e−6 of a case (Šidák).
// A negative control shows the comparison rejects a density 5 % too large, pbrt-v4's PDF()
// blend 0.9 p + 0.1/(4π), and an f 5 % too large.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <tuple>

#include "bsdf_test_util.h"
#include "layered_test_util.h"
#include "mc/statistics.h"
#include "support/param_name.h"

namespace ruleta::render {
namespace {

using namespace testing;

// Hits per pooled group: 200 for the histogram; 1000 for the weights, whose per-sample spread
// is wider (groups of ~3 % standard error).
constexpr double kValueGroup = 1000.0;

struct CellRun {
  CellEstimates density, value[3];
  std::uint64_t samples = 0;
  explicit CellRun(int n)
      : density(n), value{CellEstimates(n), CellEstimates(n), CellEstimates(n)} {}
};

// The cell estimates of both comparisons for one (BSDF, ωo, mode); `scale_pdf`/`scale_f`
// multiply the reference side (negative controls).
CellRun run_cells(const Bsdf& bsdf, Vec3 wo, TransportMode mode, std::uint64_t n_samples,
                  int per_cell) {
  const HemisphereCells cells{8, 16, wo.z > 0.0 ? 1.0 : -1.0};
  const int K = cells.count();
  CellRun run(K);
  run.samples = n_samples;
  const double N = static_cast<double>(n_samples);
  std::vector<double> hits(K, 0.0);
  mc::RandomStream rng(17, 0);
  for (std::uint64_t i = 0; i < n_samples; ++i) {
    const double ul = rng.uniform(), u0 = rng.uniform(), u1 = rng.uniform();
    const std::optional<BsdfSample> s = bsdf.sample(wo, ul, {u0, u1}, mode);
    if (!s || s->specular) continue;
    const int k = cells.index(s->wi);
    EXPECT_GE(k, 0) << "a non-specular sample on the far side";
    if (k < 0) continue;
    hits[k] += 1.0;
    for (int ch = 0; ch < 3; ++ch) {
      run.value[ch].a[k] += s->weight[ch] / N;
      run.value[ch].va[k] += s->weight[ch] * s->weight[ch] / (N * N);
    }
  }
  const double omega = cells.solid_angle();
  mc::RandomStream ref(23, 0);
  for (int k = 0; k < K; ++k) {
    mc::Accumulator p, f[3];
    for (int j = 0; j < per_cell; ++j) {
      const double u0 = ref.uniform(), u1 = ref.uniform();
      const Vec3 wi = cells.point(k, {u0, u1});
      p.add(bsdf.pdf_solid_angle(wo, wi, mode));
      const Rgb v = bsdf.f(wo, wi, mode) * std::abs(wi.z);
      for (int ch = 0; ch < 3; ++ch) f[ch].add(v[ch]);
    }
    const double m = per_cell;
    run.density.a[k] = hits[k];
    run.density.b[k] = N * omega * p.mean();
    run.density.vb[k] = (N * omega) * (N * omega) * p.variance() / m;
    run.density.va[k] = std::max(hits[k], run.density.b[k]);
    run.density.weight[k] = hits[k];
    for (int ch = 0; ch < 3; ++ch) {
      run.value[ch].b[k] = omega * f[ch].mean();
      run.value[ch].vb[k] = omega * omega * f[ch].variance() / m;
      run.value[ch].weight[k] = hits[k];
    }
  }
  return run;
}

std::string describe_run(const char* what, const CellComparison& c) {
  char head[160];
  std::snprintf(head, sizeof head, "%s: X² = %.1f, dof = %.0f, p = %.3g; groups (a vs b):\n", what,
                c.statistic, c.dof, c.p_value);
  return head + c.table;
}

class LayeredSampling
    : public ::testing::TestWithParam<std::tuple<LayeredCase, double, TransportMode>> {};

TEST_P(LayeredSampling, FollowsEstimatedPdfAndValue) {
  const auto& [c, theta, mode] = GetParam();
  const auto bsdf = c.make();
  const Vec3 wo = spherical(radians(theta), 0.3);
  const CellRun run = run_cells(*bsdf, wo, mode, 100'000, 600);
  const double alpha = mc::sidak_alpha(1e-6, 4);
  const CellComparison d = compare_cells(run.density);
  EXPECT_GT(d.p_value, alpha) << c.name << " " << describe_run("density", d);
  for (int ch = 0; ch < 3; ++ch) {
    const CellComparison v = compare_cells(run.value[ch], kValueGroup);
    EXPECT_GT(v.p_value, alpha) << c.name << " channel " << ch << " " << describe_run("value", v);
  }
  if (std::getenv("RULETA_CHI2_VERBOSE"))
    std::fprintf(stderr, "[layered] %-42s θ=%5.1f %s density p=%.3g (dof %.0f)\n", c.name.c_str(),
                 theta, mode_name(mode), d.p_value, d.dof);
}

// Every case at 35° and from below (110°) in radiance mode, and at 35° in importance mode
// (the density does not depend on the mode; the weights' η² factors do).
std::vector<std::tuple<LayeredCase, double, TransportMode>> sampling_params() {
  std::vector<std::tuple<LayeredCase, double, TransportMode>> v;
  for (const LayeredCase& c : layered_cases()) {
    v.emplace_back(c, 35.0, TransportMode::radiance);
    v.emplace_back(c, 110.0, TransportMode::radiance);
    v.emplace_back(c, 35.0, TransportMode::importance);
  }
  return v;
}

INSTANTIATE_TEST_SUITE_P(Layered, LayeredSampling, ::testing::ValuesIn(sampling_params()),
                         [](const auto& info) {
                           return test::name_parts(std::get<0>(info.param).name, "deg",
                                                   std::get<1>(info.param),
                                                   mode_name(std::get<2>(info.param)));
                         });

// The comparison has teeth: with the same numbers, a density or an f off by 5 %, and
// pbrt-v4's PDF() blend, are rejected at the same level.
TEST(LayeredSampling, RejectsWrongReferences) {
  const LayeredCase c = layered_cases()[2];  // rough interface, scattering slab
  const auto bsdf = c.make();
  const Vec3 wo = spherical(radians(35.0), 0.3);
  CellRun run = run_cells(*bsdf, wo, TransportMode::radiance, 100'000, 600);
  const double alpha = mc::sidak_alpha(1e-6, 4);
  ASSERT_GT(compare_cells(run.density).p_value, alpha);

  CellEstimates scaled = run.density, blended = run.density;
  const double omega = HemisphereCells{8, 16, 1.0}.solid_angle();
  for (std::size_t k = 0; k < scaled.b.size(); ++k) {
    scaled.b[k] *= 1.05;
    scaled.vb[k] *= 1.05 * 1.05;
    blended.b[k] = 0.9 * blended.b[k] + 0.1 * 100'000 * omega / (4.0 * kPi);
    blended.vb[k] *= 0.81;
  }
  EXPECT_LT(compare_cells(scaled).p_value, alpha)
      << describe_run("density × 1.05", compare_cells(scaled));
  EXPECT_LT(compare_cells(blended).p_value, alpha)
      << describe_run("pbrt-v4 blend", compare_cells(blended));
  CellEstimates f_scaled = run.value[1];
  for (std::size_t k = 0; k < f_scaled.b.size(); ++k) {
    f_scaled.b[k] *= 1.05;
    f_scaled.vb[k] *= 1.05 * 1.05;
  }
  if (std::getenv("RULETA_CHI2_VERBOSE"))
    std::fprintf(
        stderr,
        "[layered] negative controls: p = %.3g (pdf × 1.05), %.3g (blend), %.3g (f × 1.05)\n",
        compare_cells(scaled).p_value, compare_cells(blended).p_value,
        compare_cells(f_scaled, kValueGroup).p_value);
  EXPECT_LT(compare_cells(f_scaled, kValueGroup).p_value, alpha)
      << describe_run("f × 1.05", compare_cells(f_scaled, kValueGroup));
}

}  // namespace
}  // namespace ruleta::render
