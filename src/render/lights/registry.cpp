// The lights by name: one line each.
#include "render/lights/distant.h"
#include "render/lights/infinite.h"
#include "render/lights/light_factory.h"
#include "render/lights/point.h"

namespace ruleta::render {

const PluginRegistry<LightFactory>& light_registry() {
  static const PluginRegistry<LightFactory> registry(
      "light",
      {
          {"point", create_point_light, "isotropic point light of intensity I"},
          {"distant", create_distant_light, "directional light of radiance L from 'from' to 'to'"},
          {"infinite", create_infinite_light,
           "environment light: constant L or an equal-area image"},
      },
      {"spot", "goniometric", "projection"});
  return registry;
}

double light_scale_param(const LightContext& ctx) {
  if (const io::Param* p = ctx.params.find("power")) {
    ctx.params.get_float("power", 0.0);
    ctx.diag.not_supported(p->loc, "light: 'power' normalisation is not supported; using scale");
  }
  return ctx.params.get_float("scale", 1.0);
}

}  // namespace ruleta::render
