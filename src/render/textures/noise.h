// Gradient noise and its fractal sums, the basis of the noise textures (noise_textures.h).
//
// noise(p): Perlin's gradient noise (Perlin 1985, "An Image Synthesizer"; the smoother fade and
// the twelve edge gradients of Perlin 2002, "Improving Noise"), with pbrt-v4's choice of
// gradient per lattice point. At the corner c of p's unit cell (c integer, d = p − c) the
// gradient is chosen by h = P[P[P[cx] + cy] + cz] mod 16 (P: Perlin's permutation of 0–255,
// indices taken mod 256, so the noise repeats every 256), its value g_h·d; the eight values are
// blended trilinearly with weights w(t) = 6t⁵ − 15t⁴ + 10t³ of the offsets. It is 0 at every
// lattice point, continuous with continuous derivatives, and has mean 0 over a period.
//
// fbm and turbulence (Musgrave's fractional Brownian motion; Ebert et al., "Texturing and
// Modeling", 1994; pbrt-v3 §10.6; pbrt-v4's util/noise.cpp), antialiased by the footprint as
// pbrt-v4 does: with
// n = clamp(−1 − ½ log₂ max(|∂p/∂x|², |∂p/∂y|²), 0, octaves), λᵢ = 1.99ⁱ and ω the roughness,
//   fbm        = Σ_{i<⌊n⌋} ωⁱ noise(λᵢ p) + ω^⌊n⌋ s noise(λ_⌊n⌋ p)
//   turbulence = Σ_{i<⌊n⌋} ωⁱ |noise(λᵢ p)| + ω^⌊n⌋ ((1 − s) 0.2 + s |noise(λ_⌊n⌋ p)|)
//                + Σ_{⌊n⌋ ≤ i < octaves} ω^{i} 0.2
// with s = smoothstep(n − ⌊n⌋; 0.3, 0.7); 0.2 stands in for the mean of an octave too fine for
// the footprint. A zero footprint gives n = octaves.
#pragma once

#include "render/geometry.h"

namespace ruleta::render {

double perlin_noise(Vec3 p);
inline double perlin_noise(double x, double y = 0.5, double z = 0.5) {
  return perlin_noise(Vec3{x, y, z});
}

double fbm(Vec3 p, Vec3 dpdx, Vec3 dpdy, double omega, int octaves);
double turbulence(Vec3 p, Vec3 dpdx, Vec3 dpdy, double omega, int octaves);

// smoothstep(x; a, b) = t²(3 − 2t), t = clamp((x − a)/(b − a), 0, 1).
double smooth_step(double x, double a, double b);

}  // namespace ruleta::render
