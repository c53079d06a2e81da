// BSDF interface: a sampling technique over directions, with its pdf beside it.
//
// Everything is in the local shading frame (n = +z): wo points away from the surface toward
// the viewer (or the previous vertex), wi toward the light (or the next vertex). Both may lie
// on either side (z < 0 is the back); a BSDF is responsible for its own two-sidedness.
//   f(wo, wi)            the BSDF value (no cosine), per steradian
//   pdf_solid_angle      the density sample() draws wi with, per steradian — exactly that one,
//                        or MIS weights are wrong (tested by chi-square in tests/render)
//   sample               wi ~ pdf, returning weight = f·|cosθ_i|/pdf; a specular (delta) lobe
//                        returns pdf = the discrete probability of choosing it and weight =
//                        its throughput, with `specular` set.
// TransportMode: radiance (paths from the camera) or importance (paths from lights). They
// differ only for refraction: radiance is scaled by 1/η² across an interface, importance is
// not (Veach 1997, §5.2); the adjoint BSDF of light tracing is f*(wo, wi) = f(wi, wo).
#pragma once

#include <optional>

#include "render/geometry.h"
#include "render/spectrum.h"

namespace ruleta::render {

enum class TransportMode { radiance, importance };

// weight first: the path loop reads (r, g) with one 16-byte load, which the store buffer can
// forward only when the callee's 16-byte store covered the same bytes (docs/rendering.md).
struct BsdfSample {
  Rgb weight;                    // f·|cos θ_i| / pdf
  Vec3 wi;                       // local frame
  double pdf_solid_angle = 0.0;  // of wi (discrete probability for a specular lobe)
  bool specular = false;         // a delta lobe: no MIS with light sampling
  bool transmission = false;     // wi on the other side of the surface
  double eta = 1.0;              // relative index η_t/η_i of a refraction (1 otherwise)
};

// The other direction of transport: the mode in which wo is sampled from wi.
constexpr TransportMode adjoint(TransportMode m) {
  return m == TransportMode::radiance ? TransportMode::importance : TransportMode::radiance;
}

// What a bidirectional connection needs at a vertex, from one call (Mitsuba's eval_pdf, plus
// the reverse density): f(wo, wi), the density of wi sampled from wo, and of wo from wi.
struct BsdfEval {
  Rgb f;                     // f(wo, wi, mode)
  double pdf = 0.0;          // pdf_solid_angle(wo, wi, mode)
  double pdf_reverse = 0.0;  // pdf_solid_angle(wi, wo, adjoint(mode))
};

class Bsdf {
 public:
  virtual ~Bsdf() = default;
  // f and both densities; a BSDF may override this when they share work (exactly the three
  // values of the separate calls: tests/render/bsdf_evaluate_test.cpp).
  virtual BsdfEval evaluate(Vec3 wo, Vec3 wi, TransportMode mode) const {
    return {f(wo, wi, mode), pdf_solid_angle(wo, wi, mode), pdf_solid_angle(wi, wo, adjoint(mode))};
  }
  // f and the density of wi sampled from wo, without the reverse density (what a path tracer's
  // light sample needs): pdf_reverse is unspecified. A BSDF whose reverse density costs work of
  // its own (a Monte Carlo estimate) overrides this; the values are those of f and
  // pdf_solid_angle.
  virtual BsdfEval evaluate_forward(Vec3 wo, Vec3 wi, TransportMode mode) const {
    return evaluate(wo, wi, mode);
  }
  // f(wo, wi), 0 for a purely specular BSDF.
  virtual Rgb f(Vec3 wo, Vec3 wi, TransportMode mode) const = 0;
  virtual double pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode mode) const = 0;
  // u_lobe chooses between lobes (reflection/refraction); u the direction within a lobe.
  virtual std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u,
                                           TransportMode mode) const = 0;
  // True when f and pdf_solid_angle are Monte Carlo estimates costing a random walk each
  // (layered BSDFs): a caller evaluates them only where they matter — after its shadow ray is
  // found unoccluded, the density only when the sampled ray finds emission. Such a BSDF
  // reflects only: f is 0 when wo and wi lie on opposite sides.
  virtual bool estimated() const { return false; }
  // A density for MIS weights. Weights w_t = h(p̃_t)/Σ h(p̃_s) built from any functions
  // p̃_t ≥ 0 sum to 1 and stay unbiased when every technique's weight is computed from the same
  // p̃ (Veach 1997, §9.2.2): the true density is the best p̃, not a requirement. Default:
  // pdf_solid_angle. An estimated() BSDF returns a closed-form approximation of its density, so
  // that MIS costs no random walk (pdf_solid_angle stays the unbiased estimate of sample()'s
  // density).
  virtual double mis_density(Vec3 wo, Vec3 wi, TransportMode mode) const {
    return pdf_solid_angle(wo, wi, mode);
  }
  // sample() that may leave the density of a non-specular sample to the caller: for an
  // estimated() BSDF, pdf_solid_angle is then NaN and pdf_solid_angle(wo, wi, mode) gives it
  // (the value sample() would have returned). Any other BSDF returns sample().
  virtual std::optional<BsdfSample> sample_without_pdf(Vec3 wo, double u_lobe, Vec2 u,
                                                       TransportMode mode) const {
    return sample(wo, u_lobe, u, mode);
  }
  // True when every lobe is a delta: f and pdf are 0 for any given pair of directions.
  virtual bool is_specular() const { return false; }
  // True when the BSDF has a non-delta (evaluable) part: next-event estimation is useful.
  virtual bool has_smooth_part() const { return !is_specular(); }
};

}  // namespace ruleta::render
