// The disk (pbrt-v4 `disk`): intersections (t, normal, uv, dp/du, dp/dv, inner radius, partial
// φmax, orientation), the chi-square test of its area sampling in (ρ², φ) cells, pdf = 1/A, the
// irradiance of a disk light on its axis against E = π L (r²/(d² + r²) − r_i²/(d² + r_i²)) by a
// z-test, and the scene route (an emitting disk renders as L, bad parameters are located
// errors). False-alarm rate: α = 1e-6 per chi-square test, |z| < 5.3 for the z-tests.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "render/lights/diffuse_area.h"
#include "render/shapes/disk.h"
#include "render/shapes/shape_test_util.h"
#include "support/chi_square.h"

namespace ruleta::test {
namespace {

using render::DiskShape;
using render::kPi;
using render::Ray;

const Transform kIdentity{};

TEST(Disk, IntersectionPointNormalAndUv) {
  const DiskShape d(frame_of(kIdentity), 0.5, 2.0, 0.5, 2.0 * kPi);
  const Ray down{{1.0, 0.0, 3.0}, {0.0, 0.0, -1.0}, render::kInfinity};
  const auto t = d.intersect(down);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.5, 1e-15);
  const auto si = d.interaction(down, *t);
  EXPECT_NEAR(length(si.p - Vec3{1.0, 0.0, 0.5}), 0.0, 1e-15);
  EXPECT_NEAR(si.ng.z, 1.0, 1e-15);
  EXPECT_NEAR(si.uv.x, 0.0, 1e-15);
  EXPECT_NEAR(si.uv.y, (2.0 - 1.0) / 1.5, 1e-15);  // v = (r − ρ)/(r − r_i)
  EXPECT_NEAR(length(si.dpdu - Vec3{0.0, 2.0 * kPi, 0.0}), 0.0, 1e-14);
  EXPECT_NEAR(length(si.dpdv - Vec3{-1.5, 0.0, 0.0}), 0.0, 1e-15);
  EXPECT_NEAR(si.t, 2.5, 1e-15);
  EXPECT_GT(si.offset, 0.0);
  // From below: the same point and the same (one-sided) normal.
  const Ray up{{1.0, 0.0, -1.0}, {0.0, 0.0, 2.0}, render::kInfinity};
  ASSERT_TRUE(d.intersect(up));
  EXPECT_NEAR(*d.intersect(up), 0.75, 1e-15);
  EXPECT_NEAR(d.interaction(up, *d.intersect(up)).ng.z, 1.0, 1e-15);
  // Misses: inside the inner radius, beyond the radius, parallel, behind, past tmax.
  EXPECT_FALSE(d.intersect(Ray{{0.3, 0.2, 3.0}, {0, 0, -1}, render::kInfinity}));
  EXPECT_FALSE(d.intersect(Ray{{2.01, 0.0, 3.0}, {0, 0, -1}, render::kInfinity}));
  EXPECT_FALSE(d.intersect(Ray{{1.0, 0.0, 0.5}, {1, 0, 0}, render::kInfinity}));
  EXPECT_FALSE(d.intersect(Ray{{1.0, 0.0, 3.0}, {0, 0, 1}, render::kInfinity}));
  EXPECT_FALSE(d.intersect(Ray{{1.0, 0.0, 3.0}, {0, 0, -1}, 2.4}));
}

TEST(Disk, PartialPhiMaxAndOrientation) {
  const DiskShape quarter(frame_of(kIdentity), 0.0, 1.0, 0.0, 0.5 * kPi);
  const auto hit = [&](double x, double y) {
    return quarter.intersect(Ray{{x, y, 1.0}, {0, 0, -1}, render::kInfinity});
  };
  ASSERT_TRUE(hit(0.5, 0.5));
  const Ray r{{0.5, 0.5, 1.0}, {0, 0, -1}, render::kInfinity};
  EXPECT_NEAR(quarter.interaction(r, 1.0).uv.x, 0.5, 1e-15);  // φ = π/4 of π/2
  EXPECT_FALSE(hit(-0.5, 0.5));
  EXPECT_FALSE(hit(0.5, -0.1));
  EXPECT_NEAR(quarter.area(), 0.25 * kPi, 1e-15);
  // ReverseOrientation turns the normal around.
  const DiskShape reversed(frame_of(kIdentity, true), 0.0, 1.0, 0.0, 2.0 * kPi);
  EXPECT_NEAR(reversed.interaction(r, 1.0).ng.z, -1.0, 1e-15);
  // A rotation by 90° about x takes the object's +z to world −y; scale 2, translation.
  const Transform m = similarity(2.0, {1, 0, 0}, 0.5 * kPi, {1, 2, 3});
  const DiskShape placed(frame_of(m), 0.0, 1.0, 0.0, 2.0 * kPi);
  const Ray toward{{1.5, 10.0, 3.5}, {0, -1, 0}, render::kInfinity};
  const auto t = placed.intersect(toward);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 8.0, 1e-12);
  const auto si = placed.interaction(toward, *t);
  EXPECT_NEAR(si.ng.y, -1.0, 1e-12);
  EXPECT_NEAR(placed.area(), 4.0 * kPi, 1e-12);
  // A mirror (handedness swap) turns it around as ReverseOrientation does.
  Transform mirror;
  mirror.m[2][2] = -1.0;
  EXPECT_NEAR(DiskShape(frame_of(mirror), 0.0, 1.0, 0.0, 2.0 * kPi).interaction(r, 1.0).ng.z, 1.0,
              1e-15);  // M⁻ᵀ(+z) = −z, flipped
}

