// Image metrics against values worked out by hand: compare_images (RMSE, relative MSE with
// ε = 1e-2, MAE, means), region_means on a grid that does not divide the image evenly, and
// downsample_box with partial edge blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "io/image_metrics.h"

namespace ruleta::io {
namespace {

Image grey_pixels(int w, int h, std::initializer_list<float> values) {
  Image im = make_image(w, h);
  std::size_t i = 0;
  for (float v : values) {
    for (int c = 0; c < 3; ++c) im.rgb[3 * i + c] = v;
    ++i;
  }
  return im;
}

TEST(ImageMetrics, IdenticalImagesHaveZeroError) {
  Image a = make_image(4, 3);
  for (std::size_t i = 0; i < a.rgb.size(); ++i) a.rgb[i] = 0.1f * i;
  const ImageComparison c = compare_images(a, a);
  EXPECT_EQ(c.rmse, 0.0);
  EXPECT_EQ(c.relmse, 0.0);
  EXPECT_EQ(c.mae, 0.0);
  EXPECT_EQ(c.mean, c.mean_reference);
  EXPECT_NEAR(c.mean, 0.1 * (35 * 36 / 2) / 36, 1e-6);
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.height, 3);
}

TEST(ImageMetrics, KnownDifference) {
  // One pixel a = (0.5, 0, 3) against b = (0, 0.1, 1): d = (0.5, −0.1, 2).
  Image a = make_image(1, 1), b = make_image(1, 1);
  a.rgb = {0.5f, 0.0f, 3.0f};
  b.rgb = {0.0f, 0.1f, 1.0f};
  const ImageComparison c = compare_images(a, b);
  const double d1 = -double(0.1f);  // the float 0.1 is not 0.1
  EXPECT_NEAR(c.mse, (0.25 + d1 * d1 + 4.0) / 3, 1e-12);
  EXPECT_NEAR(c.rmse, std::sqrt((0.25 + d1 * d1 + 4.0) / 3), 1e-12);
  // (0.25/0.01 + 0.01/0.02 + 4/1.01)/3 with b² + ε as the denominator.
  EXPECT_NEAR(c.relmse, (0.25 / 0.01 + d1 * d1 / (d1 * d1 + 0.01) + 4.0 / 1.01) / 3, 1e-9);
  EXPECT_NEAR(c.relmse, (25.0 + 0.5 + 3.9603960396) / 3, 1e-6);
  EXPECT_NEAR(c.mae, (0.5 + 0.1 + 2.0) / 3, 1e-7);
  EXPECT_NEAR(c.mean, 3.5 / 3, 1e-7);
  EXPECT_NEAR(c.mean_reference, 1.1 / 3, 1e-7);
  EXPECT_EQ(c.nonfinite, 0u);
}

TEST(ImageMetrics, SizeMismatchAndNonFiniteValues) {
  EXPECT_THROW(compare_images(make_image(2, 3), make_image(3, 2)), std::invalid_argument);
  EXPECT_THROW(compare_images(Image{}, Image{}), std::invalid_argument);
  Image a = make_image(2, 1);
  a.rgb[4] = std::nanf("");
  const ImageComparison c = compare_images(a, make_image(2, 1));
  EXPECT_EQ(c.nonfinite, 1u);
  EXPECT_TRUE(std::isnan(c.rmse));
}

TEST(ImageMetrics, RegionMeansOnAnUnevenGrid) {
  // 5 × 3, value x + 10y: a 2 × 2 grid splits columns {0,1}|{2,3,4} and rows {0}|{1,2}.
  Image im = make_image(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = float(x + 10 * y);
  const auto m = region_means(im, 2, 2);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_DOUBLE_EQ(m[0], 0.5);
  EXPECT_DOUBLE_EQ(m[1], 3.0);
  EXPECT_DOUBLE_EQ(m[2], 15.5);
  EXPECT_DOUBLE_EQ(m[3], 18.0);
  EXPECT_DOUBLE_EQ(region_means(im, 1, 1)[0], image_mean(im));
  EXPECT_THROW(region_means(im, 6, 1), std::invalid_argument);
  EXPECT_THROW(region_means(im, 1, 0), std::invalid_argument);
  const auto ch = channel_means(grey_pixels(2, 1, {1.0f, 2.0f}));
  EXPECT_DOUBLE_EQ(ch[0], 1.5);
  EXPECT_DOUBLE_EQ(ch[2], 1.5);
}

TEST(ImageMetrics, DownsampleBoxAveragesBlocks) {
  Image im = make_image(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = float(x + 10 * y + 100 * c);
  const Image d = downsample_box(im, 2);
  ASSERT_EQ(d.width, 3);
  ASSERT_EQ(d.height, 2);
  EXPECT_FLOAT_EQ(d.at(0, 0, 0), 5.5f);    // x {0,1}, y {0,1}
  EXPECT_FLOAT_EQ(d.at(2, 0, 0), 9.0f);    // x {4},   y {0,1}
  EXPECT_FLOAT_EQ(d.at(0, 1, 0), 20.5f);   // x {0,1}, y {2}
  EXPECT_FLOAT_EQ(d.at(2, 1, 2), 224.0f);  // x {4},   y {2}, blue
  EXPECT_EQ(downsample_box(im, 1).rgb, im.rgb);
  EXPECT_THROW(downsample_box(im, 0), std::invalid_argument);
  // Where the factor divides the size, the mean is preserved.
  Image even = make_image(6, 4);
  for (std::size_t i = 0; i < even.rgb.size(); ++i) even.rgb[i] = float((i * 37) % 11);
  EXPECT_NEAR(image_mean(downsample_box(even, 2)), image_mean(even), 1e-6);
}

TEST(ImageMetrics, RegionComparisonUsesOnlyThePixelsOfTheRectangle) {
  // 4 × 2 image: a = 3 on column 2 of row 1, 1 elsewhere; reference all 1.
  Image a = make_image(4, 2), b = make_image(4, 2);
  for (float& v : a.rgb) v = 1.0f;
  for (float& v : b.rgb) v = 1.0f;
  for (int c = 0; c < 3; ++c) a.at(2, 1, c) = 3.0f;
  const ImageComparison inside =
      compare_images(a, b, PixelRect{1, 1, 3, 2});  // pixels (1,1), (2,1)
  EXPECT_EQ(inside.width, 2);
  EXPECT_EQ(inside.height, 1);
  EXPECT_DOUBLE_EQ(inside.mean, 2.0);
  EXPECT_DOUBLE_EQ(inside.mean_reference, 1.0);
  EXPECT_DOUBLE_EQ(inside.mse, 2.0);                    // ½·2²
  EXPECT_NEAR(inside.relmse, 0.5 * 4.0 / 1.01, 1e-12);  // ½·4/(1 + ε)
  EXPECT_DOUBLE_EQ(inside.mae, 1.0);
  const ImageComparison outside = compare_images(a, b, PixelRect{0, 0, 4, 1});
  EXPECT_EQ(outside.mse, 0.0);
  // The whole rectangle is the plain comparison.
  const ImageComparison all = compare_images(a, b, whole(a)), plain = compare_images(a, b);
  EXPECT_EQ(all.relmse, plain.relmse);
  EXPECT_EQ(all.mean, plain.mean);
  EXPECT_DOUBLE_EQ(plain.mean, (7.0 + 3.0) / 8.0);
  for (const PixelRect r : {PixelRect{0, 0, 0, 1}, PixelRect{2, 0, 1, 1}, PixelRect{-1, 0, 2, 1},
                            PixelRect{0, 0, 5, 2}, PixelRect{0, 1, 4, 3}})
    EXPECT_THROW(compare_images(a, b, r), std::invalid_argument)
        << r.x0 << "," << r.y0 << "," << r.x1 << "," << r.y1;
}

TEST(ImageMetrics, ExpectedRelmseFromAVarianceImage) {
  // ⟨σ²/(b² + ε)⟩: σ² = 0.04 on every value, b = 0 on pixel 0 and 1 on pixel 1.
  Image var = grey_pixels(2, 1, {0.04f, 0.04f}), ref = grey_pixels(2, 1, {0.0f, 1.0f});
  const double want = 0.5 * (0.04f / 0.01 + 0.04f / 1.01);
  EXPECT_NEAR(expected_relmse(var, ref, whole(var)), want, 1e-12);
  EXPECT_NEAR(expected_relmse(var, ref, PixelRect{1, 0, 2, 1}), 0.04f / 1.01, 1e-12);
  // And it predicts the measured relmse of noisy images: a = b + σ·g per value, g ~ N(0, 1).
  // The relmse is then Σ w g² / N with w = σ²/(b² + ε), of mean Σw/N and (Var g² = 2)
  // relative standard error √(2 Σw²)/Σw ≈ 0.3 % here: a 5σ test (false alarm 5.7e-7).
  Image big_ref = make_image(400, 500), big_var = make_image(400, 500),
        noisy = make_image(400, 500);
  std::uint64_t state = 12345;
  const auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return ((state >> 11) + 0.5) * 0x1.0p-53;
  };
  double sum_w = 0, sum_w2 = 0;
  for (std::size_t i = 0; i < big_ref.rgb.size(); ++i) {
    const double b = 0.5 + (i % 7) * 0.1, sigma = 0.05 * (1 + i % 3);
    const double g =
        std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * 3.14159265358979 * uniform());
    big_ref.rgb[i] = float(b);
    big_var.rgb[i] = float(sigma * sigma);
    noisy.rgb[i] = float(b + sigma * g);
    const double w =
        double(big_var.rgb[i]) / (double(big_ref.rgb[i]) * big_ref.rgb[i] + relmse_epsilon);
    sum_w += w, sum_w2 += w * w;
  }
  const double measured = compare_images(noisy, big_ref).relmse;
  const double relative_se = std::sqrt(2.0 * sum_w2) / sum_w;
  EXPECT_LT(relative_se, 0.005);
  EXPECT_NEAR(measured / expected_relmse(big_var, big_ref, whole(big_ref)), 1.0, 5.0 * relative_se);
  big_var.rgb[5] = -1.0f;
  EXPECT_THROW(expected_relmse(big_var, big_ref, whole(big_ref)), std::invalid_argument);
  EXPECT_THROW(expected_relmse(var, big_ref, whole(var)), std::invalid_argument);  // sizes differ
}

}  // namespace
}  // namespace ruleta::io
