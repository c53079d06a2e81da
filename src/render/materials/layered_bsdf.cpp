#include "render/materials/layered_bsdf.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "mc/rng.h"
#include "render/materials/fresnel.h"

namespace ruleta::render {
namespace {

// What a call's random stream is keyed by besides its arguments: f, pdf and sample draw from
// unrelated streams even for the same directions.
constexpr std::uint64_t kSaltValue = 0x6c61796572656466ULL;
constexpr std::uint64_t kSaltDensity = 0x6c61796572656470ULL;
constexpr std::uint64_t kSaltSample = 0x6c61796572656473ULL;

std::uint64_t call_key(std::uint64_t seed, std::uint64_t salt, std::initializer_list<double> xs) {
  std::uint64_t h = mc::hash_combine(seed, salt);
  for (const double x : xs) h = mc::hash_combine(h, std::bit_cast<std::uint64_t>(x));
  return h;
}

mc::RandomStream stream(std::uint64_t key) {
  return mc::RandomStream(mc::RandomStream::Keys{key, mc::mix64(key ^ 0x9e3779b97f4a7c15ULL)});
}

Vec2 next2(mc::RandomStream& rng) {
  const double a = rng.uniform();
  return {a, rng.uniform()};
}

// A free path in mean free paths, Exp(1): u ∈ (0, 1), so never 0.
double free_path(mc::RandomStream& rng) { return -std::log(rng.uniform() + 0x1p-33); }

// Transmittance over a depth difference dz along w (σ_t = 1).
double transmittance(double dz, Vec3 w) { return dz == 0.0 ? 1.0 : std::exp(-std::abs(dz / w.z)); }

double power_heuristic(double a, double b) {
  if (std::isinf(a)) return 1.0;
  const double a2 = a * a, b2 = b * b;
  return a2 > 0.0 ? a2 / (a2 + b2) : 0.0;
}

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

double max_of(double x) { return x; }
double max_of(const Rgb& x) { return x.max_component(); }

// The interface sampled in one lobe only (pbrt-v4's BxDFReflTransFlags): the dielectric's
// sampling with the lobe forced (reflection, or refraction), made conditional on it.
// `probability` is the chance the unrestricted sample() takes that lobe (R or T of the sampled
// microfacet, F = F(ωo·ωm, η)); pdf and weight are conditional: pdf = D_ωo(ωm) |dωm/dωi| (the
// unrestricted density over R or T), weight = f|cosθi|/pdf = P G/G1(ωo) [/η'² for a radiance
// refraction], with G/G1(ωo) = (1 + Λ(ωo))/(1 + Λ(ωo) + Λ(ωi)). Smooth: the delta lobes, pdf 1.
struct LobeSample {
  Vec3 wi;
  double weight = 0.0, pdf = 0.0, probability = 0.0;
};

std::optional<LobeSample> sample_lobe(const DielectricBsdf& d, Vec3 wo, bool reflection, Vec2 u,
                                      TransportMode mode) {
  if (wo.z == 0.0) return std::nullopt;
  const bool entering = wo.z > 0.0;
  const double eta_rel = entering ? d.eta() : 1.0 / d.eta();  // η' of a refraction of ωo
  const double radiance_scale = mode == TransportMode::radiance ? 1.0 / (eta_rel * eta_rel) : 1.0;
  if (d.smooth()) {
    const double R = fresnel_dielectric(wo.z, d.eta());
    if (reflection) {
      if (!(R > 0.0)) return std::nullopt;
      return LobeSample{{-wo.x, -wo.y, wo.z}, R, 1.0, R};
    }
    const double T = 1.0 - R;
    if (!(T > 0.0)) return std::nullopt;
    const std::optional<Vec3> wt = refract(wo, {0.0, 0.0, entering ? 1.0 : -1.0}, eta_rel);
    if (!wt || wt->z == 0.0) return std::nullopt;
    return LobeSample{*wt, T * radiance_scale, 1.0, T};
  }
  const TrowbridgeReitz& D = d.distribution();
  const Vec3 wm = D.sample_visible(wo, u);
  const double dot_o = dot(wo, wm);
  if (!(dot_o * wo.z > 0.0)) return std::nullopt;
  const double F = fresnel_dielectric(dot_o, d.eta());
  const double P = reflection ? F : 1.0 - F;
  if (!(P > 0.0)) return std::nullopt;
  Vec3 wi;
  double jacobian;  // |dωm/dωi|
  if (reflection) {
    wi = reflect(wo, wm);
    if (!same_hemisphere(wo, wi)) return std::nullopt;
    jacobian = 1.0 / (4.0 * std::abs(dot_o));
  } else {
    const std::optional<Vec3> wt = refract(wo, dot_o > 0.0 ? wm : -wm, eta_rel);
    if (!wt || !(wt->z * wo.z < 0.0)) return std::nullopt;
    wi = *wt;
    const double dot_i = dot(wi, wm), s = dot_i + dot_o / eta_rel;
    jacobian = std::abs(dot_i) / (s * s);
  }
  if (wi.z == 0.0) return std::nullopt;
  double lambda_o, lambda_i;
  D.lambda_pair(wo, wi, lambda_o, lambda_i);
  // D_ωo(ωm) = G1(ωo) |ωo·ωm| D(ωm)/|cosθo|
  const double pdf = std::abs(dot_o) * D.D(wm) * jacobian / ((1.0 + lambda_o) * std::abs(wo.z));
  if (!(pdf > 0.0) || !std::isfinite(pdf)) return std::nullopt;
  double weight = P * (1.0 + lambda_o) / (1.0 + lambda_o + lambda_i);
  if (!reflection) weight *= radiance_scale;
  return LobeSample{wi, weight, pdf, P};
}

// Leaving a rough interface from the inner direction w (w.z > 0, travelling up) towards ωi: the
// interface's refraction f(−w, ωi) (kDensity false) or its density p(−w → ωi) (true), and the
// exit strategy's density of −w given ωi — sample_lobe's conditional density D_ωi(ωm) |dωm/dω|
// (no Fresnel factor) — from one generalized half vector (η ωi + ωo and ωi + ωo/η point the
// same way), so one D, F and Λ pair.
struct Arrival {
  double quantity = 0.0, exit_pdf = 0.0;
};

template <bool kDensity>
Arrival arrival_terms(const DielectricBsdf& d, Vec3 w, Vec3 wi, TransportMode mode) {
  const Vec3 wo = -w;  // below the interface
  Vec3 wm;
  double etap;
  if (!d.half_vector(wo, wi, wm, etap)) return {};
  const TrowbridgeReitz& D = d.distribution();
  const double dot_o = dot(wo, wm), dot_i = dot(wi, wm);
  const double Dm = D.D(wm);
  double lambda_o, lambda_i;
  D.lambda_pair(wo, wi, lambda_o, lambda_i);
  const double T = 1.0 - fresnel_dielectric(dot_o, d.eta());
  const double s = dot_i + dot_o / etap;       // from ωo: η' = 1/η
  const double s_exit = dot_o + dot_i * etap;  // from ωi: η' = η, s_exit = s η
  Arrival a;
  a.exit_pdf = std::abs(dot_i) * Dm / ((1.0 + lambda_i) * std::abs(wi.z)) * std::abs(dot_o) /
               (s_exit * s_exit);
  if constexpr (kDensity) {
    a.quantity =
        std::abs(dot_o) * Dm / ((1.0 + lambda_o) * std::abs(wo.z)) * T * std::abs(dot_i) / (s * s);
  } else {
    double f = Dm * T * std::abs(dot_i * dot_o) /
               ((1.0 + lambda_o + lambda_i) * std::abs(wo.z * wi.z) * s * s);
    if (mode == TransportMode::radiance) f /= etap * etap;
    a.quantity = f;
  }
  return a;
}

ConductorBsdf conductor_base(const CoatedConductorParams& p) {
  const TrowbridgeReitz d(p.conductor_alpha_x, p.conductor_alpha_y);
  if (p.reflectance)
    return ConductorBsdf(Rgb(1.0), conductor_k_from_reflectance(*p.reflectance), d);
  return ConductorBsdf(p.conductor_eta, p.conductor_k, d);
}

}  // namespace

// The exit towards ωi, sampled once per walk by refracting ωi into the slab (in the adjoint
// mode: the path is traced from ωo): the inner direction v (v.z > 0) that leaves towards ωi,
// its density under this sampling, and what a connection through v multiplies by —
//   value:   f_top(−v, ωi)/pdf = weight/|cosθ_v|;
//   density: p_top(−v → ωi)/pdf, the density of sample() leaving towards ωi from v; on a
//            smooth interface T(v) |dv/dωi| = T(v) cosθi/(η² cosθ_v) (Snell: η² cos dω is
//            conserved).
template <class Base>
struct LayeredBsdf<Base>::Exit {
  Vec3 v;
  double pdf = 1.0;
  Rgb value;
  double density = 0.0;
  double transmit_full = 1.0;  // the walk's `transmit` across the whole slab along v
};

template <class Base>
LayeredBsdf<Base>::LayeredBsdf(const DielectricBsdf& top, const Base& base,
                               const LayerParams& layer)
    : top_(top), base_(base), layer_(layer), phase_(layer.g), scatters_(!layer.albedo.is_black()) {
  if (!(layer.thickness >= 0.0) || !std::isfinite(layer.thickness))
    throw std::invalid_argument("layered thickness must be finite and >= 0");
  for (int c = 0; c < 3; ++c)
    if (!(layer.albedo[c] >= 0.0 && layer.albedo[c] <= 1.0))
      throw std::invalid_argument("layered albedo must lie in [0, 1] in every channel");
  if (layer.maxdepth < 0) throw std::invalid_argument("layered maxdepth must be >= 0");
  if (layer.nsamples < 1) throw std::invalid_argument("layered nsamples must be >= 1");
}

template <class Base>
bool LayeredBsdf<Base>::upper_pair(Vec3& wo, Vec3& wi) const {
  if (wo.z < 0.0) {
    wo = -wo;
    wi = -wi;
  }
  return wo.z > 0.0 && wi.z > 0.0 && !all_specular() && finite(wo) && finite(wi);
}

template <class Base>
Rgb LayeredBsdf<Base>::f(Vec3 wo, Vec3 wi, TransportMode mode) const {
  if (!upper_pair(wo, wi)) return {};
  return estimate<false>(wo, wi, mode,
                         call_key(layer_.seed, kSaltValue, {wo.x, wo.y, wo.z, wi.x, wi.y, wi.z}));
}

template <class Base>
double LayeredBsdf<Base>::pdf_solid_angle(Vec3 wo, Vec3 wi, TransportMode mode) const {
  if (!upper_pair(wo, wi)) return 0.0;
  return estimate<true>(wo, wi, mode,
                        call_key(layer_.seed, kSaltDensity, {wo.x, wo.y, wo.z, wi.x, wi.y, wi.z}));
}

// The estimators of f (kDensity false) and of sample()'s density (true): one walk structure,
// the quantities of the header's list. Per walk: enter by the interface's refraction of ωo
// (weight T-conditional: the walk continues only on that branch), sample the exit v, then
// repeat until the event budget is spent or roulette ends the walk:
//   transport   with a scattering slab, a free path decides between a medium vertex and the
//               next boundary; without, the path reaches it (value × Tr);
//   medium      connect through v (the exit strategy, MIS against the phase function), sample
//               the phase function, and if it heads up through a rough interface add its
//               arrival there (MIS against the exit strategy);
//   base        the same with the base BSDF (no exit connection from a delta base, whose arrival
//               then has weight 1);
//   interface   from below, reflect (R-conditional): leaving was connected above.
template <class Base>
template <bool kDensity>
auto LayeredBsdf<Base>::estimate(Vec3 wo, Vec3 wi, TransportMode mode, std::uint64_t key) const
    -> Quantity<kDensity> {
  using Q = Quantity<kDensity>;
  const bool rough_top = !top_.smooth(), specular_base = base_.is_specular();
  const double thickness = layer_.thickness;
  const int maxdepth = layer_.maxdepth;
  // The probability (density) or the transmittance (value) of an uncollided segment.
  const auto transmit = [&](double dz, Vec3 w) {
    return kDensity && !scatters_ ? 1.0 : transmittance(dz, w);
  };
  // Leaving through a rough interface towards ωi from the inner direction w, weighted by the
  // power heuristic against the exit strategy (`p_walk`: the density the walk drew w with).
  const auto arrival = [&](Vec3 w, double p_walk, bool weighted) -> Q {
    const Arrival a = arrival_terms<kDensity>(top_, w, wi, mode);
    const double mis = weighted ? power_heuristic(p_walk, a.exit_pdf) : 1.0;
    return Q(a.quantity * mis);
  };
  const auto exit_factor = [](const Exit& e) -> Q {
    if constexpr (kDensity)
      return e.density;
    else
      return e.value;
  };
  // With the base albedo's powers tabulated (value only), the walk scatters off a white base
  // and a contribution that met the base k times is weighed by P_k (albedo_spectrum.h).
  const Base& base = walk_base();
  const auto colour = [&](const Q& x, int k) -> Q {
    if constexpr (kDensity)
      return x;
    else
      return powers_ ? x * powers_[k] : x;
  };

  mc::RandomStream rng = stream(key);
  Q sum{};
  for (int s = 0; s < layer_.nsamples; ++s) {
    const std::optional<LobeSample> entry = sample_lobe(top_, wo, false, next2(rng), mode);
    if (!entry) continue;
    std::optional<Exit> exit;
    if (const auto x = sample_lobe(top_, wi, false, next2(rng), adjoint(mode))) {
      Exit e;
      e.v = -x->wi;
      e.pdf = x->pdf;
      e.value = Rgb(x->weight / e.v.z);
      e.transmit_full = transmit(thickness, e.v);
      if constexpr (kDensity) {
        const double eta = top_.eta();
        e.density = rough_top ? top_.pdf_solid_angle(-e.v, wi, mode) / x->pdf
                              : x->probability * wi.z / (eta * eta * e.v.z);
      }
      exit = e;
    }
    Q beta;
    if constexpr (kDensity)
      beta = entry->probability;
    else
      beta = Rgb(entry->weight);
    Vec3 w = entry->wi;
    double z = thickness;
    int events = 0, k = 0;     // k: base events so far
    double segment_tr = -1.0;  // Tr(thickness, w) when already computed for this w, else < 0
    for (int iteration = 0;; ++iteration) {
      // Russian roulette on the estimator's own weight (survivors are divided by 1 − q).
      const double throughput = max_of(colour(beta, k));
      if (iteration > 3 && throughput < 0.25) {
        const double q = 1.0 - throughput;
        if (rng.uniform() < q) break;
        beta = beta * (1.0 / (1.0 - q));
      }
      if (scatters_) {
        const double dz = free_path(rng) * std::abs(w.z);
        const double zp = w.z > 0.0 ? z + dz : z - dz;
        if (zp == z) break;
        if (zp > 0.0 && zp < thickness) {  // a medium vertex
          if (events == maxdepth) break;
          ++events;
          if (exit) {
            const double p_up = phase_.p(-w, exit->v);
            const double mis = rough_top ? power_heuristic(exit->pdf, p_up) : 1.0;
            Q up;
            if constexpr (kDensity)
              up = p_up;
            else
              up = layer_.albedo * p_up;
            sum += colour(beta * up * exit_factor(*exit), k) *
                   (transmit(thickness - zp, exit->v) * mis);
            if (!rough_top && specular_base) {
              const double p_down = phase_.p(-w, {exit->v.x, exit->v.y, -exit->v.z});
              Q down;
              if constexpr (kDensity)
                down = p_down;
              else
                down = layer_.albedo * p_down;
              sum += beta * mirror_tails<kDensity>(*exit, up, down, zp, maxdepth - events, mode);
            }
          }
          const Vec3 wn = phase_.sample(-w, next2(rng));
          if (wn.z == 0.0) break;
          if constexpr (!kDensity) beta *= layer_.albedo;
          if (rough_top && wn.z > 0.0)
            sum += colour(beta * arrival(wn, phase_.p(-w, wn), true), k) *
                   transmit(thickness - zp, wn);
          w = wn;
          z = zp;
          continue;
        }
        z = w.z > 0.0 ? thickness : 0.0;
      } else {
        z = w.z > 0.0 ? thickness : 0.0;
        if constexpr (!kDensity)
          beta *= segment_tr >= 0.0 ? segment_tr : transmittance(thickness, w);
      }
      segment_tr = -1.0;
      if (events == maxdepth) break;  // what follows is an event inside the slab either way
      ++events;
      if (w.z > 0.0) {  // under the interface
        const std::optional<LobeSample> r = sample_lobe(top_, -w, true, next2(rng), mode);
        if (!r) break;
        if constexpr (kDensity)
          beta *= r->probability;
        else
          beta *= r->weight;
        w = r->wi;
        continue;
      }
      if (!specular_base && exit) {  // at the base: connect through v
        const double p_v = base.pdf_solid_angle(-w, exit->v, mode);
        const double mis = rough_top ? power_heuristic(exit->pdf, p_v) : 1.0;
        Q vertex;
        if constexpr (kDensity)
          vertex = p_v;
        else
          vertex = base.f(-w, exit->v, mode) * exit->v.z;
        sum += colour(beta * vertex * exit_factor(*exit), k + 1) * (exit->transmit_full * mis);
      }
      const double u_lobe = rng.uniform();
      const std::optional<BsdfSample> b = base.sample(-w, u_lobe, next2(rng), mode);
      if (!b || !(b->wi.z > 0.0)) break;
      if constexpr (!kDensity) beta *= b->weight;
      ++k;
      w = b->wi;
      if (rough_top) {
        const double tr = transmit(thickness, w);
        if (!scatters_) segment_tr = tr;  // the next segment's, along the same w
        sum += colour(beta * arrival(w, b->pdf_solid_angle, !specular_base), k) * tr;
      }
    }
  }
  Q entrance;  // reflection at the interface itself (0 when it is smooth: a delta)
  if constexpr (kDensity)
    entrance = top_.pdf_solid_angle(wo, wi, mode);
  else
    entrance = top_.f(wo, wi, mode);
  return entrance + sum * (1.0 / layer_.nsamples);
}

// Over a smooth interface and a delta base, a medium vertex at depth z reaches ωi without
// further scattering along the chains of j = 1 … events_left more events:
//   j odd   down along v̄ = (v.x, v.y, −v.z), mirrored up at the base, then (j − 1)/2 round
//           trips: down · Tr(z) · C · τ · (R C τ²)^((j−1)/2);
//   j even  up along v, reflected down (R), mirrored up (C), j/2 times: up · Tr(th − z) ·
//           (R C τ²)^(j/2);
// (j = 0, straight up, is the connection itself), with τ = Tr(thickness) along v, R the
// interface's internal reflectance at v, C the base's mirror weight (value) or 1 (density).
// `up` and `down` are the vertex's quantities for v and v̄; the sum is times the exit factor.
template <class Base>
template <bool kDensity>
auto LayeredBsdf<Base>::mirror_tails(const Exit& exit, Quantity<kDensity> up,
                                     Quantity<kDensity> down, double z, int events_left,
                                     TransportMode mode) const -> Quantity<kDensity> {
  using Q = Quantity<kDensity>;
  if (events_left <= 0) return Q{};
  const Vec3 v = exit.v;
  const double tau = transmittance(layer_.thickness, v);
  const double a = transmittance(layer_.thickness - z, v), b = transmittance(z, v);
  const double R = fresnel_dielectric(-v.z, top_.eta());
  Q C, factor;
  if constexpr (kDensity) {
    C = 1.0;
    factor = exit.density;
  } else {
    const std::optional<BsdfSample> m = base_.sample({-v.x, -v.y, v.z}, 0.5, {0.5, 0.5}, mode);
    if (!m) return Q{};
    C = m->weight;
    factor = exit.value;
  }
  const Q rho = C * (R * tau * tau);
  Q total{}, power;  // power: (R C τ²)^k
  if constexpr (kDensity)
    power = 1.0;
  else
    power = Rgb(1.0);
  for (int j = 1; j <= events_left; ++j) {
    if (j % 2 == 1) {
      total += down * C * power * (b * tau);
    } else {
      power = power * rho;
      total += up * power * a;
    }
  }
  return total * factor;
}

template <class Base>
double LayeredBsdf<Base>::mis_density(Vec3 wo, Vec3 wi, TransportMode mode) const {
  if (!upper_pair(wo, wi)) return 0.0;
  const double eta = top_.eta();
  double p = top_.smooth() ? 0.0 : top_.pdf_solid_angle(wo, wi, mode);
  double exit = wi.z * (1.0 / kPi);
  if constexpr (std::is_same_v<Base, ConductorBsdf>) {
    const std::optional<Vec3> vo = refract(wo, {0.0, 0.0, 1.0}, eta);
    const std::optional<Vec3> vi = refract(wi, {0.0, 0.0, 1.0}, eta);
    if (vo && vi && vi->z < 0.0)
      exit =
          0.5 * exit + 0.5 * base_.pdf_solid_angle(-*vo, -*vi, mode) * wi.z / (eta * eta * -vi->z);
  }
  p += (1.0 - fresnel_dielectric(wo.z, eta)) * exit;
  return p;
}

template <class Base>
std::optional<BsdfSample> LayeredBsdf<Base>::sample(Vec3 wo, double u_lobe, Vec2 u,
                                                    TransportMode mode) const {
  std::optional<BsdfSample> s = sample_without_pdf(wo, u_lobe, u, mode);
  if (s && !s->specular) s->pdf_solid_angle = pdf_solid_angle(wo, s->wi, mode);
  return s;
}

template <class Base>
std::optional<BsdfSample> LayeredBsdf<Base>::sample_without_pdf(Vec3 wo, double u_lobe, Vec2 u,
                                                                TransportMode mode) const {
  if (!(wo.z != 0.0) || !finite(wo)) return std::nullopt;
  const bool flip = wo.z < 0.0;
  const Vec3 w0 = flip ? -wo : wo;
  // The interface's samples carry no density unless specular (sample_weight_only): a rough
  // vertex makes the whole path's density NaN, which sample() replaces by the estimate.
  const std::optional<BsdfSample> s = top_.sample_weight_only(w0, u_lobe, u, mode);
  if (!s || s->wi.z == 0.0 || s->pdf_solid_angle <= 0.0) return std::nullopt;
  BsdfSample out = *s;
  if (s->transmission) {  // the walk through the slab, to the path's exit
    mc::RandomStream rng =
        stream(call_key(layer_.seed, kSaltSample, {w0.x, w0.y, w0.z, u_lobe, u.x, u.y}));
    const double thickness = layer_.thickness;
    Vec3 w = s->wi;
    double z = thickness;
    int events = 0, k = 0;  // k: base events
    for (;;) {
      if (scatters_) {
        const double dz = free_path(rng) * std::abs(w.z);
        const double zp = w.z > 0.0 ? z + dz : z - dz;
        if (zp == z) return std::nullopt;
        if (zp > 0.0 && zp < thickness) {
          if (events == layer_.maxdepth) return std::nullopt;
          ++events;
          w = phase_.sample(-w, next2(rng));
          if (w.z == 0.0) return std::nullopt;
          out.weight *= layer_.albedo;
          out.specular = false;
          z = zp;
          continue;
        }
        z = w.z > 0.0 ? thickness : 0.0;
      } else {
        out.weight *= transmittance(thickness, w);
      }
      const double ul = rng.uniform();
      const Vec2 u2 = next2(rng);
      const std::optional<BsdfSample> e = w.z > 0.0 ? top_.sample_weight_only(-w, ul, u2, mode)
                                                    : walk_base().sample(-w, ul, u2, mode);
      if (w.z < 0.0) ++k;
      if (!e || e->pdf_solid_angle <= 0.0 || e->wi.z == 0.0) return std::nullopt;
      out.weight *= e->weight;
      out.pdf_solid_angle *= e->pdf_solid_angle;
      out.specular = out.specular && e->specular;
      w = e->wi;
      if (e->transmission) {
        if (w.z > 0.0) break;  // left through the interface
        return std::nullopt;   // a base that transmits: not a coated material
      }
      if (events == layer_.maxdepth) return std::nullopt;
      ++events;
    }
    if (powers_) out.weight *= powers_[k];
    out.wi = w;
    out.transmission = false;
    out.eta = 1.0;
  }
  if (flip) out.wi = -out.wi;
  if (!out.specular) out.pdf_solid_angle = std::numeric_limits<double>::quiet_NaN();
  return out;
}

template <class Base>
const Base& LayeredBsdf<Base>::walk_base() const {
  if constexpr (std::is_same_v<Base, DiffuseBsdf>) {
    static const DiffuseBsdf white(Rgb(1.0));
    if (powers_) return white;
  }
  return base_;
}

template class LayeredBsdf<DiffuseBsdf>;
template class LayeredBsdf<ConductorBsdf>;

CoatedDiffuseBsdf::CoatedDiffuseBsdf(const CoatedDiffuseParams& p)
    : LayeredBsdf(DielectricBsdf(p.eta, TrowbridgeReitz(p.alpha_x, p.alpha_y)),
                  DiffuseBsdf(p.reflectance), p.layer) {
  powers_ = p.reflectance_powers;
}

CoatedConductorBsdf::CoatedConductorBsdf(const CoatedConductorParams& p)
    : LayeredBsdf(DielectricBsdf(p.interface_eta,
                                 TrowbridgeReitz(p.interface_alpha_x, p.interface_alpha_y)),
                  conductor_base(p), p.layer) {}

}  // namespace ruleta::render
