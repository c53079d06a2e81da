// CylinderShape: pbrt-v4's `cylinder` — the open tube
//   x² + y² = r²,  z_min ≤ z ≤ z_max,  0 ≤ φ ≤ φmax   (φ = atan2(y, x) in [0, 2π))
// of object space, placed by its ObjectFrame (analytic_shape.h).
//
// Parametrisation (pbrt-v4): u = φ/φmax, v = (z − z_min)/(z_max − z_min), so
//   dp/du = φmax (−y, x, 0),   dp/dv = (0, 0, z_max − z_min),
// and the object-space normal is (x, y, 0)/r, outward (= normalize(dp/du × dp/dv)), oriented
// in the world as analytic_shape.h says. Both sides are hit: from outside the near root, from
// inside (or past a cut-away part) the far one.
//
// Intersection in double: with the ray's xy part f = (o_x, o_y), e = (d_x, d_y), a = e·e, the
// roots of a t² + 2(f·e) t + (|f|² − r²) = 0. Its discriminant is formed as
// a (r − |m|)(r + |m|), m = f − (f·e/a) e the closest approach of the xy line to the axis (no
// cancellation for distant origins), and |f|² − r² as (|f| − r)(|f| + r) (none for origins on
// the surface); the roots by the stable pair q = −(f·e) − sgn(f·e)√Δ, t = q/a, c/q.
// Sampling: uniform by area, z = z_min + u₁ (z_max − z_min), φ = u₂ φmax, pdf = 1/A with
// A = (z_max − z_min) r φmax s_xy s_z in the world, s_xy = |M e_x| (= |M e_y|) and s_z = |M e_z|.
// That is the area exactly when M maps the xy-plane conformally and e_z perpendicular to it
// (rotations, translations, uniform scales, a scale along the axis); create_cylinder reports
// other transforms as unsupported (their area element varies over the surface).
#pragma once

#include "render/shapes/analytic_shape.h"

namespace ruleta::render {

class CylinderShape final : public AnalyticShape {
 public:
  // Throws std::invalid_argument unless radius > 0, z_min < z_max, 0 < phi_max ≤ 2π and all are
  // finite.
  CylinderShape(const ObjectFrame& frame, double radius, double z_min, double z_max,
                double phi_max);

  std::optional<double> intersect(const Ray& ray) const override;
  SurfaceInteraction interaction(const Ray& ray, double t) const override;
  double area() const override { return area_; }
  ShapeSample sample_area(Vec2 u) const override;

  double radius() const { return radius_; }
  double z_min() const { return z_min_; }
  double z_max() const { return z_max_; }
  double phi_max() const { return phi_max_; }

 private:
  // Whether the object-space point at ray parameter t lies on the (partial) tube.
  bool on_surface(const Ray& object_ray, double t) const;

  double radius_, z_min_, z_max_, phi_max_;
  double area_;
};

// Whether the transform keeps the cylinder's area element constant (see above): M e_x and
// M e_y orthogonal and of equal length, M e_z orthogonal to both (to a relative 1e-6).
bool cylinder_area_preserved(const Transform& to_world);

// pbrt-v4's `cylinder`: "radius" (1), "zmin" (−1), "zmax" (1), "phimax" (360, degrees).
// zmin > zmax are swapped, as pbrt-v4 swaps them (a note). ParseError at the parameter for
// radius ≤ 0, zmin = zmax, phimax ≤ 0.
void create_cylinder(const ShapeContext& ctx);

}  // namespace ruleta::render
