// PNG files: round trips within the quantisation of the sRGB curve, known code values, grey,
// grey-alpha and RGBA written by libpng, and truncated, corrupt and absurd files.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "image_test_support.h"
#include "io/image.h"
#include "io_test_util.h"

namespace ruleta::io {
namespace {

using testing::expect_read_error;
using testing::pattern;
using testing::png_chunk;
using testing::ScratchDir;
using testing::slurp;

// ---------------------------------------------------------------- PNG

// What an 8- or 16-bit sRGB PNG holds for linear v, decoded back to linear.
float quantised(float v, int bits) {
  const double top = bits == 16 ? 65535.0 : 255.0;
  const double s = std::min(1.0, std::max(0.0, double(linear_to_srgb(v))));
  return srgb_to_linear(float(std::floor(s * top + 0.5) / top));
}

TEST(Png, RoundTripWithinQuantisationOfTheSrgbCurve) {
  ScratchDir dir;
  Image im = pattern(31, 17, -0.2f, 1.3f);  // some values clamp at both ends
  for (int bits : {8, 16}) {
    const std::string path = dir.file("round" + std::to_string(bits) + ".png");
    write_image(path, im, ImageWriteOptions{bits});
    const Image back = read_image(path);
    ASSERT_EQ(back.width, 31);
    ASSERT_EQ(back.height, 17);
    const double step = bits == 16 ? 1.0 / 65535 : 1.0 / 255;
    for (std::size_t i = 0; i < im.rgb.size(); ++i) {
      const float v = im.rgb[i];
      EXPECT_NEAR(back.rgb[i], quantised(v, bits), 1e-6) << i;
      // In the sRGB domain, within half a code value of the clamped original.
      const double s = std::min(1.0, std::max(0.0, double(linear_to_srgb(v))));
      EXPECT_LE(std::fabs(linear_to_srgb(back.rgb[i]) - s), 0.5 * step + 1e-6) << i;
    }
  }
}

TEST(Png, KnownCodeValues) {
  ScratchDir dir;
  Image im = make_image(4, 1);
  const float v[4] = {0.5f, 0.18f, 0.0f, 1.0f};
  for (int x = 0; x < 4; ++x)
    for (int c = 0; c < 3; ++c) im.at(x, 0, c) = v[x];
  const std::string path = dir.file("codes.png");
  write_image(path, im);
  // Read the raw bytes back with libpng's simplified API (no colour conversion for 8-bit sRGB).
  png_image p;
  std::memset(&p, 0, sizeof p);
  p.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&p, path.c_str())) << p.message;
  p.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> raw(PNG_IMAGE_SIZE(p));
  ASSERT_TRUE(png_image_finish_read(&p, nullptr, raw.data(), 0, nullptr)) << p.message;
  // 255·0.735357 = 187.52 → 188; 255·0.461356 = 117.65 → 118.
  const unsigned char want[4] = {188, 118, 0, 255};
  for (int x = 0; x < 4; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(raw[3 * x + c], want[x]) << x;
}

// Writes an 8-bit PNG of the given simplified-API format from raw bytes.
std::string write_raw_png(const ScratchDir& dir, const std::string& name, int w, int h,
                          png_uint_32 format, const std::vector<unsigned char>& bytes) {
  const std::string path = dir.file(name);
  png_image p;
  std::memset(&p, 0, sizeof p);
  p.version = PNG_IMAGE_VERSION;
  p.width = w;
  p.height = h;
  p.format = format;
  EXPECT_TRUE(png_image_write_to_file(&p, path.c_str(), 0, bytes.data(), 0, nullptr)) << p.message;
  return path;
}

TEST(Png, ReadsGreyGreyAlphaAndRgba) {
  ScratchDir dir;
  const Image grey = read_image(write_raw_png(dir, "g.png", 2, 1, PNG_FORMAT_GRAY, {188, 0}));
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(grey.at(0, 0, c), srgb_to_linear(188 / 255.0f));
    EXPECT_EQ(grey.at(1, 0, c), 0.0f);
  }
  const Image ga = read_image(write_raw_png(dir, "ga.png", 1, 1, PNG_FORMAT_GA, {64, 10}));
  for (int c = 0; c < 3; ++c)
    EXPECT_FLOAT_EQ(ga.at(0, 0, c), srgb_to_linear(64 / 255.0f));  // alpha dropped
  const Image rgba =
      read_image(write_raw_png(dir, "rgba.png", 1, 1, PNG_FORMAT_RGBA, {255, 128, 3, 77}));
  EXPECT_FLOAT_EQ(rgba.at(0, 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(rgba.at(0, 0, 1), srgb_to_linear(128 / 255.0f));
  EXPECT_FLOAT_EQ(rgba.at(0, 0, 2), srgb_to_linear(3 / 255.0f));
}

TEST(Png, TruncatedCorruptAndAbsurdFilesAreErrors) {
  ScratchDir dir;
  const std::string good = dir.file("good.png");
  write_image(good, pattern(40, 30));
  const std::string bytes = slurp(good);
  for (std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{30},
                           bytes.size() / 2, bytes.size() - 13})
    expect_read_error(dir.write("cut" + std::to_string(keep) + ".png", bytes.substr(0, keep)));
  std::string smashed = bytes;
  for (std::size_t i = 60; i < smashed.size() - 20; ++i) smashed[i] = char(i * 7);
  expect_read_error(dir.write("smashed.png", smashed));
  // A well-formed IHDR claiming 60000 × 60000 RGB (3.6e9 pixels): refused before allocating.
  const std::string ihdr{char(0),    char(0), char(0xEA), char(0x60), char(0), char(0), char(0xEA),
                         char(0x60), char(8), char(2),    char(0),    char(0), char(0)};
  const std::string huge = bytes.substr(0, 8) + png_chunk("IHDR", ihdr) +
                           png_chunk("IDAT", std::string(20, '\0')) + png_chunk("IEND", "");
  expect_read_error(dir.write("huge.png", huge));
  expect_read_error(dir.write("text.png", "not a png at all"), "PNG");
}

}  // namespace
}  // namespace ruleta::io
