#include "render/shapes/bilinear_patch.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mc/warps.h"
#include "render/alpha.h"
#include "render/factory_support.h"
#include "render/lights/diffuse_area.h"
#include "render/scene.h"
#include "render/shapes/shape_factory.h"
#include "render/shapes/spherical_rectangle.h"

namespace ruleta::render {

namespace {
Vec3 lerp3(double t, Vec3 a, Vec3 b) { return a * (1.0 - t) + b * t; }
Vec2 lerp2(double t, Vec2 a, Vec2 b) { return a * (1.0 - t) + b * t; }
Vec3 unit(Vec3 a) {
  const double l2 = dot(a, a);
  return l2 > 0.0 ? a * (1.0 / std::sqrt(l2)) : a;
}
double max_corner(const BilinearPatch& p) {
  return std::max({max_abs_component(p.p00), max_abs_component(p.p10), max_abs_component(p.p01),
                   max_abs_component(p.p11)});
}
}  // namespace

Vec3 BilinearPatch::point(Vec2 uv) const {
  return lerp3(uv.x, lerp3(uv.y, p00, p01), lerp3(uv.y, p10, p11));
}

Vec2 BilinearPatch::texture_uv(Vec2 uv) const {
  if (!has_uvs) return uv;
  return lerp2(uv.x, lerp2(uv.y, uv00, uv01), lerp2(uv.y, uv10, uv11));
}

Vec3 BilinearPatch::shading_normal(Vec2 uv) const {
  if (!has_normals) return {};
  return lerp3(uv.x, lerp3(uv.y, n00, n01), lerp3(uv.y, n10, n11));
}

Vec3 BilinearPatch::geometric_normal(Vec2 uv) const {
  Vec3 N = area_normal(uv);
  // On a collapsed edge (two corners equal: a triangle-shaped patch) N vanishes; the normal
  // there is the limit from the interior.
  if (!(length_squared(N) > 0.0)) N = area_normal(uv * (1.0 - 1e-6) + Vec2{0.5e-6, 0.5e-6});
  Vec3 n = unit(N);
  if (has_normals) {
    if (dot(n, shading_normal(uv)) < 0.0) n = -n;
  } else if (flip_normals) {
    n = -n;
  }
  return n;
}

std::array<double, 4> BilinearPatch::corner_weights() const {
  return {length(cross(p10 - p00, p01 - p00)), length(cross(p10 - p00, p11 - p10)),
          length(cross(p01 - p00, p11 - p01)), length(cross(p11 - p10, p11 - p01))};
}

bool BilinearPatch::is_rectangle() const {
  const Vec3 a = p10 - p00, b = p01 - p00;
  const double la = length(a), lb = length(b);
  if (!(la > 0.0) || !(lb > 0.0)) return false;
  const double scale = std::max(la, lb);
  return length(p11 - (p10 + b)) <= 1e-6 * scale && std::abs(dot(a, b)) <= 1e-6 * la * lb;
}

double BilinearPatch::area() const {
  // A parallelogram (q = 0): N is constant.
  const Vec3 q = p11 - p10 - p01 + p00;
  if (q.x == 0.0 && q.y == 0.0 && q.z == 0.0) return length(cross(p10 - p00, p01 - p00));
  // 8-point Gauss–Legendre nodes and weights on [−1, 1].
  static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                  0.9602898564975363};
  static constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                  0.1012285362903763};
  constexpr int cells = 4;
  double sum = 0.0;
  for (int ci = 0; ci < cells; ++ci)
    for (int cj = 0; cj < cells; ++cj)
      for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) {
          const double xi = i < 4 ? -x[i] : x[i - 4], wi = i < 4 ? w[i] : w[i - 4];
          const double xj = j < 4 ? -x[j] : x[j - 4], wj = j < 4 ? w[j] : w[j - 4];
          const Vec2 uv{(ci + 0.5 * (xi + 1.0)) / cells, (cj + 0.5 * (xj + 1.0)) / cells};
          sum += wi * wj * length(area_normal(uv));
        }
  // Each cell maps [−1, 1]² to a square of side 1/cells: Jacobian (1/(2 cells))².
  return sum / (4.0 * cells * cells);
}

double BilinearPatch::offset() const { return 0x1p-28 * max_corner(*this); }

