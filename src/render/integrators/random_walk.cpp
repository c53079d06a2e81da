// The random walk: the plainest estimator of the rendering equation — the Neumann series
// sampled term by term. From the camera ray, each step samples the BSDF (ω_i ~ p_f) and
// multiplies the throughput by f·|cosθ|/p_f; emitted radiance is counted only when the walk
// happens to hit an emitter (or escapes to an infinite light). No light sampling, no MIS;
// Russian roulette on the throughput keeps it finite. Small lights make it noisy: that is
// what next-event estimation (path.cpp) is for. It is the cross-check of the path tracer.
#include <memory>

#include "render/integrators/integrator.h"
#include "render/integrators/interface_crossing.h"

namespace ruleta::render {
namespace {

class RandomWalkIntegrator final : public Integrator {
 public:
  RandomWalkIntegrator(const Scene& scene, const IntegratorSettings& s) : scene_(scene), s_(s) {}

  Rgb li(const Ray& camera_ray, PixelSampler& sampler, PathStats& stats) const override {
    Rgb L, beta(1.0);
    Ray ray = camera_ray;
    BsdfArena& arena = BsdfArena::for_this_thread();
    arena.reset();
    for (int depth = 0;; ++depth) {
      auto hit = next_scattering_hit(scene_, ray, stats);  // interfaces crossed, no bounce
      if (!hit) {
        for (const Light* light : scene_.infinite_lights) L += beta * light->escaped_radiance(ray);
        break;
      }
      if (hit->area_light) L += beta * hit->area_light->radiance(*hit, hit->wo);
      if (depth == s_.maxdepth) break;
      const Bsdf& bsdf = surface_bsdf(*hit, arena);  // may perturb hit's shading frame
      const Vec3 wo = hit->shading.to_local(hit->wo);
      const double u_lobe = sampler.get1d();
      const auto bs = bsdf.sample(wo, u_lobe, sampler.get2d(), TransportMode::radiance);
      if (!bs || bs->weight.is_black()) break;
      beta *= bs->weight;
      ray = hit->spawn_ray(hit->shading.to_world(bs->wi));
      // Survival P = min(1, max throughput): the weight stays ≤ 1 per channel's maximum.
      if (!survives_roulette(beta.max_component(), depth, s_.roulette_depth, sampler, beta)) break;
    }
    return L;
  }

 private:
  const Scene& scene_;
  IntegratorSettings s_;
};

}  // namespace

std::unique_ptr<Integrator> make_random_walk_integrator(const Scene& scene,
                                                        const IntegratorSettings& settings) {
  return std::make_unique<RandomWalkIntegrator>(scene, settings);
}

}  // namespace ruleta::render
