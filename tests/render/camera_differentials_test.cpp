// Camera::approximate_dp_dxy (pbrt-v4's Approximate_dp_dxy) against finite differences of
// generate_ray: the points where camera rays through raster (x ± h, y) and (x, y ± h) meet a
// plane, at the image centre. These are deterministic comparisons, each with the tolerance its
// approximation earns:
// - orthographic: the differential rays are the camera rays themselves, so the two agree to
//   rounding (1e-9) on any plane;
// - perspective: pbrt-v4 gives every point the *smallest* direction differential over the image,
//   that of a corner, where one pixel spans cos²θ… of the centre's angle: at fov 5° the corner's
//   is 0.29 % shorter (1 − √(1+t²)/(1+2t²), t = tan 2.5°), so 1 % bounds the difference;
// and the scale max(1/8, 1/√spp).
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera_test_util.h"
#include "render/cameras/camera.h"

namespace ruleta::render {
namespace {

// Where generate_ray(raster) meets the plane through q with normal n.
Vec3 hit(const Camera& cam, Vec2 raster, Vec3 q, Vec3 n) {
  const Ray r = cam.generate_ray(raster);
  return r.at(dot(q - r.o, n) / dot(r.d, n));
}

// Central differences of the hit point per pixel, at raster c.
PositionDifferentials finite_differences(const Camera& cam, Vec2 c, Vec3 q, Vec3 n) {
  const double h = 1e-3;
  return {(hit(cam, {c.x + h, c.y}, q, n) - hit(cam, {c.x - h, c.y}, q, n)) / (2 * h),
          (hit(cam, {c.x, c.y + h}, q, n) - hit(cam, {c.x, c.y - h}, q, n)) / (2 * h)};
}

void expect_close(Vec3 a, Vec3 b, double relative, const char* what) {
  EXPECT_LE(length(a - b), relative * length(b))
      << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y
      << ", " << b.z << ")";
}

struct Plane {
  Vec3 n;  // camera space
  const char* name;
};
const Plane kPlanes[] = {{{0, 0, -1}, "facing the camera"},
                         {{std::sin(1.0), 0, -std::cos(1.0)}, "tilted about y"},
                         {{0, std::sin(0.7), -std::cos(0.7)}, "tilted about x"}};

TEST(CameraDifferentials, OrthographicMatchesFiniteDifferences) {
  CameraModel m;
  m.projection = Projection::orthographic;
  m.screen = ScreenWindow{-2.0, 2.0, -1.0, 1.0};
  for (const Transform& t : {Transform{}, test::look_at({3, 1, -2}, {0, 0, 4}, {0, 1, 0.3})}) {
    const Camera cam(t, 40, 20, m);
    const Vec3 q = t.point({0, 0, 7});  // on the axis: the image centre
    for (const Plane& p : kPlanes) {
      const Vec3 n = t.vector(p.n);
      const PositionDifferentials fd = finite_differences(cam, {20, 10}, q, n);
      const PositionDifferentials a = cam.approximate_dp_dxy(q, n, 1);
      expect_close(a.dpdx, fd.dpdx, 1e-9, p.name);
      expect_close(a.dpdy, fd.dpdy, 1e-9, p.name);
    }
    // One pixel is 0.1 wide and high; +y in raster is down.
    const PositionDifferentials a = cam.approximate_dp_dxy(q, t.vector({0, 0, -1}), 1);
    expect_close(a.dpdx, t.vector({0.1, 0, 0}), 1e-9, "dp/dx");
    expect_close(a.dpdy, t.vector({0, -0.1, 0}), 1e-9, "dp/dy");
  }
}

TEST(CameraDifferentials, PerspectiveMatchesFiniteDifferencesAtTheCentre) {
  for (const Transform& t : {Transform{}, test::look_at({1, 2, 3}, {-2, 1, 9}, {0, 1, 0})}) {
    const Camera cam(t, 64, 64, 5.0);
    const Vec3 q = t.point({0, 0, 10});
    for (const Plane& p : kPlanes) {
      const Vec3 n = t.vector(p.n);
      const PositionDifferentials fd = finite_differences(cam, {32, 32}, q, n);
      const PositionDifferentials a = cam.approximate_dp_dxy(q, n, 1);
      expect_close(a.dpdx, fd.dpdx, 0.01, p.name);
      expect_close(a.dpdy, fd.dpdy, 0.01, p.name);
      // … and it is the smaller one, as pbrt-v4 means it (the corners' differential).
      EXPECT_LT(length(a.dpdx), length(fd.dpdx)) << p.name;
    }
  }
  // A lens does not change them (pbrt-v4 measures them at the lens centre).
  CameraModel lens;
  lens.fov_degrees = 5.0;
  lens.lens_radius = 0.2;
  lens.focal_distance = 10.0;
  const Camera pinhole(Transform{}, 64, 64, 5.0), thin(Transform{}, 64, 64, lens);
  const PositionDifferentials a = pinhole.approximate_dp_dxy({0, 0, 10}, {0, 0, -1}, 1),
                              b = thin.approximate_dp_dxy({0, 0, 10}, {0, 0, -1}, 1);
  expect_close(b.dpdx, a.dpdx, 1e-9, "lens");
  expect_close(b.dpdy, a.dpdy, 1e-9, "lens");
}

TEST(CameraDifferentials, ScaleWithSamplesPerPixel) {
  const Camera cam(Transform{}, 32, 32, 30.0);
  const Vec3 q{0.3, -0.2, 5}, n = normalize(Vec3{0.2, 0.1, -1});
  const PositionDifferentials one = cam.approximate_dp_dxy(q, n, 1);
  ASSERT_GT(length(one.dpdx), 0.0);
  for (auto [spp, scale] : {std::pair{4, 0.5}, std::pair{16, 0.25}, std::pair{64, 0.125},
                            std::pair{1000, 0.125}, std::pair{0, 1.0}}) {
    const PositionDifferentials s = cam.approximate_dp_dxy(q, n, spp);
    expect_close(s.dpdx, one.dpdx * scale, 1e-12, "dp/dx");
    expect_close(s.dpdy, one.dpdy * scale, 1e-12, "dp/dy");
  }
  // At the camera's own position there is no footprint: zero differentials, not NaN.
  const PositionDifferentials at_eye = cam.approximate_dp_dxy(cam.position(), n, 1);
  EXPECT_EQ(length(at_eye.dpdx), 0.0);
  EXPECT_EQ(length(at_eye.dpdy), 0.0);
}

}  // namespace
}  // namespace ruleta::render
