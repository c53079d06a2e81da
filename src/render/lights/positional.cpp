#include "render/lights/positional.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "render/factory_support.h"

namespace ruleta::render {

Frame light_frame(const Transform& t) {
  const Vec3 z = normalize(t.vector({0, 0, 1}));
  const Vec3 ax = t.vector({1, 0, 0});
  Vec3 x = normalize(ax - z * dot(ax, z));
  if (!(length_squared(x) > 0.5) || !std::isfinite(x.x + x.y + x.z))
    x = Frame::from_normal(z).s;  // a degenerate x axis: any orthogonal one
  Vec3 y = cross(z, x);
  if (t.determinant() < 0.0) y = -y;
  return {x, y, z};
}

LightDirections::LightDirections(const Frame& f) {
  const Vec3 axes[3] = {f.s, f.t, f.n};
  for (int j = 0; j < 3; ++j) {
    const double a[3] = {axes[j].x, axes[j].y, axes[j].z};
    for (int i = 0; i < 3; ++i) m_.m[i][j] = a[i];
  }
  inv_ = m_.transposed();  // orthonormal: the inverse is the transpose
}

LightDirections::LightDirections(const Transform& t) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m_.m[i][j] = t.m[i][j];
  const double det = m_.determinant();
  if (!(std::abs(det) > 0.0) || !std::isfinite(det))
    throw std::invalid_argument("the light transform is singular");
  inv_ = m_.inverse();
  abs_det_inv_ = 1.0 / std::abs(det);
}

Vec3 LightDirections::to_light(Vec3 w) const { return normalize(inv_ * w); }

Vec3 LightDirections::to_world(Vec3 l) const { return normalize(m_ * l); }

double LightDirections::light_per_world(Vec3 w) const {
  const double len = length(inv_ * w);
  return abs_det_inv_ / (len * len * len);
}

LightDirections light_directions(const LightContext& ctx, const std::string& what) {
  try {
    return LightDirections(ctx.light_to_world);
  } catch (const std::invalid_argument& e) {
    throw io::ParseError(ctx.loc, what + ": " + e.what());
  }
}

Rgb checked_emission(Rgb c, const char* what) {
  if (!c.is_finite() || c.r < 0 || c.g < 0 || c.b < 0)
    throw std::invalid_argument(std::string(what) + " must be finite and non-negative");
  return c;
}

PositionalLight::PositionalLight(Vec3 position) : position_(position) {
  if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z))
    throw std::invalid_argument("light position must be finite");
}

std::optional<LightLiSample> PositionalLight::sample_li(const LightSampleContext& ref, Vec2) const {
  const Vec3 d = position_ - ref.p;
  const double d2 = length_squared(d);
  if (!(d2 > 0.0)) return std::nullopt;
  LightLiSample ls;
  ls.distance = std::sqrt(d2);
  ls.wi = d / ls.distance;
  const Rgb I = intensity(-ls.wi);
  if (I.is_black()) return std::nullopt;
  ls.p_light = position_;
  ls.radiance = I / d2;
  ls.pdf_solid_angle = 1.0;
  ls.pdf_emit_area = 1.0;
  ls.pdf_emit_direction = direction_pdf(-ls.wi);
  ls.delta = true;
  return ls;
}

std::optional<LightLeSample> PositionalLight::sample_le(Vec2, Vec2 u_direction) const {
  const auto d = sample_direction(u_direction);
  if (!d || !(d->pdf > 0.0)) return std::nullopt;
  LightLeSample le;
  le.ray = Ray{position_, d->w, kInfinity};
  le.radiance = intensity(d->w);
  le.pdf_area = 1.0;
  le.pdf_direction = d->pdf;
  le.delta_position = true;
  return le;
}

LightLePdf PositionalLight::pdf_le(const Ray& ray, Vec3) const {
  return {1.0, direction_pdf(normalize(ray.d))};
}

}  // namespace ruleta::render
