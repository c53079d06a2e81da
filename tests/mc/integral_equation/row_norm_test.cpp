#include "mc/integral_equation/row_norm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>

namespace ruleta::mc::integral_equation {
namespace {

// The midpoint rule is exact for kernels linear in y, so these row norms are the sup over the
// cell centres x_i = (i + ½)/n of ∫|K(x_i, y)| dy, up to the rounding of the sum (1e-14).
TEST(RowNorm, MidpointSupOfTheRowIntegrals) {
  const auto constant = [](std::span<const double>, std::span<const double>) { return -0.8; };
  EXPECT_NEAR(row_norm(constant, 1).value, 0.8, 1e-14);  // |K|: the sign does not help
  EXPECT_FALSE(neumann_series_converges(row_norm([](auto, auto) { return 1.0; }, 2)));

  // K = x·y: ∫ x y dy = x/2, largest at the last centre, 1 − 1/128 for 64 cells.
  const auto xy = [](std::span<const double> x, std::span<const double> y) { return x[0] * y[0]; };
  const RowNorm n1 = row_norm(xy, 1);
  EXPECT_NEAR(n1.value, 0.5 * (1.0 - 1.0 / 128.0), 1e-14);
  EXPECT_DOUBLE_EQ(n1.at[0], 1.0 - 1.0 / 128.0);
  EXPECT_TRUE(neumann_series_converges(n1));

  // 2-D, K = 3·x1·y2 on 16² cells: row = 3·x1/2, sup 1.5·(1 − 1/32) ≥ 1 at x1 = 31/32.
  const auto k2 = [](std::span<const double> x, std::span<const double> y) {
    return 3.0 * x[0] * y[1];
  };
  const RowNorm n2 = row_norm(k2, 2);
  EXPECT_NEAR(n2.value, 1.5 * (1.0 - 1.0 / 32.0), 1e-14);
  EXPECT_DOUBLE_EQ(n2.at[0], 31.0 / 32.0);
  EXPECT_FALSE(neumann_series_converges(n2));

  // 3-D with an explicit grid: K = y1 + y2 + y3 has row integral 3/2 everywhere.
  const auto k3 = [](std::span<const double>, std::span<const double> y) {
    return y[0] + y[1] + y[2];
  };
  EXPECT_NEAR(row_norm(k3, 3, 4).value, 1.5, 1e-15);
}

}  // namespace
}  // namespace ruleta::mc::integral_equation
