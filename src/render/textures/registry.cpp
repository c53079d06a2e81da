// The textures by name: one line each.
#include "render/textures/basic_textures.h"
#include "render/textures/checkerboard.h"
#include "render/textures/imagemap.h"
#include "render/textures/noise_textures.h"
#include "render/textures/texture_factory.h"

namespace ruleta::render {

const PluginRegistry<TextureFactory>& texture_registry() {
  static const PluginRegistry<TextureFactory> registry(
      "texture",
      {
          {"imagemap",
           {create_imagemap_float_texture, create_imagemap_spectrum_texture},
           "an image file, MIP-mapped and filtered over the pixel footprint"},
          {"checkerboard", checkerboard_texture_factory(), "two textures in squares, antialiased"},
          {"constant", constant_texture_factory(), "one value"},
          {"scale", scale_texture_factory(), "a texture times a float texture"},
          {"mix", mix_texture_factory(), "two textures blended by a float texture"},
          {"directionmix", directionmix_texture_factory(),
           "two textures blended by the normal's alignment with a direction"},
          {"bilerp", bilerp_texture_factory(), "bilinear between four corner values"},
          {"dots", dots_texture_factory(), "polka dots of two textures, placed by noise"},
          {"fbm", fbm_texture_factory(), "fractional Brownian motion of Perlin noise"},
          {"wrinkled", wrinkled_texture_factory(), "turbulence: a fractal sum of |noise|"},
          {"windy", windy_texture_factory(), "waves of fbm scaled by a coarser fbm"},
          {"marble", marble_texture_factory(), "fbm-displaced bands through a colour spline"},
      },
      {"ptex"});
  return registry;
}

}  // namespace ruleta::render
