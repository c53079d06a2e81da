#include "render/lights/point.h"

#include "mc/warps.h"
#include "render/factory_support.h"

namespace ruleta::render {

PointLight::PointLight(Vec3 position, Rgb I, double scale)
    : PositionalLight(position), I_(checked_emission(I * scale, "point light: I·scale")) {}

std::optional<PositionalLight::DirectionSample> PointLight::sample_direction(Vec2 u) const {
  const Vec3 w = mc::square_to_uniform_sphere(u);
  return DirectionSample{w, mc::uniform_sphere_pdf_solid_angle(w)};
}

double PointLight::direction_pdf(Vec3 w) const { return mc::uniform_sphere_pdf_solid_angle(w); }

Rgb PointLight::power() const { return I_ * (4.0 * kPi); }

std::unique_ptr<Light> create_point_light(const LightContext& ctx) {
  const auto from = ctx.params.get_point3("from", {0, 0, 0});
  const Vec3 position = ctx.light_to_world.point({from[0], from[1], from[2]});
  check_traceable(position, ctx.loc, "point light: its position");
  const Rgb I = light_spectrum_param(ctx, "I", "point light");
  const double scale = light_scale_param(ctx) * light_power_factor(ctx, 4.0 * kPi);
  return std::make_unique<PointLight>(position, I, scale);
}

}  // namespace ruleta::render
