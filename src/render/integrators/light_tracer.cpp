// Light tracing (`--integrator lighttracer`): particles from the lights, each vertex connected
// to the camera and splatted to the film — the adjoint of the random walk.
//
// One light path per camera sample (the camera ray itself is not used): a light chosen by the
// scene's light sampler (∝ power, pmf P), an emitted ray by Light::sample_le (origin density
// p_A, direction density p_ω), throughput β₀ = L_e |cos θ₀| / (P p_A p_ω); at every surface
// vertex the BSDF is sampled in TransportMode::importance with the shading-normal correction
// (camera_connection.h). Vertex y_i (y_0 on the light) reaches the camera through
//   C = β_i f*(y_i; y_{i−1} → camera) |cos_s| · W_e cos θ_cam / d²    (visibility tested),
// a path of depth i as pbrt counts it (so i ≤ maxdepth); with a thin lens each connection
// goes to a lens point of its own, chosen uniformly (density 1/L, so W_e/p_lens = 1/(A cos⁴θ):
// camera_connection.h). Splats are divided by the light paths
// per pixel (Film). Specular (delta) vertices cannot be connected: a camera that sees a point
// only through a mirror or glass gets nothing there — use bdpt or path for those. Distant and
// infinite lights emit from a far disk: their first vertex is not connected (it is not in
// the scene). Russian roulette on β_i/β₀ from depth roulette_depth on.
//
// Recording (IntegratorSettings::recorder: --write-strategies, --verbose): every splat of
// vertex y_{s−1} is BDPT's strategy (s, t = 1) — s = 1 the light seen directly, s = 2 after one
// bounce, … — with weight 1 (light tracing is one unweighted strategy per path length), its
// value as the unweighted contribution, and the path y_0 … y_{s−1}, camera (no MIS densities:
// StrategyRecord::mis is null). The path is kept only when a recorder is set: li_with_splats
// dispatches to trace<true> or trace<false>, so the plain render runs the code without it.
#include <memory>
#include <optional>
#include <vector>

#include "render/integrators/bdpt_recorder.h"
#include "render/integrators/bdpt_vertex.h"
#include "render/integrators/camera_connection.h"
#include "render/integrators/integrator.h"
#include "render/integrators/interface_crossing.h"

namespace ruleta::render {
namespace {

thread_local std::vector<bdpt::PathVertex>
    t_path;  // recording: y_0 … of the light path being traced

class LightTracer final : public Integrator {
 public:
  LightTracer(const Scene& scene, const IntegratorSettings& s)
      : scene_(scene), s_(s), margin_(splat_margin(scene.filter)) {}

  Rgb li(const Ray&, PixelSampler&, PathStats&) const override { return {}; }

  Rgb li_with_splats(const CameraSample& cs, const Ray&, PixelSampler& sampler, PathStats& stats,
                     SplatBuffer& splats) const override {
    if (s_.recorder)
      trace<true>(cs, sampler, stats, splats);
    else
      trace<false>(cs, sampler, stats, splats);
    return {};
  }

 private:
  template <bool kRecord>
  void trace(const CameraSample& cs, PixelSampler& sampler, PathStats& stats,
             SplatBuffer& splats) const {
    BsdfArena& arena = BsdfArena::for_this_thread();  // the path's BSDFs, until the next sample
    arena.reset();
    const Camera& camera = *scene_.camera;
    const double u_light = sampler.get1d();
    const Vec2 u_pos = sampler.get2d(), u_dir = sampler.get2d();
    const auto chosen = scene_.light_sampler->sample(u_light);
    if (!chosen) return;
    const Light& light = *chosen->light;
    const auto le = light.sample_le(u_pos, u_dir);
    if (!le || le->radiance.is_black() || !(le->pdf_area > 0.0) || !(le->pdf_direction > 0.0))
      return;
    const double p_origin = chosen->pmf * le->pdf_area;
    const bool surface = length_squared(le->n_light) > 0.0;
    if constexpr (kRecord) start_path(light, *le, p_origin);

    // y_0 seen by the camera (emitters in view): L_e toward the camera / (P p_A) · camera terms.
    if (!light.is_infinite() && !le->delta_direction && s_.maxdepth >= 0) {
      if (const auto c =
              connect_to_camera(camera, le->ray.o, lens_sample(camera, sampler), margin_)) {
        Rgb Le = le->radiance;  // point lights: the same intensity every way
        double cos_light = 1.0;
        if (surface) {
          SurfaceInteraction on_light;
          on_light.p = le->ray.o;
          on_light.ng = on_light.ns = le->n_light;
          Le = light.radiance(on_light, c->wi);
          cos_light = std::abs(dot(le->n_light, c->wi));
        }
        if (!Le.is_black() && seen_by_camera(light, le->ray.o, surface, c->p_lens, stats)) {
          splats.push_back({c->raster, Le * (cos_light * c->importance * c->cos_camera /
                                             (c->distance * c->distance * p_origin))});
          if constexpr (kRecord) record(cs, splats.back(), c->p_lens);
        }
      }
    }

    Rgb beta = le->radiance * ((surface ? std::abs(dot(le->n_light, le->ray.d)) : 1.0) /
                               (p_origin * le->pdf_direction));
    const double beta0 = beta.max_component();
    if (!(beta0 > 0.0)) return;
    Ray ray = le->ray;
    for (int depth = 1; depth <= s_.maxdepth; ++depth) {
      auto hit = next_scattering_hit(scene_, ray, stats);  // interfaces crossed, no bounce
      if (!hit) break;
      SurfaceInteraction& si = *hit;
      const Bsdf& bsdf = surface_bsdf(si, arena);
      const Vec3 wo = si.shading.to_local(si.wo);
      if constexpr (kRecord) add_vertex(si, bsdf, beta);
      if (bsdf.has_smooth_part()) {
        if (const auto p_lens = connect(si, bsdf, wo, beta, sampler, stats, splats)) {
          if constexpr (kRecord) record(cs, splats.back(), *p_lens);
        }
      }
      if (depth == s_.maxdepth) break;

      const double u_lobe = sampler.get1d();
      const auto bs = bsdf.sample(wo, u_lobe, sampler.get2d(), TransportMode::importance);
      if (!bs || bs->weight.is_black()) break;
      const Vec3 wi = si.shading.to_world(bs->wi);
      beta *= bs->weight * shading_normal_correction(si, si.wo, wi);
      if (beta.is_black()) break;
      ray = si.spawn_ray(wi);
      if (!survives_roulette(beta.max_component() / beta0, depth, s_.roulette_depth, sampler, beta))
        break;
    }
  }

