// Image files: round trips through every format, OpenEXR pixel types and data windows, a
// Radiance HDR writer of our own (flat and run-length scanlines), and hostile input: truncated
// and corrupt files, absurd header sizes, unknown extensions — always an ImageError naming
// the file on one line, never a crash. Writes are atomic: no temporary file survives.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfRgbaFile.h>
#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "io/image.h"
#include "io/image_metrics.h"
#include "io_test_util.h"

namespace ruleta::io {
namespace {

using testing::ScratchDir;
using testing::slurp;
namespace fs = std::filesystem;

// A deterministic pattern with structure in x, y and c, values spread over [lo, hi).
Image pattern(int w, int h, float lo = 0.0f, float hi = 1.0f) {
  Image im = make_image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const double t = std::fmod(0.6180339887 * (x + 7 * y + 13 * c) + 0.1 * c, 1.0);
        im.at(x, y, c) = static_cast<float>(lo + (hi - lo) * t);
      }
  return im;
}

// `f` throws an ImageError whose message is one line, names `path` and contains `needle`.
void expect_image_error(const std::function<void()>& f, const std::string& path, const std::string& needle = "") {
  try {
    f();
    ADD_FAILURE() << "no ImageError for " << path;
  } catch (const ImageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_NE(m.find(needle), std::string::npos) << "expected '" << needle << "' in: " << m;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an ImageError: " << e.what();
  }
}

void expect_read_error(const std::string& path, const std::string& needle = "") {
  expect_image_error([&] { (void)read_image(path); }, path, needle);
}

// Only the files we put there: no temporary left behind.
std::vector<std::string> listing(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// ---------------------------------------------------------------- sRGB curve

TEST(Srgb, CurveMatchesPublishedValues) {
  // IEC 61966-2-1 values: the linear segment's end, mid grey, 18 % grey, and decode of ½.
  EXPECT_NEAR(linear_to_srgb(0.0031308f), 0.04045f, 1e-6);
  EXPECT_NEAR(linear_to_srgb(0.5f), 0.7353569831f, 1e-6);
  EXPECT_NEAR(linear_to_srgb(0.18f), 0.4613561295f, 1e-6);
  EXPECT_NEAR(srgb_to_linear(0.5f), 0.2140411405f, 1e-6);
  EXPECT_FLOAT_EQ(linear_to_srgb(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgb_to_linear(1.0f), 1.0f);
  EXPECT_EQ(linear_to_srgb(0.0f), 0.0f);
  EXPECT_EQ(linear_to_srgb(-1.0f), 0.0f);
  EXPECT_EQ(linear_to_srgb(std::nanf("")), 0.0f);
  for (int i = 0; i <= 1000; ++i) {
    const float v = i / 1000.0f;
    EXPECT_NEAR(srgb_to_linear(linear_to_srgb(v)), v, 2e-6) << v;
  }
}

// ---------------------------------------------------------------- OpenEXR

TEST(Exr, FloatRoundTripIsExact) {
  ScratchDir dir;
  Image im = pattern(37, 23, -2.0f, 1000.0f);
  im.at(0, 0, 0) = 1e-30f;
  im.at(1, 0, 1) = 3.0e38f;
  const std::string path = dir.file("round.exr");
  write_image(path, im);
  const Image back = read_image(path);
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, im.rgb);  // 32-bit float channels: bit for bit
}

TEST(Exr, ReadsHalfRgbaWrittenByOpenExr) {
  ScratchDir dir;
  const std::string path = dir.file("half.exr");
  const int w = 5, h = 4;
  std::vector<Imf::Rgba> px(w * h);
  for (int i = 0; i < w * h; ++i) px[i] = Imf::Rgba(half(0.25f * i), half(1.5f), half(-0.125f * i), half(0.5f));
  {
    Imf::RgbaOutputFile out(path.c_str(), w, h, Imf::WRITE_RGBA);
    out.setFrameBuffer(px.data(), 1, w);
    out.writePixels(h);
  }
  const Image im = read_image(path);
  ASSERT_EQ(im.width, w);
  ASSERT_EQ(im.height, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int i = y * w + x;
      EXPECT_EQ(im.at(x, y, 0), float(half(0.25f * i)));
      EXPECT_EQ(im.at(x, y, 1), 1.5f);
      EXPECT_EQ(im.at(x, y, 2), float(half(-0.125f * i)));
    }
}

// Writes an EXR with the given channels (all of one pixel type), windows and per-channel
// value function v(channel index, x, y) over the data window.
void write_custom_exr(const std::string& path, const std::vector<std::string>& names, Imf::PixelType type,
                      const Imath::Box2i& display, const Imath::Box2i& data,
                      const std::function<double(int, int, int)>& v) {
  Imf::Header header(display, data);
  for (const auto& n : names) header.channels().insert(n, Imf::Channel(type));
  const int dw = data.max.x - data.min.x + 1, dh = data.max.y - data.min.y + 1;
  std::vector<std::vector<float>> fdata(names.size(), std::vector<float>(dw * dh));
  std::vector<std::vector<unsigned>> udata(names.size(), std::vector<unsigned>(dw * dh));
  std::vector<std::vector<half>> hdata(names.size(), std::vector<half>(dw * dh));
  Imf::FrameBuffer frame;
  for (std::size_t k = 0; k < names.size(); ++k) {
    for (int y = 0; y < dh; ++y)
      for (int x = 0; x < dw; ++x) {
        const double value = v(int(k), x + data.min.x, y + data.min.y);
        fdata[k][y * dw + x] = float(value);
        udata[k][y * dw + x] = unsigned(value);
        hdata[k][y * dw + x] = half(float(value));
      }
    const long shift = long(data.min.x) + long(data.min.y) * dw;
    char* base = type == Imf::FLOAT ? reinterpret_cast<char*>(fdata[k].data() - shift)
                 : type == Imf::UINT ? reinterpret_cast<char*>(udata[k].data() - shift)
                                     : reinterpret_cast<char*>(hdata[k].data() - shift);
    const std::size_t size = type == Imf::HALF ? sizeof(half) : 4;
    frame.insert(names[k], Imf::Slice(type, base, size, size * dw));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(dh);
}

Imath::Box2i box(int x0, int y0, int x1, int y1) { return Imath::Box2i(Imath::V2i(x0, y0), Imath::V2i(x1, y1)); }

TEST(Exr, ReadsUintChannels) {
  ScratchDir dir;
  const std::string path = dir.file("uint.exr");
  write_custom_exr(path, {"R", "G", "B"}, Imf::UINT, box(0, 0, 6, 2), box(0, 0, 6, 2),
                   [](int c, int x, int y) { return 1000.0 * c + 10 * x + y; });
  const Image im = read_image(path);
  ASSERT_EQ(im.width, 7);
  ASSERT_EQ(im.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 7; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(im.at(x, y, c), 1000.0f * c + 10 * x + y);
}

TEST(Exr, ReadsLoneYChannelAsGrey) {
  ScratchDir dir;
  const std::string path = dir.file("grey.exr");
  write_custom_exr(path, {"Y"}, Imf::FLOAT, box(0, 0, 3, 3), box(0, 0, 3, 3),
                   [](int, int x, int y) { return 0.5 + x - 0.25 * y; });
  const Image im = read_image(path);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(im.at(x, y, c), float(0.5 + x - 0.25 * y));
}

TEST(Exr, MissingColourChannelsAreZero) {
  ScratchDir dir;
  const std::string path = dir.file("rg.exr");
  write_custom_exr(path, {"R", "G", "A"}, Imf::HALF, box(0, 0, 1, 1), box(0, 0, 1, 1),
                   [](int c, int, int) { return c + 1.0; });
  const Image im = read_image(path);
  EXPECT_EQ(im.at(1, 1, 0), 1.0f);
  EXPECT_EQ(im.at(1, 1, 1), 2.0f);
  EXPECT_EQ(im.at(1, 1, 2), 0.0f);
}

TEST(Exr, DataWindowInsideDisplayWindow) {
  ScratchDir dir;
  const std::string path = dir.file("window.exr");
  // Display 8×6; data covers x 2..5, y 1..3 only.
  write_custom_exr(path, {"R", "G", "B"}, Imf::FLOAT, box(0, 0, 7, 5), box(2, 1, 5, 3),
                   [](int c, int x, int y) { return 100.0 * y + 10 * x + c + 1; });
  const Image im = read_image(path);
  ASSERT_EQ(im.width, 8);
  ASSERT_EQ(im.height, 6);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) {
        const bool stored = x >= 2 && x <= 5 && y >= 1 && y <= 3;
        EXPECT_EQ(im.at(x, y, c), stored ? float(100 * y + 10 * x + c + 1) : 0.0f) << x << "," << y;
      }
}

TEST(Exr, DataWindowBeyondOffsetDisplayWindowIsCropped) {
  ScratchDir dir;
  const std::string path = dir.file("overscan.exr");
  // Display window at an offset origin (10, 20), 5×4; data window overscans it on every side.
  write_custom_exr(path, {"R", "G", "B"}, Imf::FLOAT, box(10, 20, 14, 23), box(7, 18, 16, 25),
                   [](int c, int x, int y) { return 100.0 * y + x + 0.25 * c; });
  const Image im = read_image(path);
  ASSERT_EQ(im.width, 5);
  ASSERT_EQ(im.height, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(im.at(x, y, c), float(100 * (y + 20) + (x + 10) + 0.25 * c));
}

TEST(Exr, DataWindowOutsideDisplayGivesBlack) {
  ScratchDir dir;
  const std::string path = dir.file("outside.exr");
  write_custom_exr(path, {"R", "G", "B"}, Imf::FLOAT, box(0, 0, 3, 3), box(10, 10, 12, 12),
                   [](int, int, int) { return 5.0; });
  const Image im = read_image(path);
  ASSERT_EQ(im.width, 4);
  for (float v : im.rgb) EXPECT_EQ(v, 0.0f);
}

TEST(Exr, RefusesAbsurdDisplayWindow) {
  ScratchDir dir;
  const std::string path = dir.file("huge.exr");
  write_custom_exr(path, {"R", "G", "B"}, Imf::HALF, box(0, 0, 99999, 99999), box(0, 0, 1, 1),
                   [](int, int, int) { return 1.0; });
  expect_read_error(path, "2^28");
}

// The data window of a valid file patched in its header bytes ("dataWindow\0box2i\0", size
// 16, then xmin ymin xmax ymax as little-endian int32).
TEST(Exr, RefusesAbsurdDataWindow) {
  ScratchDir dir;
  const std::string good = dir.file("good.exr");
  write_image(good, pattern(4, 4));
  const std::string bytes = slurp(good);
  const std::size_t at = bytes.find("dataWindow");
  ASSERT_NE(at, std::string::npos);
  const std::size_t box = at + std::string("dataWindow").size() + 1 + std::string("box2i").size() + 1 + 4;
  auto patched = [&](int index, std::int32_t value) {
    std::string b = bytes;
    for (int i = 0; i < 4; ++i) b[box + 4 * index + i] = char((std::uint32_t(value) >> (8 * i)) & 0xff);
    return b;
  };
  expect_read_error(dir.write("wide.exr", patched(2, 1 << 21)));        // xmax: 2^21 wide
  expect_read_error(dir.write("tall.exr", patched(3, 1 << 30)));        // ymax: 2^30 tall
  expect_read_error(dir.write("inverted.exr", patched(0, 100)));        // xmin > xmax
  expect_read_error(dir.write("negative.exr", patched(1, -(1 << 30))));  // ymin far above
}

TEST(Exr, NoColourChannelIsAnError) {
  ScratchDir dir;
  const std::string path = dir.file("depth.exr");
  write_custom_exr(path, {"Z"}, Imf::FLOAT, box(0, 0, 1, 1), box(0, 0, 1, 1), [](int, int, int) { return 1.0; });
  expect_read_error(path, "Z");
}

TEST(Exr, TruncatedAndCorruptFilesAreErrors) {
  ScratchDir dir;
  const std::string good = dir.file("good.exr");
  write_image(good, pattern(64, 48, 0.0f, 4.0f));
  const std::string bytes = slurp(good);
  ASSERT_GT(bytes.size(), 400u);
  for (std::size_t keep : {std::size_t{0}, std::size_t{3}, std::size_t{40}, bytes.size() / 2, bytes.size() - 7}) {
    const std::string path = dir.write("cut" + std::to_string(keep) + ".exr", bytes.substr(0, keep));
    expect_read_error(path);
  }
  // Everything after the magic number and version is noise.
  std::string noise = bytes.substr(0, 8);
  for (std::size_t i = 8; i < bytes.size(); ++i) noise += char((i * 2654435761u) >> 13);
  expect_read_error(dir.write("noise.exr", noise));
  // A valid header, then the chunk data overwritten (offset table and pixels).
  std::string smashed = bytes;
  for (std::size_t i = smashed.size() / 3; i < smashed.size(); ++i) smashed[i] = char(0xA5 ^ (i & 0xff));
  const std::string path = dir.write("smashed.exr", smashed);
  expect_read_error(path);
  expect_read_error(dir.write("text.exr", "this is not an image\n"));
}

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
std::string write_raw_png(const ScratchDir& dir, const std::string& name, int w, int h, png_uint_32 format,
                          const std::vector<unsigned char>& bytes) {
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
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(ga.at(0, 0, c), srgb_to_linear(64 / 255.0f));  // alpha dropped
  const Image rgba = read_image(write_raw_png(dir, "rgba.png", 1, 1, PNG_FORMAT_RGBA, {255, 128, 3, 77}));
  EXPECT_FLOAT_EQ(rgba.at(0, 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(rgba.at(0, 0, 1), srgb_to_linear(128 / 255.0f));
  EXPECT_FLOAT_EQ(rgba.at(0, 0, 2), srgb_to_linear(3 / 255.0f));
}

// A PNG chunk with its CRC.
std::string png_chunk(const std::string& type, const std::string& data) {
  auto be32 = [](std::uint32_t v) {
    return std::string{char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
  };
  const std::string body = type + data;
  const auto crc = static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size()));
  return be32(static_cast<std::uint32_t>(data.size())) + body + be32(crc);
}

TEST(Png, TruncatedCorruptAndAbsurdFilesAreErrors) {
  ScratchDir dir;
  const std::string good = dir.file("good.png");
  write_image(good, pattern(40, 30));
  const std::string bytes = slurp(good);
  for (std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{30}, bytes.size() / 2,
                           bytes.size() - 13})
    expect_read_error(dir.write("cut" + std::to_string(keep) + ".png", bytes.substr(0, keep)));
  std::string smashed = bytes;
  for (std::size_t i = 60; i < smashed.size() - 20; ++i) smashed[i] = char(i * 7);
  expect_read_error(dir.write("smashed.png", smashed));
  // A well-formed IHDR claiming 60000 × 60000 RGB (3.6e9 pixels): refused before allocating.
  const std::string ihdr{char(0), char(0), char(0xEA), char(0x60), char(0), char(0), char(0xEA), char(0x60),
                         char(8), char(2), char(0), char(0), char(0)};
  const std::string huge = bytes.substr(0, 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", std::string(20, '\0')) +
                           png_chunk("IEND", "");
  expect_read_error(dir.write("huge.png", huge));
  expect_read_error(dir.write("text.png", "not a png at all"), "PNG");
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
std::string hdr_file(const Image& im, bool rle, bool bottom_up, const std::string& extra_header = "") {
  std::string s = "#?RADIANCE\n# made by image_test\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=2.5\n" + extra_header + "\n" +
                  (bottom_up ? "+Y " : "-Y ") + std::to_string(im.height) + " +X " + std::to_string(im.width) + "\n";
  for (int i = 0; i < im.height; ++i) {
    const int y = bottom_up ? im.height - 1 - i : i;
    std::vector<std::array<unsigned char, 4>> px;
    for (int x = 0; x < im.width; ++x) px.push_back(to_rgbe(im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2)));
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
      const std::string name = std::string(rle ? "rle" : "flat") + (bottom_up ? "_up" : "_down") + ".hdr";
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
  expect_read_error(dir.write("xyze.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n\x80\x80\x80\x80"), "xyze");
  expect_read_error(dir.write("badres.hdr", "#?RADIANCE\n\n-Y 2 -Y 2\n"), "resolution");
  expect_read_error(dir.write("nosig.hdr", "RADIANCE\n\n-Y 1 +X 1\n\x80\x80\x80\x80"), "#?");
  // A scanline whose RLE header claims another length, and a run that overflows the line.
  std::string wrong = rle;
  const std::size_t data = wrong.find("+X 20\n") + 6;
  wrong[data + 3] = char(21);
  expect_read_error(dir.write("length.hdr", wrong), "corrupt");
  std::string overflow = "#?RADIANCE\n\n-Y 1 +X 8\n" + std::string{2, 2, 0, 8} + std::string{char(128 + 9), 5};
  expect_read_error(dir.write("overflow.hdr", overflow), "corrupt");
}

TEST(Hdr, CannotBeWritten) {
  ScratchDir dir;
  expect_image_error([&] { write_image(dir.file("out.hdr"), pattern(2, 2)); }, dir.file("out.hdr"), ".hdr");
  EXPECT_TRUE(listing(dir.path()).empty());
}

// ---------------------------------------------------------------- dispatch, atomic writes

TEST(ImageFiles, ExtensionsAreCaseInsensitive) {
  ScratchDir dir;
  const Image im = pattern(3, 2);
  for (const std::string name : {"a.EXR", "b.Pfm", "c.PNG"}) {
    EXPECT_TRUE(is_writable_image(name));
    write_image(dir.file(name), im);
    EXPECT_EQ(read_image(dir.file(name)).width, 3) << name;
  }
  EXPECT_TRUE(is_readable_image("x.HDR"));
  EXPECT_FALSE(is_writable_image("x.hdr"));
  EXPECT_FALSE(is_readable_image("x.tiff"));
  EXPECT_FALSE(is_readable_image("noextension"));
}

TEST(ImageFiles, UnknownExtensionAndMissingFileAreErrors) {
  ScratchDir dir;
  const std::string tiff = dir.write("image.tiff", "II*\0");
  expect_read_error(tiff, ".tiff");
  expect_image_error([&] { write_image(dir.file("out.jpg"), pattern(2, 2)); }, dir.file("out.jpg"), ".jpg");
  expect_image_error([&] { write_image(dir.file("noext"), pattern(2, 2)); }, dir.file("noext"));
  for (const std::string name : {"missing.exr", "missing.pfm", "missing.png", "missing.hdr"})
    expect_read_error(dir.file(name));
  fs::create_directories(dir.path() / "folder.pfm");
  expect_read_error(dir.file("folder.pfm"));
}

TEST(ImageFiles, WritesAreAtomicAndLeaveNoTemporary) {
  ScratchDir dir;
  const Image a = pattern(8, 8, 0.0f, 1.0f), b = pattern(5, 3, 2.0f, 3.0f);
  for (const std::string ext : {".exr", ".pfm", ".png"}) {
    const std::string path = dir.file("out" + ext);
    write_image(path, a);
    write_image(path, b);  // replaces the file whole
    const Image back = read_image(path);
    EXPECT_EQ(back.width, 5) << ext;
    EXPECT_EQ(back.height, 3) << ext;
  }
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"out.exr", "out.pfm", "out.png"}));

  // A failing write (the target is a folder, so the final rename fails) removes its temporary.
  ScratchDir other;
  fs::create_directories(other.path() / "taken.exr");
  expect_image_error([&] { write_image(other.file("taken.exr"), a); }, other.file("taken.exr"));
  EXPECT_EQ(listing(other.path()), (std::vector<std::string>{"taken.exr"}));
  EXPECT_TRUE(fs::is_empty(other.path() / "taken.exr"));
  // A folder that does not exist.
  const std::string nowhere = other.file("no/such/folder/x.pfm");
  expect_image_error([&] { write_image(nowhere, a); }, nowhere);
}

TEST(ImageFiles, InconsistentImagesAreRefusedOnWrite) {
  ScratchDir dir;
  Image bad;
  bad.width = 4;
  bad.height = 4;
  bad.rgb.resize(10);
  EXPECT_THROW(write_image(dir.file("bad.exr"), bad), std::invalid_argument);
  EXPECT_THROW(write_image(dir.file("bad.png"), pattern(2, 2), ImageWriteOptions{12}), std::invalid_argument);
  EXPECT_THROW(make_image(0, 3), std::invalid_argument);
  EXPECT_THROW(make_image(1 << 15, 1 << 14), std::invalid_argument);  // 2^29 pixels
  EXPECT_TRUE(listing(dir.path()).empty());
}

// ---------------------------------------------------------------- the shared reference image

TEST(ImageFiles, ReadsTheCornellBoxReference) {
  const std::string path = std::string(RULETA_SHARED_SCENES) + "/cornell-box/TungstenRender.exr";
  if (!fs::exists(path)) GTEST_SKIP() << "no shared scenes at " << path;
  const Image im = read_image(path);
  EXPECT_EQ(im.width, 1024);
  EXPECT_EQ(im.height, 1024);
  const double mean = image_mean(im);
  EXPECT_TRUE(std::isfinite(mean));
  EXPECT_GT(mean, 0.0);
  for (float v : im.rgb) ASSERT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace ruleta::io
