#include "render/shapes/sphere.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mc/warps.h"
#include "render/factory_support.h"
#include "render/scene.h"
#include "render/shapes/shape_factory.h"

namespace ruleta::render {

namespace {
// a/|a| by one division (hits and light samples); the zero vector stays zero.
Vec3 unit(Vec3 a) {
  const double l2 = dot(a, a);
  return l2 > 0.0 ? a * (1.0 / std::sqrt(l2)) : a;
}
}  // namespace

Vec3 SphereShape::normal_at(Vec3 p) const {
  const Vec3 n = normalize(p - center);
  return reverse_orientation ? -n : n;
}

double SphereShape::offset() const { return 0x1p-32 * (max_abs_component(center) + radius); }

void SphereShape::validate() const {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("sphere: radius must be positive and finite");
  if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(center.z))
    throw std::invalid_argument("sphere: center must be finite");
}

bool sphere_roots(const SphereShape& s, const Ray& ray, double& t0, double& t1) {
  // |f + t d|² = r² with f = o − c:  a t² + 2h t + c0 = 0, a = d·d, h = f·d, c0 = f·f − r².
  // The discriminant h² − a c0 = a r² − |f × d|² (Lagrange's identity; |f × d|²/a = |m|², m the
  // closest-approach vector), formed as (r√a − |f×d|)(r√a + |f×d|): no cancellation for distant
  // origins, and the miss test |f×d|² > a r² needs no division. c0 as (|f| − r)(|f| + r): no
  // cancellation for origins on the sphere. Roots: q = −h − sgn(h)√Δ, t = q/a and c0/q
  // (Numerical Recipes' stable pair), both from the one division 1/(a q).
  const Vec3 f = ray.o - s.center;
  const double a = dot(ray.d, ray.d);
  const double h = dot(f, ray.d);
  const Vec3 fd = cross(f, ray.d);
  const double x2 = dot(fd, fd);
  if (x2 > s.radius * s.radius * a) return false;  // the line misses the sphere
  const double ra = s.radius * std::sqrt(a), x = std::sqrt(x2);
  const double disc = (ra - x) * (ra + x);
  if (disc < 0.0) return false;
  const double lf = length(f);
  const double c0 = (lf - s.radius) * (lf + s.radius);
  const double root = std::sqrt(disc);
  const double q = h > 0.0 ? -h - root : -h + root;
  if (q == 0.0) {
    t0 = t1 = -h / a;
  } else {
    const double inv = 1.0 / (a * q);
    t0 = (q * q) * inv;
    t1 = (c0 * a) * inv;
  }
  if (t0 > t1) std::swap(t0, t1);
  return true;
}

std::optional<double> intersect(const SphereShape& s, const Ray& ray) {
  double t0, t1;
  if (!sphere_roots(s, ray, t0, t1)) return std::nullopt;
  if (t0 > 0.0 && t0 < ray.tmax) return t0;
  if (t1 > 0.0 && t1 < ray.tmax) return t1;
  return std::nullopt;
}

Vec2 sphere_uv(const SphereShape& s, Vec3 p) {
  const Vec3 outward = normalize(p - s.center);
  double phi = std::atan2(outward.y, outward.x);
  if (phi < 0.0) phi += 2.0 * kPi;
  return {phi / (2.0 * kPi), std::acos(std::clamp(outward.z, -1.0, 1.0)) / kPi};
}

bool segment_meets_sphere(const SphereShape& s, const Ray& ray) {
  // The squared distance from c, |f + t d|² (f = o − c), falls along the ray while t < −h/a
  // (h = f·d, a = d·d). When −h ≥ a·tmax the segment [0, tmax] comes nearest to c at its end e,
  // so it meets the sphere only if e is inside. A shadow ray to a light's offset point is settled
  // here: its end lies an offset (≥ 2⁻³² of the scene's scale) outside, far beyond the rounding of
  // |e|², so the answer is intersect()'s. Otherwise intersect() decides.
  if (std::isfinite(ray.tmax)) {
    const Vec3 f = ray.o - s.center;
    const double a = dot(ray.d, ray.d), h = dot(f, ray.d);
    if (-h >= a * ray.tmax) {
      const Vec3 e = f + ray.d * ray.tmax;
      if (dot(e, e) > s.radius * s.radius) return false;
    }
  }
  return intersect(s, ray).has_value();
}

