// pbrt-v4's arithmetic textures, each in a float and a spectrum kind (defaults as pbrt-v4):
//   constant      "value" (1)
//   scale         tex · scale                 "tex" (1), "scale" (1)
//   mix           (1 − a)·tex1 + a·tex2       "tex1" (0), "tex2" (1), "amount" (0.5, a float
//                                             texture)
//   directionmix  a·tex1 + (1 − a)·tex2 with a = |n·d̂|   "tex1" (0), "tex2" (1), "dir" (0,1,0)
//                                             in the texture's space
//   bilerp        bilinear in (s, t) of the mapping between "v00" (0), "v01" (1), "v10" (0),
//                 "v11" (1)
#pragma once

#include "render/textures/texture_factory.h"

namespace ruleta::render {

TextureFactory constant_texture_factory();
TextureFactory scale_texture_factory();
TextureFactory mix_texture_factory();
TextureFactory directionmix_texture_factory();
TextureFactory bilerp_texture_factory();

}  // namespace ruleta::render