Vec2 BilinearPatch::parameters_of(Vec3 p) const {
  // Start: p − p00 in the basis (p10 − p00, p01 − p00) of the plane they span.
  const Vec3 a = p10 - p00, b = p01 - p00, r0 = p - p00;
  const double aa = dot(a, a), ab = dot(a, b), bb = dot(b, b);
  const double det0 = aa * bb - ab * ab;
  Vec2 uv{0.5, 0.5};
  if (det0 > 0.0) {
    const double ra = dot(r0, a), rb = dot(r0, b);
    uv = {std::clamp((ra * bb - rb * ab) / det0, 0.0, 1.0),
          std::clamp((rb * aa - ra * ab) / det0, 0.0, 1.0)};
  }
  for (int k = 0; k < 12; ++k) {
    const Vec3 r = point(uv) - p, du = dpdu(uv.y), dv = dpdv(uv.x);
    const double m00 = dot(du, du), m01 = dot(du, dv), m11 = dot(dv, dv);
    const double det = m00 * m11 - m01 * m01;
    if (!(det > 0.0)) break;
    const double g0 = dot(du, r), g1 = dot(dv, r);
    const Vec2 step{(g0 * m11 - g1 * m01) / det, (g1 * m00 - g0 * m01) / det};
    uv = {std::clamp(uv.x - step.x, 0.0, 1.0), std::clamp(uv.y - step.y, 0.0, 1.0)};
    if (std::abs(step.x) + std::abs(step.y) < 1e-15) break;
  }
  return uv;
}

std::optional<PatchHit> intersect(const BilinearPatch& patch, const Ray& ray) {
  const Vec3 &p00 = patch.p00, &p10 = patch.p10, &p01 = patch.p01, &p11 = patch.p11;
  const Vec3 o = ray.o, d = ray.d;
  // A u² + B u + C = 0 (the top of bilinear_patch.h).
  const double A = dot(cross(p10 - p00, p01 - p11), d);
  const double C = dot(cross(p00 - o, d), p01 - p00);
  const double B = dot(cross(p10 - o, d), p11 - p10) - A - C;
  double roots[2];
  int n = 0;
  if (A == 0.0) {
    if (B == 0.0) return std::nullopt;
    roots[n++] = -C / B;
  } else {
    const double disc = B * B - 4.0 * A * C;
    if (!(disc >= 0.0)) return std::nullopt;
    const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
    roots[n++] = q / A;
    if (q != 0.0) roots[n++] = C / q;
  }
  std::optional<PatchHit> best;
  double t_best = ray.tmax;
  for (int k = 0; k < n; ++k) {
    const double u = roots[k];
    if (!(u >= 0.0 && u <= 1.0)) continue;
    const Vec3 uo = lerp3(u, p00, p10);
    const Vec3 e = lerp3(u, p01, p11) - uo;
    const Vec3 delta = uo - o;
    const Vec3 perp = cross(d, e);
    const double p2 = dot(perp, perp);
    if (!(p2 > 0.0)) continue;
    const double v = dot(delta, cross(d, perp)) / p2;
    const double t = dot(delta, cross(e, perp)) / p2;
    if (!(v >= 0.0 && v <= 1.0) || !(t > 0.0 && t < t_best)) continue;
    t_best = t;
    best = PatchHit{t, {u, v}};
  }
  return best;
}

SurfaceInteraction patch_interaction(const BilinearPatch& patch, Vec2 uv, const Ray& ray,
                                     double offset) {
  const Vec3 p = patch.point(uv);
  Vec3 dpdu = patch.dpdu(uv.y), dpdv = patch.dpdv(uv.x);
  const Vec3 ng = patch.geometric_normal(uv);
  Vec3 ns = ng;
  if (patch.has_normals) {
    ns = unit(patch.shading_normal(uv));
    if (!(length_squared(ns) > 0.0)) ns = ng;
  }
  const Vec2 st = patch.texture_uv(uv);
  if (patch.has_uvs) {
    // J = ∂(s,t)/∂(u,v); ∂p/∂s, ∂p/∂t = the columns of ∂p/∂(u,v) · J⁻¹.
    const Vec2 dstdu = lerp2(uv.y, patch.uv10, patch.uv11) - lerp2(uv.y, patch.uv00, patch.uv01);
    const Vec2 dstdv = lerp2(uv.x, patch.uv01, patch.uv11) - lerp2(uv.x, patch.uv00, patch.uv10);
    const double det = dstdu.x * dstdv.y - dstdv.x * dstdu.y;
    if (std::abs(det) > 1e-12) {
      const double inv = 1.0 / det;
      // J⁻¹ = (1/det) [[dt/dv, −ds/dv], [−dt/du, ds/du]].
      const Vec3 dpds = (dpdu * dstdv.y - dpdv * dstdu.y) * inv;
      const Vec3 dpdt = (dpdv * dstdu.x - dpdu * dstdv.x) * inv;
      dpdu = dpds;
      dpdv = dpdt;
    }
  }
  const double inv_len = 1.0 / std::sqrt(dot(ray.d, ray.d));
  return SurfaceInteraction{
      .p = p,
      .ng = ng,
      .ns = dot(ns, ng) < 0.0 ? -ns : ns,
      .shading = Frame::from_normal_tangent(dot(ns, ng) < 0.0 ? -ns : ns, dpdu),
      .uv = st,
      .dpdu = dpdu,
      .dpdv = dpdv,
      .wo = -ray.d * inv_len,
      .t = dot(p - ray.o, ray.d) * (inv_len * inv_len),
      .offset = offset,
      .material = nullptr,
      .area_light = nullptr,
      .geometry = -1,
      .primitive = 0};
}

