// TriangleMeshShape: a world-space triangle mesh (pbrt `trianglemesh` / `plymesh` after the
// scene builder applied object-to-world), and the geometry of one of its triangles:
// intersection, the SurfaceInteraction of a hit, and two ways to sample a point on it.
//
// Orientation (pbrt-v4): the geometric normal of triangle (p0, p1, p2) is
//   n = normalize(cross(p0 − p2, p1 − p2)),
// flipped to agree with the interpolated shading normal N when the mesh has normals (the
// builder turns N around under ReverseOrientation, as pbrt-v4 does), and otherwise flipped when
// `flip_normals` (= ReverseOrientation XOR a handedness-swapping transform, decided by the
// builder). Area lights emit on the side of this n.
//
// Sampling a point (each with its pdf in the measure its name says):
//   sample_area            uniform by area (Heitz's square→triangle map), pdf_area = 1/A
//   sample_solid_angle     uniform in the solid angle the triangle subtends at a reference
//                          point (spherical triangle sampling, Arvo 1995), pdf = 1/Ω; it uses
//                          area sampling (pdf = d²/(A |cos θ_l|)) instead where the triangle is
//                          small and far — a bound says Ω < 0.2 sr: the reference is farther
//                          than √(A/0.2) + R from the centroid, R the farthest vertex from it
//                          (then Ω ≤ A/(|ref − c| − R)²) — because there d² and cos θ_l vary
//                          little over the triangle, so the variance is nearly the same, and the
//                          test is one dot product where Arvo's sampler is a dependent chain of
//                          three normalisations, atan2, sincos and three square roots (Cornell
//                          box, 64 spp, 3 seeds: relative MSE +1.4 % at this threshold, +2.7 %
//                          with area sampling everywhere; 13 % fewer instructions) — and where
//                          Ω is tiny (< 3e-4 sr: the spherical formulas lose precision) or huge
//                          (> 6.22 sr: the reference is almost on the triangle)
//   pdf_solid_angle        the density sample_solid_angle draws a given point of the triangle
//                          with, seen from the reference (the same decision, the same measure)
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "io/triangle_mesh.h"
#include "render/geometry.h"
#include "render/huge_page_allocator.h"
#include "render/interaction.h"
#include "render/textures/texture.h"

namespace ruleta::render {

struct TriangleMeshShape {
  std::vector<float> positions;        // xyz per vertex, world space
  std::vector<float> normals;          // empty, or xyz per vertex (world space shading normals)
  std::vector<float> uvs;              // empty, or uv per vertex
  std::vector<std::uint32_t> indices;  // 3 per triangle
  const Material* material = nullptr;
  std::vector<const Light*> emitters;  // empty, or one per triangle (nullptr: not emitting)
  bool flip_normals = false;
  const FloatTexture* alpha = nullptr;  // cut-out test (render/alpha.h), nullptr: opaque

  std::size_t triangle_count() const { return indices.size() / 3; }
  std::size_t vertex_count() const { return positions.size() / 3; }
  // Throws std::invalid_argument on inconsistent sizes, out-of-range indices or non-finite
  // positions.
  void validate() const;
};

// One triangle in double precision with what orienting its normal needs.
struct Triangle {
  Vec3 p0, p1, p2;
  bool has_normals = false;
  Vec3 n0, n1, n2;  // shading normals at the vertices (if has_normals)
  bool flip_normals = false;

