// `ruleta render --variance FILE` and `--pixel X,Y [--sample I]`, run as a program.
//
// --variance: the image has the render's size, is finite and non-negative, and is the variance
// of each pixel's *mean*: n·V_n estimates the per-sample variance σ²_p whatever n is, so at
// 8 and 32 spp (independent seeds) the per-pixel differences d_p = 8·V₈ − 32·V₃₂ have mean 0
// — a z-test over the pixels at 5σ (two-sided false-alarm rate 5.7e-7). A variance image that
// did not shrink as 1/spp (s² instead of s²/n: E[d] = −24σ²) fails by tens of σ.
// --pixel: the driver renders only that pixel, with the samples PixelSampler(seed, pixel, i) a
// full render draws (render_driver.h), so the pixel is bit-identical to the same pixel of a
// full render with the same seed and spp and every other pixel is 0; --sample I renders only
// sample I, so the mean of --sample 0 … n−1 is the n-spp pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/image.h"
#include "io/io_test_util.h"
#include "support/run_command.h"

namespace ruleta::test {
namespace {

using io::testing::ScratchDir;

// A diffuse floor and back wall under a two-sided quad light: every estimator weight is
// bounded (no fireflies), so sample variances are well behaved.
const char* kScene = R"(
LookAt 0 3 -5   0 0.5 1   0 1 0
Camera "perspective" "float fov" [ 50 ]
Film "rgb" "integer xresolution" [ 24 ] "integer yresolution" [ 16 ] "string filename" [ "unused.exr" ]
PixelFilter "box"
Integrator "path" "integer maxdepth" [ 3 ]
WorldBegin
Material "diffuse" "rgb reflectance" [ 0.5 0.5 0.5 ]
Shape "trianglemesh" "point3 P" [ -8 0 -8   8 0 -8   8 0 4   -8 0 4 ] "integer indices" [ 0 1 2  0 2 3 ]
Shape "trianglemesh" "point3 P" [ -8 0 4   8 0 4   8 8 4   -8 8 4 ] "integer indices" [ 0 1 2  0 2 3 ]
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 4 4 4 ] "bool twosided" true
  Shape "trianglemesh" "point3 P" [ -1 3 0   1 3 0   1 3 2   -1 3 2 ] "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
)";

std::string q(const std::string& s) { return "'" + s + "'"; }

double grey(const io::Image& im, int x, int y) {
  return (im.at(x, y, 0) + im.at(x, y, 1) + im.at(x, y, 2)) / 3.0;
}

TEST(RenderCliVariance, VarianceImageIsTheVarianceOfThePixelMean) {
  ScratchDir dir;
  const std::string scene = dir.write("floor.pbrt", kScene);
  const auto render = [&](int spp, int seed, const std::string& tag) {
    const auto r =
        ruleta("render " + q(scene) + " --quiet --spp " + std::to_string(spp) + " --seed " +
               std::to_string(seed) + " --outfile " + q(dir.file(tag + ".pfm")) + " --variance " +
               q(dir.file(tag + "-var.pfm")));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return io::read_image(dir.file(tag + "-var.pfm"));
  };
  const io::Image v8 = render(8, 1, "spp8"), v32 = render(32, 2, "spp32");
  for (const io::Image* v : {&v8, &v32}) {
    ASSERT_EQ(v->width, 24);
    ASSERT_EQ(v->height, 16);
    for (float x : v->rgb) ASSERT_TRUE(std::isfinite(x) && x >= 0.0f) << x;
  }
  // d_p = 8·V₈ − 32·V₃₂ per pixel (channel mean); pixels are independent.
  const int n = 24 * 16;
  double sum = 0, sum2 = 0, m8 = 0, m32 = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      const double a = grey(v8, x, y), b = grey(v32, x, y), d = 8 * a - 32 * b;
      sum += d, sum2 += d * d, m8 += a, m32 += b;
    }
  const double mean = sum / n, sd = std::sqrt((sum2 - n * mean * mean) / (n - 1));
  ASSERT_GT(m32, 0.0) << "no noise at all: the test would be empty";
  EXPECT_LT(std::abs(mean), 5.0 * sd / std::sqrt(double(n)))
      << "mean variance at 8 spp " << m8 / n << ", at 32 spp " << m32 / n << " (ratio " << m8 / m32
      << ", expected 4)";
}

TEST(RenderCliPixel, OnePixelEqualsTheSamePixelOfAFullRender) {
  ScratchDir dir;
  const std::string scene = dir.write("floor.pbrt", kScene);
  const std::string common = "render " + q(scene) + " --quiet --seed 3 --spp 4";
  ASSERT_EQ(ruleta(common + " --outfile " + q(dir.file("full.pfm")) + " --variance " +
                   q(dir.file("full-var.pfm")))
                .exit_code,
            0);
  const io::Image full = io::read_image(dir.file("full.pfm")),
                  var = io::read_image(dir.file("full-var.pfm"));
  // The noisiest pixel: its 4 samples differ, so --sample has something to show.
  int px = 0, py = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x)
      if (grey(var, x, y) > grey(var, px, py)) px = x, py = y;
  ASSERT_GT(grey(var, px, py), 0.0);
  const std::string pixel = " --pixel " + std::to_string(px) + "," + std::to_string(py);

  const auto r = ruleta(common + pixel + " --outfile " + q(dir.file("one.pfm")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::Image one = io::read_image(dir.file("one.pfm"));
  ASSERT_EQ(one.width, 24);
  ASSERT_EQ(one.height, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x)
      for (int c = 0; c < 3; ++c) {
        if (x == px && y == py)
          EXPECT_EQ(one.at(x, y, c), full.at(x, y, c)) << "channel " << c;
        else
          ASSERT_EQ(one.at(x, y, c), 0.0f) << "pixel " << x << "," << y << " was rendered";
      }

  // --sample I: one sample each; their mean is the 4-spp pixel, and they are not all alike.
  double mean[3] = {0, 0, 0};
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < 4; ++i) {
    const std::string file = dir.file("sample" + std::to_string(i) + ".pfm");
    ASSERT_EQ(ruleta(common + pixel + " --sample " + std::to_string(i) + " --outfile " + q(file))
                  .exit_code,
              0);
    const io::Image s = io::read_image(file);
    for (int c = 0; c < 3; ++c) mean[c] += s.at(px, py, c) / 4.0;
    lo = std::min(lo, grey(s, px, py)), hi = std::max(hi, grey(s, px, py));
    double others = 0;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 24; ++x)
        if (x != px || y != py) others += std::abs(grey(s, x, y));
    EXPECT_EQ(others, 0.0) << "sample " << i;
  }
  EXPECT_LT(lo, hi) << "--sample gave the same value for every index";
  // Float rounding only: the film sums in double, the PFM holds floats.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(mean[c], full.at(px, py, c), 1e-6 * (1.0 + std::abs(mean[c]))) << "channel " << c;
}

}  // namespace
}  // namespace ruleta::test
