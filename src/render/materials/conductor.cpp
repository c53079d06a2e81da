#include "render/materials/conductor.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "render/materials/fresnel.h"
#include "render/materials/material_params.h"
#include "render/spectra/spectrum.h"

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

namespace {
// The rough lobe's terms for a pair on the upper side with half vector ωm, with 1/D = π αx αy
// (z² + …)² (no division), G = 1/(1 + Λo + Λi) and the visible-normal densities
// p(ωi | ω) = D_ω(ωm)/(4 ω·ωm) = G1(ω) D/(4 cosθ) (ω·ωm cancels the reflection's Jacobian):
//   f/F = D G/(4 cosθo cosθi) = 1/a,  a = (4/D) cosθo cosθi (1 + Λo + Λi);
//   p(ωi | ωo) = 1/b, b = (4/D)(1 + Λo) cosθo;   p(ωo | ωi) = 1/c, c = (4/D)(1 + Λi) cosθi;
// the last two from the one division 1/(b c). f(), pdf_solid_angle() and evaluate() all take
// them from here, so evaluate() equals the separate calls to the bit.
struct RoughTerms {
  double f_over_F = 0.0, pdf = 0.0, pdf_reverse = 0.0;
};
RoughTerms rough_terms(const TrowbridgeReitz& d, Vec3 wo, Vec3 wi, Vec3 wm) {
  if (!(dot(wo, wm) > 0.0) || !(dot(wi, wm) > 0.0) || !(wm.z > 0.0)) return {};
  double lo, li;
  d.lambda_pair(wo, wi, lo, li);
  const double x = 4.0 * d.inv_D(wm);
  const double a = x * wo.z * wi.z * (1.0 + lo + li), b = x * (1.0 + lo) * wo.z,
               c = x * (1.0 + li) * wi.z;
  const double inv_bc = 1.0 / (b * c);
  return {1.0 / a, c * inv_bc, b * inv_bc};
}
}  // namespace

Rgb ConductorBsdf::f(Vec3 wo_, Vec3 wi_, TransportMode) const {
  const auto hv = half_vector(distribution_, wo_, wi_);
  if (!hv) return {};
  const auto [wo, wi, wm] = *hv;
  return fresnel_(dot(wo, wm)) * rough_terms(distribution_, wo, wi, wm).f_over_F;
}

double ConductorBsdf::pdf_solid_angle(Vec3 wo_, Vec3 wi_, TransportMode) const {
  const auto hv = half_vector(distribution_, wo_, wi_);
  if (!hv) return 0.0;
  const auto [wo, wi, wm] = *hv;
  return rough_terms(distribution_, wo, wi, wm).pdf;
}

BsdfEval ConductorBsdf::evaluate(Vec3 wo_, Vec3 wi_, TransportMode) const {
  const auto hv = half_vector(distribution_, wo_, wi_);
  if (!hv) return {};
  const auto [wo, wi, wm] = *hv;
  const RoughTerms r = rough_terms(distribution_, wo, wi, wm);
  BsdfEval e;
  e.f = fresnel_(dot(wo, wm)) * r.f_over_F;
  e.pdf = r.pdf;
  e.pdf_reverse = r.pdf_reverse;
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
    // p = 1/b as in rough_terms, and f|cosθi|/p = F G/G1(ωo) = F (1 + Λo)/g with
    // g = 1 + Λo + Λi: both from the one division 1/(b g).
    double lo, li;
    distribution_.lambda_pair(wo, wi, lo, li);
    const double g = 1.0 + lo + li, b = 4.0 * distribution_.inv_D(wm) * (1.0 + lo) * wo.z;
    const double inv = 1.0 / (b * g);
    const double pdf = g * inv;
    if (!(pdf > 0.0) || !std::isfinite(pdf)) return std::nullopt;
    s.wi = wi;
    s.weight = fresnel_(c) * ((1.0 + lo) * b * inv);
    s.pdf_solid_angle = pdf;
  }
  if (below) s.wi = mirror_z(s.wi);
  return s;
}

