#include "render/spectrum_params.h"

#include "render/factory_support.h"

namespace ruleta::render {

std::optional<Rgb> spectrum_param(const io::ParamSet& params, std::string_view name,
                                  const std::string& what, const io::Diagnostics& diag) {
  const io::Param* p = params.find_single(name);
  if (!p) return std::nullopt;
  const auto& v = *p->values;
  const std::string param(name);
  const auto non_negative = [&](Rgb c) {
    for (double x : {c.r, c.g, c.b})
      if (x < 0.0)
        throw io::ParseError(
            p->loc, what + ": '" + param + "' must not be negative, got " + format_number(x));
    return c;
  };
  switch (p->type) {
    case io::ParamType::Rgb:
      return non_negative(Rgb{v.numbers[0], v.numbers[1], v.numbers[2]});
    case io::ParamType::Float:
      return non_negative(Rgb(v.numbers[0]));
    case io::ParamType::Blackbody:
      diag.not_supported(
          p->loc,
          what + ": blackbody spectra are rendered as white of the same luminance (RGB renderer)");
      return Rgb(1.0);
    case io::ParamType::Spectrum:
      if (!v.strings.empty())
        diag.not_supported(p->loc, what + ": named spectrum '" +
                                       io::quote_for_message(v.strings[0]) +
                                       "' has no RGB value here; using grey 1");
      else
        diag.not_supported(p->loc, what + ": sampled spectra are not supported; using grey 1");
      return Rgb(1.0);
    case io::ParamType::Texture:
      diag.not_supported(p->loc,
                         what + ": textures are not supported; '" + param + "' uses its default");
      return std::nullopt;
    default:
      throw io::ParseError(p->loc, what + ": '" + param + "' must be rgb, float or spectrum");
  }
}

}  // namespace ruleta::render
