// `ruleta integrate`'s output contract: the text block to the precision of the error, the
// samples used when they differ from --samples (and why), VEGAS's per-iteration table
// (--verbose, JSON per_iteration) and χ² when it is undefined.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "support/run_command.h"

namespace ruleta::test {
namespace {

// The number of times `needle` occurs in `text`.
int occurrences(const std::string& text, const std::string& needle) {
  int n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(IntegrateOutput, TextIsToThePrecisionOfTheError) {
  const auto r = ruleta("integrate x^2 --samples 10000 --seed 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 0.33…(30): two digits of the error in parentheses, the interval to the same last digit.
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex("estimate    0\\.3[0-9]{3}\\([0-9]{2}\\) \\(standard error "
                        "0\\.00[0-9]{2}\\)\n95% CI      \\[0\\.3[0-9]{3}, 0\\.3[0-9]{3}\\]\n")))
      << r.out;
  // A constant integrand is exact: no false digits of zero.
  const auto exact = ruleta("integrate '0.5 && 1' --samples 1000");
  EXPECT_NE(exact.out.find("estimate    1 (exact)\n95% CI      [1, 1]\n"), std::string::npos)
      << exact.out;
  // Large values go to scientific notation with the error's digits in the mantissa.
  const auto large = ruleta("integrate '1e6*exp(x)' --samples 100000");
  EXPECT_TRUE(
      std::regex_search(large.out, std::regex("estimate    1\\.71[0-9]{2}\\([0-9]{2}\\)e\\+06 ")))
      << large.out;
  // JSON keeps 17 significant digits.
  const auto json = ruleta("integrate x^2 --samples 10000 --seed 5 --json");
  EXPECT_TRUE(std::regex_search(json.out, std::regex("\"estimate\": 0\\.[0-9]{16,17}[,e]")))
      << json.out;
}

// Every place the samples used differ from --samples says so, in the text and in JSON.
TEST(IntegrateOutput, SamplesUsedAndWhy) {
  struct Case {
    std::string args, note;
    double used;
  };
  for (const Case& c :
       {Case{"--method sobol --samples 1000",
             "--samples 1000 rounded down to 16 replicates × 62 points = 992", 992},
        Case{"--method lhs --samples 1000 --replicates 7", "7 replicates × 142 points = 994", 994},
        Case{"--dim 3 --method stratified --samples 100000", "36^3 strata × 2 samples = 93312",
             93312},
        Case{"--method halton --samples 1001 --replicates 10", "10 replicates × 100 points = 1000",
             1000}}) {
    const auto text = ruleta("integrate 'x*x' " + c.args);
    ASSERT_EQ(text.exit_code, 0) << c.args << "\n" << text.err;
    EXPECT_NE(text.out.find(c.note), std::string::npos) << c.args << "\n" << text.out;
    const auto json = ruleta("integrate 'x*x' " + c.args + " --json");
    EXPECT_EQ(json_number(json.out, "samples"), c.used) << json.out;
    EXPECT_GT(json_number(json.out, "samples_requested"), c.used) << json.out;
    EXPECT_NE(json.out.find("\"samples_note\": \"--samples"), std::string::npos) << json.out;
  }
  // Used as given: no note.
  const auto exact = ruleta("integrate x --method sobol --samples 1024 --json");
  EXPECT_EQ(json_number(exact.out, "samples"), 1024.0);
  EXPECT_FALSE(json_has(exact.out, "samples_note")) << exact.out;
  // mis splits N over its techniques, all of it used; the split is in the method row.
  const auto mis = ruleta(
      "integrate x --method mis --pdf 1 --inverse-cdf u --pdf 2*x --inverse-cdf 'sqrt(u)' "
      "--samples 1001");
  EXPECT_NE(mis.out.find("2 techniques (501 + 500 samples)"), std::string::npos) << mis.out;
  EXPECT_NE(mis.out.find("samples     1001 "), std::string::npos) << mis.out;
  // vegas and miser: --samples counts evaluations; what the estimate leaves out is named.
  const auto vegas = ruleta("integrate 'x1*x2' --dim 2 --method vegas --samples 1e5");
  EXPECT_NE(vegas.out.find(
                "(100000 evaluations); --samples counts every evaluation: the 1 warm-up iteration"),
            std::string::npos)
      << vegas.out;
  const auto miser = ruleta("integrate 'x1*x2' --dim 2 --method miser --samples 1e5");
  EXPECT_NE(miser.out.find("the pre-samples that choose the bisections"), std::string::npos)
      << miser.out;
}

// Lepage's summary(): one row per kept iteration, the running average and χ² so far; JSON
// carries the same rows, the last average being the estimate.
TEST(IntegrateOutput, VegasPerIterationTable) {
  const std::string args =
      "integrate 'exp(-(x1+x2+x3))' --dim 3 --method vegas --samples 1e5 --iterations 5 --warmup 1";
  const auto text = ruleta(args + " --verbose");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("iteration  evaluations  integral"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("the 1 iteration not listed is discarded: warm-up"), std::string::npos)
      << text.out;
  EXPECT_TRUE(std::regex_search(
      text.out, std::regex("\n        2        22500  0\\.25[0-9]+\\([0-9]{2}\\) +0\\.25[0-9]+"
                           "\\([0-9]{2}\\) +- +-\n")))
      << text.out;
  for (const char* row : {"\n        3 ", "\n        4 ", "\n        5 "})
    EXPECT_NE(text.out.find(row), std::string::npos) << row << "\n" << text.out;
  EXPECT_EQ(ruleta(args).out.find("iteration  evaluations"),
            std::string::npos);  // only with --verbose

  const auto json = ruleta(args + " --json");
  const auto rows = json.out.find("\"per_iteration\": [");
  ASSERT_NE(rows, std::string::npos) << json.out;
  EXPECT_EQ(occurrences(json.out.substr(rows), "{\"iteration\": "), 4) << json.out;
  const auto last = json.out.rfind("{\"iteration\": 5");
  ASSERT_NE(last, std::string::npos) << json.out;
  EXPECT_EQ(json_number(json.out.substr(last), "average"), json_number(json.out, "estimate"));
  EXPECT_EQ(json_number(json.out.substr(last), "chi2_dof"), json_number(json.out, "chi2_dof"));
}

// One kept iteration: χ² has no degree of freedom, and the output says so instead of a number.
TEST(IntegrateOutput, ChiSquareNeedsTwoKeptIterations) {
  const auto text = ruleta("integrate 'x1*x2' --dim 2 --method vegas --iterations 1 --samples 1e4");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("χ²/dof needs two kept iterations and this run keeps one"),
            std::string::npos)
      << text.out;
  EXPECT_EQ(text.out.find("nan"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("χ²/dof = "), std::string::npos) << text.out;
  const auto json =
      ruleta("integrate 'x1*x2' --dim 2 --method vegas --iterations 1 --samples 1e4 --json");
  EXPECT_NE(json.out.find("\"chi2_dof\": null, \"chi2_q\": null, \"chi2_degrees_of_freedom\": 0"),
            std::string::npos)
      << json.out;
  const auto miser = ruleta("integrate 'x1*x2' --dim 2 --method miser --samples 1e4 --verbose");
  EXPECT_NE(miser.out.find("no χ² test"), std::string::npos) << miser.out;
  EXPECT_EQ(miser.out.find("nan"), std::string::npos) << miser.out;
}

TEST(IntegrateOutput, VerboseGivesTheTailShapeOfUniformPoints) {
  const auto r = ruleta("integrate 'x^2' --samples 1e4 --verbose");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex("\ntail        k = -?[0-9]\\.[0-9]{2}, the Pareto shape")))
      << r.out;
  EXPECT_EQ(ruleta("integrate 'x^2' --samples 1e4").out.find("Pareto"), std::string::npos);
}

}  // namespace
}  // namespace ruleta::test
