// The float formats without a library: PFM (exact round trips, byte orders, scale, hostile
// headers) and Radiance HDR read through a writer of our own (flat and run-length scanlines,
// old-style repeats, every orientation, hostile files).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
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

using testing::expect_image_error;
using testing::expect_read_error;
using testing::listing;
using testing::pattern;
using testing::ScratchDir;
using testing::slurp;

// ---------------------------------------------------------------- PFM

TEST(Pfm, RoundTripIsExactAndRowsAreBottomUpOnDisk) {
  ScratchDir dir;
  Image im = pattern(9, 4, -5.0f, 5.0f);
  const std::string path = dir.file("round.pfm");
  write_image(path, im);
  EXPECT_EQ(read_image(path).rgb, im.rgb);

  const std::string bytes = slurp(path);
  const std::string header = "PF\n9 4\n-1\n";
  ASSERT_EQ(bytes.compare(0, header.size(), header), 0);
  ASSERT_EQ(bytes.size(), header.size() + 9 * 4 * 12);
  // The first float on disk is the bottom-left pixel's red, little endian.
  const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.data() + header.size());
  const std::uint32_t u = p[0] | (p[1] << 8) | (p[2] << 16) | (std::uint32_t(p[3]) << 24);
  float first;
  std::memcpy(&first, &u, 4);
  EXPECT_EQ(first, im.at(0, 3, 0));
}

std::string float_bytes(float v, bool big_endian) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[big_endian ? 3 - i : i] = char((u >> (8 * i)) & 0xff);
  return s;
}

TEST(Pfm, ReadsBigEndianGreyAndAppliesScale) {
  ScratchDir dir;
  // "Pf", 2×2, scale +2 (big endian): rows bottom-up: bottom row 1, 2; top row 3, 4.
  std::string pf = "Pf\n2 2\n2.0\n";
  for (float v : {1.0f, 2.0f, 3.0f, 4.0f}) pf += float_bytes(v, true);
  const Image im = read_image(dir.write("grey.pfm", pf));
  ASSERT_EQ(im.width, 2);
  ASSERT_EQ(im.height, 2);
  const float want[2][2] = {{6, 8}, {2, 4}};  // [y][x], top row first, values × |scale|
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(im.at(x, y, c), want[y][x]);

  std::string rgb = "PF 1 1 -1\n";  // header tokens on one line are fine too
  for (float v : {0.5f, 0.25f, 0.125f}) rgb += float_bytes(v, false);
  const Image one = read_image(dir.write("one.pfm", rgb));
  EXPECT_EQ(one.rgb, (std::vector<float>{0.5f, 0.25f, 0.125f}));
}

TEST(Pfm, HostileHeadersAreErrors) {
  ScratchDir dir;
  expect_read_error(dir.write("absurd.pfm", "PF\n100000 100000\n-1\n"), "2^28");
  expect_read_error(dir.write("zero.pfm", "PF\n0 4\n-1\n"));
  expect_read_error(dir.write("negative.pfm", "PF\n-3 4\n-1\n"));
  expect_read_error(dir.write("scale0.pfm", "PF\n1 1\n0\n" + std::string(12, '\0')), "scale");
  expect_read_error(dir.write("scalenan.pfm", "PF\n1 1\nnan\n" + std::string(12, '\0')), "scale");
  expect_read_error(dir.write("magic.pfm", "P6\n1 1\n255\nabc"), "PFM");
  expect_read_error(dir.write("short.pfm", "PF\n2 2\n-1\n" + std::string(47, '\0')), "truncated");
  expect_read_error(dir.write("header.pfm", "PF\n2"));
  expect_read_error(dir.write("empty.pfm", ""));
}

// ---------------------------------------------------------------- Radiance HDR

// A tiny RGBE writer for the tests: v = m·2^e with m ∈ [½, 1) for the largest channel, stored
// as ⌊c·256/2^e⌋ with exponent byte e + 128 (Ward's float2rgbe).
std::array<unsigned char, 4> to_rgbe(float r, float g, float b) {
  const float m = std::max(r, std::max(g, b));
  if (m < 1e-32f) return {0, 0, 0, 0};
  int e;
  std::frexp(m, &e);
  const float scale = std::ldexp(1.0f, 8 - e);
  return {static_cast<unsigned char>(r * scale), static_cast<unsigned char>(g * scale),
          static_cast<unsigned char>(b * scale), static_cast<unsigned char>(e + 128)};
}

// Encodes one channel plane of a scanline as new-style runs (≥ 3 equal bytes) and literals.
void rle_plane(const std::vector<unsigned char>& v, std::string& out) {
  std::size_t i = 0;
  while (i < v.size()) {
    std::size_t run = 1;
    while (i + run < v.size() && v[i + run] == v[i] && run < 127) ++run;
    if (run >= 3) {
      out += char(128 + run);
      out += char(v[i]);
      i += run;
      continue;
    }
    std::size_t start = i, n = 0;
    while (i < v.size() && n < 128) {
      std::size_t ahead = 1;
      while (i + ahead < v.size() && v[i + ahead] == v[i] && ahead < 3) ++ahead;
      if (ahead >= 3) break;
      ++i;
      ++n;
    }
    out += char(n);
    out.append(reinterpret_cast<const char*>(v.data() + start), n);
  }
}

