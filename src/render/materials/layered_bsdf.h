// Layered BSDFs (pbrt-v4's `coateddiffuse` and `coatedconductor`): a dielectric interface on
// top of a base — Lambertian or conductor — with a homogeneous slab between them, whose BSDF is
// the light transport inside the slab. It has no closed form; f, its sampling density and a
// sample are each one Monte Carlo estimate (Guo, Hašan & Zhao 2018, "Position-Free Monte Carlo
// Simulation for Arbitrary Layered BSDFs", ACM TOG 37(6); pbrt-v4's LayeredBxDF).
//
// The local frame has n = +z pointing out of the coat. The interface lies at z = thickness, the
// base at z = 0, in units of the slab's mean free path (σ_t = 1). The slab scatters with the
// single-scattering albedo `albedo` and the Henyey–Greenstein phase function of `g`; when
// albedo is 0 it only absorbs, with transmittance Tr = exp(−Δz/|cosθ|) (pbrt-v4's convention:
// a clear coat is thickness → 0, not albedo 0). Coated materials are two-sided: for ωo below
// the surface both directions are negated. Nothing is transmitted (the base is opaque).
//
// The BSDF is the sum over all paths inside the slab with at most `maxdepth` scattering events
// (at the base, in the medium, or reflections under the interface). Estimators:
//  - f(ωo, ωi): the interface's own reflection f_top(ωo, ωi) plus `nsamples` random walks
//    entering by the interface's refraction of ωo. At each scattering vertex the exit towards ωi
//    is connected through a direction v sampled by refracting ωi into the slab (pbrt-v4's "wis"),
//    combined by the power heuristic with the walk's own next direction hitting a rough
//    interface (the densities of v under both strategies, so the weights sum to 1).
//  - pdf_solid_angle(ωo, ωi): the same estimator with every BSDF value replaced by its sampling
//    density (f|cosθ| → pdf, albedo → 1, Tr → the probability of no collision): an unbiased
//    estimate of the density with which sample() returns ωi off its delta part — unlike
//    pbrt-v4's PDF(), an approximation blended with a uniform density, which sample() does not
//    follow.
//  - Spectral base colour: a coated diffuse with a constant reflectance weighs each
//    contribution that met the base k times by P_k, the RGB of the reflectance spectrum's k-th
//    power (render/spectra/albedo_spectrum.h), as pbrt-v4's spectral walk effectively does, not
//    by rgbᵏ; f and sample() are then estimates of pbrt-v4's spectral BSDF projected to RGB.
//  - sample(): one analog walk, as pbrt-v4's Sample_f: reflection at the interface, or
//    refraction and a walk through the slab until the path leaves through the interface. The
//    weight is the path's throughput Π f|cosθ|/pdf — an unbiased estimate, not f/pdf of a
//    closed form: E[weight · h(ωi)] = ∫ f(ωo, ωi) |cosθi| h(ωi) dωi for any h. `specular` is set
//    when every event was a delta (pdf_solid_angle is then the product of the events' discrete
//    probabilities). Otherwise pdf_solid_angle is pdf_solid_angle(ωo, ωi) — pbrt-v4's
//    pdfIsProportional, after which its integrator calls PDF() — at the cost of `nsamples`
//    more walks; sample_without_pdf() leaves it out. The path tracer needs neither: it weighs
//    MIS with mis_density(), a closed form (bsdf.h says why any common density is unbiased).
//    No Russian roulette in sample(): its density must be a function of ωi alone (the
//    estimators use roulette on their own weights).
//
// Determinism: each call's random numbers come from a PCG stream keyed by a hash of its
// arguments (after the two-sided flip) and `seed`, so f and pdf are functions of (ωo, ωi) and
// MIS weights computed in two places agree. f and pdf use different keys: their estimates are
// independent, as MIS with estimated densities needs (E[f̂ w(p̂)] = f E[w(p̂)] only then).
//
// Where this differs from pbrt-v4's LayeredBxDF, each for an unbiased, mutually consistent
// f / pdf / sample (the path space and the estimators' structure are pbrt-v4's):
//  - pdf_solid_angle is the estimate above, not pbrt-v4's approximation;
//  - maxdepth bounds the events of sample() as of f() (pbrt-v4's Sample_f allows one fewer);
//  - the MIS weights use the density of the exit direction v under the exit sampling, so they
//    sum to 1 (pbrt-v4 weighs with the density of ωi given v, a different quantity);
//  - a failed exit sample drops only its own term, not the walk;
//  - over a smooth interface and a smooth conductor, the paths that leave a medium vertex
//    through mirror reflections only (no further scattering) are connected analytically; the
//    walk's next-event estimation cannot reach them (pbrt-v4's f() leaves them out).
//
// The BSDFs are built per surface hit: parameters by value, no heap memory, nothing for a
// destructor to do (asserted below for the parts; for the classes as soon as ~Bsdf is not
// virtual).
#pragma once