// Every member is initialised once, by designated initialisers (a default-constructed
// interaction filled in afterwards is zeroed first by a `rep stos`, as in triangle_interaction).
SurfaceInteraction sphere_interaction(const SphereShape& s, const Ray& ray, double t) {
  const Vec3 outward = unit(ray.at(t) - s.center);
  const Vec3 p = s.center + outward * s.radius;
  const Vec3 ng = s.reverse_orientation ? -outward : outward;
  const double inv_len = 1.0 / std::sqrt(dot(ray.d, ray.d));
  double phi = std::atan2(outward.y, outward.x);
  if (phi < 0.0) phi += 2.0 * kPi;
  const double theta = std::acos(std::clamp(outward.z, -1.0, 1.0));
  return SurfaceInteraction{
      .p = p,
      .ng = ng,
      .ns = ng,
      // dp/du ∝ (−y, x, 0): along increasing φ (undefined at the poles;
      // from_normal_tangent falls back to an arbitrary frame there).
      .shading = Frame::from_normal_tangent(ng, Vec3{-outward.y, outward.x, 0.0}),
      .uv = {phi / (2.0 * kPi), theta / kPi},
      // p = c + r (sinθ cosφ, sinθ sinφ, cosθ), u = φ/2π, v = θ/π.
      .dpdu = Vec3{-outward.y, outward.x, 0.0} * (2.0 * kPi * s.radius),
      .dpdv = Vec3{outward.z * std::cos(phi), outward.z * std::sin(phi),
                   -std::sqrt(std::max(0.0, 1.0 - outward.z * outward.z))} *
              (kPi * s.radius),
      .wo = -ray.d * inv_len,
      .t = dot(p - ray.o, ray.d) * (inv_len * inv_len),
      .offset = s.offset(),
      .material = s.material,
      .area_light = s.emitter,
      .geometry = -1,
      .primitive = 0};
}

ShapeSample sphere_sample_area(const SphereShape& s, Vec2 u) {
  const Vec3 w = mc::square_to_uniform_sphere(u);
  return {
      s.center + w * s.radius, s.reverse_orientation ? -w : w, s.offset(), 1.0 / s.area(), {}, 0.0};
}

double sphere_pdf_area(const SphereShape& s) { return 1.0 / s.area(); }

bool sphere_contains(const SphereShape& s, Vec3 ref) {
  return length_squared(ref - s.center) <= s.radius * s.radius * (1.0 + 0x1p-24);
}

PreparedSphere prepare_sphere(const SphereShape& s) {
  PreparedSphere p;
  p.shape = s;
  p.r2 = s.radius * s.radius;
  p.inv_radius = 1.0 / s.radius;
  p.inv_two_pi_r2 = 1.0 / (2.0 * kPi * p.r2);
  p.offset = s.offset();
  return p;
}

namespace {
// The visible cone from an outside point at squared distance d² = d2 and distance d = dist:
// sin²θmax = r²/d², and its cap height h = 1 − cos θmax = r²/g with g = d² + d·√(d² − r²) —
// the same number without the cancellation of 1 − cos θmax in small cones, and its root runs
// beside the one of d². 0 < h < 1; the density 1/(2πh) = g/(2πr²) needs no division. The
// sampler and its pdf form g alike, so they agree to the bit.
double cone_g(const PreparedSphere& s, double d2, double dist) {
  return d2 + dist * std::sqrt(std::max(0.0, d2 - s.r2));
}
}  // namespace

std::optional<ShapeSample> sphere_sample_solid_angle(const SphereShape& s, Vec3 ref, Vec2 u) {
  return sphere_sample_solid_angle(prepare_sphere(s), ref, u);
}
double sphere_pdf_solid_angle(const SphereShape& s, Vec3 ref, Vec3 p_on) {
  return sphere_pdf_solid_angle(prepare_sphere(s), ref, p_on);
}

