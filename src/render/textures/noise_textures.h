// pbrt-v4's procedural noise textures (noise.h for noise, fbm and turbulence; pbrt-v4's
// textures.h), with its parameters and defaults. p is the hit point in texture space (the Texture
// directive's space; TextureMapping3D) and ∂p/∂x, ∂p/∂y its footprint there.
//   dots      float, spectrum   "inside" (1) in polka dots, "outside" (0) elsewhere, through a 2-D
//                               mapping (mapping.h): the cell (i, j) = ⌊(s, t) + ½⌋ holds a dot
//                               when noise(i + ½, j + ½) > 0, of radius 0.35 about
//                               (i + 0.15 noise(i + 1.5, j + 2.8), j + 0.15 noise(i + 4.5, j
//                               + 9.8))
//   fbm       float             fbm(p) of "octaves" (8) and "roughness" ω (0.5)
//   wrinkled  float             turbulence(p) of "octaves" (8) and "roughness" (0.5)
//   windy     float             |fbm(p/10; ω = 0.5, 3 octaves)| · fbm(p; ω = 0.5, 6 octaves)
//   marble    spectrum          p′ = "scale" (1) · p, m = p′.y + "variation" (0.2) · fbm(p′) with
//                               "octaves" (8), "roughness" (0.5); t = ½ + ½ sin m through 1.5 ×
//                               the cubic Bézier spline of pbrt-v4's nine grey-blue colours
// "octaves" must lie in [0, 64] and "roughness", "scale", "variation" be finite (a located
// io::ParseError otherwise).
#pragma once

#include "render/textures/texture_factory.h"

namespace ruleta::render {

// Whether (s, t) lies in a dot (exposed for its test).
bool inside_polka_dot(Vec2 st);
// The marble colour at t ∈ [0, 1] (exposed for its test).
Rgb marble_colour(double t);

TextureFactory dots_texture_factory();
TextureFactory fbm_texture_factory();
TextureFactory wrinkled_texture_factory();
TextureFactory windy_texture_factory();
TextureFactory marble_texture_factory();

}  // namespace ruleta::render
