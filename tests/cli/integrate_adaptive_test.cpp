#include "cli/integrate_adaptive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli/command.h"

namespace ruleta::cli {
namespace {

AdaptiveOptions opts(const std::string& method) {
  AdaptiveOptions o;
  o.method = method;
  o.samples = 20000;
  o.seed = 4;
  o.threads = 1;
  return o;
}

// ∫ x1·x2² over [0,1]×[0,2] = ½ · 8/3 = 4/3; a 5σ z-test per method (false alarm 5.7e-7 each).
TEST(IntegrateAdaptive, BothMethodsEstimateAKnownIntegral) {
  const Expression e("x1 * x2^2", point_variables(2), "EXPR");
  const mc::Box box({0.0, 0.0}, {1.0, 2.0});
  for (const char* m : {"vegas", "miser"}) {
    const auto r = integrate_adaptive(e, box, opts(m));
    EXPECT_LT(std::abs(r.estimate.value - 4.0 / 3.0), 5.0 * r.estimate.standard_error) << m;
    EXPECT_GT(r.estimate.standard_error, 0.0) << m;
    EXPECT_EQ(r.estimate.evaluations, 20000u) << m;
  }
}

TEST(IntegrateAdaptive, DeterministicAcrossThreadCounts) {
  const Expression e("exp(-(x1-0.3)^2/0.01 - (x2-0.6)^2/0.02)", point_variables(2), "EXPR");
  const mc::Box box(2);
  for (const char* m : {"vegas", "miser"}) {
    AdaptiveOptions o = opts(m);
    o.samples = 100000;
    const auto one = integrate_adaptive(e, box, o);
    o.threads = 2;
    const auto two = integrate_adaptive(e, box, o);
    EXPECT_EQ(one.estimate.value, two.estimate.value) << m;
    EXPECT_EQ(one.estimate.standard_error, two.estimate.standard_error) << m;
  }
}

TEST(IntegrateAdaptive, OptionsReachTheIntegrator) {
  const Expression e("x1 + x2", point_variables(2), "EXPR");
  AdaptiveOptions o = opts("vegas");
  o.iterations = 4;
  o.warmup = 2;
  const auto r = integrate_adaptive(e, mc::Box(2), o);
  EXPECT_EQ(r.iterations, 4);
  EXPECT_EQ(r.warmup_iterations, 2);
  ASSERT_EQ(r.per_iteration.size(), 4u);
  EXPECT_TRUE(r.per_iteration[1].warmup);
  EXPECT_FALSE(r.per_iteration[2].warmup);
  // --iterations 1 alone drops the default warm-up rather than failing.
  AdaptiveOptions single = opts("vegas");
  single.iterations = 1;
  EXPECT_EQ(integrate_adaptive(e, mc::Box(2), single).warmup_iterations, 0);
  // --defensive changes which points are drawn (and so the bits), not the evaluation count.
  // (On x1 + x2 both are exact to rounding: antithetic pairs integrate a linear f exactly.)
  const Expression curved("x1 * x2^2", point_variables(2), "EXPR");
  AdaptiveOptions plain = opts("vegas"), defensive = opts("vegas");
  defensive.defensive = 0.1;
  const auto rp = integrate_adaptive(curved, mc::Box(2), plain),
             rd = integrate_adaptive(curved, mc::Box(2), defensive);
  EXPECT_NE(rp.estimate.value, rd.estimate.value);
  EXPECT_EQ(rp.estimate.evaluations, rd.estimate.evaluations);
  // --growth: the ratio of consecutive main iterations' evaluations (default 1 = equal).
  AdaptiveOptions doubling = opts("vegas");
  doubling.growth = 2.0;
  const auto rg = integrate_adaptive(e, mc::Box(2), doubling);
  ASSERT_GE(rg.per_iteration.size(), 3u);
  EXPECT_EQ(rp.per_iteration[2].evaluations, rp.per_iteration[1].evaluations);
  EXPECT_NEAR(static_cast<double>(rg.per_iteration[2].evaluations),
              2.0 * static_cast<double>(rg.per_iteration[1].evaluations), 2.0);
  // --no-fallback reaches the rule: four Gaussians along the diagonal of [0,1]⁸ (bench/genz.h
  // "diagonal", unnormalised) with 10⁴ samples fall back at the default in most of seeds 1–10,
  // and never with it.
  const Expression ridge(
      "exp(-((x1-0.125)^2+(x2-0.125)^2+(x3-0.125)^2+(x4-0.125)^2+(x5-0.125)^2+(x6-0.125)^2+(x7-0."
      "125)^2+(x8-0.125)^2)/0.04)"
      "+exp(-((x1-0.375)^2+(x2-0.375)^2+(x3-0.375)^2+(x4-0.375)^2+(x5-0.375)^2+(x6-0.375)^2+(x7-0."
      "375)^2+(x8-0.375)^2)/0.04)"
      "+exp(-((x1-0.625)^2+(x2-0.625)^2+(x3-0.625)^2+(x4-0.625)^2+(x5-0.625)^2+(x6-0.625)^2+(x7-0."
      "625)^2+(x8-0.625)^2)/0.04)"
      "+exp(-((x1-0.875)^2+(x2-0.875)^2+(x3-0.875)^2+(x4-0.875)^2+(x5-0.875)^2+(x6-0.875)^2+(x7-0."
      "875)^2+(x8-0.875)^2)/0.04)",
      point_variables(8), "EXPR");
  AdaptiveOptions peaks = opts("vegas");
  peaks.samples = 10000;
  int fell_back = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    peaks.seed = seed;
    fell_back += integrate_adaptive(ridge, mc::Box(8), peaks).uniform_fallback;
  }
  EXPECT_GE(fell_back, 3);  // measured 8 of 10
  peaks.no_fallback = true;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    peaks.seed = seed;
    EXPECT_FALSE(integrate_adaptive(ridge, mc::Box(8), peaks).uniform_fallback);
  }
}

