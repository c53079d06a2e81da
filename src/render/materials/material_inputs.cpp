#include "render/materials/material_inputs.h"

#include <algorithm>
#include <cmath>

#include "render/materials/material_params.h"
#include "render/materials/microfacet.h"
#include "render/spectrum_params.h"

namespace ruleta::render {

Roughness RoughnessInputs::at(const TextureEvalContext& ctx) const {
  const auto alpha = [&](const FloatTexture* t) {
    const double r = t->evaluate(ctx);
    return std::isfinite(r) && r > 0.0 ? roughness_to_alpha(r, remap) : 0.0;
  };
  return {alpha(u), alpha(v)};
}

RoughnessInputs roughness_inputs(const MaterialContext& ctx, const std::string& prefix) {
  RoughnessInputs r;
  r.remap = ctx.params.get_bool("remaproughness", true);
  const FloatTexture* both = ctx.textures.scalar(ctx.params, prefix + "roughness", ctx.what, 0.0);
  const FloatTexture* u = ctx.textures.scalar(ctx.params, prefix + "uroughness", ctx.what);
  const FloatTexture* v = ctx.textures.scalar(ctx.params, prefix + "vroughness", ctx.what);
  r.u = u ? u : both;
  r.v = v ? v : both;
  // A constant roughness must be a valid one: checked here, at its location.
  for (const char* name : {"roughness", "uroughness", "vroughness"})
    if (const io::Param* p = ctx.params.find(prefix + name); p && p->type == io::ParamType::Float) {
      const double x = ctx.params.get_float(prefix + name, 0.0);
      if (!(x >= 0.0 && std::isfinite(x)))
        throw io::ParseError(
            p->loc, ctx.what + ": '" + prefix + name + "' must be finite and non-negative");
    }
  return r;
}

Rgb ClampedSpectrum::at(const TextureEvalContext& ctx) const {
  const Rgb v = texture->evaluate(ctx);
  const auto c = [&](double x) { return std::isfinite(x) ? std::clamp(x, 0.0, most) : 0.0; };
  return {c(v.r), c(v.g), c(v.b)};
}

std::optional<ClampedSpectrum> reflectance_input(const MaterialContext& ctx, double most,
                                                 const std::string& name) {
  const io::Param* p = ctx.params.find(name);
  if (!p) return std::nullopt;
  if (p->type != io::ParamType::Texture) {
    // A value: read (and its clamping noted) as before, then held as a constant texture.
    const auto v = name == "reflectance" ? reflectance_param(ctx, most)
                                         : spectrum_param(ctx.params, name, ctx.what, ctx.diag);
    if (!v) return std::nullopt;
    return ClampedSpectrum{ctx.textures.constant(*v), most};
  }
  return ClampedSpectrum{ctx.textures.spectrum(ctx.params, name, ctx.what), most};
}

const SpectrumTexture* conductor_spectrum_input(const MaterialContext& ctx, const std::string& name,
                                                bool is_eta, Rgb fallback) {
  const io::Param* p = ctx.params.find(name);
  if (p && p->type == io::ParamType::Texture)
    return ctx.textures.spectrum(ctx.params, name, ctx.what);
  Rgb v = fallback;
  conductor_spectrum_param(ctx, name.c_str(), is_eta, v);
  return ctx.textures.constant(v);
}

Rgb clamp_optical_constant(Rgb v, bool is_eta) {
  const auto c = [&](double x) {
    if (!std::isfinite(x)) x = is_eta ? 1.0 : 0.0;
    return std::clamp(x, is_eta ? 1e-4 : 0.0, kMaxOpticalConstant);
  };
  return {c(v.r), c(v.g), c(v.b)};
}

const FloatTexture* eta_input(const MaterialContext& ctx, const char* name) {
  const io::Param* p = ctx.params.find_single(name);
  if (p && p->type == io::ParamType::Texture)
    return ctx.textures.scalar(ctx.params, name, ctx.what);
  return ctx.textures.constant(dielectric_eta_param(ctx, name));
}

double eta_at(const FloatTexture& eta, const TextureEvalContext& ctx) {
  const double v = eta.evaluate(ctx);
  if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
  return std::min(v, kMaxOpticalConstant);
}

const FloatTexture* float_input(const MaterialContext& ctx, const std::string& name,
                                double fallback) {
  return ctx.textures.scalar(ctx.params, name, ctx.what, fallback);
}

}  // namespace ruleta::render
