#include "render/scene.h"

namespace ruleta::render {

void Scene::finalize() {
  accel.commit();
  std::vector<Light*> all;
  infinite_lights.clear();
  for (std::size_t i = 0; i < lights.size(); ++i) {
    Light* l = lights[i].get();
    l->index = static_cast<int>(i);
    l->preprocess(accel.bounds_center(), accel.bounds_radius());
    if (l->is_infinite()) infinite_lights.push_back(l);
    all.push_back(l);
  }
  light_sampler.emplace(all, LightSelection::power);
  has_interfaces = false;
  for (const auto& m : materials) has_interfaces = has_interfaces || !m->has_bsdf();
}

}  // namespace ruleta::render
