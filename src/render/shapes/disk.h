// DiskShape: pbrt-v4's `disk` — the annulus sector
//   z = h,  r_i ≤ √(x² + y²) ≤ r,  0 ≤ φ ≤ φmax   (φ = atan2(y, x) in [0, 2π))
// of object space, placed by its ObjectFrame (analytic_shape.h).
//
// Parametrisation (pbrt-v4): u = φ/φmax, v = (r − ρ)/(r − r_i) with ρ = √(x² + y²), so
//   dp/du = φmax (−y, x, 0),   dp/dv = (r_i − r) (x, y, 0)/ρ,
// and the object-space normal is +z (= normalize(dp/du × dp/dv)), oriented in the world as
// analytic_shape.h says.
//
// Intersection: t = (h − o_z)/d_z in double, then the point's ρ and φ are tested.
// Sampling: uniform by area over the sector, ρ = √(r_i² + u₁ (r² − r_i²)), φ = u₂ φmax, so
// pdf = 1/A with A = ½ φmax (r² − r_i²) |M e_x × M e_y| (the world area: an affine map scales
// every area of the plane z = h by the same factor). pbrt-v4 samples the whole disk of radius r
// here whatever r_i and φmax are; this sampler covers exactly the surface it intersects.
#pragma once

#include "render/shapes/analytic_shape.h"

namespace ruleta::render {

class DiskShape final : public AnalyticShape {
 public:
  // Throws std::invalid_argument unless 0 ≤ inner_radius < radius, 0 < phi_max ≤ 2π and all
  // are finite.
  DiskShape(const ObjectFrame& frame, double height, double radius, double inner_radius,
            double phi_max);

  std::optional<double> intersect(const Ray& ray) const override;
  SurfaceInteraction interaction(const Ray& ray, double t) const override;
  double area() const override { return area_; }
  ShapeSample sample_area(Vec2 u) const override;

  double height() const { return height_; }
  double radius() const { return radius_; }
  double inner_radius() const { return inner_radius_; }
  double phi_max() const { return phi_max_; }

 private:
  double height_, radius_, inner_radius_, phi_max_;
  double area_;
};

// pbrt-v4's `disk`: "height" (0), "radius" (1), "innerradius" (0), "phimax" (360, degrees).
// ParseError at the parameter for radius ≤ 0, innerradius < 0 or ≥ radius, phimax ≤ 0.
void create_disk(const ShapeContext& ctx);

}  // namespace ruleta::render
