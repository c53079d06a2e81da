// Shapes: orientation rules, interactions, intersection, and the chi-square tests of triangle
// solid-angle sampling and sphere cone sampling (directions seen from reference points,
// against the pdf of the point a ray in that direction hits).
// False-alarm rate: every chi-square test case uses α = 1e-6 split over its subtests (Šidák).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mc/rng.h"
#include "mc/warps.h"
#include "render/shapes/sphere.h"
#include "render/shapes/triangle_mesh.h"
#include "render_test_util.h"
#include "support/chi_square.h"

namespace ruleta::test {
namespace {

using render::Frame;

TEST(TriangleMeshShape, GeometricNormalFollowsPbrtOrientationRule) {
  // n = normalize(cross(p0 − p2, p1 − p2)): for (0,0,0), (1,0,0), (0,1,0) that is +z.
  auto m = one_triangle_mesh({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  Triangle t = render::triangle(m, 0);
  const Vec3 n = t.geometric_normal({0.3, 0.3});
  EXPECT_NEAR(n.z, 1.0, 1e-15);
  m.flip_normals = true;
  EXPECT_NEAR(render::triangle(m, 0).geometric_normal({0.3, 0.3}).z, -1.0, 1e-15);
  // With shading normals the geometric normal agrees with them, whatever flip_normals says.
  m.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  EXPECT_NEAR(render::triangle(m, 0).geometric_normal({0.3, 0.3}).z, 1.0, 1e-15);
  m.normals = {0, 0.2f, -1, 0, 0, -1, 0.1f, 0, -1};
  m.flip_normals = false;
  EXPECT_NEAR(render::triangle(m, 0).geometric_normal({0.3, 0.3}).z, -1.0, 1e-15);
}

TEST(TriangleMeshShape, InteractionRecomputesPointAndInterpolates) {
  auto m = one_triangle_mesh({0, 0, 0}, {2, 0, 0}, {0, 2, 0});
  m.normals = {0, 0, -1, 0, 0, -1, 0, 0, -1};
  m.uvs = {0, 0, 1, 0, 0, 1};
  const auto si = hit_triangle(m, {0.5, 0.5, 3.0}, {0, 0, -1});
  ASSERT_TRUE(si);
  EXPECT_NEAR(si->p.x, 0.5, 1e-15);
  EXPECT_NEAR(si->p.y, 0.5, 1e-15);
  EXPECT_EQ(si->p.z, 0.0);
  EXPECT_NEAR(si->t, 3.0, 1e-14);
  EXPECT_NEAR(si->ng.z, -1.0, 1e-15);  // follows N
  EXPECT_NEAR(si->ns.z, -1.0, 1e-15);
  EXPECT_NEAR(si->uv.x, 0.25, 1e-12);
  EXPECT_NEAR(si->uv.y, 0.25, 1e-12);
  EXPECT_NEAR(si->shading.s.x, 1.0, 1e-12);  // s along dp/du = +x
  EXPECT_NEAR(si->wo.z, 1.0, 1e-15);
  EXPECT_GT(si->offset, 0.0);
}

// The per-triangle shortcut (TriangleFrame::constant_shading: no vertex normals, or three
// equal ones) gives the interaction the general per-hit computation gives, for every
// combination of normals, uvs and flip_normals, at random barycentrics.
TEST(TriangleMeshShape, ConstantShadingFrameAgreesWithPerHitComputation) {
  mc::RandomStream rng(17, 0);
  int constant = 0;
  for (int normals = 0; normals < 4; ++normals)
    for (int uvs = 0; uvs < 2; ++uvs)
      for (int flip = 0; flip < 2; ++flip) {
        auto m = one_triangle_mesh({0.1, -0.2, 0.3}, {2.0, 0.1, -0.4}, {0.3, 1.7, 0.5}, flip == 1);
        if (normals == 1)
          m.normals = {0.1f, 0.2f, 0.9f, 0.1f, 0.2f, 0.9f, 0.1f, 0.2f, 0.9f};  // equal, not unit
        if (normals == 2)
          m.normals = {-0.1f, 0.2f,  -0.9f, -0.1f, 0.2f,
                       -0.9f, -0.1f, 0.2f,  -0.9f};  // equal, flipped side
        if (normals == 3)
          m.normals = {0.1f, 0.2f, 0.9f, 0.0f, 0.0f, 1.0f, 0.1f, 0.2f, 0.9f};  // varying
        if (uvs == 1) m.uvs = {0.0f, 0.0f, 0.7f, 0.1f, 0.2f, 0.9f};
        const render::TriangleFrame fast = render::triangle_frame(m, 0);
        EXPECT_EQ(fast.constant_shading, normals != 3);
        constant += fast.constant_shading;
        render::TriangleFrame general = fast;
        general.constant_shading = false;
        for (int k = 0; k < 20; ++k) {
          const Vec2 b = mc::square_to_uniform_triangle({rng.uniform(), rng.uniform()});
          const Ray ray{{0.5, 0.4, 3.0}, {0.1, -0.2, -1.0}, render::kInfinity};
          const SurfaceInteraction a = render::triangle_interaction(m, fast, 0, b, ray);
          const SurfaceInteraction g = render::triangle_interaction(m, general, 0, b, ray);
          for (const auto& [x, y] : {std::pair{a.p, g.p},
                                     {a.ng, g.ng},
                                     {a.ns, g.ns},
                                     {a.wo, g.wo},
                                     {a.shading.s, g.shading.s},
                                     {a.shading.t, g.shading.t},
                                     {a.shading.n, g.shading.n}})
            EXPECT_LT(length(x - y), 1e-14)
                << "normals " << normals << " uvs " << uvs << " flip " << flip;
          EXPECT_NEAR(a.uv.x, g.uv.x, 1e-15);
          EXPECT_NEAR(a.uv.y, g.uv.y, 1e-15);
          EXPECT_EQ(a.t, g.t);
          EXPECT_EQ(a.offset, g.offset);
        }
      }
  EXPECT_EQ(constant, 12);
}

// PreparedTriangle: barycentric gradients recover the barycentrics of points of the plane, and
// the constant orientation is the one Triangle::oriented_normal gives at every point.
TEST(TriangleMeshShape, PreparedTriangleBarycentricsAndOrientation) {
  auto m = one_triangle_mesh({0.1, -0.2, 0.3}, {2.0, 0.1, -0.4}, {0.3, 1.7, 0.5}, true);
  for (int normals = 0; normals < 3; ++normals) {
    if (normals == 1)
      m.normals = {0.1f, 0.2f, 0.9f, 0.0f, 0.1f, 1.0f, 0.2f, 0.0f, 0.8f};  // one side
    if (normals == 2)
      m.normals = {0.1f, 0.2f, 0.9f, 0.0f, 0.1f, -1.0f, 0.2f, 0.0f, 0.8f};  // both sides
    const Triangle tri = render::triangle(m, 0);
    const render::PreparedTriangle pt = render::prepare_triangle(tri);
    EXPECT_EQ(pt.constant_normal, normals != 2);
    EXPECT_NEAR(pt.area, tri.area(), 1e-15);
    mc::RandomStream rng(5, normals);
    for (int k = 0; k < 100; ++k) {
      const Vec2 b = mc::square_to_uniform_triangle({rng.uniform(), rng.uniform()});
      const Vec3 d = tri.point(b) - tri.p2;
      EXPECT_NEAR(dot(d, pt.g0), b.x, 1e-14);
      EXPECT_NEAR(dot(d, pt.g1), b.y, 1e-14);
      EXPECT_LT(length(pt.normal_at(b) - tri.geometric_normal(b)), 1e-14);
    }
  }
}

// The spherical-vs-area decision: area sampling where the centroid bound says the triangle is
// small and far (triangle_samples_by_area), and otherwise where Ω lies outside
// [kMinSphericalSolidAngle, kMaxSphericalSolidAngle] — decided from tan(Ω/2) without an
// arctangent, so it must agree with Ω itself away from the thresholds: pdf = 1/Ω (spherical),
// else the converted area density.
TEST(TriangleSampling, RegimeDecisionMatchesSolidAngleThresholds) {
  const auto m = one_triangle_mesh({0, 0, 0}, {1, 0, 0}, {0.2, 0.9, 0});
  const Triangle tri = render::triangle(m, 0);
  const render::PreparedTriangle pt = render::prepare_triangle(tri);
  const Vec3 c = (tri.p0 + tri.p1 + tri.p2) / 3.0;
  int spherical = 0, area = 0, far = 0;
  for (double h : {0.0004, 0.001, 0.05, 0.1, 0.3, 0.6, 1.0, 2.0, 3.0, 5.0, 20.0, 100.0}) {
    const Vec3 ref{c.x, c.y, h};
    const double omega = render::triangle_solid_angle(tri, ref);
    const double pdf = render::triangle_pdf_solid_angle(tri, ref, c);
    const double d2 = h * h;
    const double area_pdf = d2 / (1.0 * tri.area());  // cos θ_l = 1 at the centroid below ref
    const bool by_area = render::triangle_samples_by_area(pt, ref);
    far += by_area;
    if (by_area || omega < 0.999 * render::kMinSphericalSolidAngle ||
        omega > 1.001 * render::kMaxSphericalSolidAngle) {
      EXPECT_NEAR(pdf, area_pdf, 1e-9 * area_pdf) << "h " << h;
      ++area;
    } else if (omega > 1.001 * render::kMinSphericalSolidAngle &&
               omega < 0.999 * render::kMaxSphericalSolidAngle) {
      EXPECT_NEAR(pdf, 1.0 / omega, 1e-12 / omega) << "h " << h;
      ++spherical;
    }
    // The sampler agrees with its pdf in both regimes.
    const auto s = render::triangle_sample_solid_angle(tri, ref, {0.3, 0.6});
    ASSERT_TRUE(s) << "h " << h;
    const auto si = hit_triangle(m, ref, s->p - ref);
    ASSERT_TRUE(si);
    EXPECT_NEAR(s->pdf, render::triangle_pdf_solid_angle(tri, ref, si->p), 1e-9 * s->pdf)
        << "h " << h;
    // Spherical samples carry their direction and distance (DiffuseAreaLight uses them).
    if (s->distance > 0.0) {
      EXPECT_NEAR(length(s->wi), 1.0, 1e-12);
      EXPECT_LT(length(ref + s->wi * s->distance - s->p), 1e-12 * (1 + h)) << "h " << h;
    }
    const bool is_spherical = !by_area && omega >= render::kMinSphericalSolidAngle &&
                              omega <= render::kMaxSphericalSolidAngle;
    if (is_spherical && std::abs(std::log(omega / render::kMinSphericalSolidAngle)) > 1e-3 &&
        std::abs(std::log(omega / render::kMaxSphericalSolidAngle)) > 1e-3) {
      EXPECT_GT(s->distance, 0.0) << "h " << h;
    }
  }
  EXPECT_GE(spherical, 6);
  EXPECT_GE(area, 4);
  EXPECT_GE(far, 3);
}

// The centroid bound is a bound: wherever it picks area sampling, Ω < kAreaSamplingSolidAngle
// (random triangles and references over several scales; every case asserted), and it is not
// vacuous: some references within a few bound distances are decided by it.
TEST(TriangleSampling, AreaSamplingBoundNeverExceedsItsSolidAngle) {
  mc::RandomStream rng(2024, 3);
  int decided = 0;
  for (int k = 0; k < 20000; ++k) {
    const double scale = std::pow(10.0, 4.0 * rng.uniform() - 2.0);
    auto point = [&] {
      return Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5} * scale;
    };
    const auto m = one_triangle_mesh(point(), point(), point());
    const Triangle tri = render::triangle(m, 0);
    if (!(tri.area() > 1e-6 * scale * scale)) continue;
    const render::PreparedTriangle pt = render::prepare_triangle(tri);
    const Vec3 dir = normalize(Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5});
    const Vec3 ref =
        pt.centroid + dir * (std::sqrt(pt.area_sampling_distance2) * (0.5 + 1.5 * rng.uniform()));
    if (!render::triangle_samples_by_area(pt, ref)) continue;
    ++decided;
    EXPECT_LT(render::triangle_solid_angle(tri, ref), render::kAreaSamplingSolidAngle)
        << "case " << k;
  }
  EXPECT_GT(decided, 5000);
}

TEST(TriangleMeshShape, ValidateRejectsBadMeshes) {
  auto m = one_triangle_mesh({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  m.indices = {0, 1, 3};
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m.indices = {0, 1, 2};
  m.normals = {0, 0, 1};
  EXPECT_THROW(m.validate(), std::invalid_argument);
}

TEST(TriangleMeshShape, SolidAngleFormulaMatchesOctant) {
  // The octant triangle (1,0,0), (0,1,0), (0,0,1) seen from the origin: Ω = 4π/8.
  auto m = one_triangle_mesh({1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  EXPECT_NEAR(render::triangle_solid_angle(render::triangle(m, 0), {0, 0, 0}), render::kPi / 2,
              1e-14);
}

// Chi-square of the direction wi = normalize(p − ref) of triangle_sample_solid_angle against
// triangle_pdf_solid_angle of the point a ray (ref, wi) hits, in a frame whose +z points at the
// triangle's centroid.
ChiSquareResult triangle_direction_test(const TriangleMeshShape& m, Vec3 ref, double subtests) {
  const Triangle tri = render::triangle(m, 0);
  ChiSquareOptions opt;
  opt.subtests = subtests;
  opt.samples = 500'000;
  return chi_square_test(
      TrianglePlaneDomain(tri, ref, 32, 32),
      [&](Vec2 u) -> std::optional<Vec3> {
        const auto s = render::triangle_sample_solid_angle(tri, ref, u);
        if (!s) return std::nullopt;
        return normalize(s->p - ref);
      },
      [&](Vec3 w) {
        const auto si = hit_triangle(m, ref, w);
        return si ? render::triangle_pdf_solid_angle(tri, ref, si->p) : 0.0;
      },
      opt, "triangle solid angle");
}

TEST(TriangleSampling, SolidAngleChiSquareFromSeveralPoints) {
  const auto m = one_triangle_mesh({0, 0, 0}, {1, 0, 0}, {0.2, 0.9, 0});
  const std::vector<Vec3> refs = {
      {0.3, 0.3, 1.0},     // above: spherical sampling
      {2.0, -1.0, 0.5},    // oblique
      {6.0, -4.0, 2.0},    // far: area sampling by the centroid bound
      {0.4, 0.3, -0.2},    // below (the back side)
      {3.0, 3.0, 0.02},    // grazing: tiny solid angle, area fallback
      {2.0, 1.5, 0.05},    // grazing, spherical sampling
      {30.0, 20.0, 15.0},  // far: tiny solid angle, area fallback
      {0.4, 0.3, 0.0005},  // almost on it: huge solid angle, area fallback
      {0.4, 0.3, 0.05},    // close: a large solid angle, spherical sampling
  };
  for (Vec3 ref : refs) {
    const auto r = triangle_direction_test(m, ref, static_cast<double>(refs.size()));
    EXPECT_TRUE(r.passed()) << "ref (" << ref.x << "," << ref.y << "," << ref.z << ")\n"
                            << r.report();
  }
}

TEST(TriangleSampling, AreaSamplingIsUniformInBarycentrics) {
  const auto m = one_triangle_mesh({0, 0, 0}, {3, 0, 0}, {0.2, 0.9, 1});
  const Triangle tri = render::triangle(m, 0);
  const double A = tri.area();
  const auto r = chi_square_test(
      TriangleDomain(16, 16),
      [&](Vec2 u) {
        const auto s = render::triangle_sample_area(tri, u);
        EXPECT_NEAR(s.pdf * A, 1.0, 1e-12);
        // Barycentrics of s.p by least squares on the two edges.
        const Vec3 e0 = tri.p0 - tri.p2, e1 = tri.p1 - tri.p2, d = s.p - tri.p2;
        const double a = dot(e0, e0), b = dot(e0, e1), c = dot(e1, e1), x = dot(d, e0),
                     y = dot(d, e1);
        const double det = a * c - b * b;
        return Vec2{(c * x - b * y) / det, (a * y - b * x) / det};
      },
      [&](Vec2 b) { return render::triangle_pdf_area(tri) * 2.0 * A; });
  EXPECT_TRUE(r.passed()) << r.report();
}

TEST(Sphere, IntersectionFromOutsideAndInside) {
  const SphereShape s{{1, 2, 3}, 2.0};
  auto t = render::intersect(s, Ray{{1, 2, -7}, {0, 0, 1}});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 8.0, 1e-12);
  t = render::intersect(s, Ray{{1, 2, 3}, {0, 0, 2}});  // from the center, unnormalised d
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 1.0, 1e-15);
  EXPECT_FALSE(render::intersect(s, Ray{{1, 2, -7}, {0, 0, -1}}));
  EXPECT_FALSE(render::intersect(s, Ray{{1, 2, -7}, {0, 0, 1}, 4.0}));  // tmax before the sphere
  EXPECT_FALSE(render::intersect(s, Ray{{3.0001, 2, -7}, {0, 0, 1}}));  // just misses
  // A distant origin: the stable quadratic keeps the near root accurate.
  const SphereShape tiny{{0, 0, 0}, 1e-3};
  t = render::intersect(tiny, Ray{{0, 0, -1e5}, {0, 0, 1}});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 1e5 - 1e-3, 1e-9);
}

// segment_meets_sphere (occlusion) answers as intersect() does: on shadow segments from random
// points toward the sphere's near points, ended at the light sampler's offset (the case its
// fast test settles), on segments through the sphere, and on ones ending inside it or just
// short of it.
TEST(Sphere, SegmentTestAgreesWithIntersection) {
  mc::RandomStream rng(11, 0);
  int hits = 0, misses = 0;
  for (double scale : {1.0, 1e4}) {
    const SphereShape s{Vec3{0.3, -0.2, 0.5} * scale, 0.7 * scale};
    for (int i = 0; i < 20000; ++i) {
      const Vec3 o = s.center + mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()}) *
                                    (s.radius * (1.0 + 4.0 * rng.uniform()) + 1e-3 * scale);
      const auto smp = render::sphere_sample_solid_angle(s, o, {rng.uniform(), rng.uniform()});
      ASSERT_TRUE(smp);
      const Vec3 end =
          smp->p + smp->n * smp->offset;  // a shadow ray's end, as sample_li offsets it
      const double k = rng.uniform();
      const Vec3 target = k < 0.5 ? end : s.center + (end - s.center) * (0.2 + 1.6 * rng.uniform());
      for (const Ray& r :
           {Ray{o, end - o, 1.0 - 1e-6}, Ray{o, target - o, 1.0 - 1e-6}, Ray{o, target - o, 3.0}}) {
        const bool expected = render::intersect(s, r).has_value();
        ASSERT_EQ(render::segment_meets_sphere(s, r), expected) << "scale " << scale << " i " << i;
        (expected ? hits : misses) += 1;
      }
    }
  }
  EXPECT_GT(hits, 10000);
  EXPECT_GT(misses, 10000);
}

TEST(Sphere, InteractionNormalAndUv) {
  SphereShape s{{0, 0, 0}, 2.0};
  auto si = hit_sphere(s, {0, -5, 0}, {0, 1, 0});
  ASSERT_TRUE(si);
  EXPECT_NEAR(si->ng.y, -1.0, 1e-15);
  EXPECT_NEAR(si->uv.x, 0.75, 1e-12);  // φ = 3π/2
  EXPECT_NEAR(si->uv.y, 0.5, 1e-12);   // θ = π/2
  s.reverse_orientation = true;
  si = hit_sphere(s, {0, -5, 0}, {0, 1, 0});
  EXPECT_NEAR(si->ng.y, 1.0, 1e-15);
  EXPECT_NEAR(length(si->p), 2.0, 1e-15);
}

ChiSquareResult sphere_direction_test(const SphereShape& s, Vec3 ref, double subtests) {
  const bool inside = render::sphere_contains(s, ref);
  const Frame f = Frame::from_normal(inside ? Vec3{0, 0, 1} : normalize(s.center - ref));
  double zmin = -1.0;
  if (!inside) {
    const double sin2 = s.radius * s.radius / length_squared(s.center - ref);
    zmin = std::max(-1.0, std::sqrt(std::max(0.0, 1.0 - sin2)) - 1e-3);
  }
  ChiSquareOptions opt;
  opt.subtests = subtests;
  opt.samples = 500'000;
  return chi_square_test(
      SphereDomain(24, 48, zmin, 1.0),
      [&](Vec2 u) -> std::optional<Vec3> {
        const auto smp = render::sphere_sample_solid_angle(s, ref, u);
        if (!smp) return std::nullopt;
        return f.to_local(normalize(smp->p - ref));
      },
      [&](Vec3 wl) {
        const auto si = hit_sphere(s, ref, f.to_world(wl));
        return si ? render::sphere_pdf_solid_angle(s, ref, si->p) : 0.0;
      },
      opt, "sphere solid angle");
}

TEST(SphereSampling, ConeAndInsideChiSquare) {
  const SphereShape s{{0.5, -0.2, 1.0}, 0.7};
  const std::vector<Vec3> refs = {
      {0.5, -0.2, 4.0},    // outside, cone of ~10°
      {0.5, 1.0, 1.0},     // near: wide cone
      {0.5, -0.2, 1.701},  // just outside the surface: a hemisphere-wide cone
      {20.0, 5.0, -3.0},   // far: a narrow cone
      {0.6, -0.1, 1.2},    // inside: area sampling
  };
  for (Vec3 ref : refs) {
    const auto r = sphere_direction_test(s, ref, static_cast<double>(refs.size()));
    EXPECT_TRUE(r.passed()) << "ref (" << ref.x << "," << ref.y << "," << ref.z << ")\n"
                            << r.report();
  }
}

TEST(SphereSampling, ConePointsLieOnTheVisibleSide) {
  const SphereShape s{{0, 0, 0}, 1.0};
  const Vec3 ref{0, 0, 3};
  mc::RandomStream rng(5, 0);
  for (int i = 0; i < 10000; ++i) {
    const auto smp = render::sphere_sample_solid_angle(s, ref, {rng.uniform(), rng.uniform()});
    ASSERT_TRUE(smp);
    EXPECT_NEAR(length(smp->p), 1.0, 1e-14);
    EXPECT_GE(dot(smp->n, ref - smp->p), -1e-9);  // faces the reference point
    EXPECT_GE(smp->p.z, 1.0 / 3.0 - 1e-9);        // within the visible cap z ≥ r²/d
  }
}

}  // namespace
}  // namespace ruleta::test
