#include "render/shapes/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "io/pbrt/shape_mesh.h"
#include "mc/warps.h"
#include "render/factory_support.h"
#include "render/scene.h"
#include "render/shapes/shape_factory.h"

namespace ruleta::render {

void TriangleMeshShape::validate() const {
  if (positions.size() % 3 != 0)
    throw std::invalid_argument("triangle mesh: positions are not xyz triples");
  if (indices.size() % 3 != 0)
    throw std::invalid_argument("triangle mesh: index count is not a multiple of 3");
  const std::size_t nv = vertex_count();
  if (!normals.empty() && normals.size() != positions.size())
    throw std::invalid_argument("triangle mesh: normals must be absent or one per vertex");
  if (!uvs.empty() && uvs.size() != 2 * nv)
    throw std::invalid_argument("triangle mesh: uvs must be absent or one per vertex");
  if (!emitters.empty() && emitters.size() != triangle_count())
    throw std::invalid_argument("triangle mesh: emitters must be absent or one per triangle");
  for (std::uint32_t i : indices)
    if (i >= nv)
      throw std::invalid_argument("triangle mesh: index " + std::to_string(i) + " out of range");
  for (float x : positions)
    if (!std::isfinite(x)) throw std::invalid_argument("triangle mesh: non-finite vertex position");
}

namespace {
Vec3 vertex(const std::vector<float>& v, std::uint32_t i) {
  return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}
// a/|a| by one division (the hot paths: hits and light samples); the zero vector stays zero.
Vec3 unit(Vec3 a) {
  const double l2 = dot(a, a);
  return l2 > 0.0 ? a * (1.0 / std::sqrt(l2)) : a;
}
// Frame::from_normal_tangent with unit().
Frame frame_from_tangent(Vec3 n, Vec3 dpdu) {
  const Vec3 s = unit(dpdu - n * dot(n, dpdu));
  if (!(length_squared(s) > 0.5)) return Frame::from_normal(n);
  return {s, cross(n, s), n};
}
}  // namespace

Triangle triangle(const TriangleMeshShape& mesh, std::size_t i) {
  const std::uint32_t i0 = mesh.indices[3 * i], i1 = mesh.indices[3 * i + 1],
                      i2 = mesh.indices[3 * i + 2];
  Triangle t;
  t.p0 = vertex(mesh.positions, i0);
  t.p1 = vertex(mesh.positions, i1);
  t.p2 = vertex(mesh.positions, i2);
  t.has_normals = !mesh.normals.empty();
  if (t.has_normals) {
    t.n0 = vertex(mesh.normals, i0);
    t.n1 = vertex(mesh.normals, i1);
    t.n2 = vertex(mesh.normals, i2);
  }
  t.flip_normals = mesh.flip_normals;
  return t;
}

Vec3 Triangle::shading_normal(Vec2 b) const {
  if (!has_normals) return {};
  return normalize(n0 * b.x + n1 * b.y + n2 * (1.0 - b.x - b.y));
}

Vec3 Triangle::geometric_normal(Vec2 b) const {
  return oriented_normal(normalize(cross(p0 - p2, p1 - p2)), b);
}

Vec3 Triangle::oriented_normal(Vec3 n, Vec2 b) const {
  if (has_normals) {
    // Only the sign of n·N matters: the interpolated N need not be normalised.
    const Vec3 ns = n0 * b.x + n1 * b.y + n2 * (1.0 - b.x - b.y);
    if (dot(n, ns) < 0.0) n = -n;
  } else if (flip_normals) {
    n = -n;
  }
  return n;
}

double Triangle::offset() const {
  const double m =
      std::max(max_abs_component(p0), std::max(max_abs_component(p1), max_abs_component(p2)));
  return 0x1p-20 * m;
}

std::optional<TriangleHit> intersect(const Triangle& tri, const Ray& ray) {
  // Möller–Trumbore: o + t d = (1 − u − v) p0 + u p1 + v p2.
  const Vec3 e1 = tri.p1 - tri.p0, e2 = tri.p2 - tri.p0;
  const Vec3 pv = cross(ray.d, e2);
  const double det = dot(e1, pv);
  if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
  const double inv = 1.0 / det;
  const Vec3 tv = ray.o - tri.p0;
  const double u = dot(tv, pv) * inv;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Vec3 qv = cross(tv, e1);
  const double v = dot(ray.d, qv) * inv;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = dot(e2, qv) * inv;
  if (!(t > 0.0 && t < ray.tmax)) return std::nullopt;
  return TriangleHit{t, {1.0 - u - v, u}};
}

namespace {
// pbrt-v4's orientation of a triangle hit: with a vertex normal N (unit, or degenerate), the
// geometric normal n turns to N's side and N is the shading normal (ng where N is degenerate);
// without one, ReverseOrientation (flip) turns ng and ns = ng.
void orient_normals(Vec3 n, const Vec3* vertex_normal, bool flip, Vec3& ng, Vec3& ns) {
  ng = n;
  if (vertex_normal) {
    if (dot(ng, *vertex_normal) < 0.0) ng = -ng;
    ns = length_squared(*vertex_normal) > 0.5 ? face_forward(*vertex_normal, ng) : ng;
  } else {
    if (flip) ng = -ng;
    ns = ng;
  }
}
}  // namespace

TriangleFrame triangle_frame(const TriangleMeshShape& mesh, std::size_t i) {
  const Triangle tri = triangle(mesh, i);
  TriangleFrame f;
  f.n = normalize(cross(tri.p0 - tri.p2, tri.p1 - tri.p2));
  f.offset = tri.offset();
  {
    Vec2 uv0{0, 0}, uv1{1, 0}, uv2{1, 1};
    if (!mesh.uvs.empty()) {
      const std::uint32_t i0 = mesh.indices[3 * i], i1 = mesh.indices[3 * i + 1],
                          i2 = mesh.indices[3 * i + 2];
      uv0 = {mesh.uvs[2 * i0], mesh.uvs[2 * i0 + 1]};
      uv1 = {mesh.uvs[2 * i1], mesh.uvs[2 * i1 + 1]};
      uv2 = {mesh.uvs[2 * i2], mesh.uvs[2 * i2 + 1]};
    }
    // dp/du, dp/dv from p − p2 = (u − u2) dp/du + (v − v2) dp/dv at p0 and p1 (Cramer's rule).
    const Vec2 d02 = uv0 - uv2, d12 = uv1 - uv2;
    const Vec3 e02 = tri.p0 - tri.p2, e12 = tri.p1 - tri.p2;
    const double det = d02.x * d12.y - d02.y * d12.x;
    if (std::abs(det) > 1e-12) {
      f.dpdu = (e02 * d12.y - e12 * d02.y) / det;
      f.dpdv = (e12 * d02.x - e02 * d12.x) / det;
      f.has_dpdu = !mesh.uvs.empty();
    }
    if (!(length_squared(cross(f.dpdu, f.dpdv)) > 0.0)) {
      // A degenerate parameterisation: any tangent frame of the plane.
      const Frame fr = Frame::from_normal(f.n);
      f.dpdu = fr.s;
      f.dpdv = fr.t;
    }
  }
  // Constant shading: no vertex normals, or three equal ones (then the interpolated N is N0).
  const bool has_normals = !mesh.normals.empty();
  if (!has_normals || (tri.n0.x == tri.n1.x && tri.n0.y == tri.n1.y && tri.n0.z == tri.n1.z &&
                       tri.n0.x == tri.n2.x && tri.n0.y == tri.n2.y && tri.n0.z == tri.n2.z)) {
    f.constant_shading = true;
    const Vec3 n0 =
        has_normals ? unit(tri.n0) : Vec3{};  // as triangle_interaction does with N = N0
    orient_normals(f.n, has_normals ? &n0 : nullptr, mesh.flip_normals, f.ng, f.ns);
    f.shading = (!mesh.uvs.empty() && f.has_dpdu) ? frame_from_tangent(f.ns, f.dpdu)
                                                  : Frame::from_normal(f.ns);
  }
  return f;
}

void triangle_vertex_uvs(const TriangleMeshShape& mesh, std::size_t i, Vec2 uv[3]) {
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t v = mesh.indices[3 * i + k];
    uv[k] = mesh.uvs.empty() ? Vec2{k == 0 ? 0.0 : 1.0, k == 2 ? 1.0 : 0.0}
                             : Vec2{mesh.uvs[2 * v], mesh.uvs[2 * v + 1]};
  }
}

