#include "render/shapes/spherical_rectangle.h"

#include <algorithm>
#include <cmath>

namespace ruleta::render {

namespace {
Vec3 unit(Vec3 a) {
  const double l2 = dot(a, a);
  return l2 > 0.0 ? a * (1.0 / std::sqrt(l2)) : a;
}

// b0, b1, k and the solid angle S of q's extents: the planes through o and consecutive edges,
// their inner normals and the angles γ_i between them; S = Σ γ_i − 2π. False for S ≤ 0.
bool set_solid_angle(SphericalRectangle& q) {
  const Vec3 v00{q.x0, q.y0, q.z0}, v01{q.x0, q.y1, q.z0}, v10{q.x1, q.y0, q.z0},
      v11{q.x1, q.y1, q.z0};
  const Vec3 n0 = unit(cross(v00, v10)), n1 = unit(cross(v10, v11)), n2 = unit(cross(v11, v01)),
             n3 = unit(cross(v01, v00));
  const double g0 = std::acos(std::clamp(-dot(n0, n1), -1.0, 1.0));
  const double g1 = std::acos(std::clamp(-dot(n1, n2), -1.0, 1.0));
  const double g2 = std::acos(std::clamp(-dot(n2, n3), -1.0, 1.0));
  const double g3 = std::acos(std::clamp(-dot(n3, n0), -1.0, 1.0));
  q.b0 = n0.z;
  q.b1 = n2.z;
  q.k = 2.0 * kPi - g2 - g3;
  q.S = g0 + g1 - q.k;
  return q.S > 0.0 && std::isfinite(q.S);
}

}  // namespace

std::optional<SphericalRectangle> spherical_rectangle(Vec3 corner, Vec3 ex, Vec3 ey, Vec3 o) {
  SphericalRectangle q;
  const double lx = length(ex), ly = length(ey);
  q.o = o;
  q.x = ex / lx;
  q.y = ey / ly;
  q.z = cross(q.x, q.y);
  const Vec3 d = corner - o;
  q.z0 = dot(d, q.z);
  if (q.z0 > 0.0) {
    q.z = -q.z;
    q.z0 = -q.z0;
  }
  if (!(q.z0 < 0.0)) return std::nullopt;  // o in the rectangle's plane
  q.x0 = dot(d, q.x);
  q.y0 = dot(d, q.y);
  q.x1 = q.x0 + lx;
  q.y1 = q.y0 + ly;
  if (!set_solid_angle(q)) return std::nullopt;
  return q;
}

Vec3 sample_spherical_rectangle(const SphericalRectangle& q, Vec2 u) {
  // The x coordinate: the sub-rectangle [x0, xu] subtends u1 S.
  const double au = u.x * q.S + q.k;
  const double fu = (std::cos(au) * q.b0 - q.b1) / std::sin(au);
  double cu = std::copysign(1.0, fu) / std::sqrt(fu * fu + q.b0 * q.b0);
  cu = std::clamp(cu, -1.0, 1.0);
  double xu = -(cu * q.z0) / std::sqrt(std::max(1e-300, 1.0 - cu * cu));
  if (!std::isfinite(xu)) xu = cu > 0.0 ? q.x1 : q.x0;
  xu = std::clamp(xu, q.x0, q.x1);
  // The y coordinate: h = y/√(d² + y²) uniform between its values at y0 and y1.
  const double dd = std::sqrt(xu * xu + q.z0 * q.z0);
  const double h0 = q.y0 / std::sqrt(dd * dd + q.y0 * q.y0);
  const double h1 = q.y1 / std::sqrt(dd * dd + q.y1 * q.y1);
  const double hv = h0 + u.y * (h1 - h0), hv2 = hv * hv;
  const double yv = hv2 < 1.0 - 1e-12 ? hv * dd / std::sqrt(1.0 - hv2) : q.y1;
  return q.o + q.x * xu + q.y * std::clamp(yv, q.y0, q.y1) + q.z * q.z0;
}

Vec2 invert_spherical_rectangle(const SphericalRectangle& q, Vec3 x) {
  const Vec3 d = x - q.o;
  const double xu = std::clamp(dot(d, q.x), q.x0, q.x1), yv = std::clamp(dot(d, q.y), q.y0, q.y1);
  SphericalRectangle sub = q;
  sub.x1 = xu;
  const double u1 = xu > q.x0 && set_solid_angle(sub) ? sub.S / q.S : 0.0;
  const double dd2 = xu * xu + q.z0 * q.z0;
  const double h0 = q.y0 / std::sqrt(dd2 + q.y0 * q.y0), h1 = q.y1 / std::sqrt(dd2 + q.y1 * q.y1);
  const double hv = yv / std::sqrt(dd2 + yv * yv);
  const double u2 = h1 > h0 ? (hv - h0) / (h1 - h0) : 0.0;
  return {std::clamp(u1, 0.0, 1.0), std::clamp(u2, 0.0, 1.0)};
}

}  // namespace ruleta::render