#include <cstdint>
#include <optional>
#include <type_traits>

#include "render/bsdf.h"
#include "render/materials/conductor.h"
#include "render/materials/dielectric.h"
#include "render/materials/diffuse.h"
#include "render/materials/henyey_greenstein.h"

namespace ruleta::render {

// The slab between the interface and the base, and the estimators' budget (pbrt-v4's defaults).
struct LayerParams {
  double thickness = 0.01;  // finite, ≥ 0, in mean free paths
  Rgb albedo{0.0};          // σ_s/σ_t per channel, in [0, 1]
  double g = 0.0;           // Henyey–Greenstein asymmetry (clamped to ±0.99)
  int maxdepth = 10;        // scattering events inside the slab per path, ≥ 0
  int nsamples = 1;         // walks per f() and per pdf_solid_angle() call, ≥ 1
  std::uint64_t seed = 0;   // mixed into every call's random stream (pbrt-v4's --seed)
};

// pbrt-v4's `coateddiffuse`. Roughness is the Trowbridge–Reitz α (the factory applies
// remaproughness); the interface is smooth when max(αx, αy) < 1e−3.
struct CoatedDiffuseParams {
  Rgb reflectance{0.5};  // of the Lambertian base, in [0, 1]
  // P_0 … P_{layer.maxdepth + 1}, the colours of reflectance's spectral powers
  // (render/spectra/albedo_spectrum.h), owned by the caller; null: rgbⁿ.
  const Rgb* reflectance_powers = nullptr;
  double alpha_x = 0.0, alpha_y = 0.0;  // interface
  double eta = 1.5;                     // interface: η_coat/η_outside
  LayerParams layer;
};

// pbrt-v4's `coatedconductor`: the conductor's complex index η + i k, or its normal-incidence
// `reflectance` (then η = 1 and k = 2√r/√(1 − r), r clamped to [0, 0.9999], as the conductor
// material does).
struct CoatedConductorParams {
  double interface_alpha_x = 0.0, interface_alpha_y = 0.0;
  double interface_eta = 1.5;
  Rgb conductor_eta = ConductorMaterial::copper_eta();
  Rgb conductor_k = ConductorMaterial::copper_k();
  std::optional<Rgb> reflectance;  // when set, replaces conductor_eta and conductor_k
  double conductor_alpha_x = 0.0, conductor_alpha_y = 0.0;
  LayerParams layer;
};

// A dielectric interface over `Base` (DiffuseBsdf or ConductorBsdf) with a slab between them.
template <class Base>
class LayeredBsdf : public Bsdf {
 public:
  Rgb f(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  double pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  std::optional<BsdfSample> sample(Vec3 wo, double u_lobe, Vec2 u,
                                   TransportMode mode) const override;
  // The walk of sample() without the density walk (pdf_solid_angle NaN unless specular).
  std::optional<BsdfSample> sample_without_pdf(Vec3 wo, double u_lobe, Vec2 u,
                                               TransportMode mode) const override;
  bool estimated() const override { return !all_specular(); }
  // For MIS weights (Bsdf::mis_density), in closed form: the rough interface's own reflection
  // density plus T(ωo) times an exit lobe — cosθi/π, and for a conductor base half of it
  // replaced by the base's density between the smooth refractions of ωo and ωi (with the
  // refraction's Jacobian cosθi/(η² cosθv)), pbrt-v4's single-bounce approximation.
  double mis_density(Vec3 wo, Vec3 wi, TransportMode mode) const override;
  // f, and the density only where f is not black: each is a walk of its own.
  BsdfEval evaluate_forward(Vec3 wo, Vec3 wi, TransportMode mode) const override {
    BsdfEval e;
    e.f = f(wo, wi, mode);
    if (!e.f.is_black()) e.pdf = pdf_solid_angle(wo, wi, mode);
    return e;
  }
  // Smooth interface, specular base and no scattering in the slab: every path is a delta.
  bool is_specular() const override { return all_specular(); }

  const DielectricBsdf& coat() const { return top_; }
  const Base& base() const { return base_; }
  const LayerParams& layer() const { return layer_; }

 protected:
  // std::invalid_argument for a layer outside the ranges above.
  LayeredBsdf(const DielectricBsdf& top, const Base& base, const LayerParams& layer);

 private:
  struct Exit;
  bool all_specular() const { return top_.smooth() && base_.is_specular() && !scatters_; }
  // The two-sided flip (ωo below: both negated); false when the pair has no f or density (not
  // both above, all specular, or not finite).
  bool upper_pair(Vec3& wo, Vec3& wi) const;
  // The base the walks scatter from: base_, or a white Lambertian when powers_ is set.
  const Base& walk_base() const;
  template <bool kDensity>
  using Quantity = std::conditional_t<kDensity, double, Rgb>;

  // One call's estimate for ωo.z > 0, the walks drawing from `keys`.
  template <bool kDensity>
  Quantity<kDensity> estimate(Vec3 wo, Vec3 wi, TransportMode mode, std::uint64_t key) const;
  // The walk vertex at depth z in the slab connected to the exit (see the .cpp).
  template <bool kDensity>
  Quantity<kDensity> mirror_tails(const Exit& exit, Quantity<kDensity> up, Quantity<kDensity> down,
                                  double z, int events_left, TransportMode mode) const;

  DielectricBsdf top_;
  Base base_;
  LayerParams layer_;
  HenyeyGreenstein phase_;
  bool scatters_;  // albedo > 0 in some channel: the slab is a scattering medium

 protected:
  // The base albedo's power colours P_k (a Lambertian base only): the value walks weigh a
  // contribution that met the base k times by P_k instead of multiplying the albedo k times.
  const Rgb* powers_ = nullptr;
};

class CoatedDiffuseBsdf final : public LayeredBsdf<DiffuseBsdf> {
 public:
  explicit CoatedDiffuseBsdf(const CoatedDiffuseParams& p);
};

class CoatedConductorBsdf final : public LayeredBsdf<ConductorBsdf> {
 public:
  explicit CoatedConductorBsdf(const CoatedConductorParams& p);
};

extern template class LayeredBsdf<DiffuseBsdf>;
extern template class LayeredBsdf<ConductorBsdf>;

// Per-hit construction in an arena that never runs destructors: nothing here owns a resource.
static_assert(std::is_trivially_destructible_v<LayerParams> &&
              std::is_trivially_destructible_v<CoatedDiffuseParams> &&
              std::is_trivially_destructible_v<CoatedConductorParams> &&
              std::is_trivially_destructible_v<HenyeyGreenstein> &&
              std::is_trivially_destructible_v<TrowbridgeReitz> &&
              std::is_trivially_destructible_v<ConductorFresnel>);
// The classes add no destructor of their own; only ~Bsdf being virtual makes them
// non-trivially destructible, and this holds strictly once it is not.
static_assert(std::has_virtual_destructor_v<Bsdf> ||
              (std::is_trivially_destructible_v<CoatedDiffuseBsdf> &&
               std::is_trivially_destructible_v<CoatedConductorBsdf>));

}  // namespace ruleta::render