Vec2 triangle_uv(const TriangleMeshShape& mesh, std::size_t i, double b0, double b1) {
  Vec2 uv[3];
  triangle_vertex_uvs(mesh, i, uv);
  return uv[0] * b0 + uv[1] * b1 + uv[2] * (1.0 - b0 - b1);
}

SurfaceInteraction triangle_interaction(const TriangleMeshShape& mesh, std::size_t i, Vec2 b,
                                        const Ray& ray) {
  return triangle_interaction(mesh, triangle_frame(mesh, i), i, b.x, b.y, ray);
}

// Every member is initialised once, by designated initialisers: a default-constructed
// SurfaceInteraction filled in afterwards cost a 136-byte `rep stos` per hit (≈ 20 % of this
// function), because orient_normals writes through references.
SurfaceInteraction triangle_interaction(const TriangleMeshShape& mesh, const TriangleFrame& frame,
                                        std::size_t i, double b0, double b1, const Ray& ray) {
  const std::uint32_t i0 = mesh.indices[3 * i], i1 = mesh.indices[3 * i + 1],
                      i2 = mesh.indices[3 * i + 2];
  const double b2 = 1.0 - b0 - b1;
  const Vec3 p = vertex(mesh.positions, i0) * b0 + vertex(mesh.positions, i1) * b1 +
                 vertex(mesh.positions, i2) * b2;
  const double inv_len = 1.0 / std::sqrt(dot(ray.d, ray.d));
  // pbrt's default parameterisation without uvs: (0,0), (1,0), (1,1) at p0, p1, p2.
  const Vec2 uv = mesh.uvs.empty() ? Vec2{b1 + b2, b2}
                                   : Vec2{mesh.uvs[2 * i0], mesh.uvs[2 * i0 + 1]} * b0 +
                                         Vec2{mesh.uvs[2 * i1], mesh.uvs[2 * i1 + 1]} * b1 +
                                         Vec2{mesh.uvs[2 * i2], mesh.uvs[2 * i2 + 1]} * b2;
  auto make = [&](Vec3 ng, Vec3 ns, const Frame& shading) {
    return SurfaceInteraction{.p = p,
                              .ng = ng,
                              .ns = ns,
                              .shading = shading,
                              .uv = uv,
                              .dpdu = frame.dpdu,
                              .dpdv = frame.dpdv,
                              .wo = -ray.d * inv_len,
                              .t = dot(p - ray.o, ray.d) * (inv_len * inv_len),
                              .offset = frame.offset,
                              .material = mesh.material,
                              .area_light = mesh.emitters.empty() ? nullptr : mesh.emitters[i],
                              .geometry = -1,
                              .primitive = static_cast<int>(i),
                              .vertex_normals = !mesh.normals.empty()};
  };
  // Everything but p and uv is the triangle's (triangle_frame).
  if (frame.constant_shading) return make(frame.ng, frame.ns, frame.shading);
  Vec3 ng, ns;
  if (!mesh.normals.empty()) {
    // Interpolated N, normalised once.
    const Vec3 n = unit(vertex(mesh.normals, i0) * b0 + vertex(mesh.normals, i1) * b1 +
                        vertex(mesh.normals, i2) * b2);
    orient_normals(frame.n, &n, mesh.flip_normals, ng, ns);
  } else {
    orient_normals(frame.n, nullptr, mesh.flip_normals, ng, ns);
  }
  return make(ng, ns,
              !mesh.uvs.empty() && frame.has_dpdu ? frame_from_tangent(ns, frame.dpdu)
                                                  : Frame::from_normal(ns));
}

