// The cylinder (pbrt-v4 `cylinder`): intersections from outside and inside (t, normal, uv,
// dp/du, dp/dv, the far hit past a cut-away φ range, a distant origin), the chi-square test of
// its area sampling in (z, φ) cells, pdf = 1/A, the solid angle an inward-emitting tube fills at
// a point of its axis, Ω = (φmax/2π) 2π (H₁/√(H₁² + R²) + H₂/√(H₂² + R²)), by a z-test of
// sample_li's L/p_ω, and the scene route. False-alarm rate: α = 1e-6 per chi-square test,
// |z| < 5.3 for the z-tests.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "render/lights/diffuse_area.h"
#include "render/shapes/cylinder.h"
#include "render/shapes/shape_test_util.h"
#include "support/chi_square.h"

namespace ruleta::test {
namespace {

using render::CylinderShape;
using render::kPi;
using render::Ray;

const Transform kIdentity{};

TEST(Cylinder, IntersectionFromOutsideAndInside) {
  const CylinderShape c(frame_of(kIdentity), 1.0, -1.0, 1.0, 2.0 * kPi);
  const Ray in{{3.0, 0.0, 0.5}, {-1.0, 0.0, 0.0}, render::kInfinity};
  auto t = c.intersect(in);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.0, 1e-15);
  auto si = c.interaction(in, *t);
  EXPECT_NEAR(length(si.p - Vec3{1.0, 0.0, 0.5}), 0.0, 1e-15);
  EXPECT_NEAR(si.ng.x, 1.0, 1e-15);
  EXPECT_NEAR(si.uv.x, 0.0, 1e-15);
  EXPECT_NEAR(si.uv.y, 0.75, 1e-15);
  EXPECT_NEAR(length(si.dpdu - Vec3{0.0, 2.0 * kPi, 0.0}), 0.0, 1e-14);
  EXPECT_NEAR(length(si.dpdv - Vec3{0.0, 0.0, 2.0}), 0.0, 1e-15);
  // From the axis outward: the far wall, the normal still outward.
  const Ray out{{0.0, 0.0, 0.0}, {0.0, 2.0, 0.0}, render::kInfinity};
  t = c.intersect(out);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 0.5, 1e-15);
  si = c.interaction(out, *t);
  EXPECT_NEAR(si.ng.y, 1.0, 1e-15);
  EXPECT_NEAR(si.uv.x, 0.25, 1e-15);
  EXPECT_NEAR(si.t, 0.5, 1e-15);
  // Misses: above zmax, parallel to the axis, beside the tube, past tmax.
  EXPECT_FALSE(c.intersect(Ray{{3.0, 0.0, 1.5}, {-1, 0, 0}, render::kInfinity}));
  EXPECT_FALSE(c.intersect(Ray{{0.5, 0.0, 5.0}, {0, 0, -1}, render::kInfinity}));
  EXPECT_FALSE(c.intersect(Ray{{3.0, 1.01, 0.0}, {-1, 0, 0}, render::kInfinity}));
  EXPECT_FALSE(c.intersect(Ray{{3.0, 0.0, 0.0}, {-1, 0, 0}, 1.9}));
  // Through the open top, out of the side.
  t = c.intersect(Ray{{0.0, 0.0, 2.5}, {0.5, 0.0, -1.0}, render::kInfinity});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.0, 1e-15);
  // A distant origin: the stable roots keep the near one accurate.
  t = c.intersect(Ray{{1e6, 0.0, 0.0}, {-1, 0, 0}, render::kInfinity});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 1e6 - 1.0, 1e-9);
}