  double area() const { return 0.5 * length(cross(p1 - p0, p2 - p0)); }
  Vec3 point(Vec2 b) const { return p0 * b.x + p1 * b.y + p2 * (1.0 - b.x - b.y); }
  // The interpolated shading normal at barycentrics b (normalised; zero if none).
  Vec3 shading_normal(Vec2 b) const;
  // The oriented unit geometric normal at barycentrics b (see the top of this file).
  Vec3 geometric_normal(Vec2 b) const;
  // n (a unit normal of the triangle's plane) oriented as geometric_normal orients it at b.
  Vec3 oriented_normal(Vec3 n, Vec2 b) const;
  // Self-intersection offset for points of this triangle: 2⁻²⁰ · max |coordinate| of its
  // vertices (16 float ulps at that magnitude; see accel.cpp for the error analysis).
  double offset() const;
};

Triangle triangle(const TriangleMeshShape& mesh, std::size_t i);

// Double-precision ray–triangle intersection (Möller–Trumbore), t ∈ (0, ray.tmax):
// returns (t, barycentrics (b0, b1)) with p = b0 p0 + b1 p1 + (1 − b0 − b1) p2.
struct TriangleHit {
  double t;
  Vec2 b;
};
std::optional<TriangleHit> intersect(const Triangle& tri, const Ray& ray);

// The SurfaceInteraction of a hit at barycentrics b (b0 on p0, b1 on p1) by `ray`, all in
// double: p recomputed from the vertices, ng oriented, ns interpolated and put on ng's side,
// uv interpolated, shading frame with s along dp/du when the mesh has uvs. Sets material,
// area_light, primitive and offset; geometry stays −1 (the accelerator sets it).
SurfaceInteraction triangle_interaction(const TriangleMeshShape& mesh, std::size_t i, Vec2 b,
                                        const Ray& ray);

// The uv of triangle i at barycentrics (b0 on p0, b1 on p1): the mesh's uvs interpolated, or
// pbrt's default parameterisation (0,0), (1,0), (1,1) at p0, p1, p2 without uvs (as
// triangle_interaction computes it).
Vec2 triangle_uv(const TriangleMeshShape& mesh, std::size_t i, double b0, double b1);
// The three vertex uvs of triangle i under the same rule.
void triangle_vertex_uvs(const TriangleMeshShape& mesh, std::size_t i, Vec2 uv[3]);

// What a hit on triangle i needs that depends on the triangle only, computed once per triangle
// by the accelerator (Accel::add_mesh) so a hit does not redo it: the unit normal
// normalize(cross(p0 − p2, p1 − p2)) before orientation, the offset, and dp/du (when the mesh
// has uvs and their parameterisation is not degenerate).
//
// When the shading normal is the same at every point of the triangle (the mesh has no vertex
// normals, or its three vertex normals are equal — flat-shaded meshes such as the Cornell box),
// the whole orientation and shading frame is a property of the triangle too: `constant_shading`
// is set and ng, ns and `shading` hold what triangle_interaction would compute at any point
// (the interpolated N is then the vertex normal itself), so a hit only interpolates p and uv.
struct TriangleFrame {
  Vec3 n;
  Vec3 dpdu, dpdv;  // of the uv parameterisation (pbrt's (0,0), (1,0), (1,1) without uvs)
  double offset = 0.0;
  bool has_dpdu = false;
  bool constant_shading = false;
  Vec3 ng, ns;    // oriented geometric and shading normals (if constant_shading)
  Frame shading;  // the shading frame (if constant_shading)
};
// One mesh's frames, in huge pages (they are the largest per-triangle array).
using TriangleFrames = std::vector<TriangleFrame, HugePageAllocator<TriangleFrame>>;
TriangleFrame triangle_frame(const TriangleMeshShape& mesh, std::size_t i);
// The same interaction as above (which computes the frame and calls this), from the frame of
// triangle i precomputed.
// (The barycentrics come as two doubles: g++ spills a by-value Vec2 argument to the stack and
// reloads it as one 16-byte load, a store-forwarding stall on every hit.)
SurfaceInteraction triangle_interaction(const TriangleMeshShape& mesh, const TriangleFrame& frame,
                                        std::size_t i, double b0, double b1, const Ray& ray);
inline SurfaceInteraction triangle_interaction(const TriangleMeshShape& mesh,
                                               const TriangleFrame& frame, std::size_t i, Vec2 b,
                                               const Ray& ray) {
  return triangle_interaction(mesh, frame, i, b.x, b.y, ray);
}

// What sampling points of one triangle needs that depends on the triangle only, computed once
// (each triangle light keeps one, DiffuseAreaLight): the plane, the barycentric gradients, the
// offset, the area and — when it is the same at every point — the oriented normal.
struct PreparedTriangle {
  Triangle tri;
  Vec3 n;  // unit normal of the plane, normalize(cross(p1 − p0, p2 − p0)), before orientation
  Vec3 g0, g1;        // b0 = (p − p2)·g0, b1 = (p − p2)·g1 for a point p of the plane
  double offset = 0;  // tri.offset()
  double area = 0;    // tri.area()
  bool constant_normal = false;  // no shading normals, or all three on one side of the plane
  Vec3 oriented;                 // tri.oriented_normal(n, b) for every b (if constant_normal)
  Vec3 centroid;                 // (p0 + p1 + p2)/3
  // (√(A/kAreaSamplingSolidAngle) + R)², R = max |p_i − centroid|: beyond this squared
  // distance from the centroid, Ω < kAreaSamplingSolidAngle (triangle_samples_by_area).
  double area_sampling_distance2 = 0;