ShapeSample triangle_sample_area(const Triangle& tri, Vec2 u) {
  const Vec2 b = mc::square_to_uniform_triangle(u);
  return {tri.point(b), tri.geometric_normal(b), tri.offset(), 1.0 / tri.area(), {}, 0.0};
}

double triangle_pdf_area(const Triangle& tri) { return 1.0 / tri.area(); }

PreparedTriangle prepare_triangle(const Triangle& tri) {
  PreparedTriangle t;
  t.tri = tri;
  const Vec3 n_raw = cross(tri.p1 - tri.p0, tri.p2 - tri.p0);
  const double n2 = dot(n_raw, n_raw);
  t.n = unit(n_raw);
  // With e0 = p0 − p2, e1 = p1 − p2 and N = e0 × e1 (= n_raw): g0 = (e1 × N)/|N|²,
  // g1 = (N × e0)/|N|² satisfy g_i·e_j = δ_ij, so (p − p2)·g_i are p's barycentrics on its plane.
  if (n2 > 0.0) {
    t.g0 = cross(tri.p1 - tri.p2, n_raw) / n2;
    t.g1 = cross(n_raw, tri.p0 - tri.p2) / n2;
  }
  t.offset = tri.offset();
  t.area = tri.area();
  t.constant_normal = true;
  if (tri.has_normals) {
    const double d0 = dot(t.n, tri.n0), d1 = dot(t.n, tri.n1), d2 = dot(t.n, tri.n2);
    t.constant_normal = (d0 > 0 && d1 > 0 && d2 > 0) || (d0 < 0 && d1 < 0 && d2 < 0);
  }
  // The interpolated N of a convex combination keeps the common sign: the orientation at the
  // centroid is the orientation everywhere.
  if (t.constant_normal) t.oriented = tri.oriented_normal(t.n, {1.0 / 3.0, 1.0 / 3.0});
  // Every point of the triangle lies within R of the centroid, so from a reference at distance
  // D > R from it every point is at least D − R away and Ω ≤ A/(D − R)² < τ once
  // D > √(A/τ) + R.
  t.centroid = (tri.p0 + tri.p1 + tri.p2) / 3.0;
  const double R =
      std::sqrt(std::max({length_squared(tri.p0 - t.centroid), length_squared(tri.p1 - t.centroid),
                          length_squared(tri.p2 - t.centroid)}));
  const double D = std::sqrt(t.area / kAreaSamplingSolidAngle) + R;
  t.area_sampling_distance2 = D * D;
  return t;
}