// Samples of a placed annulus sector, mapped back to object space, binned by (ρ², φ): equal-area
// cells, expected counts from the density (1/A)·½ s² per unit ρ² and φ (s² = 4, the world area
// of an object unit area).
TEST(Disk, AreaSamplingChiSquare) {
  const Transform m = similarity(2.0, normalize(Vec3{1, 2, 3}), 0.7, {-1, 0.5, 2});
  const ObjectFrame f = frame_of(m);
  const double r = 1.5, ri = 0.5, phi_max = 1.5 * kPi;
  const DiskShape d(f, 0.25, r, ri, phi_max);
  EXPECT_NEAR(d.area(), 0.5 * phi_max * (r * r - ri * ri) * 4.0, 1e-12);
  ChiSquareOptions opt;
  opt.samples = 400'000;
  const auto result = chi_square_test(
      SquareDomain({ri * ri, 0.0}, {r * r, phi_max}, 16, 24),
      [&](Vec2 u) {
        const auto s = d.sample_area(u);
        EXPECT_DOUBLE_EQ(s.pdf, 1.0 / d.area());
        const Vec3 p = f.to_object.point(s.p);
        EXPECT_NEAR(p.z, 0.25, 1e-12);
        EXPECT_NEAR(length(s.n - normalize(m.vector({0, 0, 1}))), 0.0, 1e-12);
        return Vec2{p.x * p.x + p.y * p.y, render::azimuth(p.x, p.y)};
      },
      [&](Vec2) { return 0.5 * 4.0 / d.area(); }, opt, "disk area");
  EXPECT_TRUE(result.passed()) << result.report();
}

// E at a point on the axis, facing the disk, from an emitting annulus of world radii s r, s r_i
// at distance s·h: E = π L (R²/(D² + R²) − R_i²/(D² + R_i²)); the estimate of sample_li's
// L cos θ / p_ω against it, and pdf_li of the hit point against the sample's density.
TEST(Disk, AreaLightIrradianceOnTheAxis) {
  const double s = 2.0, r = 1.0, ri = 0.4, h = 1.5, L = 3.0;
  const Transform m = similarity(s, normalize(Vec3{0.3, -1, 0.2}), 1.1, {0.5, 1, -2});
  auto disk = std::make_shared<DiskShape>(frame_of(m), 0.0, r, ri, 2.0 * kPi);
  const render::DiffuseAreaLight light(disk, render::Rgb(L));
  const Vec3 axis = normalize(m.vector({0, 0, 1}));
  const Vec3 ref = m.point({0, 0, h});
  const double R = s * r, Ri = s * ri, D = s * h;
  const double expected = kPi * L * (R * R / (D * D + R * R) - Ri * Ri / (D * D + Ri * Ri));
  const Estimate e = light_estimate(light, ref, -axis, 200'000, 42);
  EXPECT_LT(std::abs(e.mean - expected), kZThreshold * e.standard_error)
      << e.mean << " vs " << expected << " ± " << e.standard_error;
  EXPECT_LT(e.standard_error, 0.01 * expected);
  // Behind the disk (one-sided): nothing.
  EXPECT_FALSE(light.sample_li({m.point({0, 0, -h}), axis, axis}, {0.3, 0.4}));
  // pdf_li of the point a ray toward the sample hits is the sample's density.
  mc::RandomStream rng(3, 0);
  for (int i = 0; i < 100; ++i) {
    const auto ls = light.sample_li({ref, -axis, -axis}, {rng.uniform(), rng.uniform()});
    ASSERT_TRUE(ls);
    const Ray ray{ref, ls->wi, render::kInfinity};
    const auto t = disk->intersect(ray);
    ASSERT_TRUE(t);
    const double pdf = light.pdf_li({ref, -axis, -axis}, ls->wi, disk->interaction(ray, *t));
    EXPECT_NEAR(pdf, ls->pdf_solid_angle, 1e-9 * pdf);
  }
  EXPECT_NEAR(light.power().g, kPi * L * disk->area(), 1e-9);
}

const std::string kHeader =
    "LookAt 0 0 5  0 0 0  0 1 0\n"
    "Camera \"perspective\" \"float fov\" [ 20 ]\n"
    "Film \"rgb\" \"integer xresolution\" [ 8 ] \"integer yresolution\" [ 8 ]\n"
    "WorldBegin\n";

// A camera on the axis sees an emitting disk that fills its view: every pixel is L.
TEST(Disk, SceneEmitsAndRendersWithoutFindings) {
  expect_single_light_renders_as(
      kHeader +
          "AttributeBegin\n"
          "AreaLightSource \"diffuse\" \"rgb L\" [ 2 2 2 ]\n"
          "Shape \"disk\" \"float radius\" [ 3 ] \"float height\" [ 0.5 ]\n"
          "  \"float innerradius\" [ 0 ] \"float phimax\" [ 360 ]\n"
          "AttributeEnd\n",
      2.0);
}

TEST(Disk, BadParametersAreLocatedErrors) {
  EXPECT_EQ(located_build_error(kHeader + "Shape \"disk\" \"float radius\" [ -1 ]\n"),
            "5:14 disk: 'radius' must be positive and finite, got -1");
  EXPECT_EQ(located_build_error(kHeader + "Shape \"disk\" \"float innerradius\" [ 1 ]\n"),
            "5:14 disk: 'innerradius' must lie in [0, radius), got 1");
  EXPECT_EQ(located_build_error(kHeader + "Shape \"disk\" \"float phimax\" [ 0 ]\n"),
            "5:14 disk: 'phimax' must be positive, got 0");
  const auto b = build_collecting(kHeader + "Shape \"disk\" \"float phimax\" [ 400 ]\n");
  ASSERT_EQ(b.notes.size(), 1u);
  EXPECT_EQ(b.notes[0], "5:14 disk: 'phimax' above 360 clamped to 360");
}

}  // namespace
}  // namespace ruleta::test
