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
  const double a_r = n * cos_i, a_i = k * cos_i;                  // η cosθ_i
  const double b_r = n * c_r - k * c_i, b_i = n * c_i + k * c_r;  // η cosθ_t
  const auto norm2 = [](double x, double y) { return x * x + y * y; };
  const double r_parallel = norm2(a_r - c_r, a_i - c_i) / norm2(a_r + c_r, a_i + c_i);
  const double r_perpendicular = norm2(cos_i - b_r, -b_i) / norm2(cos_i + b_r, b_i);
  return 0.5 * (r_parallel + r_perpendicular);
}

// F(|cosθ_i|, η_c + i k_c) per RGB channel, for one conductor: what depends only on η + i k
// (η² = e_r + i e_i and 1/|η²|²) is kept, and the three channels run as the lanes of one vector
// (two SSE2 registers), since the square roots and divisions of fresnel_complex are most of
// its cost and a rough conductor evaluates it twice per vertex. Where cosθ_t = √w has
// Re w > 0 (always when e_r ≤ 0, i.e. k ≥ η: every metal), each amplitude ratio is taken with
// its numerator and denominator scaled by q = 2 Re cosθ_t > 0, which turns Im cosθ_t =
// Im w/(2 Re cosθ_t) into Im w: two roots and one division per channel instead of two and four.
// Otherwise (a channel with Re w ≤ 0) it is fresnel_complex channel by channel.
class ConductorFresnel {
 public:
  ConductorFresnel(const Rgb& eta, const Rgb& k) : eta_(eta), k_(k) {
    for (int c = 0; c < 4; ++c) {
      const double n = eta[std::min(c, 2)], kc = k[std::min(c, 2)];
      const double e_r = n * n - kc * kc, e_i = 2.0 * n * kc;
      Lanes& l = lanes_[c / 2];
      l.n[c % 2] = n;
      l.k[c % 2] = kc;
      l.e_r[c % 2] = e_r;
      l.e_i[c % 2] = e_i;
      l.inv_e2[c % 2] = 1.0 / (e_r * e_r + e_i * e_i);
    }
  }

  Rgb operator()(double cos_i) const {
    const double c = std::min(1.0, std::abs(cos_i));
    const double sin2_i = std::max(0.0, (1.0 - c) * (1.0 + c));
    V2 F[2];
    for (int h = 0; h < 2; ++h) {
      const Lanes& l = lanes_[h];
      const V2 s = sin2_i * l.inv_e2;  // sin²θ_t = sin²θ_i/η², w = 1 − sin²θ_t
      const V2 w_r = 1.0 - s * l.e_r, w_i = s * l.e_i;
      if (!(w_r[0] > 0.0 && w_r[1] > 0.0))  // then m ≥ Re w > 0, so q > 0
        return {fresnel_complex(c, {eta_.r, k_.r}), fresnel_complex(c, {eta_.g, k_.g}),
                fresnel_complex(c, {eta_.b, k_.b})};
      const V2 m = sqrt(w_r * w_r + w_i * w_i);
      const V2 q = 2.0 * sqrt(0.5 * (m + w_r));                           // 2 Re cosθ_t
      const V2 t_r = 0.5 * q * q, t_i = w_i;                              // q cosθ_t
      const V2 a_r = (q * c) * l.n, a_i = (q * c) * l.k;                  // q η cosθ_i
      const V2 b_r = l.n * t_r - l.k * t_i, b_i = l.n * t_i + l.k * t_r;  // q η cosθ_t
      const V2 qc = q * c;                                                // q cosθ_i
      const V2 n1 = (a_r - t_r) * (a_r - t_r) + (a_i - t_i) * (a_i - t_i);
      const V2 d1 = (a_r + t_r) * (a_r + t_r) + (a_i + t_i) * (a_i + t_i);
      const V2 n2 = (qc - b_r) * (qc - b_r) + b_i * b_i;
      const V2 d2 = (qc + b_r) * (qc + b_r) + b_i * b_i;
      F[h] = 0.5 * (n1 * d2 + n2 * d1) / (d1 * d2);  // (r_∥ + r_⊥)/2
    }
    return {F[0][0], F[0][1], F[1][0]};
  }

 private:
  using V2 = double __attribute__((vector_size(16)));  // two channels: (r, g) and (b, b)
  static V2 sqrt(V2 x) { return V2{std::sqrt(x[0]), std::sqrt(x[1])}; }
  struct Lanes {
    V2 n, k, e_r, e_i, inv_e2;
  };
  Rgb eta_, k_;
  Lanes lanes_[2];
};

// Per channel: F(|cosθ_i|, eta_c + i k_c).
inline Rgb fresnel_conductor(double cos_i, const Rgb& eta, const Rgb& k) {
  return ConductorFresnel(eta, k)(cos_i);
}

}  // namespace ruleta::render