ShapeSample triangle_sample_area(const PreparedTriangle& t, Vec2 u) {
  const Vec2 b = mc::square_to_uniform_triangle(u);
  return {t.point(b), t.normal_at(b), t.offset, 1.0 / t.area, {}, 0.0};
}

namespace {

// The unit vectors a, b, c toward the vertices and the two arguments of Van Oosterom &
// Strackee's formula, Ω = 2 atan2(num, den) (num ≥ 0, so Ω ∈ [0, 2π]); one function, so the
// sampler, its pdf and triangle_solid_angle see bit-identical values.
struct SolidAngleTerms {
  Vec3 a, b, c;
  double ab, ca, num, den;
};
inline SolidAngleTerms solid_angle_terms(const Triangle& tri, Vec3 ref) {
  SolidAngleTerms t;
  t.a = unit(tri.p0 - ref), t.b = unit(tri.p1 - ref), t.c = unit(tri.p2 - ref);
  t.ab = dot(t.a, t.b), t.ca = dot(t.c, t.a);
  t.num = std::abs(dot(t.a, cross(t.b, t.c)));
  t.den = 1.0 + t.ab + dot(t.b, t.c) + t.ca;
  return t;
}

}  // namespace

double triangle_solid_angle(const Triangle& tri, Vec3 ref) {
  const SolidAngleTerms t = solid_angle_terms(tri, ref);
  return 2.0 * std::atan2(t.num, t.den);
}

