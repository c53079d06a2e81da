// Helpers shared by the geometry and light tests: single-triangle meshes, interactions of a
// direction seen from a reference point, and direction pdfs found by intersecting a light's
// geometry (what a BSDF-sampled ray would find).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "support/chi_square.h"

#include "render/geometry.h"
#include "render/interaction.h"
#include "render/light.h"
#include "render/shapes/sphere.h"
#include "render/shapes/triangle_mesh.h"

namespace ruleta::test {

using mc::Vec2;
using mc::Vec3;
using render::Ray;
using render::SphereShape;
using render::SurfaceInteraction;
using render::Triangle;
using render::TriangleMeshShape;

inline TriangleMeshShape one_triangle_mesh(Vec3 a, Vec3 b, Vec3 c, bool flip = false) {
  TriangleMeshShape m;
  m.positions = {float(a.x), float(a.y), float(a.z), float(b.x), float(b.y),
                 float(b.z), float(c.x), float(c.y), float(c.z)};
  m.indices = {0, 1, 2};
  m.flip_normals = flip;
  return m;
}

// The interaction where the ray (ref, w) meets the mesh's only triangle, or nullopt.
inline std::optional<SurfaceInteraction> hit_triangle(const TriangleMeshShape& m, Vec3 ref,
                                                      Vec3 w) {
  const Ray ray{ref, w, render::kInfinity};
  const auto h = render::intersect(render::triangle(m, 0), ray);
  if (!h) return std::nullopt;
  return render::triangle_interaction(m, 0, h->b, ray);
}

inline std::optional<SurfaceInteraction> hit_sphere(const SphereShape& s, Vec3 ref, Vec3 w) {
  const Ray ray{ref, w, render::kInfinity};
  const auto t = render::intersect(s, ray);
  if (!t) return std::nullopt;
  return render::sphere_interaction(s, ray, *t);
}

// Directions from `ref` parameterised by where they meet the plane of a triangle, in 2-D
// coordinates of that plane: dω = |cos θ_l| dA / d³·d = |n·(q − ref)| dA / |q − ref|³. The
// rectangle bounds the triangle, so a triangle seen at a grazing angle (a sliver on the sphere
// of directions, which (z, φ) cells cannot resolve) is still cut into well-shaped cells.
struct TrianglePlaneDomain {
  using Point = Vec3;
  Vec3 ref, origin, e1, e2, n;
  Vec2 lo, hi;
  std::size_t nx, ny;
  TrianglePlaneDomain(const Triangle& tri, Vec3 ref_, std::size_t nx_, std::size_t ny_)
      : ref(ref_), origin(tri.p2), nx(nx_), ny(ny_) {
    n = normalize(cross(tri.p0 - tri.p2, tri.p1 - tri.p2));
    e1 = normalize(tri.p0 - tri.p2);
    e2 = cross(n, e1);
    lo = {1e300, 1e300};
    hi = {-1e300, -1e300};
    for (Vec3 p : {tri.p0, tri.p1, tri.p2}) {
      const Vec2 c{dot(p - origin, e1), dot(p - origin, e2)};
      lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
      hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
    }
    const double pad = 1e-7 * (hi.x - lo.x + hi.y - lo.y);
    lo = lo - Vec2{pad, pad};
    hi = hi + Vec2{pad, pad};
  }
  Grid grid() const { return {lo, hi, nx, ny}; }
  std::optional<Vec2> parameter(Vec3 w) const {
    if (!(std::abs(mc::length(w) - 1.0) <= 1e-9)) return std::nullopt;
    const double dn = dot(w, n);
    if (dn == 0.0) return std::nullopt;
    const double t = dot(origin - ref, n) / dn;
    if (!(t > 0.0)) return std::nullopt;
    const Vec3 q = ref + w * t - origin;
    const Vec2 s{dot(q, e1), dot(q, e2)};
    if (!(s.x >= lo.x && s.x <= hi.x && s.y >= lo.y && s.y <= hi.y)) return std::nullopt;
    return s;
  }
  Vec3 point(Vec2 s) const { return normalize(origin + e1 * s.x + e2 * s.y - ref); }
  double jacobian(Vec2 s) const {
    const Vec3 d = origin + e1 * s.x + e2 * s.y - ref;
    const double d2 = dot(d, d);
    return std::abs(dot(d, n)) / (d2 * std::sqrt(d2));
  }
  std::string name() const { return "directions through a triangle's plane"; }
};

}  // namespace ruleta::test
