// The parameters pbrt-v4's materials share, read the way pbrt-v4 reads them:
// - roughness: "roughness" sets both "uroughness" and "vroughness" (default 0), turned into
//   the Trowbridge–Reitz α by roughness_to_alpha when "remaproughness" (default true);
// - reflectance: a colour (spectrum_params.h) clamped to [0, most] with a note, as pbrt-v4
//   clamps it (diffuse to 1, conductor to 0.9999);
// - an index of refraction η or extinction coefficient k: finite, in (0, 1e4] (k in [0, 1e4]);
//   above 1e4 the Fresnel terms ((η² + k²)², …) lose their precision and then overflow.
#pragma once

#include <optional>
#include <string>

#include "render/materials/material_factory.h"
#include "render/spectrum.h"

namespace ruleta::render {

inline constexpr double kMaxOpticalConstant = 1e4;

struct Roughness {
  double alpha_x = 0.0, alpha_y = 0.0;
};
Roughness roughness_params(const MaterialContext& ctx);

std::optional<Rgb> reflectance_param(const MaterialContext& ctx, double most);

// Conductor η ("eta", is_eta) or k ("k"): rgb, a float, a named spectrum ("metal-Ag-eta", …)
// or a sampled one, spectra as unbounded values (spectrum_params.h); `value` keeps its default
// (copper) when the parameter is absent.
void conductor_spectrum_param(const MaterialContext& ctx, const char* name, bool is_eta,
                              Rgb& value);

// A dielectric's "eta": a float or a spectrum (pbrt-v4's named glasses "glass-BK7", …), a
// spectrum as the luminance of its unbounded RGB (spectrum_params.h); 1.5 when absent.
double dielectric_eta_param(const MaterialContext& ctx, const char* name = "eta");

}  // namespace ruleta::render
