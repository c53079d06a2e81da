// The tabulated spectra behind render/spectra/spectrum.h (numbers only; their sources are in
// named_spectra_data.cpp and THIRD-PARTY-NOTICES.md).
#pragma once

#include <span>
#include <string_view>
#include <vector>

namespace ruleta::render::spectra {

// CIE 1931 2° colour-matching functions x̄, ȳ, z̄ at every nanometre from 360 to 830 nm.
inline constexpr int kCieFirstNm = 360, kCieLastNm = 830;
inline constexpr int kCieSamples = kCieLastNm - kCieFirstNm + 1;
extern const double kCieX[kCieSamples];
extern const double kCieY[kCieSamples];
extern const double kCieZ[kCieSamples];

// How pbrt-v4 uses a named spectrum: an emission spectrum (normalised to unit luminance where
// a light reads it), or an unbounded physical quantity (η, k).
enum class SpectrumRole { illuminant, unbounded };

// A named spectrum: (wavelength in nm, value) pairs, wavelengths increasing, piecewise linear
// in between.
struct NamedSpectrumData {
  std::string_view name;
  SpectrumRole role;
  std::span<const double> interleaved;
};

// Brass (pbrt-v4's "metal-CuZn-eta", "metal-CuZn-k"): (nm, value) pairs every 10 nm, 290-890 nm
// (named_spectra_cuzn.cpp).
inline constexpr int kCuZnSamples = 61;
extern const double kCuZn_Eta[kCuZnSamples * 2];
extern const double kCuZn_K[kCuZnSamples * 2];

// pbrt-v4's named spectra that Ruleta has (stdillum-*, illum-acesD60, metal-*-eta/k, glass-*).
const std::vector<NamedSpectrumData>& named_spectrum_data();

}  // namespace ruleta::render::spectra
