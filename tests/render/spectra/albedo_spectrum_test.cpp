// The sigmoid spectrum of an RGB albedo and its power colours (render/spectra/albedo_spectrum.h):
// the fit reproduces the colour, stays a reflectance (in (0, 1) at every wavelength), grey
// colours give exact powers, and the powers of a saturated colour fall below rgbⁿ.
#include "render/spectra/albedo_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/spectra/spectrum.h"

namespace ruleta::render::spectra {
namespace {

TEST(AlbedoSpectrum, FitReproducesTheColourAndIsAReflectance) {
  const Rgb colours[] = {{1.0, 0.378676, 0.013473}, {0.243117, 0.059106, 0.000849},
                         {0.2, 0.5, 0.8},           {0.9, 0.9, 0.1},
                         {0.05, 0.6, 0.05},         {0.725, 0.71, 0.68}};
  for (const Rgb& c : colours) {
    const auto s = fit_albedo_spectrum(c);
    ASSERT_TRUE(s.has_value()) << c.r << " " << c.g << " " << c.b;
    const Rgb back = albedo_to_rgb([&](double nm) { return (*s)(nm); });
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(back[ch], c[ch], 1e-4) << ch;
    for (int nm = 360; nm <= 830; nm += 5) {
      EXPECT_GT((*s)(nm), 0.0);
      EXPECT_LT((*s)(nm), 1.0);
    }
  }
}

TEST(AlbedoSpectrum, GreyPowersAreExact) {
  const std::vector<Rgb> p = albedo_powers(Rgb(0.578596), 12);
  ASSERT_EQ(p.size(), 12u);
  for (int n = 0; n < 12; ++n)
    for (int ch = 0; ch < 3; ++ch) EXPECT_DOUBLE_EQ(p[n][ch], std::pow(0.578596, n));
}

TEST(AlbedoSpectrum, SaturatedPowersFallBelowRgbPowers) {
  const Rgb orange(1.0, 0.378676, 0.013473);
  const std::vector<Rgb> p = albedo_powers(orange, 11);
  EXPECT_EQ(p[0].r, 1.0);
  EXPECT_EQ(p[1].r, orange.r);
  // s(λ) < 1 everywhere, so P_n red decreases strictly although rgbⁿ red stays 1 (the values a
  // spectral walk sees after n base bounces, computed independently in the fit's derivation).
  for (int n = 2; n < 11; ++n) {
    EXPECT_LT(p[n].r, p[n - 1].r) << n;
    EXPECT_GE(p[n].g, 0.0);
    EXPECT_GE(p[n].b, 0.0);
  }
  EXPECT_NEAR(p[2].r, 0.846, 0.002);
  EXPECT_NEAR(p[10].r, 0.197, 0.002);
}

}  // namespace
}  // namespace ruleta::render::spectra
