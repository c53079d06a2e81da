#include "render/lights/distant.h"

#include <cmath>
#include <stdexcept>

#include "mc/warps.h"

namespace ruleta::render {

DistantLight::DistantLight(Vec3 direction_to_light, Rgb L, double scale)
    : w_(normalize(direction_to_light)), L_(L * scale) {
  if (!(length_squared(w_) > 0.5) || !std::isfinite(w_.x + w_.y + w_.z))
    throw std::invalid_argument("distant light: from and to must differ");
  if (!L_.is_finite() || L_.r < 0 || L_.g < 0 || L_.b < 0)
    throw std::invalid_argument("distant light: L·scale must be finite and non-negative");
}

void DistantLight::preprocess(Vec3 scene_center, double scene_radius) {
  center_ = scene_center;
  radius_ = scene_radius;
}

std::optional<LightLiSample> DistantLight::sample_li(const LightSampleContext& ref, Vec2) const {
  LightLiSample ls;
  ls.wi = w_;
  ls.p_light = ref.p + w_ * (2.0 * std::max(radius_, length(ref.p - center_) + radius_));
  ls.distance = kInfinity;
  ls.radiance = L_;
  ls.pdf_solid_angle = 1.0;
  ls.pdf_emit_area = radius_ > 0.0 ? 1.0 / (kPi * radius_ * radius_) : 0.0;
  ls.pdf_emit_direction = 1.0;
  ls.delta = true;
  return ls;
}

std::optional<LightLeSample> DistantLight::sample_le(Vec2 u_position, Vec2) const {
  if (!(radius_ > 0.0)) return std::nullopt;
  const Frame f = Frame::from_normal(w_);
  const Vec2 d = mc::square_to_uniform_disk_concentric(u_position);
  LightLeSample le;
  le.ray = Ray{center_ + (w_ + f.s * d.x + f.t * d.y) * radius_, -w_, kInfinity};
  le.radiance = L_;
  le.pdf_area = 1.0 / (kPi * radius_ * radius_);
  le.pdf_direction = 1.0;
  le.delta_direction = true;
  return le;
}

LightLePdf DistantLight::pdf_le(const Ray&, Vec3) const {
  return {radius_ > 0.0 ? 1.0 / (kPi * radius_ * radius_) : 0.0, 1.0};
}

Rgb DistantLight::power() const { return L_ * (kPi * radius_ * radius_); }

std::unique_ptr<Light> create_distant_light(const LightContext& ctx) {
  // pbrt-v4: a distant light's illuminance on a surface facing it is L·scale (k_e = 1).
  const double scale = light_scale_param(ctx) * light_illuminance_factor(ctx, 1.0);
  const auto from = ctx.params.get_point3("from", {0, 0, 0}),
             to = ctx.params.get_point3("to", {0, 0, 1});
  const Vec3 toward_light =
      ctx.light_to_world.vector({from[0] - to[0], from[1] - to[1], from[2] - to[2]});
  const Rgb L = light_spectrum_param(ctx, "L", "distant light");
  return std::make_unique<DistantLight>(normalize(toward_light), L, scale);
}

}  // namespace ruleta::render
