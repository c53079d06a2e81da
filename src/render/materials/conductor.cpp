#include "render/materials/conductor.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "render/materials/fresnel.h"

namespace ruleta::render {

namespace {
Vec3 mirror_z(Vec3 v) { return {v.x, v.y, -v.z}; }

// A reflection pair taken to the upper side (both mirrored when ωo is below) with its half
// vector ωm = normalize(ωo + ωi); nothing where f and both densities vanish (a smooth surface,
// opposite sides, ωi = −ωo).
struct HalfVector {
  Vec3 wo, wi, wm;
};
std::optional<HalfVector> half_vector(const TrowbridgeReitz& d, Vec3 wo, Vec3 wi) {
  if (d.effectively_smooth() || !same_hemisphere(wo, wi)) return std::nullopt;
  if (wo.z < 0.0) {
    wo = mirror_z(wo);
    wi = mirror_z(wi);
  }
  const Vec3 h = wo + wi;
  const double l2 = length_squared(h);
  if (l2 == 0.0) return std::nullopt;
  return HalfVector{wo, wi, h * (1.0 / std::sqrt(l2))};
}
}  // namespace

ConductorBsdf::ConductorBsdf(Rgb eta, Rgb k, TrowbridgeReitz distribution)
    : eta_(eta), k_(k), fresnel_(eta, k), distribution_(distribution) {
  for (int c = 0; c < 3; ++c) {
    if (!(eta[c] > 0.0) || !std::isfinite(eta[c]))
      throw std::invalid_argument("conductor eta must be finite and > 0 in every channel");
    if (!(k[c] >= 0.0) || !std::isfinite(k[c]))
      throw std::invalid_argument("conductor k must be finite and >= 0 in every channel");
  }
}

// f = F D G/(4 cosθo cosθi), G = 1/(1 + Λ(ωo) + Λ(ωi)): one division.
Rgb ConductorBsdf::f(Vec3 wo_, Vec3 wi_, TransportMode) const {
  const auto hv = half_vector(distribution_, wo_, wi_);
  if (!hv) return {};
  const auto [wo, wi, wm] = *hv;
  const double lo = distribution_.lambda(wo), li = distribution_.lambda(wi);
  return fresnel_(dot(wo, wm)) * (distribution_.D(wm) / (4.0 * wo.z * wi.z * (1.0 + lo + li)));
}

namespace {
// p(ωi | ω) = D_ω(ωm)/(4 ω·ωm) = G1(ω) D(ωm)/(4 cosθ): the visible-normal density's ω·ωm
// cancels the reflection's Jacobian, so one division (ω on the upper side).
double reflection_density(Vec3 w, Vec3 wm, double D, double lambda_w) {
  if (!(dot(w, wm) > 0.0)) return 0.0;
  return D / (4.0 * (1.0 + lambda_w) * w.z);
}
}  // namespace

double ConductorBsdf::pdf_solid_angle(Vec3 wo_, Vec3 wi_, TransportMode) const {
  const auto hv = half_vector(distribution_, wo_, wi_);
  if (!hv) return 0.0;
  const auto [wo, wi, wm] = *hv;
  return reflection_density(wo, wm, distribution_.D(wm), distribution_.lambda(wo));
}

BsdfEval ConductorBsdf::evaluate(Vec3 wo_, Vec3 wi_, TransportMode) const {
  const auto hv = half_vector(distribution_, wo_, wi_);
  if (!hv) return {};
  const auto [wo, wi, wm] = *hv;
  const double D = distribution_.D(wm), lo = distribution_.lambda(wo), li = distribution_.lambda(wi);
  BsdfEval e;
  e.f = fresnel_(dot(wo, wm)) * (D / (4.0 * wo.z * wi.z * (1.0 + lo + li)));  // as in f()
  e.pdf = reflection_density(wo, wm, D, lo);
  e.pdf_reverse = reflection_density(wi, wm, D, li);
  return e;
}

std::optional<BsdfSample> ConductorBsdf::sample(Vec3 wo, double, Vec2 u, TransportMode) const {
  if (wo.z == 0.0) return std::nullopt;
  const bool below = wo.z < 0.0;
  if (below) wo = mirror_z(wo);
  BsdfSample s;
  if (distribution_.effectively_smooth()) {
    s.wi = {-wo.x, -wo.y, wo.z};
    s.weight = fresnel_(wo.z);
    s.pdf_solid_angle = 1.0;
    s.specular = true;
  } else {
    const Vec3 wm = distribution_.sample_visible(wo, u);
    const double c = dot(wo, wm);
    const Vec3 wi = reflect(wo, wm);
    if (!(wi.z > 0.0) || !(c > 0.0)) return std::nullopt;  // reflected below the horizon
    const double lo = distribution_.lambda(wo), li = distribution_.lambda(wi);
    const double pdf = reflection_density(wo, wm, distribution_.D(wm), lo);
    if (!(pdf > 0.0)) return std::nullopt;
    s.wi = wi;
    // f|cosθi|/p = F G/G1(ωo) = F (1 + Λ(ωo))/(1 + Λ(ωo) + Λ(ωi))
    s.weight = fresnel_(c) * ((1.0 + lo) / (1.0 + lo + li));
    s.pdf_solid_angle = pdf;
  }
  if (below) s.wi = mirror_z(s.wi);
  return s;
}

}  // namespace ruleta::render
