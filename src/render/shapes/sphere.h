// SphereShape: a full sphere in world space (pbrt `sphere`, with the builder's object-to-world
// translation applied; pbrt's spheres are only translated and uniformly scaled in our scenes).
//
// Orientation: the surface normal points outward, inward with `reverse_orientation`; area
// lights emit on the side of that normal. uv = (φ/2π, θ/π) with θ from +z, φ from +x to +y.
//
// Intersection is in double with a numerically stable quadratic (no cancellation in the
// discriminant or in the small root), and reports hits from inside as well. Sampling:
//   sphere_sample_area            uniform over the whole sphere, pdf_area = 1/(4πr²)
//   sphere_sample_solid_angle     from a reference point outside: uniform in the cone of
//                                 directions that see the sphere (half-angle θmax,
//                                 sin θmax = r/d), pdf = 1/(2π(1 − cos θmax)), then the near
//                                 point of the sphere along that direction; from inside (or on
//                                 the surface): area sampling, pdf converted to solid angle
//                                 d²/(|cos θ_l| 4πr²)
//   sphere_pdf_solid_angle        that density for a given point on the sphere
#pragma once

#include <optional>

#include "render/geometry.h"
#include "render/interaction.h"
#include "render/shapes/triangle_mesh.h"  // ShapeSample
#include "render/textures/texture.h"

namespace ruleta::render {

struct SphereShape {
  Vec3 center;
  double radius = 1.0;
  const Material* material = nullptr;
  const Light* emitter = nullptr;
  bool reverse_orientation = false;
  const FloatTexture* alpha = nullptr;  // cut-out test (render/alpha.h), nullptr: opaque

  double area() const { return 4.0 * kPi * radius * radius; }
  // Oriented unit normal at a point p on the sphere.
  Vec3 normal_at(Vec3 p) const;
  // Self-intersection offset: 2⁻³² (max |center coordinate| + r) — the intersector runs in
  // double, so this only has to cover double rounding (see accel.cpp).
  double offset() const;
  // Throws std::invalid_argument unless the radius is positive and everything is finite.
  void validate() const;
};

// Smallest t ∈ (0, ray.tmax) with |o + t d − c| = r, in double.
std::optional<double> intersect(const SphereShape& s, const Ray& ray);
// Both roots t0 ≤ t1 of |o + t d − c| = r (false when the line misses the sphere).
bool sphere_roots(const SphereShape& s, const Ray& ray, double& t0, double& t1);
// uv = (φ/2π, θ/π) of the point of the sphere in the direction of p from the center.
Vec2 sphere_uv(const SphereShape& s, Vec3 p);
// Whether intersect(s, ray) finds a hit (occlusion queries), with a test first that settles
// most shadow rays without a root or a division: a segment whose point nearest to c is its end
// (or that moves away from c) and whose end lies outside the sphere misses it.
bool segment_meets_sphere(const SphereShape& s, const Ray& ray);

// The interaction at ray parameter t (p reprojected onto the sphere). Sets material,
// area_light, primitive = 0 and offset; geometry stays −1.
SurfaceInteraction sphere_interaction(const SphereShape& s, const Ray& ray, double t);

ShapeSample sphere_sample_area(const SphereShape& s, Vec2 u);
double sphere_pdf_area(const SphereShape& s);

// True when ref counts as inside (or on) the sphere, where solid-angle sampling falls back to
// area sampling: |ref − c|² ≤ r² (1 + 2⁻²⁴).
bool sphere_contains(const SphereShape& s, Vec3 ref);
std::optional<ShapeSample> sphere_sample_solid_angle(const SphereShape& s, Vec3 ref, Vec2 u);
double sphere_pdf_solid_angle(const SphereShape& s, Vec3 ref, Vec3 p_on);

// A sphere with the constants of its solid-angle sampler (r², 1/r, 1/(2πr²), the offset), so a
// light's per-sample work needs no division by them; the same samples and densities as the
// SphereShape forms above, which prepare one per call.
struct PreparedSphere {
  SphereShape shape;
  double r2 = 1.0, inv_radius = 1.0, inv_two_pi_r2 = 1.0, offset = 0.0;
};
PreparedSphere prepare_sphere(const SphereShape& s);
std::optional<ShapeSample> sphere_sample_solid_angle(const PreparedSphere& s, Vec3 ref, Vec2 u);
double sphere_pdf_solid_angle(const PreparedSphere& s, Vec3 ref, Vec3 p_on);

struct ShapeContext;
// pbrt-v4's `sphere`: "radius" (default 1) about the object-space origin; a partial sphere
// (zmin, zmax, phimax) is rendered whole (unsupported), and a non-uniform scale keeps it a
// sphere (unsupported).
void create_sphere(const ShapeContext& ctx);

}  // namespace ruleta::render