  // Appends the splat of the connection of surface vertex si to the camera and returns the lens
  // point it reached; nullopt if there is none.
  std::optional<Vec3> connect(const SurfaceInteraction& si, const Bsdf& bsdf, Vec3 wo,
                              const Rgb& beta, PixelSampler& sampler, PathStats& stats,
                              SplatBuffer& splats) const {
    const Camera& camera = *scene_.camera;
    const auto c = connect_to_camera(camera, si.p, lens_sample(camera, sampler), margin_);
    if (!c) return std::nullopt;
    const Vec3 wi = si.shading.to_local(c->wi);
    const Rgb f = bsdf.f(wo, wi, TransportMode::importance) *
                  (std::abs(wi.z) * shading_normal_correction(si, si.wo, c->wi));
    if (f.is_black()) return std::nullopt;
    ++stats.rays, ++stats.shadow_rays;
    if (scene_.occluded(si.spawn_ray_to(c->p_lens))) return std::nullopt;
    splats.push_back(
        {c->raster, beta * f * (c->importance * c->cos_camera / (c->distance * c->distance))});
    return c->p_lens;
  }

  // Recording only (kRecord): y_0 on the light, then each surface vertex, then per splat the
  // strategy (s, 1) with the camera vertex appended.
  static void start_path(const Light& light, const LightLeSample& le, double p_origin) {
    std::vector<bdpt::PathVertex>& path = t_path;
    path.clear();
    bdpt::PathVertex& y0 = path.emplace_back();
    y0.kind = bdpt::VertexKind::light;
    y0.light = &light;
    y0.si.p = le.ray.o;
    y0.si.ng = y0.si.ns = le.n_light;
    y0.delta_light = le.delta_position || le.delta_direction;
    y0.infinite =
        light.is_infinite() || le.delta_direction;  // infinite or distant: origin on the far disk
    y0.w = -le.ray.d;
    y0.beta = le.radiance / p_origin;
    y0.pdf_fwd = p_origin;
  }

  static void add_vertex(const SurfaceInteraction& si, const Bsdf& bsdf, const Rgb& beta) {
    bdpt::PathVertex& v = t_path.emplace_back();
    v.kind = bdpt::VertexKind::surface;
    v.si = si;
    v.set_bsdf(&bsdf);
    v.light = si.area_light;
    v.beta = beta;
  }

  void record(const CameraSample& cs, const Splat& splat, Vec3 p_lens) const {
    std::vector<bdpt::PathVertex>& path = t_path;
    StrategyRecord r;
    r.s = int(path.size());
    r.t = 1;
    bdpt::PathVertex& camera = path.emplace_back();
    camera.kind = bdpt::VertexKind::camera;
    camera.si.p = p_lens;
    r.sample = cs;
    r.splat = true;
    r.raster = splat.raster;
    r.unweighted = splat.value;
    r.weight = 1.0;
    r.path = path;  // r.mis stays null: no MIS densities
    s_.recorder->record(r);
    path.pop_back();
  }

  // Whether the lens point `cam` sees the emission origin p. A surface light's origin is offset
  // to the side it emits to, which need not be the camera's (two-sided lights), so the test is a
  // ray from the camera that must first hit this light at p (within the offset's scale).
  bool seen_by_camera(const Light& light, Vec3 p, bool surface, Vec3 cam, PathStats& stats) const {
    ++stats.rays, ++stats.shadow_rays;
    if (!surface) return !scene_.occluded(Ray{p, cam - p, 1.0 - 1e-6});
    const auto hit = scene_.intersect(Ray{cam, normalize(p - cam), kInfinity});
    if (!hit || hit->area_light != &light) return false;
    return length(hit->p - p) <= 1e-4 * std::max(1.0, length(p - cam));
  }

  const Scene& scene_;
  IntegratorSettings s_;
  Vec2 margin_;
};

}  // namespace

std::unique_ptr<Integrator> make_light_tracer(const Scene& scene,
                                              const IntegratorSettings& settings) {
  require_camera_importance(scene, "lighttracer");
  return std::make_unique<LightTracer>(scene, settings);
}

}  // namespace ruleta::render
