// Bilinear patches (pbrt-v4 `bilinearmesh`): ray intersections of a non-planar patch against
// the analytic surface p(u, v) (hits, misses, t, uv, normal), the chi-square tests of area
// sampling (cells in (u, v), expected counts from p_A |p_u × p_v| with the area element from the
// analytic derivatives) and of the spherical rectangle (cells in the rectangle's (u, v), density
// (1/Ω) cos θ_l / d² · |e_u||e_v|), the irradiance of a rectangle light at a point under its
// corner against the form factor of a rectangle (z-test, both samplers), pdf_li against the
// sample densities, the scene route (an emitting patch renders as L, bad parameters are located
// errors), a planar quad against two triangles, and an emitting mesh under path, lighttracer
// and bdpt. False-alarm rate: α = 1e-6 per chi-square test, |z| < 5.3 for the z-tests.
#include "render/shapes/bilinear_patch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "render/accel.h"
#include "render/integrators/integrator.h"
#include "render/lights/diffuse_area.h"
#include "render/render_scene_util.h"
#include "render/shapes/shape_test_util.h"
#include "support/chi_square.h"

namespace ruleta::test {
namespace {

using render::BilinearPatch;
using render::kInfinity;
using render::kPi;
using render::Ray;

BilinearPatch saddle() {
  BilinearPatch b;
  b.p00 = {0.0, 0.0, 0.0};
  b.p10 = {1.0, 0.1, 0.4};
  b.p01 = {-0.1, 1.0, -0.3};
  b.p11 = {1.2, 1.1, 0.9};
  return b;
}

// p(u, v) and its partial derivatives written out.
Vec3 surface(const BilinearPatch& b, double u, double v) {
  return b.p00 * ((1 - u) * (1 - v)) + b.p10 * (u * (1 - v)) + b.p01 * ((1 - u) * v) +
         b.p11 * (u * v);
}
Vec3 surface_normal(const BilinearPatch& b, double u, double v) {
  const Vec3 pu = (b.p10 - b.p00) * (1 - v) + (b.p11 - b.p01) * v;
  const Vec3 pv = (b.p01 - b.p00) * (1 - u) + (b.p11 - b.p10) * u;
  return cross(pu, pv);
}

TEST(BilinearPatch, IntersectionAgainstTheSurface) {
  const BilinearPatch b = saddle();
  mc::RandomStream rng(7, 0);
  int exact = 0;
  for (int i = 0; i < 2000; ++i) {
    const double u = 0.02 + 0.96 * rng.uniform(), v = 0.02 + 0.96 * rng.uniform();
    const Vec3 target = surface(b, u, v);
    const Vec3 dir = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const Vec3 o = target + dir * (0.5 + 3.0 * rng.uniform());
    const Ray ray{o, (target - o) * 0.7, kInfinity};  // unnormalised: t = 1/0.7 at the target
    const auto h = render::intersect(b, ray);
    ASSERT_TRUE(h);
    // The hit lies on the ray and on the surface, not beyond the target.
    EXPECT_LT(length(surface(b, h->uv.x, h->uv.y) - (o + ray.d * h->t)), 1e-12);
    EXPECT_LE(h->t, 1.0 / 0.7 + 1e-12);
    if (std::abs(h->t - 1.0 / 0.7) < 1e-9) {
      ++exact;
      EXPECT_NEAR(h->uv.x, u, 1e-9);
      EXPECT_NEAR(h->uv.y, v, 1e-9);
      const auto si = render::patch_interaction(b, h->uv, ray, b.offset());
      EXPECT_LT(length(si.p - target), 1e-12);
      EXPECT_LT(length(si.ng - normalize(surface_normal(b, u, v))), 1e-9);
      EXPECT_LT(length(si.dpdu - ((b.p10 - b.p00) * (1 - v) + (b.p11 - b.p01) * v)), 1e-9);
      EXPECT_NEAR(si.uv.x, u, 1e-9);
      EXPECT_NEAR(si.t, 1.0 / 0.7, 1e-9);
    }
  }
  EXPECT_GT(exact, 1500);  // the others meet the saddle twice and stop at the nearer hit
  // Misses: away from the patch, pointing away, past tmax, beside it.
  EXPECT_FALSE(render::intersect(b, Ray{{0.5, 0.5, 3.0}, {0, 0, 1}, kInfinity}));
  EXPECT_FALSE(render::intersect(b, Ray{{3.0, 3.0, 3.0}, {0, 0, -1}, kInfinity}));
  EXPECT_FALSE(render::intersect(b, Ray{{-2.0, 0.5, 0.0}, {0, 1, 0}, kInfinity}));
  const Vec3 c = surface(b, 0.5, 0.5);
  EXPECT_FALSE(render::intersect(b, Ray{c + Vec3{0, 0, 2}, {0, 0, -1}, 1.5}));
  ASSERT_TRUE(render::intersect(b, Ray{c + Vec3{0, 0, 2}, {0, 0, -1}, kInfinity}));
  // Orientation: flip_normals turns ng; shading normals decide when given.
  BilinearPatch f = b;
  f.flip_normals = true;
  const Ray down{c + Vec3{0, 0, 2}, {0, 0, -1}, kInfinity};
  const auto h = render::intersect(f, down);
  ASSERT_TRUE(h);
  const Vec3 n = normalize(surface_normal(b, h->uv.x, h->uv.y));
  EXPECT_LT(length(render::patch_interaction(f, h->uv, down, 0).ng + n), 1e-12);
  f.has_normals = true;
  f.n00 = f.n10 = f.n01 = f.n11 = n;
  EXPECT_LT(length(render::patch_interaction(f, h->uv, down, 0).ng - n), 1e-12);
}

// Rays leaving a point of the saddle on either side, offset by the patch's offset along the
// side's normal, do not find the patch again within 1e-6 (a real second hit of the saddle lies
// farther).
TEST(BilinearPatch, SpawnedRaysDoNotReHitThePatch) {
  const Transform m = similarity(1e3, normalize(Vec3{1, 2, -1}), 0.4, {2e3, -5e2, 1e3});
  BilinearPatch b = saddle();
  b.p00 = m.point(b.p00), b.p10 = m.point(b.p10), b.p01 = m.point(b.p01), b.p11 = m.point(b.p11);
  mc::RandomStream rng(11, 0);
  for (int i = 0; i < 20000; ++i) {
    const Vec2 uv{rng.uniform(), rng.uniform()};
    const Vec3 p = b.point(uv), n = b.geometric_normal(uv);
    Vec3 w = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    const Vec3 side = dot(w, n) > 0.0 ? n : -n;
    const Ray ray{p + side * b.offset(), w, kInfinity};
    const auto h = render::intersect(b, ray);
    if (h) {
      EXPECT_GT(h->t, 1e-6 * 1e3) << i;
    }
  }
}

// Two patches in one Accel geometry: each hit names its patch (primitive) and its light.
TEST(BilinearPatch, MeshIsOneGeometryOfPatches) {
  BilinearPatch a, c;
  a.p00 = {0, 0, 0}, a.p10 = {1, 0, 0}, a.p01 = {0, 1, 0}, a.p11 = {1, 1, 0.3};
  c.p00 = {1, 0, 0}, c.p10 = {2, 0, 0}, c.p01 = {1, 1, 0.3}, c.p11 = {2, 1, 0};
  auto mesh = std::make_shared<render::BilinearPatchMesh>(std::vector<BilinearPatch>{a, c});
  const render::DiffuseAreaLight light(render::prepare_patch(c), render::Rgb(1.0));
  mesh->emitters = {nullptr, &light};
  render::Accel accel;
  EXPECT_EQ(accel.add_analytic(mesh), 0);
  accel.commit();
  const auto ha = accel.intersect(Ray{{0.5, 0.5, 2}, {0, 0, -1}, kInfinity});
  const auto hc = accel.intersect(Ray{{1.5, 0.5, 2}, {0, 0, -1}, kInfinity});
  ASSERT_TRUE(ha && hc);
  EXPECT_EQ(ha->primitive, 0);
  EXPECT_EQ(hc->primitive, 1);
  EXPECT_EQ(ha->area_light, nullptr);
  EXPECT_EQ(hc->area_light, &light);
  EXPECT_NEAR(hc->p.z, 2.0 - hc->t, 1e-12);
  EXPECT_NEAR(hc->p.z, 0.3 * 0.5 * 0.5, 1e-12);  // p(½, ½) of c
  EXPECT_TRUE(accel.occluded(Ray{{1.5, 0.5, 2}, {0, 0, -1}, 10.0}));
  EXPECT_FALSE(accel.occluded(Ray{{2.5, 0.5, 2}, {0, 0, -1}, 10.0}));
  EXPECT_NEAR(mesh->area(), render::prepare_patch(a).area + render::prepare_patch(c).area, 1e-12);
}

// A triangle-shaped patch (p00 = p10): N vanishes on the collapsed edge, the normal does not.
TEST(BilinearPatch, CollapsedEdgeKeepsItsNormal) {
  BilinearPatch b;
  b.p00 = b.p10 = {0, 0, 0};
  b.p01 = {0, 1, 0}, b.p11 = {1, 1, 0};
  EXPECT_EQ(length(b.area_normal({0.5, 0.0})), 0.0);
  EXPECT_LT(length(b.geometric_normal({0.5, 0.0}) - Vec3{0, 0, 1}), 1e-12);
  EXPECT_NEAR(render::prepare_patch(b).area, 0.5, 1e-12);
  const auto h = render::intersect(b, Ray{{0.2, 0.5, 1}, {0, 0, -1}, kInfinity});
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 1.0, 1e-12);
}

TEST(BilinearPatch, UvAndParametersOf) {
  BilinearPatch b = saddle();
  b.has_uvs = true;
  b.uv00 = {0.0, 0.0}, b.uv10 = {2.0, 0.0}, b.uv01 = {0.0, 3.0}, b.uv11 = {2.0, 3.0};
  const Vec3 c = surface(b, 0.25, 0.75);
  const Ray ray{c + Vec3{0.1, 0.2, 2.0}, Vec3{-0.1, -0.2, -2.0}, kInfinity};
  const auto h = render::intersect(b, ray);
  ASSERT_TRUE(h);
  const auto si = render::patch_interaction(b, h->uv, ray, 0);
  EXPECT_NEAR(si.uv.x, 0.5, 1e-9);
  EXPECT_NEAR(si.uv.y, 2.25, 1e-9);
  // s = 2u, t = 3v: dp/ds = ½ dp/du, dp/dt = ⅓ dp/dv.
  EXPECT_LT(length(si.dpdu - b.dpdu(0.75) * 0.5), 1e-9);
  EXPECT_LT(length(si.dpdv - b.dpdv(0.25) / 3.0), 1e-9);
  const Vec2 uv = b.parameters_of(c);
  EXPECT_NEAR(uv.x, 0.25, 1e-12);
  EXPECT_NEAR(uv.y, 0.75, 1e-12);
}

// Area sampling of the saddle: the density per unit area it reports, times the analytic area
// element, is the density of (u, v); 20 × 20 cells. The area is the integral of the element.
TEST(BilinearPatch, AreaSamplingChiSquare) {
  const render::PreparedPatch p = render::prepare_patch(saddle());
  ASSERT_FALSE(p.rectangle);
  const BilinearPatch b = saddle();
  ChiSquareOptions opt;
  opt.samples = 400'000;
  const auto result = chi_square_test(
      SquareDomain({0.0, 0.0}, {1.0, 1.0}, 20, 20),
      [&](Vec2 u) {
        const auto s = render::patch_sample_area(p, u);
        const Vec2 uv = b.parameters_of(s.p);
        EXPECT_NEAR(s.pdf, render::patch_pdf_area(p, uv), 1e-9 * s.pdf);
        return uv;
      },
      [&](Vec2 uv) {
        return render::patch_pdf_area(p, uv) * length(surface_normal(b, uv.x, uv.y));
      },
      opt, "bilinear patch area");
  EXPECT_TRUE(result.passed()) << result.report();
  // The area against a fine midpoint sum of the element.
  double a = 0.0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      a += length(surface_normal(b, (i + 0.5) / n, (j + 0.5) / n)) / (double(n) * n);
  EXPECT_NEAR(p.area, a, 1e-5 * a);
}

// A rotated rectangle of sides 2 × 1.5.
BilinearPatch rectangle() {
  const Transform m = similarity(1.0, normalize(Vec3{1, -2, 0.5}), 0.8, {0.3, -0.2, 1.5});
  BilinearPatch r;
  r.p00 = m.point({0, 0, 0});
  r.p10 = m.point({2, 0, 0});
  r.p01 = m.point({0, 1.5, 0});
  r.p11 = m.point({2, 1.5, 0});
  return r;
}

// Without a reference normal the samples are uniform in Ω: density (1/Ω) cos θ_l/d² |e_u||e_v|
// in the rectangle's (u, v). With one, the cosine warp: the density of the samples is the pdf
// (patch_pdf_solid_angle, which inverts the warp and the map) times the same Jacobian.
TEST(BilinearPatch, SphericalRectangleChiSquare) {
  const render::PreparedPatch p = render::prepare_patch(rectangle());
  ASSERT_TRUE(p.rectangle);
  const BilinearPatch& r = p.patch;
  const Vec3 ref{-0.4, 0.6, -0.5};
  const double omega = render::rectangle_solid_angle(r, ref);
  ASSERT_GT(omega, 0.1);
  const Vec3 eu = r.p10 - r.p00, ev = r.p01 - r.p00;
  const Vec3 n = normalize(cross(eu, ev));
  for (const Vec3 ns : {Vec3{}, normalize(Vec3{1.0, -0.3, 0.4})}) {
    const bool warped = length_squared(ns) > 0.0;
    ChiSquareOptions opt;
    opt.samples = 400'000;
    opt.subtests = 2;
    const auto jacobian = [&](Vec3 x) {  // dω/d(u, v) at the rectangle's point x
      const Vec3 d = x - ref;
      const double d2 = length_squared(d);
      return std::abs(dot(n, d)) / (d2 * std::sqrt(d2)) * length(eu) * length(ev);
    };
    const auto result = chi_square_test(
        SquareDomain({0.0, 0.0}, {1.0, 1.0}, 20, 20),
        [&](Vec2 u) {
          const auto s = render::patch_sample_solid_angle(p, ref, u, ns);
          EXPECT_TRUE(s);
          const double pdf = render::patch_pdf_solid_angle(p, ref, s->p, ns);
          EXPECT_NEAR(s->pdf, pdf, 1e-6 * pdf);
          if (!warped) {
            EXPECT_NEAR(s->pdf, 1.0 / omega, 1e-12);
          }
          return Vec2{dot(s->p - r.p00, eu) / dot(eu, eu), dot(s->p - r.p00, ev) / dot(ev, ev)};
        },
        [&](Vec2 uv) {
          const Vec3 x = r.p00 + eu * uv.x + ev * uv.y;
          const double pdf = warped ? render::patch_pdf_solid_angle(p, ref, x, ns) : 1.0 / omega;
          return pdf * jacobian(x);
        },
        opt, warped ? "spherical rectangle, cosine warp" : "spherical rectangle");
    EXPECT_TRUE(result.passed()) << result.report();
  }
}

// A point under a corner of an a × b rectangle at height c, facing it: E = π L F with
// F = (1/2π)[A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²))], A = a/c, B = b/c.
TEST(BilinearPatch, RectangleLightIrradianceAgainstTheFormFactor) {
  const double a = 2.0, b = 1.5, c = 1.2, L = 3.0;
  BilinearPatch r;
  r.p00 = {0, 0, c}, r.p10 = {a, 0, c}, r.p01 = {0, b, c}, r.p11 = {a, b, c};
  r.flip_normals = true;  // emits downward
  const double A = a / c, B = b / c;
  const double F = (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                    B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
                   (2.0 * kPi);
  const double expected = kPi * L * F;
  const Vec3 ref{0, 0, 0}, up{0, 0, 1};
  render::PreparedPatch spherical = render::prepare_patch(r);
  render::PreparedPatch by_area = spherical;
  by_area.rectangle = false;  // area sampling of the same rectangle
  for (const auto* prepared : {&spherical, &by_area}) {
    const render::DiffuseAreaLight light(*prepared, render::Rgb(L));
    const Estimate e = light_estimate(light, ref, up, 200'000, 42);
    EXPECT_LT(std::abs(e.mean - expected), kZThreshold * e.standard_error)
        << e.mean << " vs " << expected << " ± " << e.standard_error;
    EXPECT_LT(e.standard_error, 0.01 * expected);
    EXPECT_FALSE(light.sample_li({{0.5, 0.5, 2 * c}, up, up}, {0.3, 0.4}));  // behind it
    EXPECT_NEAR(light.power().g, kPi * L * a * b, 1e-9);
  }
}

// pdf_li of the point a ray toward a light sample hits is the sample's density, for the
// spherical rectangle and for area sampling of the saddle (both sides).
TEST(BilinearPatch, PdfLiMatchesTheSamples) {
  for (const BilinearPatch& b : {rectangle(), saddle()}) {
    const render::DiffuseAreaLight light(render::prepare_patch(b), render::Rgb(1.0), 1.0, true);
    mc::RandomStream rng(3, 0);
    const Vec3 ref{0.4, 0.3, -1.5};
    const Vec3 nref = normalize(Vec3{0.2, -0.5, 1.0});
    int checked = 0;
    for (int i = 0; i < 200; ++i) {
      const auto ls = light.sample_li({ref, nref, nref}, {rng.uniform(), rng.uniform()});
      ASSERT_TRUE(ls);
      const Ray ray{ref, ls->wi, kInfinity};
      const auto h = render::intersect(b, ray);
      ASSERT_TRUE(h);
      if (std::abs(h->t - ls->distance) > 1e-6) continue;  // the saddle, met nearer first
      ++checked;
      const auto si = render::patch_interaction(b, h->uv, ray, 0);
      const double pdf = light.pdf_li({ref, nref, nref}, ls->wi, si);
      EXPECT_NEAR(pdf, ls->pdf_solid_angle, 1e-6 * pdf);
      const auto le = light.pdf_le(Ray{si.p, -ls->wi, kInfinity}, si.ng);
      EXPECT_NEAR(le.area, ls->pdf_emit_area, 1e-6 * le.area);
    }
    EXPECT_GT(checked, 150);
  }
}

// A point on a one-sided rectangle light's back (a hit there, on the patch's own plane up to
// rounding) sees the light edge-on and receives nothing from it: light sampling's estimate
// L |cos θ| / pdf is 0 there, as it is a hair behind the plane. (The spherical rectangle from
// such a point subtends Ω → 2π at the point itself; sampled by it, every sample landed on the
// point, in any direction, and the estimate was of order L.)
TEST(BilinearPatch, PointOnTheLightsBackReceivesNothingByLightSampling) {
  const BilinearPatch b = rectangle();
  const render::DiffuseAreaLight light(render::prepare_patch(b), render::Rgb(1.0));
  mc::RandomStream rng(5, 0);
  for (const Vec2 at : {Vec2{0.3, 0.6}, Vec2{0.71, 0.18}}) {
    const Vec3 n_back = -b.geometric_normal(at);
    for (const double behind : {0.0, 1e-12}) {
      const Vec3 ref = b.point(at) + n_back * behind;
      double estimate = 0.0;
      for (int i = 0; i < 1000; ++i) {
        const auto ls = light.sample_li({ref, n_back, n_back}, {rng.uniform(), rng.uniform()});
        if (ls) estimate += ls->radiance.r * std::abs(dot(n_back, ls->wi)) / ls->pdf_solid_angle;
      }
      EXPECT_LT(estimate / 1000, 1e-6) << at.x << " " << at.y << " behind " << behind;
    }
  }
}

const std::string kHeader =
    "LookAt 0 0 5  0 0 0  0 1 0\n"
    "Camera \"perspective\" \"float fov\" [ 20 ]\n"
    "Film \"rgb\" \"integer xresolution\" [ 8 ] \"integer yresolution\" [ 8 ]\n"
    "WorldBegin\n";

TEST(BilinearPatch, SceneEmitsAndRendersWithoutFindings) {
  expect_single_light_renders_as(kHeader +
                                     "AttributeBegin\n"
                                     "AreaLightSource \"diffuse\" \"rgb L\" [ 2 2 2 ]\n"
                                     "Shape \"bilinearmesh\"\n"
                                     "  \"point3 P\" [ -3 -3 0  3 -3 0  -3 3 0  3 3 0 ]\n"
                                     "AttributeEnd\n",
                                 2.0);
}

TEST(BilinearPatch, BadParametersAreLocatedErrors) {
  const std::string shape = "Shape \"bilinearmesh\" \"point3 P\" [ 0 0 0  1 0 0  0 1 0  1 1 0 ]\n";
  EXPECT_EQ(located_build_error(kHeader + shape + "  \"integer indices\" [ 0 1 2 ]\n"),
            "6:3 parameter 'indices' needs a multiple of 4 values, found 3");
  EXPECT_EQ(located_build_error(kHeader + shape + "  \"integer indices\" [ 0 1 2 4 ]\n"),
            "6:3 parameter 'indices': index 4 out of range (4 vertices)");
  EXPECT_EQ(located_build_error(kHeader + shape + "  \"point2 uv\" [ 0 0  1 0  0 1 ]\n"),
            "6:3 parameter 'uv' has 3 entries for 4 vertices");
  EXPECT_EQ(located_build_error(kHeader + shape + "  \"float uv\" [ 0 0  1 0  0 1  1 1 ]\n"), "");
  const auto b = build_collecting(kHeader + shape + "  \"integer faceIndices\" [ 0 1 ]\n");
  ASSERT_EQ(b.notes.size(), 1u);
  EXPECT_EQ(b.notes[0],
            "6:3 parameter 'faceIndices' has 2 values for 1 patches (ignored, as pbrt-v4 ignores "
            "them)");
  EXPECT_TRUE(b.unsupported.empty());
  const auto e = build_collecting(kHeader + shape + "  \"string emissionfilename\" \"e.exr\"\n");
  ASSERT_EQ(e.unsupported.size(), 1u);
  EXPECT_EQ(located_build_error(kHeader + shape + "  \"normal N\" [ 0 0 1 ]\n"),
            "6:3 parameter 'N' has 1 normals for 4 vertices");
  EXPECT_EQ(located_build_error(kHeader +
                                "Shape \"bilinearmesh\" \"point3 P\" [ 0 0 0  1 0 0  0 1 0 ]\n"),
            "5:1 bilinearmesh without \"integer indices\" needs exactly 4 vertices, found 3");
}

// A lit diffuse quad seen by the camera, as one bilinear patch and as two triangles: the same
// image (region means by z-tests).
TEST(BilinearPatch, PlanarQuadRendersAsTwoTriangles) {
  const std::string head =
      "LookAt 0 -4 3  0 0 0  0 0 1\n"
      "Camera \"perspective\" \"float fov\" [ 40 ]\n"
      "Film \"rgb\" \"integer xresolution\" [ 16 ] \"integer yresolution\" [ 12 ]\n"
      "WorldBegin\n"
      "AttributeBegin\n"
      "  AreaLightSource \"diffuse\" \"rgb L\" [ 4 4 4 ]\n"
      "  Translate 0.5 0.3 2\n"
      "  ReverseOrientation\n"
      "  Shape \"disk\" \"float radius\" [ 0.7 ]\n"
      "AttributeEnd\n"
      "Material \"diffuse\" \"rgb reflectance\" [ 0.6 0.5 0.4 ]\n"
      "Rotate 20 0 0 1\n";
  const std::string P = "\"point3 P\" [ -1.5 -1 0  1.8 -1.2 0  -1.3 1.4 0  1.6 1.1 0 ]\n";
  const auto quad = scene_from_text(head + "Shape \"bilinearmesh\" " + P);
  const auto tris = scene_from_text(head + "Shape \"trianglemesh\" " + P +
                                    "  \"integer indices\" [ 0 1 3  0 3 2 ]\n");
  std::vector<std::vector<RegionMean>> regions;
  for (const auto* scene : {&quad, &tris}) {
    render::IntegratorSettings s;
    s.maxdepth = 3;
    const auto r = render_scene(**scene, "path", 128, s, 5 + regions.size(), 0);
    regions.push_back(cell_means(*r.film, 16, 12));
  }
  EXPECT_GT(regions[0][5].mean, 0.05);  // the quad is lit where the camera looks
  expect_regions_agree(regions, 0, {"bilinear", "triangles"},
                       [](std::size_t k) { return cell_name(k, 4); });
}

// A rectangle light and a two-sided non-planar emitting patch over a floor of bilinear patches
// (one of them curved): path (mis), lighttracer and bdpt agree.
TEST(BilinearPatch, AreaLightsUnderEveryIntegrator) {
  const std::string scene_text =
      std::string(kAgreementCamera) +
      "AttributeBegin\n"
      "  AreaLightSource \"diffuse\" \"rgb L\" [ 3 3 3 ]\n"
      "  Translate 0 0 3.5\n"
      "  ReverseOrientation\n"
      "  Shape \"bilinearmesh\" \"point3 P\" [ -1 -0.8 0  1 -0.8 0  -1 0.8 0  1 0.8 0 ]\n"
      "AttributeEnd\n"
      "AttributeBegin\n"
      "  AreaLightSource \"diffuse\" \"rgb L\" [ 0.8 0.6 0.4 ] \"bool twosided\" true\n"
      "  Shape \"bilinearmesh\" \"point3 P\" [ 1.5 0.5 0.2  2.5 0.8 0.5  1.6 1.0 1.8  2.4 1.2 1.0 "
      "]\n"
      "AttributeEnd\n"
      "Material \"diffuse\" \"rgb reflectance\" [ 0.6 0.6 0.6 ]\n"
      "Shape \"bilinearmesh\" \"point3 P\" [ -6 -6 0  0 -6 0  6 -6 0  -6 6 0  0 6 0.8  6 6 0 ]\n"
      "  \"integer indices\" [ 0 1 3 4  1 2 4 5 ]\n";
  const auto scene = scene_from_text(scene_text);
  ASSERT_EQ(scene->lights.size(), 2u);
  const std::vector<IntegratorVariant> variants = {
      {"path mis", "path", render::Strategy::mis, 256},
      {"lighttracer", "lighttracer", render::Strategy::mis, 256},
      {"bdpt", "bdpt", render::Strategy::mis, 128}};
  std::vector<std::string> names;
  const auto regions = variant_cell_means(*scene, variants, 3, 11, 16, 12, names);
  // The floor below the camera is lit by the downward rectangle (ReverseOrientation).
  for (std::size_t k = 8; k < 12; ++k) EXPECT_GT(regions[0][k].mean, 0.03) << cell_name(k, 4);
  expect_regions_agree(regions, 0, names, [](std::size_t k) { return cell_name(k, 4); });
}

}  // namespace
}  // namespace ruleta::test
