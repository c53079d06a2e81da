#include "render/materials/material_params.h"

#include <algorithm>
#include <map>

#include "render/factory_support.h"
#include "render/materials/microfacet.h"
#include "render/spectrum_params.h"

namespace ruleta::render {

namespace {

// RGB values of the named spectra pbrt-v4 scenes use most (linear sRGB approximations of the
// measured data): conductors' η and k, and glasses' index at 550 nm.
struct NamedConductor {
  Rgb eta, k;
};
const std::map<std::string, NamedConductor>& named_conductors() {
  static const std::map<std::string, NamedConductor> m = {
      {"metal-Cu", {{0.200438, 0.924033, 1.102212}, {3.912949, 2.452848, 2.142188}}},
      {"metal-Au", {{0.143119, 0.374957, 1.442479}, {3.983160, 2.385721, 1.603215}}},
      {"metal-Ag", {{0.155265, 0.116723, 0.138342}, {4.828350, 3.122249, 2.146961}}},
      {"metal-Al", {{1.657460, 0.880369, 0.521229}, {9.223869, 6.269523, 4.837001}}},
  };
  return m;
}
const std::map<std::string, double>& named_glasses() {
  static const std::map<std::string, double> m = {
      {"glass-BK7", 1.5168}, {"glass-BAF10", 1.67},    {"glass-FK51A", 1.4866},
      {"glass-LASF9", 1.85}, {"glass-F5", 1.6034},     {"glass-F10", 1.6200},
      {"glass-F11", 1.6209}, {"fused-silica", 1.4585},
  };
  return m;
}

}  // namespace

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
  if (p->type == io::ParamType::Spectrum && !p->values->strings.empty()) {
    const std::string& s = p->values->strings[0];
    const std::string suffix = is_eta ? "-eta" : "-k";
    if (s.size() > suffix.size() &&
        s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0) {
      const auto c = named_conductors().find(s.substr(0, s.size() - suffix.size()));
      if (c != named_conductors().end()) {
        value = is_eta ? c->second.eta : c->second.k;
        return;
      }
    }
    ctx.diag.not_supported(
        p->loc, ctx.what + ": unknown spectrum '" + io::quote_for_message(s) + "'; using copper");
    return;
  }
  if (p->type == io::ParamType::Rgb) {
    value = {p->values->numbers[0], p->values->numbers[1], p->values->numbers[2]};
  } else if (p->type == io::ParamType::Float) {
    value = Rgb(p->values->numbers[0]);
  } else {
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

double dielectric_eta_param(const MaterialContext& ctx) {
  double eta = 1.5;
  if (const io::Param* p = ctx.params.find_single("eta")) {
    if (p->type == io::ParamType::Float) {
      eta = p->values->numbers[0];
    } else if (p->type == io::ParamType::Spectrum && !p->values->strings.empty()) {
      const auto g = named_glasses().find(p->values->strings[0]);
      if (g != named_glasses().end())
        eta = g->second;
      else
        ctx.diag.not_supported(p->loc, ctx.what + ": unknown glass '" +
                                           io::quote_for_message(p->values->strings[0]) +
                                           "'; using eta 1.5");
    } else {
      ctx.diag.not_supported(p->loc,
                             ctx.what + ": eta must be a float or a named spectrum; using 1.5");
    }
  }
  if (!(eta > 0.0 && eta <= kMaxOpticalConstant))
    throw io::ParseError(ctx.loc, ctx.what + ": eta must lie in (0, " +
                                      format_number(kMaxOpticalConstant) + "], got " +
                                      format_number(eta));
  return eta;
}

}  // namespace ruleta::render
