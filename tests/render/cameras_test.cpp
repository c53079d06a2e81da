// The projective cameras (camera.h): the orthographic projection and its screen window, the
// thin lens (every lens point's ray through a raster point meets the pinhole ray on the plane of
// focus), the importance functions of a lens camera (raster_of_ray inverts generate_ray, the
// direction density integrates to 1, W_e = p_lens p_dir / cos θ), and sample_wi's lens points
// against their solid-angle density by the chi-square harness (false alarm ≤ 1e-6 per case).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mc/rng.h"
#include "render/camera_test_util.h"
#include "render/cameras/camera.h"
#include "support/chi_square.h"

namespace ruleta::render {
namespace {

using test::look_at;

CameraModel lens_model(Projection p, double radius, double focal_distance) {
  CameraModel m;
  m.projection = p;
  m.fov_degrees = 50.0;
  m.lens_radius = radius;
  m.focal_distance = focal_distance;
  return m;
}

TEST(Camera, DefaultScreenWindowSpansTheShorterAxis) {
  const ScreenWindow wide = default_screen_window(2.0), tall = default_screen_window(0.5),
                     square = default_screen_window(1.0);
  EXPECT_EQ(wide.x0, -2.0);
  EXPECT_EQ(wide.x1, 2.0);
  EXPECT_EQ(wide.y0, -1.0);
  EXPECT_EQ(wide.y1, 1.0);
  EXPECT_EQ(tall.x1, 1.0);
  EXPECT_EQ(tall.y0, -2.0);
  EXPECT_EQ(tall.y1, 2.0);
  EXPECT_EQ(square.x1, 1.0);
  EXPECT_EQ(square.y1, 1.0);
}

TEST(Camera, OrthographicRaysLeaveTheScreenWindowAlongTheAxis) {
  CameraModel m;
  m.projection = Projection::orthographic;
  m.screen = ScreenWindow{-3.0, 1.0, -0.5, 1.5};
  const Camera cam(Transform{}, 40, 20, m);
  // Raster (0, 0) is the top-left corner: screen (x0, y1); raster (W, H) is (x1, y0).
  const Ray tl = cam.generate_ray({0, 0}), br = cam.generate_ray({40, 20}),
            mid = cam.generate_ray({20, 10});
  for (const Ray& r : {tl, br, mid}) {
    EXPECT_EQ(r.d.x, 0.0);
    EXPECT_EQ(r.d.y, 0.0);
    EXPECT_EQ(r.d.z, 1.0);
    EXPECT_EQ(r.o.z, 0.0);
  }
  EXPECT_NEAR(tl.o.x, -3.0, 1e-12);
  EXPECT_NEAR(tl.o.y, 1.5, 1e-12);
  EXPECT_NEAR(br.o.x, 1.0, 1e-12);
  EXPECT_NEAR(br.o.y, -0.5, 1e-12);
  EXPECT_NEAR(mid.o.x, -1.0, 1e-12);
  EXPECT_NEAR(mid.o.y, 0.5, 1e-12);
  EXPECT_FALSE(cam.supports_importance());
  EXPECT_FALSE(cam.raster_of_ray(mid.o, mid.d));
  EXPECT_FALSE(cam.sample_wi({0, 0, 5}, {0.5, 0.5}));
}

TEST(Camera, PerspectiveScreenWindowScalesTheFieldOfView) {
  // The screen window [0, 1] × [0, 1] at fov 90° is the quarter of the view up and to the right.
  CameraModel m;
  m.fov_degrees = 90.0;
  m.screen = ScreenWindow{0.0, 1.0, 0.0, 1.0};
  const Camera cam(Transform{}, 10, 10, m);
  const Ray bl = cam.generate_ray({0, 10}), tr = cam.generate_ray({10, 0});
  EXPECT_NEAR(bl.d.x, 0.0, 1e-12);
  EXPECT_NEAR(bl.d.y, 0.0, 1e-12);
  EXPECT_NEAR(tr.d.x / tr.d.z, 1.0, 1e-12);  // tan 45°
  EXPECT_NEAR(tr.d.y / tr.d.z, 1.0, 1e-12);
  EXPECT_NEAR(cam.image_plane_area(), 1.0, 1e-12);
}

// All lens points' rays through one raster point meet on the plane of focus where the lens
// centre's ray does; they start on the lens disk; and raster_of_ray sends each back there.
TEST(Camera, ThinLensFocusesItsFocalPlane) {
  const Transform t = look_at({1, 2, -3}, {0.5, 1.5, 2}, {0, 1, 0});
  for (Projection p : {Projection::perspective, Projection::orthographic}) {
    const double f = 4.0, r = 0.3;
    const Camera cam(t, 32, 24, lens_model(p, r, f));
    const Vec3 axis = cam.forward(), centre = cam.position();
    mc::RandomStream rng(5, 0);
    for (Vec2 raster : {Vec2{3.5, 20.25}, Vec2{16, 12}, Vec2{31.9, 0.1}}) {
      const Ray c = cam.generate_ray(raster);  // lens centre
      const Vec3 focus = c.at(f / dot(c.d, axis) - dot(c.o - centre, axis) / dot(c.d, axis));
      EXPECT_NEAR(dot(focus - centre, axis), f, 1e-9);
      for (int k = 0; k < 20; ++k) {
        const Vec2 u{rng.uniform(), rng.uniform()};
        const Ray ray = cam.generate_ray(raster, u);
        EXPECT_NEAR(length(ray.d), 1.0, 1e-12);
        const Vec3 on_lens = ray.o - centre;
        EXPECT_NEAR(dot(on_lens, axis), 0.0, 1e-12);
        EXPECT_LE(length(on_lens), r * (1 + 1e-12));
        EXPECT_NEAR(length(on_lens - (cam.lens_point(u) - centre)), 0.0, 1e-12);
        const Vec3 hit = ray.at(dot(focus - ray.o, axis) / dot(ray.d, axis));
        EXPECT_NEAR(length(hit - focus), 0.0, 1e-9) << "raster " << raster.x << "," << raster.y;
        if (p == Projection::perspective) {
          const auto back = cam.raster_of_ray(ray.o, ray.d);
          ASSERT_TRUE(back.has_value());
          EXPECT_NEAR(back->x, raster.x, 1e-9);
          EXPECT_NEAR(back->y, raster.y, 1e-9);
        }
      }
    }
  }
}

// From any lens point the direction density integrates to 1 over the image (a midpoint sum in
// raster space, dω = cos³θ dA on the plane of focus scaled to z = 1), and W_e = p_lens p_dir/cos θ.
TEST(Camera, LensImportanceIsNormalisedAndConsistent) {
  const Camera cam(Transform{}, 40, 30, lens_model(Projection::perspective, 0.25, 2.0));
  EXPECT_NEAR(cam.lens_area(), kPi * 0.0625, 1e-15);
  EXPECT_NEAR(cam.pdf_lens(), 1.0 / (kPi * 0.0625), 1e-12);
  for (Vec2 u : {Vec2{0.5, 0.5}, Vec2{0.9, 0.2}}) {
    double total = 0.0;
    const int n = 400;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Ray ray = cam.generate_ray({(i + 0.5) * 40.0 / n, (j + 0.5) * 30.0 / n}, u);
        const auto c = cam.importance_of(ray.o, ray.d);
        ASSERT_TRUE(c.has_value());
        const double cos = c->cos_theta;
        total += c->pdf_direction * cos * cos * cos * cam.image_plane_area() / (n * n);
        EXPECT_NEAR(c->importance, cam.pdf_lens() * c->pdf_direction / cos, 1e-12 * c->importance);
      }
    EXPECT_NEAR(total, 1.0, 1e-9);
  }
  // Outside the image: no importance; a margin widens it.
  const Vec3 o = cam.lens_point({0.5, 0.5});
  const Vec3 beyond = normalize(Vec3{1.01 * 4.0 / 3.0 * std::tan(25.0 * kPi / 180), 0, 1});
  EXPECT_EQ(cam.importance(o, beyond), 0.0);
  EXPECT_GT(cam.importance(o, beyond, {2, 2}), 0.0);
}

// Directions from a reference point toward the lens disk, parameterised by the point where they
// meet it in polar coordinates (ρ², φ): dA = ½ d(ρ²) dφ, dω = |cos θ| dA / d².
struct LensDomain {
  using Point = Vec3;
  Vec3 ref, centre, e1, e2, n;
  double radius;
  std::size_t nr, nphi;
  test::Grid grid() const { return {{0.0, 0.0}, {radius * radius, 2 * kPi}, nr, nphi}; }
  std::optional<Vec2> parameter(Vec3 w) const {
    if (!(std::abs(length(w) - 1.0) <= 1e-9)) return std::nullopt;
    const double dn = dot(w, n);
    if (dn == 0.0) return std::nullopt;
    const double t = dot(centre - ref, n) / dn;
    if (!(t > 0.0)) return std::nullopt;
    const Vec3 q = ref + w * t - centre;
    const double x = dot(q, e1), y = dot(q, e2), r2 = x * x + y * y;
    if (!(r2 <= radius * radius * (1 + 1e-12))) return std::nullopt;
    double phi = std::atan2(y, x);
    if (phi < 0) phi += 2 * kPi;
    return Vec2{std::min(r2, radius * radius), phi};
  }
  Vec3 on_lens(Vec2 s) const {
    const double rho = std::sqrt(s.x);
    return centre + e1 * (rho * std::cos(s.y)) + e2 * (rho * std::sin(s.y));
  }
  Vec3 point(Vec2 s) const { return normalize(on_lens(s) - ref); }
  double jacobian(Vec2 s) const {
    const Vec3 d = on_lens(s) - ref;
    const double d2 = dot(d, d);
    return 0.5 * std::abs(dot(d, n)) / (d2 * std::sqrt(d2));
  }
  std::string name() const { return "directions toward the lens disk (rho^2, phi)"; }
};

TEST(Camera, LensSamplingMatchesItsPdf) {
  const Transform rotated = look_at({0.5, -1, 2}, {0, 0, 8}, {0.2, 1, 0});
  const Transform cases[] = {Transform{}, rotated};
  for (const Transform& t : cases) {
    const Camera cam(t, 32, 32, lens_model(Projection::perspective, 0.4, 1.5));
    // A point well inside the view, so every lens point sees it on the image.
    const Vec3 ref = t.point({0.3, -0.2, 2.5});
    const LensDomain domain{ref,
                            cam.position(),
                            normalize(t.vector({1, 0, 0})),
                            normalize(t.vector({0, 1, 0})),
                            cam.forward(),
                            cam.lens_radius(),
                            12,
                            24};
    double worst = 0.0;
    const auto result = test::chi_square_test(
        domain,
        [&](Vec2 u) -> std::optional<Vec3> {
          const auto s = cam.sample_wi(ref, u);
          if (!s) return std::nullopt;
          worst = std::max(worst, std::abs(s->pdf() - cam.pdf_wi(ref, s->wi)) / s->pdf());
          return s->wi;
        },
        [&](Vec3 wi) { return cam.pdf_wi(ref, wi); });
    EXPECT_TRUE(result.passed()) << result.report();
    EXPECT_LT(worst, 1e-9) << "sample_wi's pdf against pdf_wi";
    EXPECT_EQ(result.absorbed, 0u) << "every lens point sees the reference point";
  }
}

TEST(Camera, PinholeSampleWiIsThePinhole) {
  const Camera cam(Transform{}, 16, 16, 60.0);
  const auto s = cam.sample_wi({0.1, 0.2, 3.0}, {0.3, 0.8});
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->p_lens, cam.position());
  EXPECT_EQ(cam.lens_area(), 1.0);
  EXPECT_NEAR(s->pdf(), s->distance * s->distance / dot(-s->wi, cam.forward()), 1e-12 * s->pdf());
  EXPECT_EQ(cam.pdf_wi({0.1, 0.2, 3.0}, s->wi), 0.0) << "a delta: no density";
}

}  // namespace
}  // namespace ruleta::render
