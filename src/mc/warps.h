// Warps: maps from the unit square [0,1)² onto disks, hemispheres, spheres, cones and
// triangles, each with its pdf next to it (the measure is in the name) and, where the map is
// invertible, its inverse. Triples follow one pattern:
//   square_to_X(u)       the sample                     (u ∈ [0,1)²)
//   X_pdf_<measure>(p)   its density in that measure    (0 outside the support)
//   invert_X(p)          u with square_to_X(u) = p      (∈ [0,1)², up to rounding)
// Directions are unit vectors about +z (z up); φ is measured from +x towards +y.
// Every map is measure-preserving up to a constant, so the pdfs are the constant 1/(measure of
// the support) except the cosine-weighted hemisphere (cosθ/π). Each triple has a chi-square
// goodness-of-fit test and an inversion round trip in tests/mc/warps_test.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mc/vector.h"

namespace ruleta::mc {

// The largest double below 1: what "u < 1" means after rounding.
inline constexpr double one_minus_epsilon = 0x1.fffffffffffffp-1;

namespace warp_detail {
inline constexpr double pi = std::numbers::pi;
inline constexpr double inv_pi = std::numbers::inv_pi;
inline constexpr double inv_two_pi = 0.5 * std::numbers::inv_pi;
inline constexpr double inv_four_pi = 0.25 * std::numbers::inv_pi;

inline double clamp_unit(double v) { return std::clamp(v, 0.0, one_minus_epsilon); }

// Azimuth of (x, y) as a fraction of a turn, in [0, 1).
inline double azimuth_fraction(double x, double y) {
  double phi = std::atan2(y, x);
  if (phi < 0.0) phi += 2.0 * pi;
  return clamp_unit(phi * inv_two_pi);
}

// sin θ and cos θ for |θ| ≤ π/4 by their Taylor polynomials through θ¹⁵ and θ¹⁶ (the
// truncation error there is below 5e-17; the evaluation adds ~1 ulp): no range reduction, no
// call and no branch, which is what the warps below need — their angles come from a uniform
// number and need no reduction beyond the exact one of sincos_turn. (glibc's sincos is
// ≈ 5 % of a render's time otherwise.)
inline void sincos_quarter(double t, double& s, double& c) {
  // Estrin's scheme in x = θ²: the pairs (a + b·x) are independent and are combined by x² and
  // x⁴, so the dependent chain is 4 multiply–adds deep instead of Horner's 8. The warps sit on
  // a path's critical chain (direction → ray → query); with BsdfSample's field order, Cornell box
  // +3 % samples/s (bench/render_bench; docs/rendering.md).
  const double x = t * t, x2 = x * x, x4 = x2 * x2;
  const double s01 = 1.0 + x * (-1.0 / 6), s23 = 1.0 / 120 + x * (-1.0 / 5040),
               s45 = 1.0 / 362880 + x * (-1.0 / 39916800),
               s67 = 1.0 / 6227020800 + x * (-1.0 / 1307674368000);
  s = t * ((s01 + x2 * s23) + x4 * (s45 + x2 * s67));
  const double c01 = 1.0 + x * -0.5, c23 = 1.0 / 24 + x * (-1.0 / 720),
               c45 = 1.0 / 40320 + x * (-1.0 / 3628800),
               c67 = 1.0 / 479001600 + x * (-1.0 / 87178291200), c8 = 1.0 / 20922789888000;
  c = (c01 + x2 * c23) + x4 * ((c45 + x2 * c67) + x4 * c8);
}

// cos(2πv) and sin(2πv) for v ∈ [0, 1]: with q = round(4v), 4v − q ∈ [−½, ½] is exact
// (Sterbenz), θ = (4v − q)·π/2 ∈ [−π/4, π/4], and φ = θ + q·π/2 turns (cos θ, sin θ) by q
// quarter turns — swaps and sign changes, exact.
inline void sincos_turn(double v, double& s, double& c) {
  // round(4v) to nearest even by the 1.5·2⁵² trick (exact for |4v| < 2⁵¹): the baseline ISA has
  // no roundsd, and nearbyint is a library call on the warps' dependent chain.
  const double q = (4.0 * v + 0x1.8p52) - 0x1.8p52;
  double st, ct;
  sincos_quarter((4.0 * v - q) * (pi / 2.0), st, ct);
  const int k = static_cast<int>(q) & 3;
  const double x = (k & 1) ? -st : ct, y = (k & 1) ? ct : st;  // a quarter turn: (c, s) → (−s, c)
  c = (k & 2) ? -x : x;  // a half turn: (c, s) → (−c, −s)
  s = (k & 2) ? -y : y;
}

// Unit direction from its height z = cosθ, sinθ (≥ 0, computed by the caller without
// cancellation) and the azimuth fraction v (φ = 2πv).
inline Vec3 direction(double z, double sin_theta, double v) {
  double s, c;
  sincos_turn(v, s, c);
  return {sin_theta * c, sin_theta * s, z};
}
}  // namespace warp_detail

// ---- Uniform disk, concentric map (Shirley & Chiu 1997) --------------------------------
// The square [-1,1]² (a = 2u−1) is mapped ring by ring onto the unit disk: the square of
// "radius" r = max(|a|,|b|) goes to the circle of radius r, so area is preserved up to the
// constant π/4 and strata stay compact. Density 1/π per unit area.
inline Vec2 square_to_uniform_disk_concentric(Vec2 u) {
  using warp_detail::pi;
  const double a = 2.0 * u.x - 1.0, b = 2.0 * u.y - 1.0;
  if (a == 0.0 && b == 0.0) return {0.0, 0.0};
  // Left/right wedges (|a| > |b|): φ = (π/4)(b/a) about the ±x axis, the point r(cos φ, sin φ)
  // with r = a; top/bottom wedges: φ = π/2 − (π/4)(a/b) about the ±y axis, so with θ = (π/4)(a/b)
  // the point is r(sin θ, cos θ), r = b. Selects, not branches: the wedge is a coin flip.
  const bool left_right = std::abs(a) > std::abs(b);
  const double r = left_right ? a : b;
  double s, c;
  warp_detail::sincos_quarter((pi / 4.0) * ((left_right ? b : a) / r), s, c);
  return left_right ? Vec2{r * c, r * s} : Vec2{r * s, r * c};
}

// Per unit area: 1/π on the closed unit disk, 0 outside.
inline double uniform_disk_pdf_area(Vec2 p) {
  return length_squared(p) <= 1.0 ? warp_detail::inv_pi : 0.0;
}

// Inverse of the concentric map. A point with |x| ≥ |y| came from the left/right wedges
// (a = ±ρ, φ = atan(y/x)); otherwise from the top/bottom ones (b = ±ρ, π/2 − φ = atan(x/y)).
inline Vec2 invert_uniform_disk_concentric(Vec2 p) {
  using warp_detail::pi;
  const double rho = std::hypot(p.x, p.y);
  if (rho == 0.0) return {0.5, 0.5};
  double a, b;
  if (std::abs(p.x) >= std::abs(p.y)) {
    a = std::copysign(rho, p.x);
    b = a * std::atan(p.y / p.x) * (4.0 / pi);
  } else {
    b = std::copysign(rho, p.y);
    a = b * std::atan(p.x / p.y) * (4.0 / pi);
  }
  return {warp_detail::clamp_unit(0.5 * (a + 1.0)), warp_detail::clamp_unit(0.5 * (b + 1.0))};
}

// ---- Cosine-weighted hemisphere (Malley's method) -----------------------------------------
// Lift a uniform disk point to the hemisphere: z = √(1 − r²). Projected solid angle is
// preserved, so the density is cosθ/π per unit solid angle. z is computed as √((1−r)(1+r))
// from the concentric radius r = max(|a|,|b|) (no cancellation at the rim) and kept ≥ 2⁻⁵³,
// so every sample has a positive pdf (at u.x = 0 or u.y = 0 the point is on the rim; the
// resulting direction has |w| = 1 + O(2⁻¹⁰⁶)).
inline Vec3 square_to_cosine_hemisphere(Vec2 u) {
  const Vec2 d = square_to_uniform_disk_concentric(u);
  const double r = std::max(std::abs(2.0 * u.x - 1.0), std::abs(2.0 * u.y - 1.0));
  const double z = std::max(std::sqrt(std::max(0.0, (1.0 - r) * (1.0 + r))), 0x1p-53);
  return {d.x, d.y, z};
}

// Per unit solid angle: cosθ/π for z > 0, 0 on the lower hemisphere.
inline double cosine_hemisphere_pdf_solid_angle(Vec3 w) {
  return w.z > 0.0 ? w.z * warp_detail::inv_pi : 0.0;
}

inline Vec2 invert_cosine_hemisphere(Vec3 w) { return invert_uniform_disk_concentric({w.x, w.y}); }

// ---- Cosine-weighted hemisphere, polar map ------------------------------------------------
// The same density by the polar disk map, r = √u₁, φ = 2πu₂, lifted by z = √(1 − u₁) (kept
// ≥ 2⁻⁵³ as above). It distorts strata more than the concentric map, which matters only to
// stratified or low-discrepancy u; in exchange it has no division and its roots and sin/cos
// are independent, so the direction is ready sooner — the renderer's diffuse BSDF, whose
// samples feed the next ray query directly and whose u are independent, uses it.
inline Vec3 square_to_cosine_hemisphere_polar(Vec2 u) {
  const double r = std::sqrt(u.x), z = std::max(std::sqrt(1.0 - u.x), 0x1p-53);
  double s, c;
  warp_detail::sincos_turn(u.y, s, c);
  return {r * c, r * s, z};
}

// u₁ = x² + y² (no cancellation near the pole), u₂ the azimuth as a fraction of a turn.
inline Vec2 invert_cosine_hemisphere_polar(Vec3 w) {
  return {warp_detail::clamp_unit(w.x * w.x + w.y * w.y), warp_detail::azimuth_fraction(w.x, w.y)};
}

// ---- Uniform hemisphere (z ≥ 0) -------------------------------------------------------------
// Archimedes: dω = dz dφ, so z = u.x, φ = 2π u.y is uniform. Density 1/(2π) per solid angle.
inline Vec3 square_to_uniform_hemisphere(Vec2 u) {
  const double z = u.x;
  const double sin_theta = std::sqrt(std::max(0.0, (1.0 - z) * (1.0 + z)));
  return warp_detail::direction(z, sin_theta, u.y);
}

// Per unit solid angle: 1/(2π) for z ≥ 0, 0 below.
inline double uniform_hemisphere_pdf_solid_angle(Vec3 w) {
  return w.z >= 0.0 ? warp_detail::inv_two_pi : 0.0;
}

inline Vec2 invert_uniform_hemisphere(Vec3 w) {
  return {warp_detail::clamp_unit(w.z), warp_detail::azimuth_fraction(w.x, w.y)};
}

// ---- Uniform sphere ------------------------------------------------------------------------
// z = 1 − 2u.x, φ = 2π u.y; sinθ = 2√(u.x(1 − u.x)) avoids cancellation at the poles.
// Density 1/(4π) per solid angle.
inline Vec3 square_to_uniform_sphere(Vec2 u) {
  const double z = 1.0 - 2.0 * u.x;
  const double sin_theta = 2.0 * std::sqrt(std::max(0.0, u.x * (1.0 - u.x)));
  return warp_detail::direction(z, sin_theta, u.y);
}

inline double uniform_sphere_pdf_solid_angle(Vec3 /*w*/) { return warp_detail::inv_four_pi; }

inline Vec2 invert_uniform_sphere(Vec3 w) {
  return {warp_detail::clamp_unit(0.5 * (1.0 - w.z)), warp_detail::azimuth_fraction(w.x, w.y)};
}

// ---- Uniform cone / spherical cap about +z ---------------------------------------------------
// Directions with cosθ ≥ cos_theta_max (∈ [−1, 1]); the cap has solid angle 2π(1 − cosθmax),
// so the density is 1/(2π(1 − cosθmax)). With t = 1 − cosθ = u.x (1 − cosθmax):
// z = 1 − t and sinθ = √(t(2 − t)), accurate for tiny cones (cosθmax → 1).
// cos_theta_max = 1 is the delta limit: the sample is +z and the pdf is +∞.
// The polar part alone, (cos θ, sin θ) for u.x — for callers that need sin θ as well as the
// direction (sphere light sampling): square_to_uniform_cone(u) = direction(cos θ, sin θ, u.y).
inline Vec2 uniform_cone_polar(double ux, double cos_theta_max) {
  const double h = 1.0 - cos_theta_max;  // cap height
  const double t = ux * h;
  const double z = std::max(1.0 - t, cos_theta_max);  // rounding never leaves the cap
  return {z, std::sqrt(std::max(0.0, t * (2.0 - t)))};
}
inline Vec3 square_to_uniform_cone(Vec2 u, double cos_theta_max) {
  const Vec2 cs = uniform_cone_polar(u.x, cos_theta_max);
  return warp_detail::direction(cs.x, cs.y, u.y);
}

// Per unit solid angle: 1/(2π(1 − cosθmax)) inside the cap, 0 outside.
inline double uniform_cone_pdf_solid_angle(Vec3 w, double cos_theta_max) {
  if (w.z < cos_theta_max) return 0.0;
  return warp_detail::inv_two_pi / (1.0 - cos_theta_max);
}

// 1 − z is computed as (x² + y²)/(1 + z) on the upper hemisphere, which keeps its relative
// accuracy in tiny cones.
inline Vec2 invert_uniform_cone(Vec3 w, double cos_theta_max) {
  const double h = 1.0 - cos_theta_max;
  const double t = w.z > 0.0 ? (w.x * w.x + w.y * w.y) / (1.0 + w.z) : 1.0 - w.z;
  const double ux = h > 0.0 ? warp_detail::clamp_unit(t / h) : 0.0;
  return {ux, warp_detail::azimuth_fraction(w.x, w.y)};
}

// ---- Uniform triangle (Heitz 2019, "A low-distortion map between triangle and square") -----
// Returns barycentrics (b0, b1), b2 = 1 − b0 − b1: the square is cut along its diagonal and each
// half is sheared onto the triangle, so the map is area-preserving (Jacobian 1/2) and keeps
// strata compact. The point is b0·p0 + b1·p1 + b2·p2.
inline Vec2 square_to_uniform_triangle(Vec2 u) {
  if (u.y > u.x) {
    const double b0 = 0.5 * u.x;
    return {b0, u.y - b0};
  }
  const double b1 = 0.5 * u.y;
  return {u.x - b1, b1};
}

// Per unit area of the barycentric plane (b0, b1): 2 on the reference triangle, 0 outside.
inline double uniform_triangle_pdf_barycentric(Vec2 b) {
  return (b.x >= 0.0 && b.y >= 0.0 && b.x + b.y <= 1.0) ? 2.0 : 0.0;
}

// Per unit area of the triangle (p0, p1, p2) itself: 1/area (+∞ for a degenerate triangle).
inline double uniform_triangle_pdf_area(Vec3 p0, Vec3 p1, Vec3 p2) {
  return 2.0 / length(cross(p1 - p0, p2 - p0));
}

inline Vec2 invert_uniform_triangle(Vec2 b) {
  using warp_detail::clamp_unit;
  if (b.y > b.x) return {clamp_unit(2.0 * b.x), clamp_unit(b.x + b.y)};
  return {clamp_unit(b.x + b.y), clamp_unit(2.0 * b.y)};
}

}  // namespace ruleta::mc