PreparedPatch prepare_patch(const BilinearPatch& patch) {
  PreparedPatch p;
  p.patch = patch;
  p.w = patch.corner_weights();
  p.rectangle = patch.is_rectangle();
  p.area =
      p.rectangle ? length(patch.p10 - patch.p00) * length(patch.p01 - patch.p00) : patch.area();
  p.offset = patch.offset();
  return p;
}

namespace {

// x ∈ [0, 1] with density ∝ (1 − x) a + x b: F⁻¹(u) = u (a + b)/(a + √lerp(u, a², b²)).
double sample_linear(double u, double a, double b) {
  if (u == 0.0 && a == 0.0) return 0.0;
  const double x = u * (a + b) / (a + std::sqrt((1.0 - u) * a * a + u * b * b));
  return std::min(x, mc::one_minus_epsilon);
}

// The bilinear density on [0, 1]² of the corner values w = (w00, w10, w01, w11).
double bilinear_pdf(Vec2 p, const std::array<double, 4>& w) {
  const double sum = w[0] + w[1] + w[2] + w[3];
  if (!(sum > 0.0)) return 1.0;
  return 4.0 *
         ((1 - p.x) * (1 - p.y) * w[0] + p.x * (1 - p.y) * w[1] + (1 - p.x) * p.y * w[2] +
          p.x * p.y * w[3]) /
         sum;
}

// v from its marginal (linear between w00 + w10 and w01 + w11), then u from the conditional
// (linear between lerp(v, w00, w01) and lerp(v, w10, w11)).
Vec2 sample_bilinear(Vec2 u, const std::array<double, 4>& w) {
  const double sum = w[0] + w[1] + w[2] + w[3];
  if (!(sum > 0.0)) return u;
  const double v = sample_linear(u.y, w[0] + w[1], w[2] + w[3]);
  const double x = sample_linear(u.x, (1 - v) * w[0] + v * w[2], (1 - v) * w[1] + v * w[3]);
  return {x, v};
}

// Whether solid-angle sampling uses the spherical rectangle (the same test in the sampler and
// its pdf). Not for a reference within the patch's offset of its plane (a point found on the
// patch itself, as a hit on its back): the rectangle subtends Ω → 2π there, all of it at the
// reference's own foot point, so every sample would land on the reference (d ≈ 0, any
// direction); area sampling gives such a point its true grazing emission.
std::optional<SphericalRectangle> spherical_for(const PreparedPatch& p, Vec3 ref) {
  if (!p.rectangle) return std::nullopt;
  auto q =
      spherical_rectangle(p.patch.p00, p.patch.p10 - p.patch.p00, p.patch.p01 - p.patch.p00, ref);
  if (!q || q->S < kMinSphericalSolidAngle || -q->z0 <= p.offset) return std::nullopt;
  return q;
}

// pbrt-v4's warp of the spherical rectangle's square for the cosine at the reference: the
// bilinear density with corner weights max(0.01, |cos θ|) toward p00, p10, p01, p11 (the
// corners (0,0), (1,0), (0,1), (1,1) of the square map to them). None without a normal.
std::optional<std::array<double, 4>> cosine_weights(const BilinearPatch& r, Vec3 ref, Vec3 ns) {
  if (!(length_squared(ns) > 0.0)) return std::nullopt;
  const Vec3 n = unit(ns);
  auto w = [&](Vec3 c) { return std::max(0.01, std::abs(dot(unit(c - ref), n))); };
  return std::array<double, 4>{w(r.p00), w(r.p10), w(r.p01), w(r.p11)};
}

}  // namespace