  Vec3 normal_at(Vec2 b) const { return constant_normal ? oriented : tri.oriented_normal(n, b); }
  Vec3 point(Vec2 b) const { return tri.point(b); }
};
PreparedTriangle prepare_triangle(const Triangle& tri);

// A point sampled on a shape.
struct ShapeSample {
  Vec3 p;             // on the surface
  Vec3 n;             // oriented unit geometric normal there
  double offset = 0;  // self-intersection offset at p
  double pdf = 0;     // in the measure of the function that returned it
  // The unit direction from the reference point to p and the distance, when the sampler has
  // them at hand (triangle spherical sampling); distance = 0 when not filled.
  Vec3 wi;
  double distance = 0;
};

// An area sample's density converted to solid angle at ref: p_ω = p_A d²/|cos θ_l|
// (nullopt where that is zero or not finite).
inline std::optional<ShapeSample> area_sample_as_solid_angle(ShapeSample s, Vec3 ref) {
  const Vec3 d = s.p - ref;
  const double d2 = length_squared(d);
  const double cos_l = std::abs(dot(s.n, d)) / std::sqrt(d2);
  if (!(cos_l > 0.0)) return std::nullopt;
  s.pdf *= d2 / cos_l;
  if (!std::isfinite(s.pdf)) return std::nullopt;
  return s;
}

// The same density for a point p_on with unit normal n drawn with p_A = 1/area (0 where it is
// not finite).
inline double area_density_as_solid_angle(double area, Vec3 n, Vec3 ref, Vec3 p_on) {
  const Vec3 d = p_on - ref;
  const double d2 = length_squared(d);
  const double cos_l = std::abs(dot(n, d)) / std::sqrt(d2);
  if (!(cos_l > 0.0)) return 0.0;
  const double pdf = d2 / (cos_l * area);
  return std::isfinite(pdf) ? pdf : 0.0;
}

// Uniform by area: pdf = 1/A (per unit area).
ShapeSample triangle_sample_area(const Triangle& tri, Vec2 u);
double triangle_pdf_area(const Triangle& tri);

ShapeSample triangle_sample_area(const PreparedTriangle& tri, Vec2 u);

// Uniform in solid angle seen from ref (with the area fallback described at the top);
// pdf per unit solid angle at ref. nullopt when ref lies in the triangle's plane.
// The Triangle overloads prepare the triangle and call the PreparedTriangle ones.
std::optional<ShapeSample> triangle_sample_solid_angle(const Triangle& tri, Vec3 ref, Vec2 u);
std::optional<ShapeSample> triangle_sample_solid_angle(const PreparedTriangle& tri, Vec3 ref,
                                                       Vec2 u);
// Density per unit solid angle at ref of the point p_on (a point of the triangle, e.g. a hit
// found from ref), as drawn by triangle_sample_solid_angle.
double triangle_pdf_solid_angle(const Triangle& tri, Vec3 ref, Vec3 p_on);
double triangle_pdf_solid_angle(const PreparedTriangle& tri, Vec3 ref, Vec3 p_on);

// Solid angle subtended by the triangle at ref (Van Oosterom & Strackee 1983):
//   tan(Ω/2) = |a·(b×c)| / (1 + a·b + b·c + c·a) for the unit vectors a, b, c toward the vertices.
double triangle_solid_angle(const Triangle& tri, Vec3 ref);

// Where the solid-angle sampler uses spherical sampling (and not its area fallback).
inline constexpr double kMinSphericalSolidAngle = 3e-4;
inline constexpr double kMaxSphericalSolidAngle = 6.22;
// Below this solid angle (by the centroid bound above) the sampler draws by area.
inline constexpr double kAreaSamplingSolidAngle = 0.2;
// The cheap part of the decision, shared by triangle_sample_solid_angle and its pdf: the
// reference is so far from the triangle that Ω < kAreaSamplingSolidAngle for certain.
inline bool triangle_samples_by_area(const PreparedTriangle& t, Vec3 ref) {
  return length_squared(ref - t.centroid) > t.area_sampling_distance2;
}

struct ShapeContext;
// pbrt-v4's `trianglemesh` and `plymesh` (io/pbrt/shape_mesh.h reads their vertices); a zero-area
// emitting triangle emits nothing (a note), since real meshes have some.
void create_triangle_mesh(const ShapeContext& ctx);
// The object-space mesh m of the shape being built, placed by its transform, with one
// DiffuseAreaLight per triangle inside an AreaLightSource block (create_triangle_mesh and the
// shapes that become triangles, loopsubdiv). Shading normals are turned around under
// ReverseOrientation, as pbrt-v4 turns them.
void add_triangle_mesh(const ShapeContext& ctx, io::TriangleMesh m);

}  // namespace ruleta::render
