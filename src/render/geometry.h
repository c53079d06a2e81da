// Geometry vocabulary of the renderer: points and directions are mc::Vec3 (double), so the
// warps of the Monte Carlo layer are used as they are; rays, orthonormal frames and the
// directional helpers of reflection and refraction.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "mc/vector.h"

namespace ruleta::render {

using mc::cross;
using mc::dot;
using mc::length;
using mc::length_squared;
using mc::normalize;
using mc::Vec2;
using mc::Vec3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInvPi = 1.0 / kPi;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline double abs_dot(Vec3 a, Vec3 b) { return std::abs(dot(a, b)); }
inline Vec3 face_forward(Vec3 n, Vec3 v) { return dot(n, v) < 0.0 ? -n : n; }
inline double max_abs_component(Vec3 v) {
  return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
}

// A ray o + t·d for t ∈ (0, tmax); d need not be normalised (shadow rays use tmax = 1).
struct Ray {
  Vec3 o, d;
  double tmax = kInfinity;
  Vec3 at(double t) const { return o + d * t; }
};

// Orthonormal frame (s, t, n) around a unit normal n (Duff et al. 2017, "Building an
// Orthonormal Basis, Revisited"). Local coordinates have n = +z, as the warps assume.
struct Frame {
  Vec3 s, t, n;

  static Frame from_normal(Vec3 n) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    return {
        {1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
  }
  // A frame whose s follows the tangent direction dpdu (made orthogonal to n).
  static Frame from_normal_tangent(Vec3 n, Vec3 dpdu) {
    const Vec3 s = normalize(dpdu - n * dot(n, dpdu));
    if (!(length_squared(s) > 0.5)) return from_normal(n);
    return {s, cross(n, s), n};
  }
  Vec3 to_local(Vec3 v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
  Vec3 to_world(Vec3 v) const { return s * v.x + t * v.y + n * v.z; }
};

// Local-frame trigonometry (n = +z).
inline double cos_theta(Vec3 w) { return w.z; }
inline double abs_cos_theta(Vec3 w) { return std::abs(w.z); }
inline bool same_hemisphere(Vec3 a, Vec3 b) { return a.z * b.z > 0.0; }

// Mirror direction of wo about n.
inline Vec3 reflect(Vec3 wo, Vec3 n) { return -wo + n * (2.0 * dot(wo, n)); }

// Refraction of wo through a surface with normal n (on wo's side) and relative index
// eta = η_t/η_i; nullopt on total internal reflection. Snell: sinθ_t = sinθ_i/eta.
inline std::optional<Vec3> refract(Vec3 wo, Vec3 n, double eta) {
  const double cos_i = dot(n, wo);
  const double sin2_i = std::max(0.0, 1.0 - cos_i * cos_i);
  const double sin2_t = sin2_i / (eta * eta);
  if (sin2_t >= 1.0) return std::nullopt;
  const double cos_t = std::sqrt(1.0 - sin2_t);
  return -wo / eta + n * (cos_i / eta - cos_t);
}

}  // namespace ruleta::render
