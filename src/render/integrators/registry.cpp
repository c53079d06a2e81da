// The integrators by name: one line each.
#include <stdexcept>

#include "render/integrators/integrator.h"

namespace ruleta::render {

std::unique_ptr<Integrator> make_random_walk_integrator(const Scene&, const IntegratorSettings&);
std::unique_ptr<Integrator> make_path_integrator(const Scene&, const IntegratorSettings&);
std::unique_ptr<Integrator> make_light_tracer(const Scene&, const IntegratorSettings&);
std::unique_ptr<Integrator> make_bdpt_integrator(const Scene&, const IntegratorSettings&);

const PluginRegistry<IntegratorFactory>& integrator_registry() {
  static const PluginRegistry<IntegratorFactory> registry(
      "integrator",
      {
          {"randomwalk", make_random_walk_integrator,
           "unidirectional, BSDF sampling only (no light sampling)"},
          {"path", make_path_integrator,
           "path tracing with next-event estimation (--strategy, --heuristic)"},
          {"lighttracer", make_light_tracer,
           "light tracing: paths from the lights, connected to the camera"},
          {"lightpath", make_light_tracer, "pbrt-v4's name for lighttracer"},
          {"bdpt", make_bdpt_integrator, "bidirectional path tracing with MIS over all strategies"},
      },
      {"volpath", "simplepath", "simplevolpath", "ambientocclusion", "aov", "mlt", "sppm"});
  return registry;
}

std::unique_ptr<Integrator> make_integrator(const std::string& name, const Scene& scene,
                                            const IntegratorSettings& settings) {
  if (const auto* p = integrator_registry().find(name)) return p->create(scene, settings);
  throw std::invalid_argument(integrator_registry().unknown(name));
}

}  // namespace ruleta::render
