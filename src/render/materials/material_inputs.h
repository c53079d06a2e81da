// Texture inputs of pbrt-v4's materials (textures/texture_inputs.h): each parameter a texture
// may drive is read as a texture — the named one, or a constant of the given value — and
// evaluated per hit; a material whose inputs are all constant builds its BSDF once.
//   roughness   "roughness" sets both "uroughness" and "vroughness" (default 0); with
//               "remaproughness" (default true) α = roughness_to_alpha(r)
//   reflectance clamped per hit to [0, most] (pbrt-v4 clamps diffuse albedos to 1)
// A `prefix` reads the same inputs under another name ("interface.", "conductor.").
#pragma once

#include <optional>
#include <string>

#include "render/materials/material_factory.h"
#include "render/materials/material_params.h"
#include "render/textures/texture.h"

namespace ruleta::render {

struct RoughnessInputs {
  const FloatTexture* u = nullptr;
  const FloatTexture* v = nullptr;
  bool remap = true;

  bool constant() const { return u->constant() && v->constant(); }
  Roughness at(const TextureEvalContext& ctx) const;
};
RoughnessInputs roughness_inputs(const MaterialContext& ctx, const std::string& prefix = "");

// A colour input clamped to [0, most] per channel when evaluated (NaN becomes 0).
struct ClampedSpectrum {
  const SpectrumTexture* texture = nullptr;
  double most = 1.0;
  bool constant() const { return texture->constant().has_value(); }
  Rgb at(const TextureEvalContext& ctx) const;
};
// "reflectance" (or `name`): nullopt when absent.
std::optional<ClampedSpectrum> reflectance_input(const MaterialContext& ctx, double most,
                                                 const std::string& name = "reflectance");

// A conductor's η (is_eta) or k: the named spectrum texture when given as "texture", else the
// value conductor_spectrum_param reads (rgb, float, named or sampled spectrum), else `fallback`.
const SpectrumTexture* conductor_spectrum_input(const MaterialContext& ctx, const std::string& name,
                                                bool is_eta, Rgb fallback);
// η or k of a texture, kept where ConductorBsdf accepts it: η ∈ [1e-4, 1e4], k ∈ [0, 1e4];
// a non-finite channel becomes 1 (η) or 0 (k).
Rgb clamp_optical_constant(Rgb v, bool is_eta);

// An interface's η: a float, a spectrum (its luminance: material_params.h) or a float texture
// (pbrt-v4's FloatTexture eta), as a texture — a constant one unless textured. eta_at is its
// value at a hit: 1 where the texture is not a positive finite number (pbrt-v4 turns η = 0
// into 1), at most kMaxOpticalConstant.
const FloatTexture* eta_input(const MaterialContext& ctx, const char* name = "eta");
double eta_at(const FloatTexture& eta, const TextureEvalContext& ctx);

// A float input with a fallback (e.g. a coating's "thickness").
const FloatTexture* float_input(const MaterialContext& ctx, const std::string& name,
                                double fallback);

// A point-independent evaluation context, for inputs known to be constant.
inline TextureEvalContext constant_context() { return {}; }

}  // namespace ruleta::render
