// Camera conventions (pbrt-v4), the filters' sample() against pdf() (chi-square, false alarm
// ≤ 1e-6), and the film's per-pixel mean and variance.
#include <gtest/gtest.h>

#include <cmath>

#include "render/cameras/camera.h"
#include "render/film.h"
#include "render/filters/filter.h"
#include "support/chi_square.h"

namespace ruleta::render {
namespace {

Transform look_at_z() { return Transform{}; }  // camera at the origin looking down +z

TEST(Camera, CentreRayLooksForwardAndRasterRoundTrips) {
  const Camera cam(look_at_z(), 64, 32, 40.0);
  const Ray r = cam.generate_ray({32, 16});
  EXPECT_NEAR(r.d.x, 0.0, 1e-12);
  EXPECT_NEAR(r.d.y, 0.0, 1e-12);
  EXPECT_NEAR(r.d.z, 1.0, 1e-12);
  for (Vec2 p : {Vec2{0.5, 0.5}, Vec2{63.2, 1.7}, Vec2{10, 30}}) {
    const auto back = cam.raster_of_ray(cam.position(), cam.generate_ray(p).d);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->x, p.x, 1e-9);
    EXPECT_NEAR(back->y, p.y, 1e-9);
  }
  // Raster +y runs down the image: the top row looks up (+y in camera space); +x is right.
  EXPECT_GT(cam.generate_ray({32, 0}).d.y, 0.0);
  EXPECT_GT(cam.generate_ray({64, 16}).d.x, 0.0);
}

TEST(Camera, FovSpansTheShorterAxis) {
  for (auto [w, h] : {std::pair{64, 32}, std::pair{32, 64}}) {
    const Camera cam(look_at_z(), w, h, 60.0);
    // The middle of the shorter axis' edge is 30° off axis.
    const Ray r = w > h ? cam.generate_ray({w / 2.0, 0.0}) : cam.generate_ray({0.0, h / 2.0});
    EXPECT_NEAR(std::acos(r.d.z) * 180.0 / kPi, 30.0, 1e-9);
  }
}

// The camera's direction pdf integrates to 1 over the image: ∫ pdf dω = Σ over raster cells
// of pdf·(dω/dA_raster)·dA. Checked by a fine midpoint sum in raster space.
TEST(Camera, DirectionPdfIsNormalised) {
  const Camera cam(look_at_z(), 40, 30, 50.0);
  double total = 0.0;
  const int n = 400;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 p{(i + 0.5) * 40.0 / n, (j + 0.5) * 30.0 / n};
      const Vec3 d = cam.generate_ray(p).d;
      // dω = cos³θ dA_plane for the plane at z = 1; dA_plane per raster area = A/(W H).
      const double c = d.z;
      total += cam.pdf_direction(cam.position(), d) * c * c * c * cam.image_plane_area() / (n * n);
    }
  EXPECT_NEAR(total, 1.0, 1e-9);
}

TEST(Filter, SamplesFollowTheirPdf) {
  for (const Filter& f :
       {Filter::box({0.5, 0.5}), Filter::triangle({1.0, 2.0}), Filter::gaussian({1.5, 1.5}, 0.5)}) {
    const Vec2 r = f.radius();
    const auto result = ruleta::test::chi_square_test(
        ruleta::test::SquareDomain({-r.x, -r.y}, {r.x, r.y}, 24, 24),
        [&](Vec2 u) { return f.sample(u); }, [&](Vec2 d) { return f.pdf(d); });
    EXPECT_TRUE(result.passed()) << result.report();
  }
}

TEST(Film, MeanAndVarianceOfPixel) {
  Film film(2, 1);
  for (double v : {1.0, 2.0, 3.0, 6.0}) film.add_sample(1, 0, Rgb(v));
  const auto img = film.image(), var = film.variance_image();
  EXPECT_FLOAT_EQ(img[3], 3.0f);
  // s² = ((−2)² + 1 + 0 + 9)/3 = 14/3; variance of the mean s²/n = 14/12.
  EXPECT_FLOAT_EQ(var[3], float(14.0 / 12.0));
  EXPECT_EQ(img[0], 0.0f);
  film.add_splat(0, 0, Rgb(8.0));
  film.set_splat_normalisation(4.0);
  EXPECT_FLOAT_EQ(film.image()[0], 2.0f);
}

}  // namespace
}  // namespace ruleta::render
