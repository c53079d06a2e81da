#include "mc/integral_equation/adjoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "closed_forms.h"
#include "mc/integral_equation/nystrom.h"
#include "mc/integral_equation/problem.h"
#include "mc/integral_equation/source_sampler.h"

namespace ruleta::mc::integral_equation {
namespace {

using testing::Exponential1D;
using testing::Separable1D;
using testing::Separable2D;
using testing::within;
using testing::z_threshold;

const auto one = [](std::span<const double>) { return 1.0; };

// ⟨1, f⟩ in closed form, and ⟨w, f⟩ for w = x² against Nyström (exact to 1e-13 on these
// smooth problems); false alarm ≤ 1e-6 per test case (Bonferroni).
TEST(Adjoint, FunctionalsOfClosedFormSolutions) {
  const double z = z_threshold(7);
  const auto square = [](std::span<const double> x) { return x[0] * x[0]; };
  {
    const Separable1D c;
    const FredholmProblem problem{c.kernel(), c.source(), 1};
    const TabulatedSource h(problem.source, 1);
    EXPECT_TRUE(within(adjoint(problem, one, h, 50000, {Roulette::from_weight()}, {}, 0).estimate,
                       c.integral_f(), z));
    EXPECT_TRUE(within(
        adjoint(problem, one, UniformSource{}, 50000, {Roulette::fixed(0.6)}, {}, 1).estimate,
        c.integral_f(), z));
    const double ref = nystrom(problem, 16).functional(square);
    EXPECT_TRUE(within(adjoint(problem, square, h, 50000, {}, {}, 2).estimate, ref, z));
  }
  {
    const Exponential1D c;
    const FredholmProblem problem{c.kernel(), c.source(), 1};
    EXPECT_TRUE(within(
        adjoint(problem, one, UniformSource{}, 50000, {Roulette::fixed(0.5)}, {}, 3).estimate,
        c.integral_f(), z));
  }
  {
    const Separable2D c;
    const FredholmProblem problem{c.kernel(), c.source(), 2};
    EXPECT_TRUE(within(adjoint(problem, one, UniformSource{}, 50000, {}, {}, 4).estimate,
                       c.integral_f(), z));
    // A detector on a corner: w = x₁x₂, ⟨w, f⟩ = 1/4 + c ⟨x₁x₂, (1+x₁)(1+x₂)⟩ = 1/4 + c (5/6)².
    const auto corner = [](std::span<const double> x) { return x[0] * x[1]; };
    const double exact = 0.25 + c.rank_one().c() * 25.0 / 36.0;
    EXPECT_TRUE(
        within(adjoint(problem, corner, UniformSource{}, 50000, {}, {}, 5).estimate, exact, z));
    EXPECT_NEAR(nystrom(problem, 3).functional(corner), exact, 1e-13);
  }
}

// A non-symmetric kernel checks the transposition: K(x, y) = 0.9 x² (1 − y), g = 1, w = x.
// a = ⟨1−y, y²⟩ = 1/12, b = ⟨1−y, 1⟩ = 1/2, so f = 1 + c x², c = 0.45 / (1 − 0.075) and
// ⟨x, f⟩ = 1/2 + c/4 ≈ 0.622; the untransposed kernel would give 1/2 + c'/6 ≈ 0.554.
TEST(Adjoint, UsesTheTransposedKernel) {
  const FredholmProblem problem{[](std::span<const double> x, std::span<const double> y) {
                                  return 0.9 * x[0] * x[0] * (1 - y[0]);
                                },
                                one, 1};
  const auto w = [](std::span<const double> x) { return x[0]; };
  const double c = 0.45 / (1.0 - 0.075);
  EXPECT_TRUE(
      within(adjoint(problem, w, UniformSource{}, 50000).estimate, 0.5 + c / 4.0, z_threshold(1)));
}

}  // namespace
}  // namespace ruleta::mc::integral_equation
