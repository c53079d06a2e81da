#include "render/shapes/sphere.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mc/warps.h"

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
  if (!(radius > 0.0) || !std::isfinite(radius)) throw std::invalid_argument("sphere: radius must be positive and finite");
  if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(center.z))
    throw std::invalid_argument("sphere: center must be finite");
}

std::optional<double> intersect(const SphereShape& s, const Ray& ray) {
  // |f + t d|² = r² with f = o − c:  a t² + 2h t + c0 = 0, a = d·d, h = f·d, c0 = f·f − r².
  // The discriminant h² − a c0 = a (r² − |m|²) with m = f − d h/a the closest-approach
  // vector, formed as a (r − |m|)(r + |m|) (no cancellation for distant origins); c0 as
  // (|f| − r)(|f| + r) (no cancellation for origins on the sphere). Roots: q = −h − sgn(h)√Δ,
  // t = q/a and c0/q (Numerical Recipes' stable pair).
  const Vec3 f = ray.o - s.center;
  const double a = dot(ray.d, ray.d);
  const double h = dot(f, ray.d);
  const Vec3 m = f - ray.d * (h / a);
  const double m2 = dot(m, m);
  if (m2 > s.radius * s.radius) return std::nullopt;  // the line misses the sphere
  const double lm = std::sqrt(m2);
  const double disc = a * (s.radius - lm) * (s.radius + lm);
  if (disc < 0.0) return std::nullopt;
  const double lf = length(f);
  const double c0 = (lf - s.radius) * (lf + s.radius);
  const double root = std::sqrt(disc);
  const double q = h > 0.0 ? -h - root : -h + root;
  double t0, t1;
  if (q == 0.0) {
    t0 = t1 = -h / a;
  } else {
    t0 = q / a;
    t1 = c0 / q;
  }
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > 0.0 && t0 < ray.tmax) return t0;
  if (t1 > 0.0 && t1 < ray.tmax) return t1;
  return std::nullopt;
}

SurfaceInteraction sphere_interaction(const SphereShape& s, const Ray& ray, double t) {
  SurfaceInteraction si;
  const Vec3 outward = unit(ray.at(t) - s.center);
  si.p = s.center + outward * s.radius;
  si.ng = s.reverse_orientation ? -outward : outward;
  si.ns = si.ng;
  const double inv_len = 1.0 / std::sqrt(dot(ray.d, ray.d));
  si.t = dot(si.p - ray.o, ray.d) * (inv_len * inv_len);
  si.wo = -ray.d * inv_len;
  double phi = std::atan2(outward.y, outward.x);
  if (phi < 0.0) phi += 2.0 * kPi;
  const double theta = std::acos(std::clamp(outward.z, -1.0, 1.0));
  si.uv = {phi / (2.0 * kPi), theta / kPi};
  // dp/du ∝ (−y, x, 0): along increasing φ (undefined at the poles; from_normal_tangent falls
  // back to an arbitrary frame there).
  si.shading = Frame::from_normal_tangent(si.ns, Vec3{-outward.y, outward.x, 0.0});
  si.offset = s.offset();
  si.material = s.material;
  si.area_light = s.emitter;
  si.primitive = 0;
  return si;
}

ShapeSample sphere_sample_area(const SphereShape& s, Vec2 u) {
  const Vec3 w = mc::square_to_uniform_sphere(u);
  return {s.center + w * s.radius, s.reverse_orientation ? -w : w, s.offset(), 1.0 / s.area(), {}, 0.0};
}

double sphere_pdf_area(const SphereShape& s) { return 1.0 / s.area(); }

bool sphere_contains(const SphereShape& s, Vec3 ref) {
  return length_squared(ref - s.center) <= s.radius * s.radius * (1.0 + 0x1p-24);
}

namespace {
// cos θmax = √(d² − r²)/d of the visible cone from an outside point at squared distance d2,
// with inv_dist = 1/d: the root of d² − r² runs beside the one of d² instead of after it, and
// the product is kept ≤ 1 against rounding (the sampler and its pdf form it alike, so they
// agree to the bit).
double cos_theta_max(const SphereShape& s, double d2, double inv_dist) {
  return std::min(std::sqrt(std::max(0.0, d2 - s.radius * s.radius)) * inv_dist, 1.0);
}
}  // namespace

std::optional<ShapeSample> sphere_sample_solid_angle(const SphereShape& s, Vec3 ref, Vec2 u) {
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
  // One dependent chain, kept short: 1/d by one square root and one division (d and the axis
  // follow by products, cos θmax by a root beside it), sin θ taken from the cone warp's own
  // terms, w left as the frame gives it (orthonormal frame, unit local direction: unit up to
  // rounding), and p where the ray along w meets the sphere, not reprojected.
  const Vec3 axis = s.center - ref;
  const double d2 = length_squared(axis);
  const double inv_dist = 1.0 / std::sqrt(d2);
  const double dist = d2 * inv_dist;
  const double cmax = cos_theta_max(s, d2, inv_dist);
  const Frame frame = Frame::from_normal(axis * inv_dist);
  // square_to_uniform_cone, with sin θ kept.
  const Vec2 polar = mc::uniform_cone_polar(u.x, cmax);
  const double z = polar.x, sin_theta = polar.y;
  const Vec3 w = frame.to_world(mc::warp_detail::direction(z, sin_theta, u.y));
  // Near intersection along w: ds = d cos θ − √(r² − d² sin²θ) (the product form: accurate).
  const double under = std::max(0.0, (s.radius - dist * sin_theta) * (s.radius + dist * sin_theta));
  const double ds = dist * z - std::sqrt(under);
  // p on the sphere up to rounding (|p − c| = r to ~ε·d/r relative, far below the offset that
  // moves a shadow ray's end off it), so the normal needs no root: (p − c)/r.
  const Vec3 p = ref + w * ds;
  const Vec3 outward = (p - s.center) * (1.0 / s.radius);
  return ShapeSample{p, s.reverse_orientation ? -outward : outward, s.offset(),
                     mc::uniform_cone_pdf_solid_angle(Vec3{0.0, 0.0, 1.0}, cmax), w, ds > 0.0 ? ds : 0.0};
}

double sphere_pdf_solid_angle(const SphereShape& s, Vec3 ref, Vec3 p_on) {
  if (sphere_contains(s, ref)) {
    const Vec3 d = p_on - ref;
    const double d2 = length_squared(d);
    const double cos_l = std::abs(dot(normalize(p_on - s.center), d)) / std::sqrt(d2);
    if (!(cos_l > 0.0)) return 0.0;
    const double pdf = d2 / (cos_l * s.area());
    return std::isfinite(pdf) ? pdf : 0.0;
  }
  const double d2 = length_squared(s.center - ref);
  const double cmax = cos_theta_max(s, d2, 1.0 / std::sqrt(d2));
  return mc::uniform_cone_pdf_solid_angle(Vec3{0.0, 0.0, 1.0}, cmax);
}

}  // namespace ruleta::render
