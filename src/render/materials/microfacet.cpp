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

// Visible normals by spherical caps (Dupuy & Benyoub 2023, "Sampling Visible GGX Normals with
// Spherical Caps", HPG): in the stretched configuration of unit roughness, ωs = the stretched,
// normalised ω, the visible normals are h/|h| with h = c + ωs and c uniform on the cap of the
// unit sphere z ∈ [−ωs.z, 1]; unstretching h gives the ellipsoid's normal. One sincos and two
// normalisations, no frame around ωs.
Vec3 TrowbridgeReitz::sample_visible(Vec3 w, Vec2 u) const {
  const Vec3 up = w.z >= 0.0 ? w : -w;
  const Vec3 ws = normalize(Vec3{ax_ * up.x, ay_ * up.y, up.z});
  double s, c;
  mc::warp_detail::sincos_turn(u.x, s, c);
  const double z = (1.0 - u.y) * (1.0 + ws.z) - ws.z;
  const double sin_theta = std::sqrt(std::max(0.0, (1.0 - z) * (1.0 + z)));
  const Vec3 h{sin_theta * c + ws.x, sin_theta * s + ws.y, z + ws.z};
  return normalize(Vec3{ax_ * h.x, ay_ * h.y, std::max(1e-6, h.z)});
}

}  // namespace ruleta::render