ConductorMaterial::ConductorMaterial(Rgb eta, Rgb k, double alpha_x, double alpha_y)
    : bsdf_(eta, k, TrowbridgeReitz(alpha_x, alpha_y)) {}

Rgb conductor_k_from_reflectance(Rgb reflectance) {
  Rgb k;
  double* out[3] = {&k.r, &k.g, &k.b};
  for (int c = 0; c < 3; ++c) {
    if (std::isnan(reflectance[c]))
      throw std::invalid_argument("conductor reflectance must not be NaN");
    const double r = std::clamp(reflectance[c], 0.0, 0.9999);  // pbrt-v4: avoids k = ∞ at r = 1
    *out[c] = 2.0 * std::sqrt(r) / std::sqrt(1.0 - r);
  }
  return k;
}

ConductorMaterial ConductorMaterial::from_reflectance(Rgb reflectance, double alpha_x,
                                                      double alpha_y) {
  return ConductorMaterial(Rgb(1.0), conductor_k_from_reflectance(reflectance), alpha_x, alpha_y);
}

bool ConductorMaterial::Inputs::constant() const {
  if (!roughness.constant()) return false;
  if (reflectance) return reflectance->constant();
  return eta->constant() && k->constant();
}

ConductorBsdf ConductorMaterial::Inputs::at(const TextureEvalContext& ctx) const {
  const Roughness a = roughness.at(ctx);
  const TrowbridgeReitz d(a.alpha_x, a.alpha_y);
  if (reflectance)
    return ConductorBsdf(Rgb(1.0), conductor_k_from_reflectance(reflectance->at(ctx)), d);
  return ConductorBsdf(clamp_optical_constant(eta->evaluate(ctx), true),
                       clamp_optical_constant(k->evaluate(ctx), false), d);
}

ConductorMaterial::ConductorMaterial(Inputs inputs, const TextureFootprint* footprint)
    : bsdf_(inputs.at(constant_context())), footprint_(footprint) {
  if (!inputs.constant()) inputs_ = inputs;
}

const Bsdf& ConductorMaterial::bsdf(const SurfaceInteraction& si, BsdfArena& arena) const {
  if (!inputs_) return bsdf_;
  return arena.make<ConductorBsdf>(inputs_->at(texture_context(si, footprint_)));
}

namespace {
Rgb named_unbounded(const char* name) {
  const auto s = spectra::find_named_spectrum(name);
  if (!s) throw std::logic_error(std::string("missing named spectrum ") + name);
  return spectra::unbounded_to_rgb([&](double nm) { return s->spectrum->clamped(nm); });
}
}  // namespace

Rgb ConductorMaterial::copper_eta() {
  static const Rgb eta = named_unbounded("metal-Cu-eta");
  return eta;
}

Rgb ConductorMaterial::copper_k() {
  static const Rgb k = named_unbounded("metal-Cu-k");
  return k;
}

std::unique_ptr<Material> create_conductor_material(const MaterialContext& ctx) {
  ConductorMaterial::Inputs in;
  in.roughness = roughness_inputs(ctx);
  in.reflectance = reflectance_input(ctx, 0.9999);
  if (in.reflectance) {
    for (const char* name : {"eta", "k"})
      if (const io::Param* p = ctx.params.find(name))
        throw io::ParseError(p->loc, ctx.what +
                                         ": give either \"reflectance\" or \"eta\" and "
                                         "\"k\", not both (pbrt-v4 refuses both)");
    return std::make_unique<ConductorMaterial>(in, ctx.textures.footprint);
  }
  in.eta = conductor_spectrum_input(ctx, "eta", true, ConductorMaterial::copper_eta());
  in.k = conductor_spectrum_input(ctx, "k", false, ConductorMaterial::copper_k());
  return std::make_unique<ConductorMaterial>(in, ctx.textures.footprint);
}

}  // namespace ruleta::render