namespace {

// The density of area sampling per unit solid angle at ref, for d = p − ref:
// p_ω = p_A d²/|cos θ_l| = d² |d| / (|n·d| A) — one root and one division (the same
// expression in the sampler and in triangle_pdf_solid_angle).
double area_density_as_solid_angle(const PreparedTriangle& tri, Vec3 n, Vec3 d) {
  const double d2 = length_squared(d), nd = std::abs(dot(n, d));
  if (!(nd > 0.0) || !(d2 > 0.0)) return 0.0;
  const double pdf = d2 * std::sqrt(d2) / (nd * tri.area);
  return std::isfinite(pdf) ? pdf : 0.0;
}

// Area sampling with its density converted to solid angle at ref.
std::optional<ShapeSample> area_as_solid_angle(const PreparedTriangle& tri, Vec3 ref, Vec2 u) {
  ShapeSample s = triangle_sample_area(tri, u);
  s.pdf = area_density_as_solid_angle(tri, s.n, s.p - ref);
  if (!(s.pdf > 0.0)) return std::nullopt;
  return s;
}

// Ω = 0 (ref in the triangle's plane, outside it) or undefined: nothing to sample.
bool zero_solid_angle(const SolidAngleTerms& t) { return !(t.num > 0.0) && !(t.den < 0.0); }

// kMinSphericalSolidAngle ≤ Ω ≤ kMaxSphericalSolidAngle without the arctangent: with
// φ = Ω/2 = atan2(num, den), φ ≥ φ_min ⟺ den ≤ 0 or num ≥ tan(φ_min)·den, and (φ_max > π/2)
// φ ≤ φ_max ⟺ den ≥ 0 or num ≥ tan(π − φ_max)·(−den). So the area fallback costs no atan2.
const double kTanHalfMin = std::tan(0.5 * kMinSphericalSolidAngle);
const double kTanHalfMaxSupplement = std::tan(kPi - 0.5 * kMaxSphericalSolidAngle);
bool use_spherical(const SolidAngleTerms& t) {
  return (t.den <= 0.0 || t.num >= kTanHalfMin * t.den) &&
         (t.den >= 0.0 || t.num >= kTanHalfMaxSupplement * -t.den);
}

}  // namespace

std::optional<ShapeSample> triangle_sample_solid_angle(const Triangle& tri, Vec3 ref, Vec2 u) {
  return triangle_sample_solid_angle(prepare_triangle(tri), ref, u);
}