TEST(Cylinder, PartialPhiMaxShowsTheFarWall) {
  const CylinderShape half(frame_of(kIdentity), 1.0, -1.0, 1.0, kPi);  // y ≥ 0
  const Ray front{{0.0, 3.0, 0.0}, {0.0, -1.0, 0.0}, render::kInfinity};
  ASSERT_TRUE(half.intersect(front));
  EXPECT_NEAR(*half.intersect(front), 2.0, 1e-15);
  // From −y the near wall (φ = 3π/2) is cut away: the far one at (0, 1, 0), seen from inside.
  const Ray back{{0.0, -3.0, 0.0}, {0.0, 1.0, 0.0}, render::kInfinity};
  const auto t = half.intersect(back);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 4.0, 1e-15);
  const auto si = half.interaction(back, *t);
  EXPECT_NEAR(si.ng.y, 1.0, 1e-15);
  EXPECT_NEAR(si.uv.x, 0.5, 1e-15);
  EXPECT_FALSE(half.intersect(Ray{{3.0, -0.5, 0.0}, {-1, 0, 0}, render::kInfinity}));
  EXPECT_NEAR(half.area(), 2.0 * kPi, 1e-15);
  // ReverseOrientation: normals inward.
  const CylinderShape reversed(frame_of(kIdentity, true), 1.0, -1.0, 1.0, 2.0 * kPi);
  EXPECT_NEAR(reversed.interaction(front, 2.0).ng.y, -1.0, 1e-15);
}

// Samples of a placed partial tube, mapped back to object space and binned by (z, φ): the
// density per unit z and φ is (1/A)·r·s² (s = 1.5, the similarity's scale).
TEST(Cylinder, AreaSamplingChiSquare) {
  const double s = 1.5, r = 0.8, z0 = -0.5, z1 = 1.25, phi_max = 1.25 * kPi;
  const Transform m = similarity(s, normalize(Vec3{-1, 0.5, 2}), 2.1, {3, -1, 0.5});
  const ObjectFrame f = frame_of(m);
  const CylinderShape c(f, r, z0, z1, phi_max);
  EXPECT_NEAR(c.area(), (z1 - z0) * r * phi_max * s * s, 1e-12);
  ChiSquareOptions opt;
  opt.samples = 400'000;
  const auto result = chi_square_test(
      SquareDomain({z0, 0.0}, {z1, phi_max}, 16, 24),
      [&](Vec2 u) {
        const auto smp = c.sample_area(u);
        EXPECT_DOUBLE_EQ(smp.pdf, 1.0 / c.area());
        const Vec3 p = f.to_object.point(smp.p);
        EXPECT_NEAR(std::hypot(p.x, p.y), r, 1e-12);
        const Vec3 n = normalize(m.vector({p.x, p.y, 0.0}));
        EXPECT_NEAR(length(smp.n - n), 0.0, 1e-12);
        return Vec2{p.z, render::azimuth(p.x, p.y)};
      },
      [&](Vec2) { return r * s * s / c.area(); }, opt, "cylinder area");
  EXPECT_TRUE(result.passed()) << result.report();
}

