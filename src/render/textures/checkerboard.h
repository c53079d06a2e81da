// pbrt-v4's `checkerboard`: "tex1" (1) on the squares where ⌊s⌋ + ⌊t⌋ is even, "tex2" (0) on
// the others, through a 2-D mapping ("dimension" 2, the default) — or of ⌊x⌋ + ⌊y⌋ + ⌊z⌋ in
// texture space ("dimension" 3, point-sampled).
//
// The 2-D board is antialiased as pbrt-v4 does: it is box-filtered over the footprint
// [s ± Δs] × [t ± Δt], Δs = 1.5 max(|∂s/∂x|, |∂s/∂y|) (likewise Δt). With the integral of the
// 1-D square wave c(x) = 1 where ⌊x⌋ is odd, 0 elsewhere,
//   C(x) = ∫₀ˣ c = ⌊x/2⌋ + 2 max(x/2 − ⌊x/2⌋ − ½, 0),
// the fraction of tex2 in each direction is f_s = (C(s + Δs) − C(s − Δs)) / 2Δs, and in 2-D
// (where tex2 fills the squares of odd ⌊s⌋ + ⌊t⌋) f = f_s + f_t − 2 f_s f_t. A footprint inside
// one square is point-sampled.
#pragma once

#include "render/textures/texture_factory.h"

namespace ruleta::render {

// The weight of tex2 at st with footprint half-widths (ds, dt) — the function above (exposed
// for its test).
double checkerboard_tex2_fraction(Vec2 st, double ds, double dt);

TextureFactory checkerboard_texture_factory();

}  // namespace ruleta::render
