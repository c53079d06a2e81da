// cli/heavy_tail_warning.h: the one heavy-tail warning of integrate and solve.
#include "cli/heavy_tail_warning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ruleta::cli {
namespace {

TEST(HeavyTailWarning, OnlyAtTheThresholdAndSaysWhere) {
  const std::vector<double> light = {0.1, 0.69, std::nan("")};
  EXPECT_EQ(heavy_tail_warning(light, "f", "do x"), "");
  const std::vector<double> one = {1.15};
  EXPECT_EQ(heavy_tail_warning(one, "the integrand", "remove the singularity"),
            "warning: the largest values of the integrand have a heavy tail (Pareto shape k = 1.15 "
            "≥ 0.7; k ≥ 0.5: "
            "no finite variance, k ≥ 1: no finite mean): the standard error is not to be trusted; "
            "remove the "
            "singularity");
  const std::vector<double> points = {0.2, 0.9, 1.4, std::nan("")};
  const std::string several = heavy_tail_warning(points, "the walks' scores", "look");
  EXPECT_NE(several.find(
                "the walks' scores have a heavy tail at 2 of 4 points (Pareto shape k up to 1.40"),
            std::string::npos)
      << several;
}

}  // namespace
}  // namespace ruleta::cli
