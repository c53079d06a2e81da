// Light tracing (`--integrator lighttracer`): particles from the lights, each vertex connected
// to the pinhole camera and splatted to the film — the adjoint of the random walk.
//
// One light path per camera sample (the camera ray itself is not used): a light chosen by the
// scene's light sampler (∝ power, pmf P), an emitted ray by Light::sample_le (origin density
// p_A, direction density p_ω), throughput β₀ = L_e |cos θ₀| / (P p_A p_ω); at every surface
// vertex the BSDF is sampled in TransportMode::importance with the shading-normal correction
// (camera_connection.h). Vertex y_i (y_0 on the light) reaches the camera through
//   C = β_i f*(y_i; y_{i−1} → camera) |cos_s| · W_e cos θ_cam / d²    (visibility tested),
// a path of depth i as pbrt counts it (so i ≤ maxdepth). Splats are divided by the light paths
// per pixel (Film). Specular (delta) vertices cannot be connected: a camera that sees a point
// only through a mirror or glass gets nothing there — use bdpt or path for those. Distant and
// infinite lights emit from a far disk: their first vertex is not connected (it is not in
// the scene). Russian roulette on β_i/β₀ from depth roulette_depth on.
#include <memory>

#include "mc/russian_roulette.h"
#include "render/integrators/camera_connection.h"
#include "render/integrators/integrator.h"

namespace ruleta::render {
namespace {

class LightTracer final : public Integrator {
 public:
  LightTracer(const Scene& scene, const IntegratorSettings& s)
      : scene_(scene), s_(s), margin_(splat_margin(scene.filter)) {}

  Rgb li(const Ray&, PixelSampler&, PathStats&) const override { return {}; }

  Rgb li_with_splats(const CameraSample&, const Ray&, PixelSampler& sampler, PathStats& stats,
                     SplatBuffer& splats) const override {
    const PerspectiveCamera& camera = *scene_.camera;
    const double u_light = sampler.get1d();
    const Vec2 u_pos = sampler.get2d(), u_dir = sampler.get2d();
    const auto chosen = scene_.light_sampler->sample(u_light);
    if (!chosen) return {};
    const Light& light = *chosen->light;
    const auto le = light.sample_le(u_pos, u_dir);
    if (!le || le->radiance.is_black() || !(le->pdf_area > 0.0) || !(le->pdf_direction > 0.0)) return {};
    const double p_origin = chosen->pmf * le->pdf_area;
    const bool surface = length_squared(le->n_light) > 0.0;

    // y_0 seen by the camera (emitters in view): L_e toward the camera / (P p_A) · camera terms.
    if (!light.is_infinite() && !le->delta_direction && s_.maxdepth >= 0) {
      if (const auto c = connect_to_camera(camera, le->ray.o, margin_)) {
        Rgb Le = le->radiance;  // point lights: the same intensity every way
        double cos_light = 1.0;
        if (surface) {
          SurfaceInteraction on_light;
          on_light.p = le->ray.o;
          on_light.ng = on_light.ns = le->n_light;
          Le = light.radiance(on_light, c->wi);
          cos_light = std::abs(dot(le->n_light, c->wi));
        }
        if (!Le.is_black() && seen_by_camera(light, le->ray.o, surface, stats))
          splats.push_back({c->raster, Le * (cos_light * c->importance * c->cos_camera /
                                             (c->distance * c->distance * p_origin))});
      }
    }

    Rgb beta = le->radiance * ((surface ? std::abs(dot(le->n_light, le->ray.d)) : 1.0) / (p_origin * le->pdf_direction));
    const double beta0 = beta.max_component();
    if (!(beta0 > 0.0)) return {};
    Ray ray = le->ray;
    for (int depth = 1; depth <= s_.maxdepth; ++depth) {
      const auto hit = scene_.intersect(ray);
      ++stats.rays;
      if (!hit) break;
      const SurfaceInteraction& si = *hit;
      const Bsdf& bsdf = si.material->bsdf();
      const Vec3 wo = si.shading.to_local(si.wo);
      if (bsdf.has_smooth_part()) connect(si, bsdf, wo, beta, stats, splats);
      if (depth == s_.maxdepth) break;

      const double u_lobe = sampler.get1d();
      const auto bs = bsdf.sample(wo, u_lobe, sampler.get2d(), TransportMode::importance);
      if (!bs || bs->weight.is_black()) break;
      const Vec3 wi = si.shading.to_world(bs->wi);
      beta *= bs->weight * shading_normal_correction(si, si.wo, wi);
      if (beta.is_black()) break;
      ray = si.spawn_ray(wi);
      const double rr = beta.max_component() / beta0;
      if (depth >= s_.roulette_depth && rr < 1.0) {
        if (!mc::roulette_survives(rr, sampler.get1d())) break;
        beta *= 1.0 / rr;
      }
    }
    return {};
  }

 private:
  void connect(const SurfaceInteraction& si, const Bsdf& bsdf, Vec3 wo, const Rgb& beta, PathStats& stats,
               SplatBuffer& splats) const {
    const auto c = connect_to_camera(*scene_.camera, si.p, margin_);
    if (!c) return;
    const Vec3 wi = si.shading.to_local(c->wi);
    const Rgb f = bsdf.f(wo, wi, TransportMode::importance) *
                  (std::abs(wi.z) * shading_normal_correction(si, si.wo, c->wi));
    if (f.is_black()) return;
    ++stats.rays, ++stats.shadow_rays;
    if (scene_.occluded(si.spawn_ray_to(scene_.camera->position()))) return;
    splats.push_back({c->raster, beta * f * (c->importance * c->cos_camera / (c->distance * c->distance))});
  }

  // Whether the camera sees the emission origin p. A surface light's origin is offset to the
  // side it emits to, which need not be the camera's (two-sided lights), so the test is a ray
  // from the camera that must first hit this light at p (within the offset's scale).
  bool seen_by_camera(const Light& light, Vec3 p, bool surface, PathStats& stats) const {
    const Vec3 cam = scene_.camera->position();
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

std::unique_ptr<Integrator> make_light_tracer(const Scene& scene, const IntegratorSettings& settings) {
  return std::make_unique<LightTracer>(scene, settings);
}

}  // namespace ruleta::render
