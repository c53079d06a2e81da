#include "render/shapes/cylinder.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "render/factory_support.h"
#include "render/shapes/shape_factory.h"

namespace ruleta::render {

CylinderShape::CylinderShape(const ObjectFrame& frame, double radius, double z_min, double z_max,
                             double phi_max)
    : AnalyticShape(frame), radius_(radius), z_min_(z_min), z_max_(z_max), phi_max_(phi_max) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("cylinder: radius must be positive and finite");
  if (!(z_min < z_max) || !std::isfinite(z_min) || !std::isfinite(z_max))
    throw std::invalid_argument("cylinder: zmin must be below zmax, both finite");
  if (!(phi_max > 0.0 && phi_max <= 2.0 * kPi))
    throw std::invalid_argument("cylinder: phimax must lie in (0, 360] degrees");
  set_object_bounds({-radius, -radius, z_min}, {radius, radius, z_max});
  const double s_xy = length(frame.to_world.vector({1, 0, 0}));
  const double s_z = length(frame.to_world.vector({0, 0, 1}));
  area_ = (z_max - z_min) * radius * phi_max * s_xy * s_z;
}

bool CylinderShape::on_surface(const Ray& ray, double t) const {
  if (!(t > 0.0 && t < ray.tmax)) return false;
  const double z = ray.o.z + t * ray.d.z;
  if (z < z_min_ || z > z_max_) return false;
  if (phi_max_ < 2.0 * kPi && azimuth(ray.o.x + t * ray.d.x, ray.o.y + t * ray.d.y) > phi_max_)
    return false;
  return true;
}

std::optional<double> CylinderShape::intersect(const Ray& world_ray) const {
  const Ray ray = to_object(world_ray);
  const double a = ray.d.x * ray.d.x + ray.d.y * ray.d.y;
  if (!(a > 0.0)) return std::nullopt;                     // parallel to the axis
  const double h = ray.o.x * ray.d.x + ray.o.y * ray.d.y;  // f·e
  // m = f − (h/a) e; the line misses the tube when |m| > r.
  const double k = h / a;
  const double mx = ray.o.x - k * ray.d.x, my = ray.o.y - k * ray.d.y;
  const double m = std::sqrt(mx * mx + my * my);
  if (m > radius_) return std::nullopt;
  const double disc = a * (radius_ - m) * (radius_ + m);
  const double lf = std::sqrt(ray.o.x * ray.o.x + ray.o.y * ray.o.y);
  const double c = (lf - radius_) * (lf + radius_);
  const double root = std::sqrt(disc);
  const double q = h > 0.0 ? -h - root : -h + root;
  double t0, t1;
  if (q == 0.0) {
    t0 = t1 = -k;
  } else {
    t0 = q / a;
    t1 = c / q;
  }
  if (t0 > t1) std::swap(t0, t1);
  if (on_surface(ray, t0)) return t0;
  if (on_surface(ray, t1)) return t1;
  return std::nullopt;
}

SurfaceInteraction CylinderShape::interaction(const Ray& world_ray, double t) const {
  const Ray ray = to_object(world_ray);
  // The hit reprojected onto the tube: (x, y) scaled to length r.
  double x = ray.o.x + t * ray.d.x, y = ray.o.y + t * ray.d.y;
  const double rho = std::sqrt(x * x + y * y);
  if (rho > 0.0) {
    x *= radius_ / rho;
    y *= radius_ / rho;
  }
  const Vec3 p{x, y, std::clamp(ray.o.z + t * ray.d.z, z_min_, z_max_)};
  const double phi = azimuth(x, y);
  const Vec2 uv{phi / phi_max_, (p.z - z_min_) / (z_max_ - z_min_)};
  const Vec3 dpdu{-phi_max_ * y, phi_max_ * x, 0.0};
  const Vec3 dpdv{0.0, 0.0, z_max_ - z_min_};
  return world_interaction(world_ray, p, {x, y, 0.0}, dpdu, dpdv, uv);
}

ShapeSample CylinderShape::sample_area(Vec2 u) const {
  const double z = z_min_ + u.x * (z_max_ - z_min_);
  const double phi = u.y * phi_max_;
  const double x = radius_ * std::cos(phi), y = radius_ * std::sin(phi);
  return world_sample({x, y, z}, {x, y, 0.0});
}

bool cylinder_area_preserved(const Transform& to_world) {
  const Vec3 cx = to_world.vector({1, 0, 0}), cy = to_world.vector({0, 1, 0}),
             cz = to_world.vector({0, 0, 1});
  const double sx = length(cx), sy = length(cy), sz = length(cz);
  constexpr double eps = 1e-6;
  return std::abs(sx - sy) <= eps * sx && std::abs(dot(cx, cy)) <= eps * sx * sy &&
         std::abs(dot(cx, cz)) <= eps * sx * sz && std::abs(dot(cy, cz)) <= eps * sy * sz;
}

void create_cylinder(const ShapeContext& ctx) {
  const LocatedFloat radius = shape_float(ctx, "radius", 1.0);
  LocatedFloat z_min = shape_float(ctx, "zmin", -1.0);
  LocatedFloat z_max = shape_float(ctx, "zmax", 1.0);
  if (!(radius.value > 0.0) || !std::isfinite(radius.value))
    throw io::ParseError(radius.loc, "cylinder: 'radius' must be positive and finite, got " +
                                         format_number(radius.value));
  if (!std::isfinite(z_min.value))
    throw io::ParseError(z_min.loc, "cylinder: 'zmin' must be finite");
  if (!std::isfinite(z_max.value))
    throw io::ParseError(z_max.loc, "cylinder: 'zmax' must be finite");
  if (z_min.value == z_max.value)
    throw io::ParseError(z_max.loc, "cylinder: 'zmin' and 'zmax' are equal (" +
                                        format_number(z_min.value) + "): the cylinder is empty");
  if (z_min.value > z_max.value) {
    ctx.diag.note(z_min.loc, "cylinder: 'zmin' (" + format_number(z_min.value) +
                                 ") above 'zmax' (" + format_number(z_max.value) +
                                 "): swapped, as pbrt-v4 swaps them");
    std::swap(z_min, z_max);
  }
  const double phi_max = shape_phimax(ctx);
  const ObjectFrame frame = object_frame(ctx);
  if (!cylinder_area_preserved(frame.to_world))
    ctx.diag.not_supported(ctx.shape.loc,
                           "cylinder: under a shear or a non-uniform scale across its axis its "
                           "area and its sampling density are approximate");
  auto cylinder = located(ctx.shape.loc, "", [&] {
    return std::make_shared<CylinderShape>(frame, radius.value, z_min.value, z_max.value, phi_max);
  });
  add_analytic_shape(ctx, std::move(cylinder));
}

}  // namespace ruleta::render
