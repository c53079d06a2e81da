// OpenEXR files: exact float round trips, half/uint/Y channels written by OpenEXR itself, data
// windows inside, beyond and outside the display window, and hostile headers and data.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfRgbaFile.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "image_test_support.h"
#include "io/image.h"
#include "io_test_util.h"

namespace ruleta::io {
namespace {

using testing::expect_read_error;
using testing::pattern;
using testing::ScratchDir;
using testing::slurp;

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
  for (int i = 0; i < w * h; ++i)
    px[i] = Imf::Rgba(half(0.25f * i), half(1.5f), half(-0.125f * i), half(0.5f));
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
void write_custom_exr(const std::string& path, const std::vector<std::string>& names,
                      Imf::PixelType type, const Imath::Box2i& display, const Imath::Box2i& data,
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
    char* base = type == Imf::FLOAT  ? reinterpret_cast<char*>(fdata[k].data() - shift)
                 : type == Imf::UINT ? reinterpret_cast<char*>(udata[k].data() - shift)
                                     : reinterpret_cast<char*>(hdata[k].data() - shift);
    const std::size_t size = type == Imf::HALF ? sizeof(half) : 4;
    frame.insert(names[k], Imf::Slice(type, base, size, size * dw));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(dh);
}

Imath::Box2i box(int x0, int y0, int x1, int y1) {
  return Imath::Box2i(Imath::V2i(x0, y0), Imath::V2i(x1, y1));
}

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
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(im.at(x, y, c), float(100 * (y + 20) + (x + 10) + 0.25 * c));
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
  const std::size_t box =
      at + std::string("dataWindow").size() + 1 + std::string("box2i").size() + 1 + 4;
  auto patched = [&](int index, std::int32_t value) {
    std::string b = bytes;
    for (int i = 0; i < 4; ++i)
      b[box + 4 * index + i] = char((std::uint32_t(value) >> (8 * i)) & 0xff);
    return b;
  };
  expect_read_error(dir.write("wide.exr", patched(2, 1 << 21)));         // xmax: 2^21 wide
  expect_read_error(dir.write("tall.exr", patched(3, 1 << 30)));         // ymax: 2^30 tall
  expect_read_error(dir.write("inverted.exr", patched(0, 100)));         // xmin > xmax
  expect_read_error(dir.write("negative.exr", patched(1, -(1 << 30))));  // ymin far above
}

TEST(Exr, NoColourChannelIsAnError) {
  ScratchDir dir;
  const std::string path = dir.file("depth.exr");
  write_custom_exr(path, {"Z"}, Imf::FLOAT, box(0, 0, 1, 1), box(0, 0, 1, 1),
                   [](int, int, int) { return 1.0; });
  expect_read_error(path, "Z");
}

TEST(Exr, TruncatedAndCorruptFilesAreErrors) {
  ScratchDir dir;
  const std::string good = dir.file("good.exr");
  write_image(good, pattern(64, 48, 0.0f, 4.0f));
  const std::string bytes = slurp(good);
  ASSERT_GT(bytes.size(), 400u);
  for (std::size_t keep :
       {std::size_t{0}, std::size_t{3}, std::size_t{40}, bytes.size() / 2, bytes.size() - 7}) {
    const std::string path =
        dir.write("cut" + std::to_string(keep) + ".exr", bytes.substr(0, keep));
    expect_read_error(path);
  }
  // Everything after the magic number and version is noise.
  std::string noise = bytes.substr(0, 8);
  for (std::size_t i = 8; i < bytes.size(); ++i) noise += char((i * 2654435761u) >> 13);
  expect_read_error(dir.write("noise.exr", noise));
  // A valid header, then the chunk data overwritten (offset table and pixels).
  std::string smashed = bytes;
  for (std::size_t i = smashed.size() / 3; i < smashed.size(); ++i)
    smashed[i] = char(0xA5 ^ (i & 0xff));
  const std::string path = dir.write("smashed.exr", smashed);
  expect_read_error(path);
  expect_read_error(dir.write("text.exr", "this is not an image\n"));
}

}  // namespace
}  // namespace ruleta::io
