// Bidirectional path tracing (`--integrator bdpt`, Veach 1997 ch. 10; Veach & Guibas 1995).
//
// Per camera sample: a camera sub-path z_0 … (up to maxdepth + 2 vertices) and a light
// sub-path y_0 … (up to maxdepth + 1), bdpt_subpaths.h; then every strategy (s, t) with
// s + t − 2 ≤ maxdepth is evaluated (bdpt_connect.h; (1, 1) only for delta lights) and
// weighted by the balance or power heuristic over all strategies that could have made the same
// path (bdpt_mis.h). Strategies with t ≥ 2 add to the camera sample's pixel; t = 1 strategies
// are splatted. With IntegratorSettings::max_light_vertices = 1 only s = 0 and s = 1 are used
// and weighted: a path tracer with next-event estimation and MIS (the tests compare it with
// `path`).
#include <memory>

#include "render/integrators/bdpt_connect.h"
#include "render/integrators/bdpt_recorder.h"
#include "render/integrators/camera_connection.h"
#include "render/integrators/integrator.h"

namespace ruleta::render {
namespace {

thread_local bdpt::Scratch t_scratch;  // sub-paths and densities, reused sample after sample

class BdptIntegrator final : public Integrator {
 public:
  BdptIntegrator(const Scene& scene, const IntegratorSettings& s)
      : scene_(scene), s_(s), ctx_{scene_, s_, splat_margin(scene.filter)} {}

  Rgb li(const Ray&, PixelSampler&, PathStats&) const override { return {}; }

  Rgb li_with_splats(const CameraSample& cs, const Ray& ray, PixelSampler& sampler,
                     PathStats& stats, SplatBuffer& splats) const override {
    bdpt::Scratch& scratch = t_scratch;
    BsdfArena::for_this_thread().reset();  // the BSDFs of both sub-paths live until the end
    bdpt::camera_subpath(ctx_, ray, sampler, stats, scratch.camera);
    bdpt::light_subpath(ctx_, sampler, stats, scratch.light);
    const int nc = int(scratch.camera.size()), nl = int(scratch.light.size());
    const int smax = s_.max_light_vertices >= 0 ? std::min(s_.max_light_vertices, std::max(nl, 1))
                                                : std::max(nl, 1);
    Rgb L;
    for (int t = 1; t <= nc; ++t) {
      for (int s = 0; s <= smax; ++s) {
        const int depth = s + t - 2;
        if (depth < 0 || depth > s_.maxdepth) continue;
        if (s >= 2 && s > nl) break;
        const bdpt::PathVertex& pt = scratch.camera[t - 1];
        if (s == 0 && pt.at_infinity()) {
          for (const Light* inf : scene_.infinite_lights)
            add(connect(scratch, s, t, inf, sampler, stats, cs), L, splats);
          continue;
        }
        if (pt.at_infinity()) break;
        // The cheap reasons a strategy contributes nothing, tested before the call: s = 0 needs
        // an emitter at z_{t−1}; s ≥ 1 a vertex that a connection can use on either side.
        if (s == 0 ? !pt.light
                   : (!pt.connectible() || (s >= 2 && !scratch.light[s - 1].connectible())))
          continue;
        add(connect(scratch, s, t, nullptr, sampler, stats, cs), L, splats);
      }
    }
    return L;
  }

 private:
  std::optional<bdpt::Contribution> connect(bdpt::Scratch& scratch, int s, int t, const Light* inf,
                                            PixelSampler& sampler, PathStats& stats,
                                            const CameraSample& cs) const {
    return bdpt::connect(ctx_, scratch.light, s, scratch.camera, t, inf, sampler, stats, scratch,
                         s_.recorder, cs);
  }

  static void add(const std::optional<bdpt::Contribution>& c, Rgb& L, SplatBuffer& splats) {
    if (!c || !(c->weight > 0.0)) return;
    const Rgb v = c->unweighted * c->weight;
    if (c->splat)
      splats.push_back({c->raster, v});
    else
      L += v;
  }

  const Scene& scene_;
  IntegratorSettings s_;
  bdpt::Context ctx_;
};

}  // namespace

std::unique_ptr<Integrator> make_bdpt_integrator(const Scene& scene,
                                                 const IntegratorSettings& settings) {
  require_camera_importance(scene, "bdpt");
  return std::make_unique<BdptIntegrator>(scene, settings);
}

}  // namespace ruleta::render
