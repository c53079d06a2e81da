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
  if (length_squared(h) == 0.0) return std::nullopt;
  return HalfVector{wo, wi, normalize(h)};
}
}  // namespace

ConductorBsdf::ConductorBsdf(Rgb eta, Rgb k, TrowbridgeReitz distribution)
    : eta_(eta), k_(k), distribution_(distribution) {
  for (int c = 0; c < 3; ++c) {
    if (!(eta[c] > 0.0) || !std::isfinite(eta[c]))
      throw std::invalid_argument("conductor eta must be finite and > 0 in every channel");
    if (!(k[c] >= 0.0) || !std::isfinite(k[c]))
      throw std::invalid_argument("conductor k must be finite and >= 0 in every channel");
  }
}

Rgb ConductorBsdf::f(Vec3 wo_, Vec3 wi_, TransportMode) const {
  const auto hv = half_vector(distribution_, wo_, wi_);
  if (!hv) return {};
  const auto [wo, wi, wm] = *hv;
  const Rgb F = fresnel_conductor(dot(wo, wm), eta_, k_);
  return F * (distribution_.D(wm) * distribution_.G(wo, wi) / (4.0 * wo.z * wi.z));
}

double ConductorBsdf::pdf_solid_angle(Vec3 wo_, Vec3 wi_, TransportMode) const {
  const auto hv = half_vector(distribution_, wo_, wi_);
  if (!hv) return 0.0;
  const auto [wo, wi, wm] = *hv;
  const double c = dot(wo, wm);
  if (!(c > 0.0)) return 0.0;
  return distribution_.pdf_visible(wo, wm) / (4.0 * c);
}

BsdfEval ConductorBsdf::evaluate(Vec3 wo_, Vec3 wi_, TransportMode) const {
  const auto hv = half_vector(distribution_, wo_, wi_);
  if (!hv) return {};
  const auto [wo, wi, wm] = *hv;
  const double D = distribution_.D(wm), lo = distribution_.lambda(wo), li = distribution_.lambda(wi);
  BsdfEval e;
  // f as in f(): F · D G / (4 cosθo cosθi), G = 1/(1 + Λ(ωo) + Λ(ωi)).
  e.f = fresnel_conductor(dot(wo, wm), eta_, k_) * (D * (1.0 / (1.0 + lo + li)) / (4.0 * wo.z * wi.z));
  // Each density as in pdf_solid_angle(): D_ω(ωm)/(4 ω·ωm).
  auto density = [&](Vec3 w, double lambda_w) {
    const double c = dot(w, wm);
    if (!(c > 0.0)) return 0.0;
    return TrowbridgeReitz::pdf_visible(w, wm, D, lambda_w) / (4.0 * c);
  };
  e.pdf = density(wo, lo);
  e.pdf_reverse = density(wi, li);
  return e;
}

std::optional<BsdfSample> ConductorBsdf::sample(Vec3 wo, double, Vec2 u, TransportMode) const {
  if (wo.z == 0.0) return std::nullopt;
  const bool below = wo.z < 0.0;
  if (below) wo = mirror_z(wo);
  BsdfSample s;
  if (distribution_.effectively_smooth()) {
    s.wi = {-wo.x, -wo.y, wo.z};
    s.weight = fresnel_conductor(wo.z, eta_, k_);
    s.pdf_solid_angle = 1.0;
    s.specular = true;
  } else {
    const Vec3 wm = distribution_.sample_visible(wo, u);
    const double c = dot(wo, wm);
    const Vec3 wi = reflect(wo, wm);
    if (!(wi.z > 0.0) || !(c > 0.0)) return std::nullopt;  // reflected below the horizon
    const double pdf = distribution_.pdf_visible(wo, wm) / (4.0 * c);
    if (!(pdf > 0.0)) return std::nullopt;
    s.wi = wi;
    // f|cosθi|/p = D G F/(4 cosθo) · 4(ωo·ωm) cosθo/(G1(ωo)(ωo·ωm) D) = F G/G1(ωo)
    s.weight = fresnel_conductor(c, eta_, k_) *
               (distribution_.G(wo, wi) / distribution_.G1(wo));
    s.pdf_solid_angle = pdf;
  }
  if (below) s.wi = mirror_z(s.wi);
  return s;
}

}  // namespace ruleta::render