// A Radiance file of `im`: "-Y H +X W" (or "+Y H +X W" when bottom_up), flat or RLE scanlines.
std::string hdr_file(const Image& im, bool rle, bool bottom_up,
                     const std::string& extra_header = "") {
  std::string s = "#?RADIANCE\n# made by image_test\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=2.5\n" +
                  extra_header + "\n" + (bottom_up ? "+Y " : "-Y ") + std::to_string(im.height) +
                  " +X " + std::to_string(im.width) + "\n";
  for (int i = 0; i < im.height; ++i) {
    const int y = bottom_up ? im.height - 1 - i : i;
    std::vector<std::array<unsigned char, 4>> px;
    for (int x = 0; x < im.width; ++x)
      px.push_back(to_rgbe(im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2)));
    if (!rle) {
      for (const auto& p : px) s.append(reinterpret_cast<const char*>(p.data()), 4);
      continue;
    }
    s += char(2);
    s += char(2);
    s += char(im.width >> 8);
    s += char(im.width & 0xff);
    for (int c = 0; c < 4; ++c) {
      std::vector<unsigned char> plane;
      for (const auto& p : px) plane.push_back(p[c]);
      rle_plane(plane, s);
    }
  }
  return s;
}

// An image with long constant stretches (so RLE has runs) and varied pixels (literals).
Image hdr_pattern(int w, int h) {
  Image im = pattern(w, h, 0.001f, 50.0f);
  for (int y = 0; y < h; ++y)
    for (int x = w / 3; x < w; ++x)
      if (x < 2 * w / 3 || y % 2 == 0)
        for (int c = 0; c < 3; ++c) im.at(x, y, c) = 0.75f + c;
  im.at(0, 0, 0) = im.at(0, 0, 1) = im.at(0, 0, 2) = 0.0f;
  return im;
}

// Each channel within the RGBE quantum of its pixel: |decoded − v| ≤ ½·2^(e−8).
void expect_rgbe_close(const Image& got, const Image& want) {
  ASSERT_EQ(got.width, want.width);
  ASSERT_EQ(got.height, want.height);
  for (int y = 0; y < want.height; ++y)
    for (int x = 0; x < want.width; ++x) {
      const float m = std::max(want.at(x, y, 0), std::max(want.at(x, y, 1), want.at(x, y, 2)));
      int e = 0;
      std::frexp(m, &e);
      const double quantum = m > 0 ? std::ldexp(1.0, e - 8) : 0.0;
      for (int c = 0; c < 3; ++c)
        EXPECT_LE(std::fabs(got.at(x, y, c) - want.at(x, y, c)), 0.5 * quantum * (1 + 1e-6))
            << x << "," << y << "," << c;
    }
}

TEST(Hdr, ReadsFlatAndRunLengthScanlinesInBothOrientations) {
  ScratchDir dir;
  const Image im = hdr_pattern(40, 6);
  for (bool rle : {false, true})
    for (bool bottom_up : {false, true}) {
      const std::string name =
          std::string(rle ? "rle" : "flat") + (bottom_up ? "_up" : "_down") + ".hdr";
      const std::string bytes = hdr_file(im, rle, bottom_up);
      if (rle) {
        EXPECT_LT(bytes.size(), 4u * 40 * 6);  // the runs did compress
      }
      SCOPED_TRACE(name);
      expect_rgbe_close(read_image(dir.write(name, bytes)), im);
    }
}

TEST(Hdr, ReadsOldStyleRepeatPixels) {
  ScratchDir dir;
  // 300 pixels on one scanline: one pixel, then (1,1,1,43) and (1,1,1,1): 43 + 1·256 repeats.
  const auto p = to_rgbe(2.0f, 1.0f, 0.5f);
  std::string s = "#?RGBE\n\n-Y 1 +X 300\n";
  s.append(reinterpret_cast<const char*>(p.data()), 4);
  s += std::string{1, 1, 1, 43};
  s += std::string{1, 1, 1, 1};
  const Image im = read_image(dir.write("old.hdr", s));
  ASSERT_EQ(im.width, 300);
  for (int x = 0; x < 300; ++x) {
    EXPECT_NEAR(im.at(x, 0, 0), 2.0f, 2.0 / 256) << x;
    EXPECT_NEAR(im.at(x, 0, 2), 0.5f, 2.0 / 256) << x;
  }
}

TEST(Hdr, HostileFilesAreErrors) {
  ScratchDir dir;
  const Image im = hdr_pattern(20, 3);
  const std::string rle = hdr_file(im, true, false);
  expect_read_error(dir.write("cut.hdr", rle.substr(0, rle.size() - 5)), "truncated");
  expect_read_error(dir.write("cuthead.hdr", rle.substr(0, 20)), "truncated");
  expect_read_error(dir.write("absurd.hdr", "#?RADIANCE\n\n-Y 100000 +X 100000\n"), "2^28");
  expect_read_error(
      dir.write("xyze.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n\x80\x80\x80\x80"),
      "xyze");
  expect_read_error(dir.write("badres.hdr", "#?RADIANCE\n\n-Y 2 -Y 2\n"), "resolution");
  expect_read_error(dir.write("nosig.hdr", "RADIANCE\n\n-Y 1 +X 1\n\x80\x80\x80\x80"), "#?");
  // A scanline whose RLE header claims another length, and a run that overflows the line.
  std::string wrong = rle;
  const std::size_t data = wrong.find("+X 20\n") + 6;
  wrong[data + 3] = char(21);
  expect_read_error(dir.write("length.hdr", wrong), "corrupt");
  std::string overflow =
      "#?RADIANCE\n\n-Y 1 +X 8\n" + std::string{2, 2, 0, 8} + std::string{char(128 + 9), 5};
  expect_read_error(dir.write("overflow.hdr", overflow), "corrupt");
}

TEST(Hdr, CannotBeWritten) {
  ScratchDir dir;
  expect_image_error([&] { write_image(dir.file("out.hdr"), pattern(2, 2)); }, dir.file("out.hdr"),
                     ".hdr");
  EXPECT_TRUE(listing(dir.path()).empty());
}

}  // namespace
}  // namespace ruleta::io
