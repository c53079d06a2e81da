#include "render/materials/microfacet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mc/warps.h"

namespace ruleta::render {

double roughness_to_alpha(double roughness, bool remap) {
  if (!(roughness >= 0.0) || !std::isfinite(roughness))
    throw std::invalid_argument("microfacet roughness must be finite and >= 0");
  return remap ? std::sqrt(roughness) : roughness;
}

namespace {
constexpr double kMinAlpha = 1e-4;
constexpr double kSmoothAlpha = 1e-3;  // pbrt-v4's EffectivelySmooth threshold
}  // namespace

TrowbridgeReitz::TrowbridgeReitz(double alpha_x, double alpha_y) {
  if (!(alpha_x >= 0.0) || !(alpha_y >= 0.0) || !std::isfinite(alpha_x) || !std::isfinite(alpha_y))
    throw std::invalid_argument("Trowbridge-Reitz alpha must be finite and >= 0");
  smooth_ = std::max(alpha_x, alpha_y) < kSmoothAlpha;
  ax_ = std::max(alpha_x, kMinAlpha);
  ay_ = std::max(alpha_y, kMinAlpha);
  inv_ax_ = 1.0 / ax_;
  inv_ay_ = 1.0 / ay_;
  pi_axay_ = kPi * ax_ * ay_;
  inv_pi_axay_ = 1.0 / pi_axay_;
}

// D = 1/(π αx αy z⁴ (1 + e)²), e = tan²θ (cos²φ/αx² + sin²φ/αy²) = (x²/αx² + y²/αy²)/z², and
// z²(1 + e) = z² + x²/αx² + y²/αy² =: s (ωm.z > 0): D = 1/(π αx αy s²), one division.
double TrowbridgeReitz::stretched(Vec3 wm) const {
  const double xa = wm.x * inv_ax_, ya = wm.y * inv_ay_;
  return wm.z * wm.z + (xa * xa + ya * ya);
}

double TrowbridgeReitz::D(Vec3 wm) const {
  if (!(wm.z > 0.0)) return 0.0;
  const double s = stretched(wm);
  return inv_pi_axay_ / (s * s);
}

double TrowbridgeReitz::inv_D(Vec3 wm) const {
  if (!(wm.z > 0.0)) return kInfinity;
  const double s = stretched(wm);
  return pi_axay_ * (s * s);
}

void TrowbridgeReitz::lambda_pair(Vec3 a, Vec3 b, double& lambda_a, double& lambda_b) const {
  using V2 = double __attribute__((vector_size(16)));
  const V2 z2{a.z * a.z, b.z * b.z};
  const V2 xa{ax_ * a.x, ax_ * b.x}, ya{ay_ * a.y, ay_ * b.y};
  const V2 t = (xa * xa + ya * ya) / z2;
  const V2 u = 1.0 + t;
  const V2 r{std::sqrt(u[0]), std::sqrt(u[1])};  // sqrtpd
  const V2 l = 0.5 * (r - 1.0);
  lambda_a = z2[0] == 0.0 ? kInfinity : l[0];
  lambda_b = z2[1] == 0.0 ? kInfinity : l[1];
}

double TrowbridgeReitz::lambda(Vec3 w) const {
  const double z2 = w.z * w.z;
  if (z2 == 0.0) return kInfinity;
  // α(φ)² tan²θ = (αx² x² + αy² y²)/z²
  const double xa = ax_ * w.x, ya = ay_ * w.y;
  const double a2t2 = (xa * xa + ya * ya) / z2;
  return 0.5 * (std::sqrt(1.0 + a2t2) - 1.0);
}

double TrowbridgeReitz::pdf_visible(Vec3 w, Vec3 wm) const {
  if (w.z == 0.0) return 0.0;
  const Vec3 up = w.z > 0.0 ? w : -w;
  return pdf_visible(up, wm, D(wm), lambda(up));
}

double TrowbridgeReitz::pdf_visible(Vec3 w, Vec3 wm, double D_wm, double lambda_w) {
  if (w.z == 0.0) return 0.0;
  const Vec3 up = w.z > 0.0 ? w : -w;
  const double c = dot(up, wm);
  if (!(c > 0.0)) return 0.0;
  return (1.0 / (1.0 + lambda_w)) * c * D_wm / up.z;  // G1(ω) c D(ωm)/cosθ
}

Vec3 TrowbridgeReitz::sample_visible(Vec3 w, Vec2 u) const {
  const Vec3 up = w.z >= 0.0 ? w : -w;
  // 1. Stretch ω to the configuration of the unit-roughness (hemispherical) distribution.
  // 2. Orthonormal basis (t1, t2, vh), t1 in the tangent plane: t1 ∝ (−v_y, v_x, 0) of the
  //    stretched v itself, so both normalisations share one division, 1/(|v| |v_xy|).
  const Vec3 v{ax_ * up.x, ay_ * up.y, up.z};
  const double lensq = v.x * v.x + v.y * v.y;
  const double len = std::sqrt(lensq + v.z * v.z), len_xy = std::sqrt(lensq);
  Vec3 vh, t1{1.0, 0.0, 0.0};
  if (lensq > 0.0) {
    const double inv = 1.0 / (len * len_xy);
    vh = v * (inv * len_xy);
    t1 = Vec3{-v.y, v.x, 0.0} * (inv * len);
  } else {
    vh = v * (1.0 / len);
  }
  const Vec3 t2 = cross(vh, t1);
  // 3. A uniform disk point, its t2 coordinate squeezed onto the projection of the visible
  //    hemisphere (half disk below t2 = 0 scaled by (1 + vh.z)/2).
  Vec2 p = mc::square_to_uniform_disk_concentric(u);
  const double h = std::sqrt(std::max(0.0, 1.0 - p.x * p.x));
  const double s = 0.5 * (1.0 + vh.z);
  p.y = (1.0 - s) * h + s * p.y;
  // 4. Lift to the hemisphere, 5. unstretch to the ellipsoid's normal.
  const double pz = std::sqrt(std::max(0.0, 1.0 - p.x * p.x - p.y * p.y));
  const Vec3 nh = t1 * p.x + t2 * p.y + vh * pz;
  return normalize(Vec3{ax_ * nh.x, ay_ * nh.y, std::max(1e-6, nh.z)});
}

}  // namespace ruleta::render
