// Colour parameters of a pbrt-v4 directive as the RGB renderer reads them:
//   "rgb"        three values, linear sRGB, as they are;
//   "float"      grey;
//   "blackbody"  [T] in kelvin: Planck's spectrum (normalised to peak 1, as pbrt-v4 does);
//   "spectrum"   one of pbrt-v4's named spectra ("stdillum-D65", "metal-Ag-eta", "glass-BK7",
//                …: render/spectra/spectral_data.h) or (wavelength, value) pairs, linear in
//                between;
//   "texture"    unsupported: the parameter keeps its default.
// Spectra become RGB by what the parameter is (render/spectra/spectrum.h): an illuminant has
// unit luminance (pbrt-v4 normalises every light's spectrum to it), an albedo is its colour
// under D65, an unbounded value (η, k) its D65-and-CMF-weighted average per channel. A
// channel a spectrum gives below 0 (outside the sRGB gamut) is clamped to 0 with a note.
// pbrt-v4 names Ruleta lacks (the camera curves) and spectrum files are unsupported
// (grey 1); any other name is an error at the parameter with the closest known name. A
// negative rgb or float component, a temperature ≤ 0 or a malformed sampled spectrum is an
// error at the parameter. Each lookup checks the value count (ParamSet::find_single).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/spectrum.h"

namespace ruleta::render {

// pbrt-v4's SpectrumType: what the parameter's spectrum stands for.
enum class SpectrumType { albedo, unbounded, illuminant };

// The colour, or nullopt when the parameter is absent (or a texture). `what` names the owner
// in messages ("material 'floor'").
std::optional<Rgb> spectrum_param(const io::ParamSet& params, std::string_view name,
                                  const std::string& what, const io::Diagnostics& diag,
                                  SpectrumType type = SpectrumType::albedo);

}  // namespace ruleta::render