double rectangle_solid_angle(const BilinearPatch& rect, Vec3 ref) {
  const auto q = spherical_rectangle(rect.p00, rect.p10 - rect.p00, rect.p01 - rect.p00, ref);
  return q ? q->S : 0.0;
}

double patch_pdf_area(const PreparedPatch& p, Vec2 uv) {
  if (p.rectangle) return 1.0 / p.area;
  const double j = length(p.patch.area_normal(uv));
  return j > 0.0 ? bilinear_pdf(uv, p.w) / j : 0.0;
}

ShapeSample patch_sample_area(const PreparedPatch& p, Vec2 u) {
  const Vec2 uv = p.rectangle ? u : sample_bilinear(u, p.w);
  return {
      p.patch.point(uv), p.patch.geometric_normal(uv), p.offset, patch_pdf_area(p, uv), {}, 0.0};
}

std::optional<ShapeSample> patch_sample_solid_angle(const PreparedPatch& p, Vec3 ref, Vec2 u,
                                                    Vec3 ns) {
  if (const auto q = spherical_for(p, ref)) {
    double pdf = 1.0 / q->S;
    if (const auto w = cosine_weights(p.patch, ref, ns)) {
      u = sample_bilinear(u, *w);
      pdf *= bilinear_pdf(u, *w);
    }
    const Vec3 x = sample_spherical_rectangle(*q, u);
    const Vec3 e = p.patch.p10 - p.patch.p00, f = p.patch.p01 - p.patch.p00;
    const Vec2 uv{std::clamp(dot(x - p.patch.p00, e) / dot(e, e), 0.0, 1.0),
                  std::clamp(dot(x - p.patch.p00, f) / dot(f, f), 0.0, 1.0)};
    return ShapeSample{x, p.patch.geometric_normal(uv), p.offset, pdf, {}, 0.0};
  }
  return area_sample_as_solid_angle(patch_sample_area(p, u), ref);
}

double patch_pdf_solid_angle(const PreparedPatch& p, Vec3 ref, Vec3 p_on, Vec3 ns) {
  if (const auto q = spherical_for(p, ref)) {
    const auto w = cosine_weights(p.patch, ref, ns);
    return (w ? bilinear_pdf(invert_spherical_rectangle(*q, p_on), *w) : 1.0) / q->S;
  }
  const Vec2 uv = p.patch.parameters_of(p_on);
  const double pdf_area = patch_pdf_area(p, uv);
  if (!(pdf_area > 0.0)) return 0.0;
  return area_density_as_solid_angle(1.0 / pdf_area, unit(p.patch.area_normal(uv)), ref, p_on);
}

BilinearPatchMesh::BilinearPatchMesh(std::vector<BilinearPatch> patches)
    : AnalyticShape(ObjectFrame{}), patches_(std::move(patches)) {
  if (patches_.empty()) throw std::invalid_argument("bilinear mesh: no patches");
  Vec3 lo{kInfinity, kInfinity, kInfinity}, hi = -lo;
  for (const BilinearPatch& p : patches_) {
    for (const Vec3& c : {p.p00, p.p10, p.p01, p.p11}) {
      if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
        throw std::invalid_argument("bilinear mesh: non-finite corner");
      lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
      hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
    }
    const double a = prepare_patch(p).area;
    areas_.push_back(a);
    area_ += a;
    cdf_.push_back(area_);
  }
  set_object_bounds(lo, hi);
}

std::optional<double> BilinearPatchMesh::intersect_primitive(const Ray& ray, std::size_t i) const {
  const auto h = render::intersect(patches_[i], ray);
  if (!h) return std::nullopt;
  return h->t;
}

SurfaceInteraction BilinearPatchMesh::primitive_interaction(const Ray& ray, double t,
                                                            std::size_t i) const {
  const BilinearPatch& p = patches_[i];
  // The parameters again from the ray (the hit is exact there), else from the point.
  Ray r = ray;
  r.tmax = kInfinity;
  const auto h = render::intersect(p, r);
  const Vec2 uv = h && std::abs(h->t - t) <= 1e-9 * std::max(1.0, t)
                      ? h->uv
                      : p.parameters_of(ray.o + ray.d * t);
  SurfaceInteraction si = patch_interaction(p, uv, ray, p.offset());
  si.material = material;
  si.area_light = emitters.empty() ? nullptr : emitters[i];
  si.primitive = static_cast<int>(i);
  return si;
}

