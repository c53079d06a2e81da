// TextureInputs: how a directive's parameter becomes a texture input (pbrt-v4's
// TextureParameterDictionary). A parameter given as "texture name" is the named texture of the
// kind the input needs (a float texture where a float is read, a spectrum texture where a colour
// is); a value ("rgb", "float", "spectrum", "blackbody") is a constant texture; an absent
// parameter is the default. Misnamed textures, and a texture of the wrong kind, are located
// errors. The scene owns every texture, constants included.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/textures/texture.h"

namespace ruleta::render {

class TextureInputs {
 public:
  explicit TextureInputs(const io::Diagnostics& diag) : diag_(diag) {}

  // Names a texture made by a `Texture` directive (a later one of the same name replaces it, as
  // in pbrt-v4, with a warning).
  void add_named(const std::string& name, std::unique_ptr<FloatTexture> t,
                 const io::SourceLocation& loc);
  void add_named(const std::string& name, std::unique_ptr<SpectrumTexture> t,
                 const io::SourceLocation& loc);

  // The spectrum input `name` of `params`: nullptr when absent. A value must be non-negative.
  const SpectrumTexture* spectrum(const io::ParamSet& params, std::string_view name,
                                  const std::string& what);
  const SpectrumTexture* spectrum(const io::ParamSet& params, std::string_view name,
                                  const std::string& what, Rgb fallback) {
    const SpectrumTexture* t = spectrum(params, name, what);
    return t ? t : constant(fallback);
  }
  // The float input `name`: nullptr when absent.
  const FloatTexture* scalar(const io::ParamSet& params, std::string_view name,
                             const std::string& what);
  const FloatTexture* scalar(const io::ParamSet& params, std::string_view name,
                             const std::string& what, double fallback) {
    const FloatTexture* t = scalar(params, name, what);
    return t ? t : constant(fallback);
  }

  const SpectrumTexture* constant(Rgb v);
  const FloatTexture* constant(double v);

  // Ownership of a texture that is no directive's (e.g. one made by a material factory).
  template <class T>
  const T* keep(std::unique_ptr<T> t) {
    const T* p = t.get();
    if constexpr (std::is_base_of_v<FloatTexture, T>)
      floats_.push_back(std::move(t));
    else
      spectra_.push_back(std::move(t));
    return p;
  }

  // Where textures take their footprint from (null until the camera is known: point sampling).
  const TextureFootprint* footprint = nullptr;

 private:
  io::Diagnostics diag_;
  std::vector<std::unique_ptr<FloatTexture>> floats_;
  std::vector<std::unique_ptr<SpectrumTexture>> spectra_;
  std::map<std::string, const FloatTexture*, std::less<>> named_floats_;
  std::map<std::string, const SpectrumTexture*, std::less<>> named_spectra_;
};

}  // namespace ruleta::render