std::optional<ShapeSample> sphere_sample_solid_angle(const PreparedSphere& ps, Vec3 ref, Vec2 u) {
  const SphereShape& s = ps.shape;
  if (sphere_contains(s, ref)) {
    ShapeSample smp = sphere_sample_area(s, u);
    const Vec3 d = smp.p - ref;
    const double d2 = length_squared(d);
    const double cos_l = std::abs(dot(smp.n, d)) / std::sqrt(d2);
    if (!(cos_l > 0.0) || !(d2 > 0.0)) return std::nullopt;
    smp.pdf *= d2 / cos_l;
    if (!std::isfinite(smp.pdf)) return std::nullopt;
    return smp;
  }
  // Uniform in the cone of half-angle θmax about the axis A = c − ref, with two divisions (the
  // divide/root unit is what a path's vertex runs short of): the cap height h = r²/g, and
  // x = 1/(d e) with e = σd + A_z, which gives both 1/d = x e and the frame's −1/(σ + n_z) =
  // −d² x (Duff et al. 2017's basis about n = A/d; σ = sign A_z, so |e| ≥ d).
  // With t = u_x·h: cos θ = 1 − t, sin θ = √(t(2 − t)); the near intersection along w is
  // ds = d cos θ − √(r² − d² sin²θ), and r²/d² − sin²θ = h(1 − u_x)(2 − h(1 + u_x)) exactly
  // (r²/d² = h(2 − h)), a product of positive factors: no cancellation at the cone's edge.
  const Vec3 axis = s.center - ref;
  const double d2 = length_squared(axis);
  const double dist = std::sqrt(d2);
  const double g = cone_g(ps, d2, dist);
  const double h = ps.r2 / g;
  const double sign = std::copysign(1.0, axis.z);
  const double e = sign * dist + axis.z;
  const double x = 1.0 / (dist * e);
  const double fa = -d2 * x;
  const Vec3 n = axis * (x * e);
  const double fb = n.x * n.y * fa;
  const Vec3 ts{1.0 + sign * n.x * n.x * fa, sign * fb, -sign * n.x},
      tb{fb, sign + n.y * n.y * fa, -n.y};

  const double t = u.x * h;
  const double z = 1.0 - t;
  const double sin_theta = std::sqrt(t * (2.0 - t));
  const double near = std::sqrt(h * (1.0 - u.x) * (2.0 - h * (1.0 + u.x)));
  const Vec3 local = mc::warp_detail::direction(z, sin_theta, u.y);
  const Vec3 w = ts * local.x + tb * local.y + n * local.z;
  const double ds = dist * (z - near);
  // p on the sphere up to rounding (|p − c| = r to ~ε·d/r relative, far below the offset that
  // moves a shadow ray's end off it), so the normal needs no root: (p − c)/r.
  const Vec3 p = ref + w * ds;
  const Vec3 outward = (p - s.center) * ps.inv_radius;
  return ShapeSample{p,         s.reverse_orientation ? -outward : outward,
                     ps.offset, g * ps.inv_two_pi_r2,
                     w,         ds > 0.0 ? ds : 0.0};
}

double sphere_pdf_solid_angle(const PreparedSphere& ps, Vec3 ref, Vec3 p_on) {
  const SphereShape& s = ps.shape;
  if (sphere_contains(s, ref)) {
    const Vec3 d = p_on - ref;
    const double d2 = length_squared(d);
    const double cos_l = std::abs(dot(normalize(p_on - s.center), d)) / std::sqrt(d2);
    if (!(cos_l > 0.0)) return 0.0;
    const double pdf = d2 / (cos_l * s.area());
    return std::isfinite(pdf) ? pdf : 0.0;
  }
  const double d2 = length_squared(s.center - ref);
  return cone_g(ps, d2, std::sqrt(d2)) * ps.inv_two_pi_r2;
}

void create_sphere(const ShapeContext& ctx) {
  const io::ShapeDescription& s = ctx.shape;
  const double radius = s.params.get_float("radius", 1.0);
  if (!(radius > 0.0)) throw io::ParseError(s.loc, "sphere: radius must be positive");
  if (s.params.get_float("zmin", -radius) > -radius ||
      s.params.get_float("zmax", radius) < radius || s.params.get_float("phimax", 360.0) < 360.0)
    ctx.diag.not_supported(s.loc, "partial spheres (zmin, zmax, phimax) are rendered whole");
  const Transform t = affine(s.object_to_world, s.loc, "shape");
  // A similarity transform keeps a sphere a sphere: the scale is the length of any column.
  const Vec3 cx = t.vector({1, 0, 0}), cy = t.vector({0, 1, 0}), cz = t.vector({0, 0, 1});
  const double sx = length(cx), sy = length(cy), sz = length(cz);
  if (std::abs(sx - sy) > 1e-6 * sx || std::abs(sx - sz) > 1e-6 * sx ||
      std::abs(dot(cx, cy)) > 1e-6 * sx * sy)
    ctx.diag.not_supported(s.loc, "sphere under a non-uniform scale is rendered as a sphere");
  SphereShape shape;
  shape.center = t.point({0, 0, 0});
  shape.radius = radius * sx;
  const Vec3 corner{shape.radius, shape.radius, shape.radius};
  check_traceable(shape.center + corner, s.loc, "sphere: its bounding box");
  check_traceable(shape.center - corner, s.loc, "sphere: its bounding box");
  shape.material = ctx.material;
  shape.alpha = ctx.alpha;
  shape.reverse_orientation = s.reverse_orientation != s.object_to_world.swaps_handedness();
  if (const auto& e = ctx.emission) {
    auto light = located(s.loc, "", [&] {
      return std::make_unique<DiffuseAreaLight>(shape, e->L, e->scale_for(shape.area()),
                                                e->twosided);
    });
    light->set_alpha(ctx.alpha);
    shape.emitter = light.get();
    ctx.scene.lights.push_back(std::move(light));
  }
  located(s.loc, "", [&] { ctx.scene.accel.add_sphere(shape); });
}

}  // namespace ruleta::render
