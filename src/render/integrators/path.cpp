// Path tracing: the random walk of the rendering equation with next-event estimation,
// combined with BSDF sampling by multiple importance sampling (Veach & Guibas 1995).
//
// At every vertex x with BSDF f and outgoing direction ω_o, the emitted radiance reaching x
// is estimated by two techniques — a light sample (light chosen ∝ power with pmf P(ℓ), point
// with solid-angle density p_ℓ) and the BSDF sample that continues the path (density p_f) —
// weighted by the heuristic w(p_ℓ·P(ℓ), p_f). Strategy "light" keeps only the first for
// non-specular vertices, "bsdf" only the second, "mis" both; all three are unbiased.
// Depth is counted as pbrt-v4 counts it (maxdepth 1 = direct lighting); Russian roulette on
// the throughput (scaled by η² so refraction does not bias the decision) from depth 2 on.
#include <cstdio>
#include <memory>

#include "render/integrators/integrator.h"
#include "render/integrators/interface_crossing.h"
#include "render/integrators/mis_weight.h"

namespace ruleta::render {
namespace {

class PathIntegrator final : public Integrator {
 public:
  PathIntegrator(const Scene& scene, const IntegratorSettings& s) : scene_(scene), s_(s) {}

  Rgb li(const Ray& camera_ray, PixelSampler& sampler, PathStats& stats) const override {
    Rgb L, beta(1.0);
    Ray ray = camera_ray;
    bool specular_bounce = false;
    double eta_scale = 1.0, pdf_bsdf = 0.0;
    // An estimated BSDF's MIS density (Bsdf::mis_density, the same function its light samples
    // are weighed with) of the sampled direction, computed only when emission needs it: the
    // previous vertex's BSDF and directions (pdf_bsdf is NaN until then).
    const Bsdf* previous_bsdf = nullptr;
    Vec3 previous_wo, previous_wi;
    const auto bsdf_density = [&] {
      if (std::isnan(pdf_bsdf))
        pdf_bsdf = previous_bsdf->mis_density(previous_wo, previous_wi, TransportMode::radiance);
      return pdf_bsdf;
    };
    LightSampleContext previous{};
    Ray shadow;     // the light sample's shadow ray, and
    Rgb nee_value;  // what it adds to L (before β) if unoccluded; kept out of the loop, so
                    // they are not zeroed at every vertex (set by next_event, or after the
                    // shadow ray for an estimated BSDF)
    const bool use_light = s_.strategy != Strategy::bsdf, use_bsdf = s_.strategy != Strategy::light;
    BsdfArena& arena = BsdfArena::for_this_thread();
    arena.reset();

    for (int depth = 0;; ++depth) {
      bool crossed = false;  // an interface: the continued ray is specular (interface_crossing.h)
      auto hit = next_scattering_hit(scene_, ray, stats, &crossed);
      specular_bounce = specular_bounce || crossed;
      // Emission found by the path itself: escaped rays (infinite lights) and emitters hit.
      if (!hit) {
        for (const Light* light : scene_.infinite_lights) {
          const Rgb Le = light->escaped_radiance(ray);
          if (Le.is_black()) continue;
          L += beta * Le *
               emission_weight(
                   depth, specular_bounce, use_light, use_bsdf,
                   [&] {
                     return scene_.light_sampler->pmf(*light) *
                            light->pdf_li_escaped(previous, ray.d);
                   },
                   bsdf_density);
        }
        break;
      }
      SurfaceInteraction& si = *hit;
      if (s_.trace) [[unlikely]]
        std::fprintf(
            s_.trace,
            "  path vertex %d p (%.5g, %.5g, %.5g) ng (%.3f, %.3f, %.3f) pdf_bsdf %.6g%s\n",
            depth + 1, si.p.x, si.p.y, si.p.z, si.ng.x, si.ng.y, si.ng.z,
            depth > 0 && !specular_bounce ? bsdf_density() : pdf_bsdf,
            specular_bounce ? " (specular)" : "");
      if (si.area_light) {
        const Rgb Le = si.area_light->radiance(si, si.wo);
        if (!Le.is_black())
          L += beta * Le *
               emission_weight(
                   depth, specular_bounce, use_light, use_bsdf,
                   [&] {
                     return scene_.light_sampler->pmf(*si.area_light) *
                            si.area_light->pdf_li(previous, ray.d, si);
                   },
                   bsdf_density);
      }
      if (depth == s_.maxdepth) break;

      const Bsdf& bsdf = surface_bsdf(si, arena);
      const Vec3 wo = si.shading.to_local(si.wo);
      const LightSampleContext here{si.p, si.ng, si.ns};
      LightSampleRecord nee_record;
      const bool nee = use_light && bsdf.has_smooth_part() &&
                       next_event(si, bsdf, wo, here, sampler, shadow, nee_value, nee_record);

      // Continue the walk by sampling the BSDF. It needs nothing of the light sample, so it is
      // drawn before the shadow ray is traced, where its arithmetic can overlap the light
      // sample's (measured within ±1 % of the other order by bench/render_bench); the
      // same random numbers in the same order, so the same image to the bit.
      const double u_lobe = sampler.get1d();
      const auto bs = bsdf.sample_without_pdf(wo, u_lobe, sampler.get2d(), TransportMode::radiance);
      if (nee) {
        ++stats.rays;
        ++stats.shadow_rays;
        if (!scene_.occluded(shadow)) {
          if (nee_record.deferred) nee_value = light_sample_value(bsdf, wo, nee_record);
          L += beta * nee_value;
        } else if (s_.trace) [[unlikely]] {
          std::fprintf(s_.trace, "  light sample occluded\n");
        }
      }
      if (!bs || bs->weight.is_black()) break;
      beta *= bs->weight;
      pdf_bsdf = bs->pdf_solid_angle;
      previous_bsdf = &bsdf;
      previous_wo = wo;
      previous_wi = bs->wi;
      specular_bounce = bs->specular;
      if (bs->transmission) eta_scale *= bs->eta * bs->eta;
      const Vec3 wi = si.shading.to_world(bs->wi);
      ray = si.spawn_ray(wi);
      previous = here;

      if (!survives_roulette(beta.max_component() * eta_scale, depth, s_.roulette_depth, sampler,
                             beta))
        break;
    }
    return L;
  }

