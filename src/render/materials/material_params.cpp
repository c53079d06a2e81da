#include "render/materials/material_params.h"

#include <algorithm>

#include "render/factory_support.h"
#include "render/materials/microfacet.h"
#include "render/spectrum_params.h"

namespace ruleta::render {

Roughness roughness_params(const MaterialContext& ctx) {
  const bool remap = ctx.params.get_bool("remaproughness", true);
  const double rough = ctx.params.get_float("roughness", 0.0);
  return {roughness_to_alpha(ctx.params.get_float("uroughness", rough), remap),
          roughness_to_alpha(ctx.params.get_float("vroughness", rough), remap)};
}

std::optional<Rgb> reflectance_param(const MaterialContext& ctx, double most) {
  auto r = spectrum_param(ctx.params, "reflectance", ctx.what, ctx.diag);
  if (r && (r->r > most || r->g > most || r->b > most)) {
    ctx.diag.note(ctx.params.find("reflectance")->loc,
                  ctx.what + ": reflectance above " + format_number(most) + " clamped to it");
    *r = Rgb{std::min(r->r, most), std::min(r->g, most), std::min(r->b, most)};
  }
  return r;
}

void conductor_spectrum_param(const MaterialContext& ctx, const char* name, bool is_eta,
                              Rgb& value) {
  const io::Param* p = ctx.params.find_single(name);
  if (!p) return;
  switch (p->type) {
    case io::ParamType::Rgb:
    case io::ParamType::Float:
    case io::ParamType::Spectrum:
    case io::ParamType::Blackbody:
      // Named and sampled spectra by render/spectra/spectrum.h's unbounded conversion.
      if (const auto v =
              spectrum_param(ctx.params, name, ctx.what, ctx.diag, SpectrumType::unbounded))
        value = *v;
      break;
    default:
      ctx.diag.not_supported(p->loc, ctx.what + ": '" + std::string(name) +
                                         "' must be rgb or a named spectrum; using copper");
      return;
  }
  for (double c : {value.r, value.g, value.b})
    if (!((is_eta ? c > 0.0 : c >= 0.0) && c <= kMaxOpticalConstant))
      throw io::ParseError(p->loc, ctx.what + ": '" + std::string(name) + "' must lie in " +
                                       (is_eta ? "(0, " : "[0, ") +
                                       format_number(kMaxOpticalConstant) + "], got " +
                                       format_number(c));
}

double dielectric_eta_param(const MaterialContext& ctx, const char* name) {
  double eta = 1.5;
  if (const io::Param* p = ctx.params.find_single(name)) {
    if (p->type == io::ParamType::Float) {
      eta = p->values->numbers[0];
    } else if (p->type == io::ParamType::Spectrum) {
      // A spectrum (glass-*, or sampled): the luminance-weighted mean of its unbounded RGB
      // (render/spectra/spectrum.h); pbrt-v4 renders the dispersion, one η per wavelength.
      eta = spectrum_param(ctx.params, name, ctx.what, ctx.diag, SpectrumType::unbounded)
                .value_or(Rgb(1.5))
                .luminance();
    } else {
      ctx.diag.not_supported(p->loc,
                             ctx.what + ": eta must be a float or a named spectrum; using 1.5");
    }
  }
  if (!(eta > 0.0 && eta <= kMaxOpticalConstant))
    throw io::ParseError(ctx.loc, ctx.what + ": " + name + " must lie in (0, " +
                                      format_number(kMaxOpticalConstant) + "], got " +
                                      format_number(eta));
  return eta;
}

}  // namespace ruleta::render
