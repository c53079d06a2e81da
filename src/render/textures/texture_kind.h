// One texture class, two value kinds: TextureOf<double> is FloatTexture, TextureOf<Rgb> is
// SpectrumTexture; texture_input<V> reads an input of that kind. Texture classes that exist in
// both kinds (scale, mix, checkerboard, …) are written once as templates over V.
#pragma once

#include <memory>
#include <string_view>

#include "render/textures/texture_factory.h"

namespace ruleta::render {

template <class V>
struct TextureOfT;
template <>
struct TextureOfT<double> {
  using type = FloatTexture;
};
template <>
struct TextureOfT<Rgb> {
  using type = SpectrumTexture;
};
template <class V>
using TextureOf = typename TextureOfT<V>::type;

template <class V>
const TextureOf<V>* texture_input(const TextureContext& ctx, std::string_view name, V fallback) {
  if constexpr (std::is_same_v<V, double>)
    return ctx.inputs.scalar(ctx.params, name, ctx.what, fallback);
  else
    return ctx.inputs.spectrum(ctx.params, name, ctx.what, fallback);
}

// A texture class written once as Tmpl<V>: the factory pair of the registry.
template <template <class> class Tmpl>
TextureFactory texture_factory_pair() {
  return {[](const TextureContext& c) -> std::unique_ptr<FloatTexture> {
            return Tmpl<double>::create(c);
          },
          [](const TextureContext& c) -> std::unique_ptr<SpectrumTexture> {
            return Tmpl<Rgb>::create(c);
          }};
}

}  // namespace ruleta::render