TEST(IntegrateAdaptive, ValidationNamesTheFlag) {
  auto message = [](const AdaptiveOptions& o, std::size_t dim = 2) -> std::string {
    try {
      validate_adaptive_options(o, dim);
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message(opts("vegas")), "");
  EXPECT_EQ(message(opts("miser")), "");
  // Each case: a method, one bad setting, and what the message must contain.
  auto bad = [&](const char* method, void (*set)(AdaptiveOptions&), const char* needle) {
    AdaptiveOptions o = opts(method);
    set(o);
    EXPECT_NE(message(o).find(needle), std::string::npos) << needle << ": " << message(o);
  };
  bad(
      "vegas", [](AdaptiveOptions& o) { o.method = "plain"; }, "--method");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.alpha = -1.0; }, "--alpha");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.beta = 2.0; }, "--beta");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.iterations = 0; }, "--iterations");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.iterations = 3, o.warmup = 3; }, "--warmup");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.warmup = -1; }, "--warmup");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.samples = 10; }, "--samples");  // 1 per iteration
  bad(
      "miser", [](AdaptiveOptions& o) { o.beta = 0.5; }, "vegas only");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.defensive = 1.0; }, "--defensive");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.defensive = -0.5; }, "--defensive");
  bad(
      "miser", [](AdaptiveOptions& o) { o.defensive = 0.1; }, "vegas only");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.growth = 0.0; }, "--growth");
  bad(
      "miser", [](AdaptiveOptions& o) { o.growth = 2.0; }, "vegas only");
  bad(
      "miser", [](AdaptiveOptions& o) { o.no_fallback = true; }, "vegas only");
  bad(
      "miser", [](AdaptiveOptions& o) { o.samples = 1; }, "--samples");
  bad(
      "vegas", [](AdaptiveOptions& o) { o.threads = -2; }, "--threads");
}

TEST(IntegrateAdaptive, JsonFieldsAndWarning) {
  mc::AdaptiveResult r;
  r.chi2_dof = 0.5;
  r.chi2_q = 0.75;
  r.iterations = 7;
  r.warmup_iterations = 1;
  r.chi2_degrees_of_freedom = 2;
  EXPECT_EQ(
      adaptive_json(r).str(),
      "{\"chi2_dof\": 0.5, \"chi2_q\": 0.75, \"chi2_degrees_of_freedom\": 2, \"iterations\": 7, "
      "\"warmup_iterations\": 1, \"suspect\": false, \"uniform_fallback\": false, "
      "\"per_iteration\": []}");
  EXPECT_EQ(adaptive_warning(r), "");
  r.chi2_dof = 3.25;
  r.chi2_q = 0.039;
  r.suspect = true;
  EXPECT_NE(adaptive_json(r).str().find("\"suspect\": true"), std::string::npos);
  EXPECT_NE(adaptive_warning(r).find("3.25"), std::string::npos);
  EXPECT_NE(adaptive_warning(r).find("Q = 0.039"), std::string::npos);
  r.chi2_dof = std::nan("");
  EXPECT_NE(adaptive_json(r).str().find("\"chi2_dof\": null"), std::string::npos);
}

}  // namespace
}  // namespace ruleta::cli
