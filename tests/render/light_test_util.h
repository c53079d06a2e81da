// Helpers for the light tests: plain Monte Carlo estimates with their standard errors, the
// 5σ z-test that uses them, and a chi-square run of a positional light's emitted directions.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "mc/rng.h"
#include "render/lights/positional.h"
#include "support/chi_square.h"

namespace ruleta::test {

// Mean and standard error of n draws of f(rng), from RandomStream(seed, 0).
struct Estimate {
  double mean = 0, se = 0;
};
template <class F>
Estimate estimate(int n, std::uint64_t seed, F f) {
  mc::RandomStream rng(seed, 0);
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = f(rng);
    s += v;
    s2 += v * v;
  }
  const double m = s / n;
  return {m, std::sqrt(std::max(0.0, s2 / n - m * m) / (n - 1))};
}

// |estimate − truth| < 5σ (two-sided false-alarm rate 5.7e-7), after checking that σ resolves
// `relative` of the truth (so that the test can fail).
inline void expect_z(const Estimate& e, double truth, double relative, const std::string& what) {
  EXPECT_LT(e.se, relative * std::abs(truth)) << what << ": the estimate is too noisy to test";
  EXPECT_LT(std::abs(e.mean - truth), 5.0 * e.se)
      << what << ": " << e.mean << " ± " << e.se << " vs " << truth;
}

// sample_le's directions against pdf_le on `domain` (whose points are world directions), also
// checking that every sample reports the density pdf_le gives it.
template <class Domain>
ChiSquareResult emission_chi_square(const render::PositionalLight& light, const Domain& domain,
                                    const ChiSquareOptions& opt, const std::string& name) {
  return chi_square_test(
      domain,
      [&](Vec2 u) -> std::optional<Vec3> {
        const auto le = light.sample_le({0.5, 0.5}, u);
        if (!le) return std::nullopt;
        EXPECT_NEAR(le->pdf_direction, light.pdf_le(le->ray, {}).direction,
                    1e-9 * le->pdf_direction);
        return le->ray.d;
      },
      [&](Vec3 w) {
        return light.pdf_le(render::Ray{light.position(), w}, {}).direction;
      },
      opt, name);
}

}  // namespace ruleta::test
