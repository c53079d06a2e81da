#include "render/textures/texture_inputs.h"

#include <type_traits>

#include "render/factory_support.h"
#include "render/spectrum_params.h"

namespace ruleta::render {

namespace {
template <class Map, class T>
void name_texture(Map& named, const std::string& name, const T* t, const io::SourceLocation& loc,
                  const io::Diagnostics& diag, const char* kind) {
  if (named.contains(name))
    diag.note(loc, std::string(kind) + " texture '" + io::quote_for_message(name) +
                       "' redefined; this definition replaces the earlier one");
  named[name] = t;
}
// The texture a "texture" parameter names in `wanted`; a located error when it names one of the
// other kind or none (with the closest name of the wanted kind).
template <class Wanted, class Other>
auto named_texture(const Wanted& wanted, const Other& other, const io::Param& p,
                   const std::string& what, const char* kind, const char* other_kind) {
  const std::string& tex = p.values->strings[0];
  if (auto it = wanted.find(tex); it != wanted.end()) return it->second;
  if (other.contains(tex))
    throw io::ParseError(p.loc, what + ": '" + p.name + "' needs a " + kind + " texture; '" +
                                    io::quote_for_message(tex) + "' is a " + other_kind +
                                    " texture");
  std::vector<std::string> known;
  for (const auto& [n, t] : wanted) known.push_back(n);
  throw io::ParseError(p.loc, what + ": no " + kind + " texture named '" +
                                  io::quote_for_message(tex) + "'" + io::did_you_mean(tex, known));
}
}  // namespace

void TextureInputs::add_named(const std::string& name, std::unique_ptr<FloatTexture> t,
                              const io::SourceLocation& loc) {
  name_texture(named_floats_, name, t.get(), loc, diag_, "float");
  floats_.push_back(std::move(t));
}

void TextureInputs::add_named(const std::string& name, std::unique_ptr<SpectrumTexture> t,
                              const io::SourceLocation& loc) {
  name_texture(named_spectra_, name, t.get(), loc, diag_, "spectrum");
  spectra_.push_back(std::move(t));
}

const SpectrumTexture* TextureInputs::constant(Rgb v) {
  return keep(std::make_unique<ConstantSpectrumTexture>(v));
}

const FloatTexture* TextureInputs::constant(double v) {
  return keep(std::make_unique<ConstantFloatTexture>(v));
}

const SpectrumTexture* TextureInputs::spectrum(const io::ParamSet& params, std::string_view name,
                                               const std::string& what) {
  const io::Param* p = params.find_single(name);
  if (!p) return nullptr;
  if (p->type == io::ParamType::Texture)
    return named_texture(named_spectra_, named_floats_, *p, what, "spectrum", "float");
  const auto v = spectrum_param(params, name, what, diag_);
  return v ? constant(*v) : nullptr;
}

const FloatTexture* TextureInputs::scalar(const io::ParamSet& params, std::string_view name,
                                          const std::string& what) {
  const io::Param* p = params.find_single(name);
  if (!p) return nullptr;
  if (p->type == io::ParamType::Texture)
    return named_texture(named_floats_, named_spectra_, *p, what, "float", "spectrum");
  if (p->type != io::ParamType::Float)
    throw io::ParseError(p->loc,
                         what + ": '" + std::string(name) + "' must be a float or a texture");
  return constant(params.get_float(name, 0.0));
}

}  // namespace ruleta::render
