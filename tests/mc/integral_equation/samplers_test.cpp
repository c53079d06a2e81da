// The tabulated samplers: pdf() integrates to 1, and sample() draws from pdf() (chi-square).
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "mc/integral_equation/problem.h"
#include "mc/integral_equation/source_sampler.h"
#include "mc/integral_equation/subcritical.h"
#include "mc/rng.h"

namespace ruleta::mc::integral_equation {
namespace {

// Upper 1e-6 quantile of χ²_k (Wilson & Hilferty 1931; z = 4.753 is the one-sided normal
// 1e-6 quantile); accurate to a few percent for k ≥ 10, which is ample at this level.
double chi2_critical(int k) {
  const double z = 4.753424, a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

// Draws n samples in 1-D, bins them in `bins` equal bins and compares with the expected
// counts ∫_bin pdf (midpoint rule on 64 points per bin; pdf is piecewise constant). Returns
// the chi-square statistic; the caller compares with chi2_critical(bins − 1).
template <class Sample, class Pdf>
double chi_square_1d(const Sample& sample, const Pdf& pdf, int n, int bins) {
  std::vector<double> observed(bins, 0.0);
  RandomStream rng(11, 0);
  for (int i = 0; i < n; ++i) {
    const double y = sample(rng);
    observed[std::min(bins - 1, static_cast<int>(y * bins))] += 1;
  }
  double chi2 = 0.0, total = 0.0;
  for (int b = 0; b < bins; ++b) {
    double p = 0.0;
    for (int j = 0; j < 64; ++j) p += pdf((b + (j + 0.5) / 64.0) / bins);
    p /= 64.0 * bins;
    total += p;
    const double e = p * n;
    chi2 += (observed[b] - e) * (observed[b] - e) / e;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  return chi2;
}

TEST(TabulatedSource, SamplesItsPdf) {
  const auto g = [](std::span<const double> x) {
    return std::exp(-20 * (x[0] - 0.3) * (x[0] - 0.3)) + 0.05;
  };
  const TabulatedSource h(g, 1, 32);
  const double chi2 = chi_square_1d(
      [&](RandomStream& rng) {
        double y;
        h.sample(rng, {&y, 1});
        return y;
      },
      [&](double y) { return h.pdf(std::span<const double>(&y, 1)); }, 200000, 64);
  EXPECT_LT(chi2, chi2_critical(63));  // false alarm 1e-6
}

TEST(KernelProportionalTransition, SamplesItsPdfAndTabulatesTheSurvival) {
  const auto k = [](std::span<const double> x, std::span<const double> y) {
    return 0.8 * std::exp(-5 * std::abs(x[0] - y[0]));
  };
  const KernelProportionalTransition t(k, 1, {}, 16);
  const double x = 0.71;
  const double chi2 = chi_square_1d(
      [&](RandomStream& rng) {
        double y;
        t.sample({&x, 1}, rng, {&y, 1});
        return y;
      },
      [&](double y) {
        return t.pdf(std::span<const double>(&x, 1), std::span<const double>(&y, 1));
      },
      200000, 64);
  EXPECT_LT(chi2, chi2_critical(63));  // false alarm 1e-6
  // Survival: the midpoint sum of the row, ≈ ∫ K(c, y) dy at the cell centre c = 23/32 to O(h²).
  const double c = 23.0 / 32.0;
  const double exact = 0.8 / 5.0 * (2.0 - std::exp(-5 * c) - std::exp(-5 * (1 - c)));
  EXPECT_NEAR(t.survival({&x, 1}), exact, 0.02);
  // 2-D pdf integrates to 1 over the cell grid.
  const auto k2 = [](std::span<const double> a, std::span<const double> b) {
    return 0.3 * (1 + a[0] * b[1]);
  };
  const KernelProportionalTransition t2(k2, 2, {}, 8);
  const double x2[] = {0.4, 0.9};
  double total = 0.0;
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j) {
      const double y[] = {(i + 0.5) / 32, (j + 0.5) / 32};
      total += t2.pdf(x2, y) / 1024.0;
    }
  EXPECT_NEAR(total, 1.0, 1e-12);
}

}  // namespace
}  // namespace ruleta::mc::integral_equation
