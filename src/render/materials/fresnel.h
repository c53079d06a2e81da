// Fresnel reflectance of unpolarised light: the fraction of power reflected at a smooth
// interface, the mean of the s- and p-polarised reflectances (Born & Wolf §1.5).
//   dielectric: real relative index η = η_t/η_i, exact, total internal reflection included;
//   conductor:  complex relative index η + i k, per RGB channel.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>

#include "render/spectrum.h"

namespace ruleta::render {

// F(cosθ_i, η) for a dielectric interface with relative index eta = η_t/η_i, where θ_i is
// measured on the side of the normal. cos_i < 0 means the incident direction is on the back
// side (inside the medium): then η is replaced by 1/η and cosθ_i by |cosθ_i|. Returns 1 under
// total internal reflection (sin²θ_t = sin²θ_i/η² ≥ 1).
//   r_∥ = (η cosθ_i − cosθ_t)/(η cosθ_i + cosθ_t),  r_⊥ = (cosθ_i − η cosθ_t)/(cosθ_i + η cosθ_t),
//   F = (r_∥² + r_⊥²)/2.
inline double fresnel_dielectric(double cos_i, double eta) {
  cos_i = std::clamp(cos_i, -1.0, 1.0);
  if (cos_i < 0.0) {
    eta = 1.0 / eta;
    cos_i = -cos_i;
  }
  const double sin2_i = std::max(0.0, (1.0 - cos_i) * (1.0 + cos_i));
  const double sin2_t = sin2_i / (eta * eta);
  if (sin2_t >= 1.0) return 1.0;
  const double cos_t = std::sqrt(std::max(0.0, 1.0 - sin2_t));
  const double r_parallel = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  const double r_perpendicular = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5 * (r_parallel * r_parallel + r_perpendicular * r_perpendicular);
}

// F(cosθ_i, η + i k) for a conductor (complex relative index), cosθ_i ∈ [0, 1]: the same
// Fresnel amplitudes with complex η and cosθ_t = √(1 − sin²θ_i/η²) (principal branch).
// With k = 0 it equals fresnel_dielectric.
// Evaluated in real arithmetic (it runs per conductor hit and per light sample): |r|² =
// |x − y|²/|x + y|² needs no complex division, and √ is the principal branch written out.
inline double fresnel_complex(double cos_i, std::complex<double> eta) {
  cos_i = std::clamp(cos_i, 0.0, 1.0);
  const double n = eta.real(), k = eta.imag();
  const double sin2_i = std::max(0.0, (1.0 - cos_i) * (1.0 + cos_i));
  // sin²θ_t = sin²θ_i/η² with η² = e_r + i e_i; w = 1 − sin²θ_t.
  const double e_r = n * n - k * k, e_i = 2.0 * n * k;
  const double s = sin2_i / (e_r * e_r + e_i * e_i);
  const double w_r = 1.0 - s * e_r, w_i = s * e_i;
  // cos θ_t = √w (principal branch, Re ≥ 0), without cancellation in either part.
  const double m = std::sqrt(w_r * w_r + w_i * w_i);
  double c_r, c_i;
  if (w_r >= 0.0) {
    c_r = std::sqrt(0.5 * (m + w_r));
    c_i = c_r > 0.0 ? w_i / (2.0 * c_r) : 0.0;
  } else {
    const double t = std::sqrt(0.5 * (m - w_r));
    c_r = std::abs(w_i) / (2.0 * t);
    c_i = std::copysign(t, w_i);
  }
  // r_∥ = (η cosθ_i − cosθ_t)/(η cosθ_i + cosθ_t), r_⊥ = (cosθ_i − η cosθ_t)/(cosθ_i + η cosθ_t).
  const double a_r = n * cos_i, a_i = k * cos_i;                        // η cosθ_i
  const double b_r = n * c_r - k * c_i, b_i = n * c_i + k * c_r;        // η cosθ_t
  const auto norm2 = [](double x, double y) { return x * x + y * y; };
  const double r_parallel = norm2(a_r - c_r, a_i - c_i) / norm2(a_r + c_r, a_i + c_i);
  const double r_perpendicular = norm2(cos_i - b_r, -b_i) / norm2(cos_i + b_r, b_i);
  return 0.5 * (r_parallel + r_perpendicular);
}

// Per channel: F(|cosθ_i|, eta_c + i k_c).
inline Rgb fresnel_conductor(double cos_i, const Rgb& eta, const Rgb& k) {
  const double c = std::min(1.0, std::abs(cos_i));
  return {fresnel_complex(c, {eta.r, k.r}), fresnel_complex(c, {eta.g, k.g}),
          fresnel_complex(c, {eta.b, k.b})};
}

}  // namespace ruleta::render