 private:
  // MIS weight of emission reached by BSDF sampling.
  template <class LightPdf, class BsdfPdf>
  double emission_weight(int depth, bool specular, bool use_light, bool use_bsdf,
                         LightPdf&& light_pdf, BsdfPdf&& bsdf_pdf) const {
    if (depth == 0 || specular) return 1.0;  // no other technique could have found it
    if (!use_bsdf) return 0.0;               // the light strategy estimates it by NEE
    if (!use_light) return 1.0;
    const double pdf_bsdf = bsdf_pdf(), pdf_light = light_pdf();
    const double w = mis_weight(s_.heuristic, pdf_bsdf, pdf_light);
    if (s_.trace) [[unlikely]]
      std::fprintf(s_.trace, "  emission hit: pdf_bsdf %.6g pdf_light %.6g weight %.6g\n", pdf_bsdf,
                   pdf_light, w);
    return w;
  }

  // A light sample as next_event leaves it for light_sample_value: its direction (local), its
  // radiance over the light's density and that density, when the BSDF is estimated().
  struct LightSampleRecord {
    bool deferred = false;
    Vec3 wi;
    Rgb radiance;
    double p_light = 0.0;
    bool weighted = false;  // MIS against BSDF sampling (not a delta light)
    bool delta = false;     // a delta light (for --verbose)
    Vec3 point;             // on the light (for --verbose)
  };

