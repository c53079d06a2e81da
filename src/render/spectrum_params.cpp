#include "render/spectrum_params.h"

#include <cmath>
#include <stdexcept>

#include "render/factory_support.h"
#include "render/spectra/spectrum.h"

namespace ruleta::render {

namespace {

Rgb convert(const spectra::SpectrumFunction& s, const spectra::SpectrumFunction& clamped,
            SpectrumType type) {
  switch (type) {
    case SpectrumType::illuminant:
      return spectra::illuminant_to_rgb(s);
    case SpectrumType::albedo:
      return spectra::albedo_to_rgb(s);
    case SpectrumType::unbounded:
      break;
  }
  return spectra::unbounded_to_rgb(clamped);
}

// A spectrum's RGB with its out-of-gamut channels clamped to 0 (and a note saying so).
Rgb in_gamut(Rgb c, const io::Param& p, const std::string& what, const io::Diagnostics& diag) {
  if (c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0) return c;
  diag.note(p.loc, what + ": '" + p.name + "' lies outside the sRGB gamut; its negative " +
                       "channels are clamped to 0");
  return {std::max(0.0, c.r), std::max(0.0, c.g), std::max(0.0, c.b)};
}

std::optional<Rgb> named(const io::Param& p, const std::string& what, const io::Diagnostics& diag,
                         SpectrumType type) {
  const std::string& name = p.values->strings[0];
  if (const auto s = spectra::find_named_spectrum(name)) {
    const spectra::PiecewiseLinearSpectrum* f = s->spectrum;
    return convert([f](double nm) { return (*f)(nm); }, [f](double nm) { return f->clamped(nm); },
                   type);
  }
  if (spectra::is_pbrt_only_spectrum(name)) {
    diag.not_supported(p.loc, what + ": pbrt-v4's named spectrum '" + name +
                                  "' is not available here; using grey 1");
    return Rgb(1.0);
  }
  if (name.find_first_of("./") != std::string::npos) {
    diag.not_supported(p.loc, what + ": spectrum files ('" + io::quote_for_message(name) +
                                  "') are not read; using grey 1");
    return Rgb(1.0);
  }
  std::vector<std::string> all = spectra::named_spectrum_names();
  for (const auto& n : spectra::pbrt_only_spectrum_names()) all.push_back(n);
  throw io::ParseError(p.loc, what + ": unknown named spectrum '" + io::quote_for_message(name) +
                                  "'" + io::did_you_mean(name, all));
}

}  // namespace

std::optional<Rgb> spectrum_param(const io::ParamSet& params, std::string_view name,
                                  const std::string& what, const io::Diagnostics& diag,
                                  SpectrumType type) {
  const io::Param* p = params.find_single(name);
  if (!p) return std::nullopt;
  const auto& v = *p->values;
  const std::string param(name);
  // η and k (unbounded) are range-checked by their readers (material_params.h).
  const auto non_negative = [&](Rgb c) {
    if (type == SpectrumType::unbounded) return c;
    for (double x : {c.r, c.g, c.b})
      if (x < 0.0)
        throw io::ParseError(
            p->loc, what + ": '" + param + "' must not be negative, got " + format_number(x));
    return c;
  };
  try {
    switch (p->type) {
      case io::ParamType::Rgb:
        return non_negative(Rgb{v.numbers[0], v.numbers[1], v.numbers[2]});
      case io::ParamType::Float:
        return non_negative(Rgb(v.numbers[0]));
      case io::ParamType::Blackbody: {
        const double t = v.numbers[0];
        if (!(t > 0.0) || !std::isfinite(t))
          throw io::ParseError(p->loc, what + ": blackbody '" + param +
                                           "' needs a temperature above 0 K, got " +
                                           format_number(t));
        const auto bb = [t](double nm) { return spectra::normalized_blackbody(nm, t); };
        return in_gamut(convert(bb, bb, type), *p, what, diag);
      }
      case io::ParamType::Spectrum: {
        if (!v.strings.empty()) {
          const auto c = named(*p, what, diag, type);
          return c ? std::optional<Rgb>(in_gamut(*c, *p, what, diag)) : std::nullopt;
        }
        const spectra::PiecewiseLinearSpectrum s(v.numbers);
        return in_gamut(convert([&](double nm) { return s(nm); },
                                [&](double nm) { return s.clamped(nm); }, type),
                        *p, what, diag);
      }
      case io::ParamType::Texture:
        diag.not_supported(p->loc,
                           what + ": textures are not supported; '" + param + "' uses its default");
        return std::nullopt;
      default:
        throw io::ParseError(p->loc, what + ": '" + param + "' must be rgb, float or spectrum");
    }
  } catch (const io::ParseError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw io::ParseError(p->loc, what + ": '" + param + "': " + e.what());
  }
}

}  // namespace ruleta::render
