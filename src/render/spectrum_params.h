// Colour parameters of a pbrt-v4 directive as the RGB renderer reads them:
//   "rgb"        three values, linear sRGB;
//   "float"      grey;
//   "blackbody"  white of the same luminance (unsupported: no spectral rendering);
//   "spectrum"   a named spectrum the caller knows (pbrt-v4's metal-*-eta/k, glass-*), else grey
//                1 (unsupported), or sampled (wavelength, value) pairs: grey 1 (unsupported);
//   "texture"    unsupported: the parameter keeps its default.
// A negative component is an error at the parameter. Each lookup checks the value count
// (ParamSet::find_single).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/spectrum.h"

namespace ruleta::render {

// The colour, or nullopt when the parameter is absent (or a texture). `what` names the owner
// in messages ("material 'floor'").
std::optional<Rgb> spectrum_param(const io::ParamSet& params, std::string_view name,
                                  const std::string& what, const io::Diagnostics& diag);

}  // namespace ruleta::render
