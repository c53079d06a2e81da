// Lights by name (pbrt-v4's `LightSource "type" …`). A factory reads its parameters from the
// context; the scene builder then reports every parameter it did not read, at its location.
// Area lights (`AreaLightSource "diffuse"`) belong to shapes: shapes/shape_factory.h.
//
// Adding a light: its class and `create_<name>_light` in one file of this folder, one line in
// registry.cpp, and its test (docs/architecture.md, "Adding a plugin").
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/light.h"
#include "render/plugin_registry.h"
#include "render/transform.h"

namespace ruleta::render {

struct LightContext {
  const io::ParamSet& params;
  const io::SourceLocation& loc;  // the LightSource directive
  const Transform& light_to_world;
  const io::Diagnostics& diag;
};

using LightFactory = std::unique_ptr<Light> (*)(const LightContext&);

// point, spot, goniometric, projection, distant, infinite: every pbrt-v4 light.
const PluginRegistry<LightFactory>& light_registry();

// What every pbrt-v4 light reads besides its geometry (pbrt-v4's lights.cpp):
// - its emission colour (`name` = "I" or "L"), an illuminant spectrum (spectrum_params.h):
//   "rgb" as it is, a blackbody or named spectrum at unit luminance — pbrt-v4 divides the
//   light's spectrum by its luminance, under an RGB value only the colour space's illuminant;
//   default (1, 1, 1), the illuminant itself. Negative is an error at the parameter.
// - "scale" (default 1), any finite value ≥ 0 (an error at the parameter otherwise);
// - "power" Φ_v: when > 0 (pbrt-v4's default −1 means none), the scale is multiplied by
//   Φ_v / k_e, k_e being the power the light emits at unit scale and unit luminance
//   (light_power_factor below with the light's k_e). An "rgb" colour multiplies on top of that,
//   as in pbrt-v4: the emitted power's luminance is Φ_v · Y(rgb) — Φ_v itself for any colour
//   of luminance 1, such as the default white.
// - "illuminance" E_v (distant and infinite lights): when > 0, the scale is multiplied by
//   E_v / k_e with k_e the illuminance at unit scale (1 for a distant light, π for a constant
//   sky; infinite.h for image maps).
Rgb light_spectrum_param(const LightContext& ctx, std::string_view name, const std::string& what);
double light_scale_param(const LightContext& ctx);
// Φ_v / k_e, or 1 without a "power" > 0. k_e must be > 0 (else an error at the parameter:
// a light that emits nothing cannot be scaled to a power).
double light_power_factor(const LightContext& ctx, double k_e);
// E_v / k_e, or 1 without an "illuminance" > 0 (the same rules).
double light_illuminance_factor(const LightContext& ctx, double k_e);

}  // namespace ruleta::render