std::optional<ShapeSample> triangle_sample_solid_angle(const PreparedTriangle& pt, Vec3 ref,
                                                       Vec2 u) {
  if (triangle_samples_by_area(pt, ref)) return area_as_solid_angle(pt, ref, u);
  const Triangle& tri = pt.tri;
  // A, B, C: the unit vectors toward p0, p1, p2 (as triangle_solid_angle forms them).
  const SolidAngleTerms terms = solid_angle_terms(tri, ref);
  if (zero_solid_angle(terms)) return std::nullopt;
  if (!use_spherical(terms)) return area_as_solid_angle(pt, ref, u);
  const Vec3 A = terms.a, B = terms.b, C = terms.c;
  const double triple = terms.num, ab = terms.ab, ac = terms.ca;
  const double omega = 2.0 * std::atan2(terms.num, terms.den);

  // Arvo 1995, "Stratified sampling of spherical triangles": choose the sub-triangle
  // (A, B, C') of area Â = u₁ Ω, then a point on the arc B–C' with z = cos ∠(P, B) uniform in
  // [C'·B, 1]. α is the angle at A between the arcs AB and AC, i.e. between the planes' normals
  // A×B and A×C: cos α ∝ (A×B)·(A×C), sin α ∝ |(A×B)×(A×C)| (no inverse trigonometry; the
  // spherical excess α + β + γ − π is Ω itself). sin/cos(Â − α) by the angle-difference rule.
  // (|A| = 1: |(A×B)×(A×C)| = |A·(B×C)|, the triple product already at hand.)
  const double ca = dot(cross(A, B), cross(A, C)), sa = triple;
  const double r2 = ca * ca + sa * sa;
  if (!(r2 > 0.0)) return std::nullopt;
  const double inv_r = 1.0 / std::sqrt(r2);
  const double cos_alpha = ca * inv_r, sin_alpha = sa * inv_r;
  const double a_hat = u.x * omega;
  const double sin_a = std::sin(a_hat), cos_a = std::cos(a_hat);
  const double s = sin_a * cos_alpha - cos_a * sin_alpha;  // sin(Â − α)
  const double t = cos_a * cos_alpha + sin_a * sin_alpha;  // cos(Â − α)
  const double uu = t - cos_alpha;
  const double vv = s + sin_alpha * ab;  // cos c, c the arc A–B
  const double den = (vv * s + uu * t) * sin_alpha;
  double q = den != 0.0 ? ((vv * t - uu * s) * cos_alpha - vv) / den : 1.0;
  q = std::clamp(q, -1.0, 1.0);
  // c_perp (off the critical path: it does not depend on u).
  const Vec3 c_perp = unit(C - A * ac);
  const Vec3 C_hat = A * q + c_perp * std::sqrt(std::max(0.0, 1.0 - q * q));
  const double cb = dot(C_hat, B);
  const double z = 1.0 - u.y * (1.0 - cb);
  // w = z B + √(1 − z²) b̂ with b̂ the unit part of C' orthogonal to B: one square root and
  // one division for the normalisation and the sine together.
  const Vec3 b_perp = C_hat - B * cb;
  const double lb2 = dot(b_perp, b_perp);
  const double sz = lb2 > 0.0 ? std::sqrt(std::max(0.0, 1.0 - z * z) / lb2) : 0.0;
  // Unit up to rounding; only its direction matters below.
  const Vec3 w = B * z + b_perp * sz;

  // The point where ref + s w meets the triangle's plane, and its barycentrics (b0, b1) —
  // clamped into the triangle — from the precomputed plane and barycentric gradients.
  const double dn = dot(w, pt.n);
  if (dn == 0.0) return std::nullopt;
  const double dist = dot(tri.p0 - ref, pt.n) / dn;
  if (!(dist > 0.0)) return std::nullopt;
  const Vec3 p = ref + w * dist - tri.p2;
  double b0 = dot(p, pt.g0), b1 = dot(p, pt.g1);
  b0 = std::clamp(b0, 0.0, 1.0);
  b1 = std::clamp(b1, 0.0, 1.0 - b0);
  const Vec2 b{b0, b1};
  // w and dist are the direction and distance to the point (up to rounding, and to the clamp,
  // which only moves points that rounding put outside the triangle).
  return ShapeSample{pt.point(b), pt.normal_at(b), pt.offset, 1.0 / omega, w, dist};
}

double triangle_pdf_solid_angle(const Triangle& tri, Vec3 ref, Vec3 p_on) {
  return triangle_pdf_solid_angle(prepare_triangle(tri), ref, p_on);
}

double triangle_pdf_solid_angle(const PreparedTriangle& pt, Vec3 ref, Vec3 p_on) {
  if (!triangle_samples_by_area(pt, ref)) {
    const SolidAngleTerms terms = solid_angle_terms(pt.tri, ref);
    if (zero_solid_angle(terms)) return 0.0;
    if (use_spherical(terms))
      return 1.0 / (2.0 * std::atan2(terms.num, terms.den));  // 1/Ω, as sampled
  }
  return area_density_as_solid_angle(pt, pt.n, p_on - ref);
}

