// The lights by name: one line each.
#include <cmath>

#include "render/factory_support.h"
#include "render/lights/distant.h"
#include "render/lights/goniometric.h"
#include "render/lights/infinite.h"
#include "render/lights/light_factory.h"
#include "render/lights/point.h"
#include "render/lights/projection.h"
#include "render/lights/spot.h"
#include "render/spectrum_params.h"

namespace ruleta::render {

const PluginRegistry<LightFactory>& light_registry() {
  static const PluginRegistry<LightFactory> registry(
      "light",
      {
          {"point", create_point_light, "isotropic point light of intensity I"},
          {"spot", create_spot_light, "point light in a cone, smooth falloff at its edge"},
          {"goniometric", create_goniometric_light,
           "point light whose intensity is an equal-area image"},
          {"projection", create_projection_light,
           "point light projecting an image through a pinhole of field of view fov"},
          {"distant", create_distant_light, "directional light of radiance L from 'from' to 'to'"},
          {"infinite", create_infinite_light,
           "environment light: constant L or an equal-area image"},
      });
  return registry;
}

Rgb light_spectrum_param(const LightContext& ctx, std::string_view name, const std::string& what) {
  return spectrum_param(ctx.params, name, what, ctx.diag, SpectrumType::illuminant)
      .value_or(Rgb(1.0));
}

double light_scale_param(const LightContext& ctx) {
  const double scale = ctx.params.get_float("scale", 1.0);
  if (!(scale >= 0.0) || !std::isfinite(scale))
    throw io::ParseError(
        ctx.params.find("scale")->loc,
        "light: 'scale' must be finite and not negative, got " + format_number(scale));
  return scale;
}

namespace {
double target_factor(const LightContext& ctx, const char* name, double k_e) {
  const double target = ctx.params.get_float(name, -1.0);
  if (!(target > 0.0)) return 1.0;  // pbrt-v4: absent (−1), zero or negative means none
  const io::SourceLocation& loc = ctx.params.find(name)->loc;
  if (!std::isfinite(target))
    throw io::ParseError(loc, std::string("light: '") + name + "' must be finite");
  if (!(k_e > 0.0) || !std::isfinite(k_e))
    throw io::ParseError(loc, std::string("light: cannot normalise to '") + name +
                                  "': the light emits nothing at unit scale");
  return target / k_e;
}
}  // namespace

double light_power_factor(const LightContext& ctx, double k_e) {
  return target_factor(ctx, "power", k_e);
}

double light_illuminance_factor(const LightContext& ctx, double k_e) {
  return target_factor(ctx, "illuminance", k_e);
}

}  // namespace ruleta::render