// A point of the axis inside an inward-emitting (ReverseOrientation) tube of radius R from
// H₂ below it to H₁ above it, φmax = 270°: ∫ L dω = L Ω with the Ω above.
TEST(Cylinder, AreaLightSolidAngleOnTheAxis) {
  const double s = 2.0, r = 1.0, z0 = -1.0, z1 = 2.0, L = 1.5, phi_max = 1.5 * kPi;
  const Transform m = similarity(s, normalize(Vec3{1, 1, 0}), 0.4, {0, 2, -1});
  auto tube = std::make_shared<CylinderShape>(frame_of(m, true), r, z0, z1, phi_max);
  const render::DiffuseAreaLight light(tube, render::Rgb(L));
  const double z_ref = 0.25;
  const Vec3 ref = m.point({0, 0, z_ref});
  const double R = s * r, H1 = s * (z1 - z_ref), H2 = s * (z_ref - z0);
  const double omega = (phi_max / (2.0 * kPi)) * 2.0 * kPi *
                       (H1 / std::sqrt(H1 * H1 + R * R) + H2 / std::sqrt(H2 * H2 + R * R));
  const Estimate e = light_estimate(light, ref, {}, 200'000, 7);
  EXPECT_LT(std::abs(e.mean - L * omega), kZThreshold * e.standard_error)
      << e.mean << " vs " << L * omega << " ± " << e.standard_error;
  EXPECT_LT(e.standard_error, 0.02 * L * omega);
  // pdf_li agrees with the sample's density at the point a ray toward it finds.
  mc::RandomStream rng(9, 0);
  for (int i = 0; i < 100; ++i) {
    const auto ls = light.sample_li({ref, {}, {}}, {rng.uniform(), rng.uniform()});
    ASSERT_TRUE(ls);
    const Ray ray{ref, ls->wi, render::kInfinity};
    const auto t = tube->intersect(ray);
    ASSERT_TRUE(t);
    const double pdf = light.pdf_li({ref, {}, {}}, ls->wi, tube->interaction(ray, *t));
    EXPECT_NEAR(pdf, ls->pdf_solid_angle, 1e-9 * pdf);
  }
}

const std::string kHeader =
    "LookAt 0 0 0  1 0 0  0 0 1\n"
    "Camera \"perspective\" \"float fov\" [ 20 ]\n"
    "Film \"rgb\" \"integer xresolution\" [ 8 ] \"integer yresolution\" [ 8 ]\n"
    "WorldBegin\n";

// A camera on the axis of an inward-emitting black tube looks at its wall: every pixel is L.
TEST(Cylinder, SceneEmitsInwardAndRendersWithoutFindings) {
  expect_single_light_renders_as(
      kHeader +
          "AttributeBegin\n"
          "ReverseOrientation\n"
          "Material \"diffuse\" \"rgb reflectance\" [ 0 0 0 ]\n"
          "AreaLightSource \"diffuse\" \"rgb L\" [ 0.5 0.5 0.5 ]\n"
          "Shape \"cylinder\" \"float radius\" [ 2 ] \"float zmin\" [ -3 ]\n"
          "  \"float zmax\" [ 3 ] \"float phimax\" [ 360 ]\n"
          "AttributeEnd\n",
      0.5);
}

TEST(Cylinder, BadParametersAreLocatedErrors) {
  EXPECT_EQ(located_build_error(kHeader + "Shape \"cylinder\" \"float radius\" [ -1 ]\n"),
            "5:18 cylinder: 'radius' must be positive and finite, got -1");
  EXPECT_EQ(located_build_error(kHeader +
                                "Shape \"cylinder\" \"float zmin\" [ 1 ] \"float zmax\" [ 1 ]\n"),
            "5:37 cylinder: 'zmin' and 'zmax' are equal (1): the cylinder is empty");
  EXPECT_EQ(located_build_error(kHeader + "Shape \"cylinder\" \"float phimax\" [ -5 ]\n"),
            "5:18 cylinder: 'phimax' must be positive, got -5");
  // zmin > zmax: swapped, as pbrt-v4 swaps them, with a note.
  const auto b =
      build_collecting(kHeader + "Shape \"cylinder\" \"float zmin\" [ 2 ] \"float zmax\" [ -1 ]\n");
  ASSERT_EQ(b.notes.size(), 1u);
  EXPECT_EQ(b.notes[0],
            "5:18 cylinder: 'zmin' (2) above 'zmax' (-1): swapped, as pbrt-v4 swaps them");
  const auto& c = b.scene->accel.analytic(0);
  EXPECT_NEAR(c.area(), 3.0 * 2.0 * kPi, 1e-12);
  // A non-uniform scale across the axis: the area is approximate (unsupported).
  const auto sheared = build_collecting(kHeader + "Scale 1 2 1\nShape \"cylinder\"\n");
  EXPECT_EQ(sheared.unsupported.size(), 1u);
  const auto stretched = build_collecting(kHeader + "Scale 2 2 5\nShape \"cylinder\"\n");
  EXPECT_TRUE(stretched.unsupported.empty());
}

}  // namespace
}  // namespace ruleta::test
