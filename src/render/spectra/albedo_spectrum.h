// The smooth reflectance spectrum behind an RGB albedo, and the colours of its powers.
//
// An RGB renderer multiplies albedos channel by channel; a spectral one (pbrt-v4) multiplies
// spectra wavelength by wavelength and projects the product to RGB. For one reflection the two
// agree; for a light path that meets the same albedo n times they differ, since the RGB of
// s(λ)ⁿ is not rgbⁿ: a saturated orange (1, 0.379, 0.013) has RGB(s²) red 0.85, not 1. Inside
// a layered BSDF the light meets the base dozens of times, so coated materials use the colours
// of the powers, P_n = albedo_to_rgb(sⁿ), instead of rgbⁿ (layered_bsdf.h).
//
// s is the spectrum pbrt-v4 gives an RGB albedo (RGBAlbedoSpectrum): the sigmoid of a quadratic
// (Jakob & Hanika 2019, "A Low-Dimensional Function Space for Efficient Spectral Upsampling",
// Computer Graphics Forum 38(2)),
//   s(λ) = S(c₀ t² + c₁ t + c₂),  S(x) = ½ + x/(2√(1 + x²)),  t = (λ − 360 nm)/470 nm,
// with c fitted so that albedo_to_rgb(s) = rgb (spectrum.h: under D65, the sRGB white) —
// pbrt-v4 tabulates the same fit offline; here it is solved per colour by damped Gauss–Newton.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "render/spectrum.h"

namespace ruleta::render::spectra {

struct SigmoidSpectrum {
  std::array<double, 3> c{};  // c₀, c₁, c₂ in t = (λ − 360)/470
  double operator()(double nm) const;
};

// The fit for rgb ∈ [0, 1]³, when it reproduces rgb within 1e−4 in every channel (a colour at
// the edge of the gamut the sigmoids can reach may not: nullopt).
std::optional<SigmoidSpectrum> fit_albedo_spectrum(const Rgb& rgb);

// P_0 … P_{count−1}: P_n = albedo_to_rgb(sⁿ), each channel clamped to ≥ 0, for the fitted s;
// rgbⁿ exactly for a grey rgb (a constant spectrum) and where no fit exists.
std::vector<Rgb> albedo_powers(const Rgb& rgb, int count);

}  // namespace ruleta::render::spectra
