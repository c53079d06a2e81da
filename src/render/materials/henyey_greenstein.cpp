#include "render/materials/henyey_greenstein.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ruleta::render {

double henyey_greenstein(double cos_scattering, double g) {
  const double g2 = g * g;
  const double d = std::max(0.0, 1.0 + g2 - 2.0 * g * cos_scattering);
  return (0.25 * kInvPi) * (1.0 - g2) / (d * std::sqrt(d));
}

namespace {
// 1 + μ and 1 − μ of the inverse CDF at u (header), each a product of positive factors.
struct CosinePair {
  double one_plus, one_minus;
};
CosinePair inverse_cdf(double u, double g) {
  const double d = 1.0 - g + 2.0 * g * u, inv_d2 = 1.0 / (d * d);
  return {2.0 * u * (1.0 + g) * (1.0 + g) * (1.0 - g + g * u) * inv_d2,
          2.0 * (1.0 - u) * (1.0 - g) * (1.0 - g) * (1.0 + g * u) * inv_d2};
}
// μ from the smaller of 1 ± μ, whose relative precision carries over to μ near that pole.
double cosine(const CosinePair& c) {
  return std::clamp(c.one_plus < c.one_minus ? c.one_plus - 1.0 : 1.0 - c.one_minus, -1.0, 1.0);
}
}  // namespace

double sample_henyey_greenstein_cosine(double u, double g) {
  const CosinePair c = inverse_cdf(u, g);
  return cosine(c);
}

HenyeyGreenstein::HenyeyGreenstein(double g) {
  if (!std::isfinite(g)) throw std::invalid_argument("Henyey-Greenstein g must be finite");
  g_ = std::clamp(g, -kMaxAbsG, kMaxAbsG);
}

double HenyeyGreenstein::p(Vec3 wo, Vec3 wi) const {
  return henyey_greenstein(std::clamp(-dot(wo, wi), -1.0, 1.0), g_);
}

Vec3 HenyeyGreenstein::sample(Vec3 wo, Vec2 u) const {
  const CosinePair c = inverse_cdf(u.x, g_);
  const double mu = cosine(c);
  const double sin_theta = std::sqrt(std::max(0.0, c.one_plus * c.one_minus));
  const double phi = 2.0 * kPi * u.y;
  const Frame frame = Frame::from_normal(-wo);  // about the forward direction
  return normalize(frame.to_world({sin_theta * std::cos(phi), sin_theta * std::sin(phi), mu}));
}

}  // namespace ruleta::render