void BilinearPatchMesh::primitive_bounds(std::size_t i, Vec3& lo, Vec3& hi) const {
  const BilinearPatch& p = patches_[i];
  lo = hi = p.p00;
  for (const Vec3& c : {p.p10, p.p01, p.p11}) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  }
}

std::optional<double> BilinearPatchMesh::intersect(const Ray& ray) const {
  Ray r = ray;
  std::optional<double> best;
  for (std::size_t i = 0; i < patches_.size(); ++i)
    if (const auto t = intersect_primitive(r, i)) {
      best = *t;
      r.tmax = *t;
    }
  return best;
}

SurfaceInteraction BilinearPatchMesh::interaction(const Ray& ray, double t) const {
  Ray r = ray;
  r.tmax = std::nextafter(t, kInfinity) * (1.0 + 1e-12);
  std::size_t best = 0;
  double best_err = kInfinity;
  for (std::size_t i = 0; i < patches_.size(); ++i)
    if (const auto ti = intersect_primitive(r, i); ti && std::abs(*ti - t) < best_err) {
      best_err = std::abs(*ti - t);
      best = i;
    }
  return primitive_interaction(ray, t, best);
}

ShapeSample BilinearPatchMesh::sample_area(Vec2 u) const {
  const double target = u.x * area_;
  const std::size_t i = std::min<std::size_t>(
      std::upper_bound(cdf_.begin(), cdf_.end(), target) - cdf_.begin(), patches_.size() - 1);
  const double lo = i == 0 ? 0.0 : cdf_[i - 1];
  const double ux = std::clamp((target - lo) / areas_[i], 0.0, mc::one_minus_epsilon);
  PreparedPatch p;  // prepare_patch without the quadrature: the area is at hand
  p.patch = patches_[i];
  p.w = p.patch.corner_weights();
  p.area = areas_[i];
  p.offset = p.patch.offset();
  p.rectangle = p.patch.is_rectangle();
  ShapeSample s = patch_sample_area(p, {ux, u.y});
  s.pdf *= areas_[i] / area_;
  return s;
}

namespace {
io::SourceLocation where(const io::Param* p, const io::ShapeDescription& s) {
  return p ? p->loc : s.loc;
}
}  // namespace

