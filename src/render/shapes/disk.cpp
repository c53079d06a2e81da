#include "render/shapes/disk.h"

#include <cmath>
#include <stdexcept>

#include "render/factory_support.h"
#include "render/shapes/shape_factory.h"

namespace ruleta::render {

DiskShape::DiskShape(const ObjectFrame& frame, double height, double radius, double inner_radius,
                     double phi_max)
    : AnalyticShape(frame),
      height_(height),
      radius_(radius),
      inner_radius_(inner_radius),
      phi_max_(phi_max) {
  if (!std::isfinite(height) || !std::isfinite(radius) || !(radius > 0.0))
    throw std::invalid_argument("disk: radius must be positive and finite, height finite");
  if (!(inner_radius >= 0.0 && inner_radius < radius))
    throw std::invalid_argument("disk: inner radius must lie in [0, radius)");
  if (!(phi_max > 0.0 && phi_max <= 2.0 * kPi))
    throw std::invalid_argument("disk: phimax must lie in (0, 360] degrees");
  set_object_bounds({-radius, -radius, height}, {radius, radius, height});
  // The plane's area element in the world: |M e_x × M e_y| per unit object area.
  const double scale =
      length(cross(frame.to_world.vector({1, 0, 0}), frame.to_world.vector({0, 1, 0})));
  area_ = 0.5 * phi_max * (radius - inner_radius) * (radius + inner_radius) * scale;
}

std::optional<double> DiskShape::intersect(const Ray& world_ray) const {
  const Ray ray = to_object(world_ray);
  if (ray.d.z == 0.0) return std::nullopt;
  const double t = (height_ - ray.o.z) / ray.d.z;
  if (!(t > 0.0 && t < ray.tmax)) return std::nullopt;
  const double x = ray.o.x + t * ray.d.x, y = ray.o.y + t * ray.d.y;
  const double rho2 = x * x + y * y;
  if (rho2 > radius_ * radius_ || rho2 < inner_radius_ * inner_radius_) return std::nullopt;
  if (phi_max_ < 2.0 * kPi && azimuth(x, y) > phi_max_) return std::nullopt;
  return t;
}

SurfaceInteraction DiskShape::interaction(const Ray& world_ray, double t) const {
  const Ray ray = to_object(world_ray);
  // The hit on the plane z = h exactly.
  const Vec3 p{ray.o.x + t * ray.d.x, ray.o.y + t * ray.d.y, height_};
  const double rho = std::sqrt(p.x * p.x + p.y * p.y);
  const double phi = azimuth(p.x, p.y);
  const Vec2 uv{phi / phi_max_, (radius_ - rho) / (radius_ - inner_radius_)};
  const Vec3 dpdu{-phi_max_ * p.y, phi_max_ * p.x, 0.0};
  // At the centre (ρ = 0) dp/dv has no direction of its own: the one of φ = 0.
  const Vec3 radial = rho > 0.0 ? Vec3{p.x / rho, p.y / rho, 0.0} : Vec3{1.0, 0.0, 0.0};
  const Vec3 dpdv = radial * (inner_radius_ - radius_);
  return world_interaction(world_ray, p, {0.0, 0.0, 1.0}, dpdu, dpdv, uv);
}

ShapeSample DiskShape::sample_area(Vec2 u) const {
  // Uniform in area: ρ² uniform in [r_i², r²], φ uniform in [0, φmax].
  const double ri2 = inner_radius_ * inner_radius_;
  const double rho = std::sqrt(ri2 + u.x * (radius_ * radius_ - ri2));
  const double phi = u.y * phi_max_;
  return world_sample({rho * std::cos(phi), rho * std::sin(phi), height_}, {0.0, 0.0, 1.0});
}

void create_disk(const ShapeContext& ctx) {
  const LocatedFloat height = shape_float(ctx, "height", 0.0);
  const LocatedFloat radius = shape_float(ctx, "radius", 1.0);
  const LocatedFloat inner = shape_float(ctx, "innerradius", 0.0);
  if (!std::isfinite(height.value))
    throw io::ParseError(height.loc, "disk: 'height' must be finite");
  if (!(radius.value > 0.0) || !std::isfinite(radius.value))
    throw io::ParseError(radius.loc, "disk: 'radius' must be positive and finite, got " +
                                         format_number(radius.value));
  if (!(inner.value >= 0.0 && inner.value < radius.value))
    throw io::ParseError(inner.loc, "disk: 'innerradius' must lie in [0, radius), got " +
                                        format_number(inner.value));
  const double phi_max = shape_phimax(ctx);
  auto disk = located(ctx.shape.loc, "", [&] {
    return std::make_shared<DiskShape>(object_frame(ctx), height.value, radius.value, inner.value,
                                       phi_max);
  });
  add_analytic_shape(ctx, std::move(disk));
}

}  // namespace ruleta::render
