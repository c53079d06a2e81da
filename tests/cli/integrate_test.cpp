// `ruleta integrate` end to end: answers within 5σ of closed forms (false alarm 5.7e-7 each),
// JSON keys, determinism across --threads, and every kind of bad input → exit 2 + one line.
#include <gtest/gtest.h>

#include <cmath>

#include "support/run_command.h"

namespace ruleta::test {
namespace {

struct Case {
  std::string args;
  double exact;
};

TEST(IntegrateCli, EveryMethodAgreesWithClosedForm) {
  const double e1 = std::exp(1.0);
  const std::vector<Case> cases = {
      {"x^2 --method crude", 1.0 / 3},
      {"'x1*x2*x3' --dim 3 --method stratified --samples 100000", 0.125},
      {"'x1^2+x2^2' --dim 2 --lower -1 --upper 2 --method lhs --samples 100000", 2 * 3 * 3.0},
      {"'exp(x)' --method importance --pdf '(1+2*x)/2' --inverse-cdf '(sqrt(1+8*u)-1)/2'", e1 - 1},
      {"'exp(x)' --method mis --pdf '(1+2*x)/2' --inverse-cdf '(sqrt(1+8*u)-1)/2' --pdf 1 "
       "--inverse-cdf u",
       e1 - 1},
      {"'exp(x)' --method mis --heuristic balance --pdf '(1+2*x)/2' --inverse-cdf "
       "'(sqrt(1+8*u)-1)/2' --pdf 1 --inverse-cdf u",
       e1 - 1},
      {"'exp(x)' --method importance --pdf 'exp(x)' --tabulate 64 --upper 1", e1 - 1},
      {"'exp(x)' --method control --control '1+x' --control-integral 1.5", e1 - 1},
      {"'exp(x)' --method control --control '1+x' --control-integral 1.5 --coefficient 1", e1 - 1},
      {"'exp(x)' --method roulette --survival 0.3", e1 - 1},
      {"'exp(-(x1+x2+x3+x4+x5))' --dim 5 --method halton --samples 65536", std::pow(1 - 1 / e1, 5)},
      {"'exp(-(x1+x2+x3+x4+x5))' --dim 5 --method sobol --samples 65536", std::pow(1 - 1 / e1, 5)},
      {"'exp(-(x1+x2+x3))' --dim 3 --method vegas", std::pow(1 - 1 / e1, 3)},
      {"'exp(-(x1+x2+x3))' --dim 3 --method miser", std::pow(1 - 1 / e1, 3)},
  };
  for (const Case& c : cases) {
    const std::string samples =
        c.args.find("--samples") == std::string::npos ? " --samples 200000" : "";
    const auto r = ruleta("integrate " + c.args + samples + " --json");
    ASSERT_EQ(r.exit_code, 0) << c.args << "\n" << r.err;
    for (const char* key : {"method", "estimate", "stderr", "samples", "evaluations", "seconds"})
      EXPECT_TRUE(json_has(r.out, key)) << key << " missing in " << r.out;
    EXPECT_EQ(count_lines(r.out), 1) << r.out;
    const double est = json_number(r.out, "estimate"), se = json_number(r.out, "stderr");
    EXPECT_GT(se, 0.0) << c.args;
    EXPECT_LT(std::abs(est - c.exact), 5 * se) << c.args << " → " << r.out;
  }
}

TEST(IntegrateCli, SameSeedSameBitsWithAnyThreadCount) {
  for (const std::string m :
       {"crude", "sobol", "mis --pdf 1 --inverse-cdf u --pdf 2*x --inverse-cdf 'sqrt(u)'"}) {
    const auto one = ruleta("integrate 'sin(3*x)^2' --method " + m +
                            " --samples 300000 --seed 9 --threads 1 --json");
    const auto two = ruleta("integrate 'sin(3*x)^2' --method " + m +
                            " --samples 300000 --seed 9 --threads 2 --json");
    ASSERT_EQ(one.exit_code, 0) << one.err;
    EXPECT_EQ(json_number(one.out, "estimate"), json_number(two.out, "estimate")) << m;
    EXPECT_EQ(json_number(one.out, "stderr"), json_number(two.out, "stderr")) << m;
  }
}

// The Pareto tail diagnostic of the uniform-point methods (mc/pareto_tail.h). With x uniform,
// x^−a is exactly Pareto with shape k = a above any threshold. At N = 10⁵ the fit uses M = 948
// values and its standard deviation is (1 + k)/√M; each k̂ check allows 5.3 of it (two-sided
// false alarm 1.2e-7; fixed seeds). The warning (k̂ ≥ 0.7) must come for x^−1.2 (k = 1.2: 7 sd
// above 0.7) and not for x^−0.4 (k = 0.4: finite variance, 6.6 sd below) or x² (bounded, k < 0).
// The same k̂ for any thread count; roulette, whose samples are not f, does not report it.
TEST(IntegrateCli, HeavyTailsAreMeasuredAndWarnedOf) {
  const double m = 948.0;
  struct TailCase {
    const char* expr;
    double k;   // exact; NaN: bounded, only k̂ < 0 is asserted
    int warns;  // 1 must warn, 0 must not, −1 either (k near the threshold)
  };
  for (const TailCase& c : std::vector<TailCase>{{"x^-1.2", 1.2, 1},
                                                 {"1/x", 1.0, -1},
                                                 {"x^-0.9", 0.9, -1},
                                                 {"x^-0.4", 0.4, 0},
                                                 {"x^2", NAN, 0}}) {
    for (const char* method : {"crude", "stratified", "sobol"}) {
      const auto r = ruleta(std::string("integrate '") + c.expr + "' --method " + method +
                            " --samples 100000 --json");
      ASSERT_EQ(r.exit_code, 0) << c.expr << "\n" << r.err;
      const double k = json_number(r.out, "tail_shape");
      if (std::isnan(c.k)) {
        EXPECT_LT(k, 0.0) << c.expr << " " << method;
      } else {
        EXPECT_NEAR(k, c.k, 5.3 * (1.0 + c.k) / std::sqrt(m)) << c.expr << " " << method;
      }
      const bool warned = r.err.find("heavy tail") != std::string::npos;
      EXPECT_EQ(warned, k >= 0.7) << c.expr << " " << method << ": " << r.err;
      if (c.warns >= 0) {
        EXPECT_EQ(warned, c.warns == 1) << c.expr << " " << method << ": " << r.err;
      }
    }
  }
  // Importance sampling: the sample value is f/p with x ~ p. f = 1 with p = 2x gives f/p = 1/(2x),
  // Pareto with k = ½ (no variance); f = x with p = 3x² gives k = 1/3; f = x^−1.5 with p = 2x
  // gives k = 1.25 (the integral is infinite) and must warn (8 sd above 0.7); f ∝ p is constant
  // (no tail: null).
  struct IsCase {
    const char* args;
    double k;
  };
  for (const IsCase& c :
       std::vector<IsCase>{{"1 --pdf 2*x --inverse-cdf 'sqrt(u)'", 0.5},
                           {"x --pdf '3*x^2' --inverse-cdf 'u^(1/3)'", 1.0 / 3.0},
                           {"'x^-1.5' --pdf 2*x --inverse-cdf 'sqrt(u)'", 1.25}}) {
    const auto r =
        ruleta(std::string("integrate ") + c.args + " --method importance --samples 100000 --json");
    ASSERT_EQ(r.exit_code, 0) << c.args << "\n" << r.err;
    const double k = json_number(r.out, "tail_shape");
    EXPECT_NEAR(k, c.k, 5.3 * (1.0 + c.k) / std::sqrt(m)) << c.args;
    EXPECT_EQ(r.err.find("heavy tail") != std::string::npos, k >= 0.7) << c.args << ": " << r.err;
    if (c.k > 1.0) {
      EXPECT_NE(r.err.find("density is too light"), std::string::npos) << r.err;
    }
  }
  EXPECT_NE(ruleta("integrate '1/sqrt(x)' --method importance --pdf '0.5/sqrt(x)' --inverse-cdf "
                   "'u^2' --json")
                .out.find("\"tail_shape\": null"),
            std::string::npos);
  const auto one = ruleta("integrate '1/x' --samples 100000 --seed 3 --threads 1 --json");
  const auto two = ruleta("integrate '1/x' --samples 100000 --seed 3 --threads 2 --json");
  EXPECT_EQ(json_number(one.out, "tail_shape"), json_number(two.out, "tail_shape"));
  EXPECT_FALSE(
      json_has(ruleta("integrate x --method roulette --survival 0.5 --samples 1000 --json").out,
               "tail_shape"));
}

TEST(IntegrateCli, HumanOutputHasIntervalAndRate) {
  const auto r = ruleta("integrate x^2 --samples 10000");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("(standard error "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("95% CI"), std::string::npos);
  EXPECT_NE(r.out.find("evaluations/s"), std::string::npos);
}

// A logical operator between constants is true for any nonzero operand, as between variables:
// each of these integrands is the constant 1, so every method gives exactly 1 ± 0.
TEST(IntegrateCli, LogicalOperatorsOfConstantsIntegrateAsTheyEvaluate) {
  for (const char* expr :
       {"0.5 && 1", "0.5 || 0", "(0*x+0.5) && 1", "2^44 || 4", "x < 2 && 0.25"}) {
    const auto r = ruleta(std::string("integrate '") + expr + "' --samples 1000 --json");
    ASSERT_EQ(r.exit_code, 0) << expr << "\n" << r.err;
    EXPECT_EQ(json_number(r.out, "estimate"), 1.0) << expr << "\n" << r.out;
    EXPECT_EQ(json_number(r.out, "stderr"), 0.0) << expr << "\n" << r.out;
  }
}

// Bad input: exit code 2 and exactly one line on stderr that says what is wrong.
TEST(IntegrateCli, BadInputIsOneLineAndExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"'x +* 2'", "EXPR"},
      {"'sin(x'", "EXPR"},
      {"'x1 + x3' --dim 2", "'x3'"},
      {"'y'", "'y'"},
      {"x --samples 0", "--samples"},
      {"x --samples -5", "--samples"},
      {"x --samples lots", "--samples"},
      {"x --samples 1.5", "--samples"},
      {"x --dim 0", "--dim"},
      {"x --dim 2 --lower 0,0,0", "--lower"},
      {"x --lower 1 --upper 0", "--upper"},
      {"x --method nonsense", "nonsense"},
      {"x --method importance --pdf 2*x", "--inverse-cdf"},
      {"x --method importance", "--pdf"},
      {"x --method importance --pdf 'x-0.5' --inverse-cdf u", "--pdf"},
      {"x --method importance --pdf '2*x' --inverse-cdf u", "--inverse-cdf"},
      {"x --method importance --pdf '3*x' --inverse-cdf 'sqrt(u)'", "integrates to"},
      {"1 --method importance --pdf '2*(x>0.5)' --inverse-cdf '0.5+u/2'", "--pdf"},
      {"x --method importance --pdf 1 --inverse-cdf 'u+2'", "outside"},
      {"x --method mis --pdf 1 --inverse-cdf u", "two"},
      {"x --method mis --pdf 1 --inverse-cdf u --pdf 1 --inverse-cdf u --heuristic nope",
       "heuristic"},
      {"x --method control", "--control"},
      {"x --method control --control x", "--control-integral"},
      {"x --method roulette --survival 0", "--survival"},
      {"x --method roulette --survival 1.5", "--survival"},
      {"x --method sobol --replicates 1", "--replicates"},
      {"x --threads -1", "--threads"},
      {"'sqrt(x)' --lower -1", "finite"},
      {"x --bogus-option", "bogus"},
      {"x --method crude --iterations 3", "--iterations"},
      {"x --method vegas --alpha -1", "alpha"},
      {"x --method vegas --iterations 0", "iterations"},
      {"x --method vegas --defensive 1", "--defensive"},
      {"x --method miser --defensive 0.1", "vegas only"},
      {"x --method crude --defensive 0.1", "--defensive"},
      {"x --method vegas --growth -1", "--growth"},
      {"x --method crude --growth 2", "--growth"},
      {"x --method miser --no-fallback", "vegas only"},
      {"x --method crude --no-fallback", "--no-fallback"},
  };
  for (const auto& [args, needle] : cases) {
    const std::string samples =
        args.find("--samples") == std::string::npos ? " --samples 1000" : "";
    const auto r = ruleta("integrate " + args + samples);
    EXPECT_EQ(r.exit_code, 2) << args << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
  }
}

}  // namespace
}  // namespace ruleta::test
