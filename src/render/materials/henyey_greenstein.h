// The Henyey–Greenstein phase function (Henyey & Greenstein 1941, "Diffuse radiation in the
// galaxy", ApJ 93): the angular distribution of light scattered once in a medium, a
// one-parameter family whose mean cosine of the scattering angle is g.
//
//   p(μ) = (1 − g²) / (4π (1 + g² − 2 g μ)^{3/2}),   ∫_{S²} p dω = 2π ∫_{−1}^{1} p(μ) dμ = 1,
//
// μ the cosine of the scattering angle between the propagation directions before and after
// the event. g > 0 scatters forwards, g < 0 backwards, g = 0 is isotropic (1/4π). As pbrt-v4,
// g is clamped to [−0.99, 0.99]: the function tends to a delta as |g| → 1, where a phase
// function made for a delta serves better.
//
// Directions follow the BSDF convention (render/bsdf.h): wo and wi both point away from the
// scattering point; the path arrives along −wo and leaves along wi, so μ = −wo·wi. p is
// symmetric in (wo, wi) and is a probability density, so sampling it exactly has weight 1.
//
// Sampling inverts the CDF of μ, P(μ) = (1 − g²)/(2g) ((1 + g² − 2gμ)^{−1/2} − 1/(1 + g)):
// μ = (1 + g² − s²)/(2g) with s = (1 − g²)/(1 − g + 2gu). Written as
//   1 + μ = 2u (1 + g)² (1 − g + gu) / d²,   1 − μ = 2(1 − u)(1 − g)² (1 + gu) / d²,
// d = 1 − g + 2gu, both are products of positive factors: no division by g and no
// cancellation, so μ is exact to rounding for every g (g = 0 gives μ = 2u − 1: no threshold
// below which an isotropic sample stands in for an anisotropic one), μ(0) = −1, μ(1) = 1, and
// sin²θ = (1 + μ)(1 − μ) keeps its relative precision near both poles.
#pragma once

#include "render/geometry.h"

namespace ruleta::render {

// p(μ) for μ ∈ [−1, 1] and g ∈ (−1, 1) as given (no clamping).
double henyey_greenstein(double cos_scattering, double g);

// The cosine μ of the scattering angle with P(μ) = u, u ∈ [0, 1] (g as given, |g| < 1).
double sample_henyey_greenstein_cosine(double u, double g);

class HenyeyGreenstein {
 public:
  // g finite (std::invalid_argument otherwise), clamped to [−0.99, 0.99].
  explicit HenyeyGreenstein(double g);

  double g() const { return g_; }
  // p(wo, wi) per steradian of wi, μ = −wo·wi (unit vectors).
  double p(Vec3 wo, Vec3 wi) const;
  // The density sample() draws wi with: p itself.
  double pdf(Vec3 wo, Vec3 wi) const { return p(wo, wi); }
  // wi ~ p(wo, ·): μ from u.x by the inverse CDF, the azimuth about −wo from u.y.
  Vec3 sample(Vec3 wo, Vec2 u) const;

  static constexpr double kMaxAbsG = 0.99;

 private:
  double g_;
};

}  // namespace ruleta::render
