// Spectra for an RGB renderer: pbrt-v4's spectral parameters (blackbody, named and sampled
// spectra) turned into the linear sRGB that Ruleta renders with.
//
// Colorimetry (CIE 015:2018): a spectrum s(λ) has tristimulus values
//   X = Σ s(λ) x̄(λ) / Σ ȳ(λ),  Y, Z likewise,  λ = 360, 361, …, 830 nm,
// the same 1 nm sums pbrt-v4 uses (a constant spectrum 1 has Y = 1). Linear sRGB is
// M · (X, Y, Z) with M built as pbrt-v4's RGBColorSpace builds it: the ITU-R BT.709 primaries
// (0.64, 0.33), (0.30, 0.60), (0.15, 0.06) and the white point of the D65 table
// ((x, y) = (0.31273, 0.32902)), so that stdillum-D65 is exactly (1, 1, 1).
//
// Conversions, by what the parameter is (pbrt-v4's SpectrumType):
//   illuminant   XYZ(s)/Y(s) → sRGB: unit luminance. pbrt-v4 divides every light's emission
//                spectrum by its luminance ("SpectrumToPhotometric"), so this is what it
//                renders (an "rgb" emission keeps its own luminance: pbrt-v4 normalises only
//                the colour space's illuminant under it).
//   albedo       the colour a white-lit surface of reflectance s shows: M · XYZ(s · D65) /
//                Y(D65), pbrt-v4's spectral result under an "rgb L" [1 1 1] light (D65).
//   unbounded    η and k: the same linear functional — channel c is Σ w_c(λ) s(λ) with the
//                weights w_c(λ) = (M · (x̄, ȳ, z̄)(λ))_c · D65(λ) / Σ ȳ D65, which sum to 1 —
//                so a spectrally flat value stays itself; a channel below 0 (the sRGB red
//                weight is negative near 500 nm) becomes 0. For metal-Ag this reproduces the
//                spectral Fresnel reflectance within 0.001 (tests/render/spectra).
// A scalar from a spectrum (a dielectric's η) is the luminance Y of its unbounded RGB.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/spectra/spectral_data.h"
#include "render/spectrum.h"

namespace ruleta::render::spectra {

struct Xyz {
  double x = 0.0, y = 0.0, z = 0.0;
};

// (wavelength, value) samples, linear in between. pbrt-v4's PiecewiseLinearSpectrum is 0
// outside its samples; `clamped` extends the end values instead (η and k, which are never 0).
class PiecewiseLinearSpectrum {
 public:
  // Throws std::invalid_argument unless there are ≥ 2 pairs, finite, wavelengths increasing.
  explicit PiecewiseLinearSpectrum(std::span<const double> interleaved);
  double operator()(double nm) const { return eval(nm, false); }
  double clamped(double nm) const { return eval(nm, true); }
  double min_value() const;

 private:
  double eval(double nm, bool clamp) const;
  std::vector<double> lambda_, value_;
};

using SpectrumFunction = std::function<double(double nm)>;

// Planck's law B(λ, T) in W·sr⁻¹·m⁻³ (pbrt-v4's constants), and normalised to its peak
// (Wien's λ_max = 2.8977721e-3 m·K / T), as pbrt-v4's "blackbody" parameter is.
double planck(double nm, double kelvin);
double normalized_blackbody(double nm, double kelvin);

Xyz spectrum_to_xyz(const SpectrumFunction& s);
Rgb xyz_to_linear_srgb(const Xyz& c);
Xyz linear_srgb_to_xyz(const Rgb& c);
// The sRGB white point (chromaticity of the D65 table).
double white_x();
double white_y();

// Throws std::invalid_argument when s has no luminance (Y ≤ 0).
Rgb illuminant_to_rgb(const SpectrumFunction& s);
Rgb albedo_to_rgb(const SpectrumFunction& s);
Rgb unbounded_to_rgb(const SpectrumFunction& s);

// A named spectrum, or nullptr. The spectrum stays valid for the program's lifetime.
struct NamedSpectrum {
  const PiecewiseLinearSpectrum* spectrum;
  SpectrumRole role;
};
std::optional<NamedSpectrum> find_named_spectrum(std::string_view name);
std::vector<std::string> named_spectrum_names();
// pbrt-v4's named spectra Ruleta does not have (the camera sensor curves).
bool is_pbrt_only_spectrum(std::string_view name);
std::vector<std::string> pbrt_only_spectrum_names();

}  // namespace ruleta::render::spectra
