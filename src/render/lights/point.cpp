#include "render/lights/point.h"

#include <cmath>
#include <stdexcept>

#include "mc/warps.h"
#include "render/factory_support.h"
#include "render/spectrum_params.h"

namespace ruleta::render {

PointLight::PointLight(Vec3 position, Rgb I, double scale) : position_(position), I_(I * scale) {
  if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z))
    throw std::invalid_argument("point light: position must be finite");
  if (!I_.is_finite() || I_.r < 0 || I_.g < 0 || I_.b < 0)
    throw std::invalid_argument("point light: I·scale must be finite and non-negative");
}

std::optional<LightLiSample> PointLight::sample_li(const LightSampleContext& ref, Vec2) const {
  const Vec3 d = position_ - ref.p;
  const double d2 = length_squared(d);
  if (!(d2 > 0.0)) return std::nullopt;
  LightLiSample ls;
  ls.distance = std::sqrt(d2);
  ls.wi = d / ls.distance;
  ls.p_light = position_;
  ls.radiance = I_ / d2;
  ls.pdf_solid_angle = 1.0;
  ls.pdf_emit_area = 1.0;
  ls.pdf_emit_direction = mc::uniform_sphere_pdf_solid_angle(-ls.wi);
  ls.delta = true;
  return ls;
}

std::optional<LightLeSample> PointLight::sample_le(Vec2, Vec2 u_direction) const {
  LightLeSample le;
  le.ray = Ray{position_, mc::square_to_uniform_sphere(u_direction), kInfinity};
  le.radiance = I_;
  le.pdf_area = 1.0;
  le.pdf_direction = mc::uniform_sphere_pdf_solid_angle(le.ray.d);
  le.delta_position = true;
  return le;
}

LightLePdf PointLight::pdf_le(const Ray& ray, Vec3) const {
  return {1.0, mc::uniform_sphere_pdf_solid_angle(ray.d)};
}

Rgb PointLight::power() const { return I_ * (4.0 * kPi); }

std::unique_ptr<Light> create_point_light(const LightContext& ctx) {
  const double scale = light_scale_param(ctx);
  const auto from = ctx.params.get_point3("from", {0, 0, 0});
  const Vec3 position = ctx.light_to_world.point({from[0], from[1], from[2]});
  check_traceable(position, ctx.loc, "point light: its position");
  const Rgb I = spectrum_param(ctx.params, "I", "point light", ctx.diag).value_or(Rgb(1.0));
  return std::make_unique<PointLight>(position, I, scale);
}

}  // namespace ruleta::render