void create_triangle_mesh(const ShapeContext& ctx) {
  add_triangle_mesh(ctx, io::shape_triangle_mesh(ctx.shape, ctx.diag.warn));
}

void add_triangle_mesh(const ShapeContext& ctx, io::TriangleMesh m) {
  const io::ShapeDescription& s = ctx.shape;
  const Transform t = affine(s.object_to_world, s.loc, "shape");
  const auto inv = s.object_to_world.inverse();
  if (!inv) throw io::ParseError(s.loc, "shape: singular transform");
  const Transform ti = affine(*inv, s.loc, "shape");
  TriangleMeshShape shape;
  shape.positions.reserve(m.positions.size() * 3);
  for (const auto& p : m.positions) {
    const Vec3 w = t.point({p[0], p[1], p[2]});
    if (!traceable(w)) throw untraceable(w, s.loc, "shape '" + s.type + "': a vertex");
    shape.positions.insert(shape.positions.end(), {float(w.x), float(w.y), float(w.z)});
  }
  for (const auto& n : m.normals) {
    // pbrt-v4 turns the shading normals around under ReverseOrientation (and the geometric
    // normal follows them).
    const Vec3 w =
        normalize(ti.transpose_vector({n[0], n[1], n[2]})) * (s.reverse_orientation ? -1.0 : 1.0);
    shape.normals.insert(shape.normals.end(), {float(w.x), float(w.y), float(w.z)});
  }
  for (const auto& uv : m.uvs) shape.uvs.insert(shape.uvs.end(), {uv[0], uv[1]});
  shape.indices = std::move(m.indices);
  shape.material = ctx.material;
  shape.flip_normals = s.reverse_orientation != s.object_to_world.swaps_handedness();
  shape.alpha = ctx.alpha;
  if (const auto& e = ctx.emission) {
    shape.emitters.assign(shape.triangle_count(), nullptr);
    // The area `power` is spread over, per triangle: pbrt-v4 creates one area light per
    // triangle (each emits `power`), and per quad of a PLY file (its bilinear patch emits
    // `power`; the two halves here share it in proportion to their areas).
    std::vector<double> power_area(shape.triangle_count());
    for (std::size_t i = 0; i < shape.triangle_count(); ++i)
      power_area[i] = triangle(shape, i).area();
    for (const std::uint32_t q : m.quads) {
      if (q + 1 >= shape.triangle_count()) continue;
      const double a = power_area[q] + power_area[q + 1];
      power_area[q] = power_area[q + 1] = a;
    }
    std::size_t degenerate = 0;
    for (std::size_t i = 0; i < shape.triangle_count(); ++i) {
      const Triangle tri = triangle(shape, i);
      if (!(tri.area() > 0.0 && std::isfinite(tri.area()))) {
        ++degenerate;
        continue;
      }
      auto light = located(s.loc, "", [&] {
        return std::make_unique<DiffuseAreaLight>(tri, e->L, e->scale_for(power_area[i]),
                                                  e->twosided);
      });
      if (ctx.alpha) {
        Vec2 uv[3];
        triangle_vertex_uvs(shape, i, uv);
        light->set_alpha(ctx.alpha, uv);
      }
      shape.emitters[i] = light.get();
      ctx.scene.lights.push_back(std::move(light));
    }
    if (degenerate > 0)
      ctx.diag.note(s.loc, "shape '" + s.type + "': " + std::to_string(degenerate) + " of " +
                               std::to_string(shape.triangle_count()) +
                               " emitting triangles have no area and emit nothing");
  }
  located(s.loc, "", [&] {
    if (ctx.object >= 0)
      ctx.scene.accel.add_object_mesh(ctx.object, std::move(shape));
    else
      ctx.scene.accel.add_mesh(std::move(shape));
  });
}

}  // namespace ruleta::render
