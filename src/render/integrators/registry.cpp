// The integrators by name: one line each.
#include <functional>
#include <stdexcept>
#include <utility>

#include "render/integrators/integrator.h"

namespace ruleta::render {

std::unique_ptr<Integrator> make_random_walk_integrator(const Scene&, const IntegratorSettings&);
std::unique_ptr<Integrator> make_path_integrator(const Scene&, const IntegratorSettings&);
std::unique_ptr<Integrator> make_light_tracer(const Scene&, const IntegratorSettings&);
std::unique_ptr<Integrator> make_bdpt_integrator(const Scene&, const IntegratorSettings&);

namespace {
using Factory = std::unique_ptr<Integrator> (*)(const Scene&, const IntegratorSettings&);
const std::pair<const char*, Factory> kIntegrators[] = {
    {"randomwalk", make_random_walk_integrator},
    {"path", make_path_integrator},
    {"lighttracer", make_light_tracer},
    {"bdpt", make_bdpt_integrator},
};
}  // namespace

std::unique_ptr<Integrator> make_integrator(const std::string& name, const Scene& scene,
                                            const IntegratorSettings& settings) {
  for (const auto& [known, factory] : kIntegrators)
    if (name == known) return factory(scene, settings);
  std::string list;
  for (const auto& [known, factory] : kIntegrators) list += (list.empty() ? "" : ", ") + std::string(known);
  throw std::invalid_argument("unknown integrator '" + name + "' (known: " + list + ")");
}

std::vector<std::string> integrator_names() {
  std::vector<std::string> names;
  for (const auto& [known, factory] : kIntegrators) names.emplace_back(known);
  return names;
}

}  // namespace ruleta::render