  // Next-event estimation: one light chosen ∝ power, one point on it. False when it adds
  // nothing; otherwise the shadow ray, and what it adds to L (before β) if that is unoccluded
  // — in `value`, or, for an estimated() BSDF, in `record` for light_sample_value once the
  // shadow ray is found unoccluded (its f and density are random walks of their own).
  bool next_event(const SurfaceInteraction& si, const Bsdf& bsdf, Vec3 wo,
                  const LightSampleContext& here, PixelSampler& sampler, Ray& shadow, Rgb& value,
                  LightSampleRecord& record) const {
    const double u_light = sampler.get1d();
    const Vec2 u = sampler.get2d();
    const auto chosen = scene_.light_sampler->sample(u_light);
    if (!chosen) return false;
    const auto ls = chosen->light->sample_li(here, u);
    if (!ls || !(ls->pdf_solid_angle > 0.0) || ls->radiance.is_black()) return false;
    record.wi = si.shading.to_local(ls->wi);
    record.radiance = ls->radiance;
    record.p_light = chosen->pmf * ls->pdf_solid_angle;
    record.weighted = !ls->delta && s_.strategy == Strategy::mis;
    record.delta = ls->delta;
    record.point = ls->p_light;
    shadow = std::isinf(ls->distance) ? si.spawn_ray(ls->wi) : si.spawn_ray_to(ls->p_light);
    if (bsdf.estimated()) {
      if (!(record.wi.z * wo.z > 0.0)) return false;  // it reflects only
      record.deferred = true;
      if (s_.trace) [[unlikely]]
        std::fprintf(s_.trace, "  light sample: p (%.5g, %.5g, %.5g) pdf_light %.6g%s\n",
                     ls->p_light.x, ls->p_light.y, ls->p_light.z, record.p_light,
                     ls->delta ? " (delta light)" : "");
      return true;
    }
    // f and its density in one call (the BSDFs that override evaluate share D, Λ, … between
    // them; the same values as f and pdf_solid_angle).
    const BsdfEval e = bsdf.evaluate_forward(wo, record.wi, TransportMode::radiance);
    if (e.f.is_black()) return false;
    value = weighted_light_sample(e, record);
    return true;
  }

  // What an unoccluded light sample adds to L (before β) at an estimated() BSDF.
  Rgb light_sample_value(const Bsdf& bsdf, Vec3 wo, const LightSampleRecord& r) const {
    BsdfEval e;
    e.f = bsdf.f(wo, r.wi, TransportMode::radiance);
    if (e.f.is_black()) return {};
    if (r.weighted) e.pdf = bsdf.mis_density(wo, r.wi, TransportMode::radiance);
    return weighted_light_sample(e, r);
  }

  // f |cosθi| L w/p_light, w the MIS weight against BSDF sampling.
  Rgb weighted_light_sample(const BsdfEval& e, const LightSampleRecord& r) const {
    const double w_over_p =
        r.weighted ? mis_weight_over_pdf(s_.heuristic, r.p_light, e.pdf) : 1.0 / r.p_light;
    if (s_.trace && r.deferred) [[unlikely]]
      std::fprintf(s_.trace, "  light sample unoccluded: pdf_bsdf %.6g weight %.6g\n", e.pdf,
                   w_over_p * r.p_light);
    else if (s_.trace) [[unlikely]]
      std::fprintf(s_.trace,
                   "  light sample: p (%.5g, %.5g, %.5g) pdf_light %.6g pdf_bsdf %.6g weight "
                   "%.6g%s\n",
                   r.point.x, r.point.y, r.point.z, r.p_light, e.pdf, w_over_p * r.p_light,
                   r.delta ? " (delta light)" : "");
    return e.f * std::abs(r.wi.z) * r.radiance * w_over_p;
  }

  const Scene& scene_;
  IntegratorSettings s_;
};

}  // namespace

std::unique_ptr<Integrator> make_path_integrator(const Scene& scene,
                                                 const IntegratorSettings& settings) {
  return std::make_unique<PathIntegrator>(scene, settings);
}

}  // namespace ruleta::render
