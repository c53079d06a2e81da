#include "mc/integral_equation/nystrom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

#include "closed_forms.h"
#include "mc/integral_equation/problem.h"

namespace ruleta::mc::integral_equation {
namespace {

using testing::Exponential1D;
using testing::Separable1D;
using testing::Separable2D;

template <class Solution, class Exact>
double max_error_1d(const Solution& s, const Exact& exact) {
  double e = 0.0;
  for (double x = 0.0; x <= 1.0; x += 0.0625) {
    const double p[] = {x};
    e = std::max(e, std::abs(s(p) - exact(x)));
  }
  return e;
}

// Smooth kernel and source: the error falls like the Gauss–Legendre error, spectrally.
TEST(Nystrom, SeparableKernelConvergesSpectrally) {
  const Separable1D c;
  const FredholmProblem problem{c.kernel(), c.source(), 1};
  const auto exact = [&](double x) { return c.f(x); };
  const double e2 = max_error_1d(nystrom(problem, 2), exact);
  const double e4 = max_error_1d(nystrom(problem, 4), exact);
  const double e10 = max_error_1d(nystrom(problem, 10), exact);
  EXPECT_GT(e2, 1e-6);  // too few nodes: visibly wrong
  EXPECT_LT(e4, e2);
  EXPECT_LT(e10, 1e-13);
  const auto s = nystrom(problem, 10);
  EXPECT_NEAR(s.functional([](std::span<const double>) { return 1.0; }), c.integral_f(), 1e-13);
}

// K = λ e^{−|x−y|} has a kink on x = y: the quadrature error, and the Nyström error, is
// O(n^{−2}). The functional ⟨1, f_n⟩ has a clean asymptotic error C/n² (doubling n divides it
// by 4 → the ratio must lie in (3.5, 4.5) from n = 8 on); the pointwise error oscillates with
// the position of the kink between the nodes, but n² · max error must stay in a band
// [0.05, 0.3] (second order: neither slower nor faster).
TEST(Nystrom, ExponentialKernelConvergesAtSecondOrder) {
  const Exponential1D c;
  const FredholmProblem problem{c.kernel(), c.source(), 1};
  const auto exact = [&](double x) { return c.f(x); };
  const auto one = [](std::span<const double>) { return 1.0; };
  double previous = 0.0;
  for (std::size_t n = 8; n <= 256; n *= 2) {
    const auto s = nystrom(problem, n);
    const double pointwise = max_error_1d(s, exact) * double(n * n);
    EXPECT_GT(pointwise, 0.05) << "n = " << n;
    EXPECT_LT(pointwise, 0.3) << "n = " << n;
    const double e = std::abs(s.functional(one) - c.integral_f());
    if (previous > 0.0) {
      EXPECT_GT(previous / e, 3.5) << "n = " << n;
      EXPECT_LT(previous / e, 4.5) << "n = " << n;
    }
    previous = e;
  }
  EXPECT_LT(previous, 3e-6);  // n = 256
}

TEST(Nystrom, TwoDimensionalProductKernel) {
  const Separable2D c;
  const FredholmProblem problem{c.kernel(), c.source(), 2};
  // u, v and g are polynomials of degree ≤ 1 per axis: 2 nodes per axis are already exact.
  const auto s2 = nystrom(problem, 2);
  const auto s6 = nystrom(problem, 6);
  for (double x1 : {0.0, 0.3, 1.0})
    for (double x2 : {0.1, 0.8}) {
      const double p[] = {x1, x2};
      EXPECT_NEAR(s2(p), c.f(x1, x2), 1e-13);
      EXPECT_NEAR(s6(p), c.f(x1, x2), 1e-13);
    }
  EXPECT_NEAR(s6.functional([](std::span<const double>) { return 1.0; }), c.integral_f(), 1e-13);
}

TEST(Nystrom, ThreeDimensionsConstantKernel) {
  const FredholmProblem problem{
      [](std::span<const double>, std::span<const double>) { return 0.5; },
      [](std::span<const double> x) { return x[0] * x[1] * x[2]; }, 3};
  // f = g + c with c = λ(⟨1,g⟩ + c) → c = λ/8 / (1 − λ) = 1/8.
  const auto s = nystrom(problem, 3);
  const double p[] = {0.2, 0.5, 0.9};
  EXPECT_NEAR(s(p), 0.2 * 0.5 * 0.9 + 0.125, 1e-14);
}

// K ≡ 1: T has the eigenvalue 1 (eigenfunction 1); I − KW is singular.
TEST(Nystrom, SingularSystemThrows) {
  const FredholmProblem problem{
      [](std::span<const double>, std::span<const double>) { return 1.0; },
      [](std::span<const double>) { return 1.0; }, 1};
  EXPECT_THROW(nystrom(problem, 8), std::runtime_error);
}

}  // namespace
}  // namespace ruleta::mc::integral_equation
