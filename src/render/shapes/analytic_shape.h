// AnalyticShape: a quadric of pbrt-v4 (disk, cylinder) defined in its object space and placed
// by an affine object-to-world transform M, intersected in closed form in double precision as
// Embree user geometry (Accel::add_analytic), and sampled uniformly by area.
//
// What every such shape shares lives here:
//   * rays go to object space (o' = M⁻¹ o, d' = M⁻¹ d, the same parameter t);
//   * world-space results: p = M p', dp/du = M dp'/du, dp/dv = M dp'/dv, and the normal
//     n = normalize(M⁻ᵀ n'), flipped when `reverse_orientation` (= ReverseOrientation XOR a
//     handedness-swapping M, as pbrt-v4 orients a hit's normal; area lights emit on its side);
//   * the self-intersection offset 2⁻³² · max |coordinate| of the world bounding box: the
//     intersector runs in double on the unrounded ray, so only double rounding of the
//     transforms has to be covered (as for the sphere, accel.cpp);
//   * the world bounding box, the 8 transformed corners of the object box.
#pragma once

#include <cmath>
#include <memory>
#include <optional>

#include "io/pbrt/diagnostics.h"
#include "render/geometry.h"
#include "render/interaction.h"
#include "render/shapes/triangle_mesh.h"  // ShapeSample
#include "render/transform.h"

namespace ruleta::render {

struct ShapeContext;

// Where a shape's object space sits in the world.
struct ObjectFrame {
  Transform to_world;   // M
  Transform to_object;  // M⁻¹
  bool reverse_orientation = false;
};

// The ObjectFrame of the shape being built (ParseError at the shape for a projective or
// singular transform).
ObjectFrame object_frame(const ShapeContext& ctx);

class AnalyticShape {
 public:
  explicit AnalyticShape(const ObjectFrame& frame) : frame_(frame) {}
  virtual ~AnalyticShape() = default;

  // Smallest t ∈ (0, ray.tmax) where the world-space ray meets the surface.
  virtual std::optional<double> intersect(const Ray& ray) const = 0;
  // The interaction at a t returned by intersect(ray). Sets material, area_light,
  // primitive = 0 and offset; geometry stays −1 (the accelerator sets it).
  virtual SurfaceInteraction interaction(const Ray& ray, double t) const = 0;
  // World-space area and a point uniform in it (pdf = 1/area()).
  virtual double area() const = 0;
  virtual ShapeSample sample_area(Vec2 u) const = 0;

  const ObjectFrame& frame() const { return frame_; }
  Vec3 bounds_lower() const { return lower_; }
  Vec3 bounds_upper() const { return upper_; }
  double offset() const { return offset_; }

  const Material* material = nullptr;
  const Light* emitter = nullptr;
  const FloatTexture* alpha = nullptr;  // cut-out test (render/alpha.h), nullptr: opaque

 protected:
  // Sets the world bounding box (and the offset) from the object-space box [lo, hi].
  void set_object_bounds(Vec3 lo, Vec3 hi);
  Ray to_object(const Ray& ray) const;
  // The oriented unit world normal of object-space normal n (any length).
  Vec3 world_normal(Vec3 n) const;
  // The world-space interaction of an object-space hit.
  SurfaceInteraction world_interaction(const Ray& ray, Vec3 p, Vec3 n, Vec3 dpdu, Vec3 dpdv,
                                       Vec2 uv) const;
  // The world-space sample of an object-space point with normal n, pdf 1/area().
  ShapeSample world_sample(Vec3 p, Vec3 n) const;

 private:
  ObjectFrame frame_;
  Vec3 lower_, upper_;
  double offset_ = 0.0;
};

// Adds the shape to the scene: inside an AreaLightSource block one DiffuseAreaLight for it
// first, then the geometry to the accelerator (ParseErrors at the shape).
void add_analytic_shape(const ShapeContext& ctx, std::shared_ptr<AnalyticShape> shape);

// A float parameter's value and, when it is given, its location (else the shape's).
struct LocatedFloat {
  double value;
  io::SourceLocation loc;
};
LocatedFloat shape_float(const ShapeContext& ctx, const char* name, double fallback);

// φ = atan2(y, x) in [0, 2π), the azimuth of pbrt-v4's quadrics.
inline double azimuth(double x, double y) {
  const double phi = std::atan2(y, x);
  return phi < 0.0 ? phi + 2.0 * kPi : phi;
}

// pbrt-v4's phimax (degrees, clamped to [0, 360], as pbrt-v4 clamps it: a note) in radians;
// ParseError at the parameter unless it is positive.
double shape_phimax(const ShapeContext& ctx);

}  // namespace ruleta::render