void create_bilinear_mesh(const ShapeContext& ctx) {
  const io::ShapeDescription& s = ctx.shape;
  const io::ParamSet& ps = s.params;
  const io::Param* p_param = ps.find("P");
  const std::vector<io::Double3> P = ps.get_point3s("P");
  if (P.empty())
    throw io::ParseError(where(p_param, s), "bilinearmesh needs a non-empty \"point3 P\"");
  const io::Param* i_param = ps.find("indices");
  std::vector<int> idx = ps.get_ints("indices");
  if (!i_param) {
    if (P.size() != 4)
      throw io::ParseError(s.loc,
                           "bilinearmesh without \"integer indices\" needs exactly 4 "
                           "vertices, found " +
                               std::to_string(P.size()));
    idx = {0, 1, 2, 3};
  } else {
    if (idx.empty() || idx.size() % 4 != 0)
      throw io::ParseError(
          i_param->loc,
          "parameter 'indices' needs a multiple of 4 values, found " + std::to_string(idx.size()));
    for (int i : idx)
      if (i < 0 || static_cast<std::size_t>(i) >= P.size())
        throw io::ParseError(i_param->loc, "parameter 'indices': index " + std::to_string(i) +
                                               " out of range (" + std::to_string(P.size()) +
                                               " vertices)");
  }
  const io::Param* n_param = ps.find("N");
  const std::vector<io::Double3> N = ps.get_normals("N");
  if (n_param && N.size() != P.size())
    throw io::ParseError(n_param->loc, "parameter 'N' has " + std::to_string(N.size()) +
                                           " normals for " + std::to_string(P.size()) +
                                           " vertices");
  const io::Param* uv_param = ps.find("uv");
  std::vector<io::Double2> uv;
  if (uv_param && uv_param->type == io::ParamType::Float) {  // pbrt-v3's "float uv", in pairs
    const std::vector<double> f = ps.get_floats("uv");
    for (std::size_t i = 0; i + 1 < f.size(); i += 2) uv.push_back({f[i], f[i + 1]});
  } else {
    uv = ps.get_point2s("uv");
  }
  if (uv_param && uv.size() != P.size())
    throw io::ParseError(uv_param->loc, "parameter 'uv' has " + std::to_string(uv.size()) +
                                            " entries for " + std::to_string(P.size()) +
                                            " vertices");
  const std::size_t n_patches = idx.size() / 4;
  if (const io::Param* f = ps.find("faceIndices")) {
    const std::vector<int> faces = ps.get_ints("faceIndices");
    // Only ptex lookups use them; pbrt-v4 drops a mismatched array with a message.
    if (faces.size() != n_patches)
      ctx.diag.note(f->loc, "parameter 'faceIndices' has " + std::to_string(faces.size()) +
                                " values for " + std::to_string(n_patches) +
                                " patches (ignored, as pbrt-v4 ignores them)");
  }
  if (const io::Param* e = ps.find("emissionfilename"))
    ctx.diag.not_supported(e->loc,
                           "bilinearmesh: image-driven emission sampling "
                           "('emissionfilename') is not supported");

  const Transform t = affine(s.object_to_world, s.loc, "shape");
  const auto inv = s.object_to_world.inverse();
  if (!inv) throw io::ParseError(s.loc, "shape 'bilinearmesh': singular transform");
  const Transform ti = affine(*inv, s.loc, "shape");
  const bool flip = s.reverse_orientation != s.object_to_world.swaps_handedness();
  auto point = [&](int i) {
    const Vec3 w = t.point({P[i][0], P[i][1], P[i][2]});
    if (!traceable(w)) throw untraceable(w, where(p_param, s), "bilinearmesh: a vertex");
    return w;
  };
  // pbrt-v4 turns the shading normals around under ReverseOrientation (the geometric normal
  // follows them).
  auto normal = [&](int i) {
    return normalize(ti.transpose_vector({N[i][0], N[i][1], N[i][2]})) *
           (s.reverse_orientation ? -1.0 : 1.0);
  };
  std::vector<BilinearPatch> patches(n_patches);
  for (std::size_t k = 0; k < n_patches; ++k) {
    const int* v = &idx[4 * k];
    BilinearPatch& b = patches[k];
    b.p00 = point(v[0]), b.p10 = point(v[1]), b.p01 = point(v[2]), b.p11 = point(v[3]);
    b.flip_normals = flip;
    if ((b.has_normals = !N.empty()))
      b.n00 = normal(v[0]), b.n10 = normal(v[1]), b.n01 = normal(v[2]), b.n11 = normal(v[3]);
    if ((b.has_uvs = !uv.empty())) {
      auto at = [&](int i) { return Vec2{uv[i][0], uv[i][1]}; };
      b.uv00 = at(v[0]), b.uv10 = at(v[1]), b.uv01 = at(v[2]), b.uv11 = at(v[3]);
    }
  }
  auto mesh = located(s.loc, "", [&] { return std::make_shared<BilinearPatchMesh>(patches); });
  mesh->material = ctx.material;
  mesh->alpha = alpha_test(ctx.alpha);
  if (const auto& e = ctx.emission) {
    mesh->emitters.assign(n_patches, nullptr);
    std::size_t degenerate = 0;
    for (std::size_t k = 0; k < n_patches; ++k) {
      const PreparedPatch pp = prepare_patch(mesh->patch(k));
      if (!(pp.area > 0.0 && std::isfinite(pp.area))) {
        ++degenerate;
        continue;
      }
      auto light = located(s.loc, "", [&] {
        return std::make_unique<DiffuseAreaLight>(pp, e->L, e->scale_for(pp.area), e->twosided);
      });
      light->set_alpha(ctx.alpha);
      mesh->emitters[k] = light.get();
      ctx.scene.lights.push_back(std::move(light));
    }
    if (degenerate > 0)
      ctx.diag.note(s.loc, "shape 'bilinearmesh': " + std::to_string(degenerate) + " of " +
                               std::to_string(n_patches) +
                               " emitting patches have no area and emit nothing");
  }
  located(s.loc, "", [&] { ctx.scene.accel.add_analytic(std::move(mesh)); });
}

}  // namespace ruleta::render
