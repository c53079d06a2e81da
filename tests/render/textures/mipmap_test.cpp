// MIPMap: the pyramid's sizes, memory and box averages; the filters on images whose answer is
// known (constant images, texel centres, a fine pattern under a wide footprint).
#include "render/textures/mipmap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ruleta::render {
namespace {

TexelImage u8_image(int w, int h, int channels, auto value) {
  TexelImage img;
  img.width = w;
  img.height = h;
  img.channels = channels;
  img.format = TexelFormat::u8;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) img.u8.push_back(std::uint8_t(value(x, y, c)));
  return img;
}

TexelImage f32_image(int w, int h, auto value) {
  TexelImage img;
  img.width = w;
  img.height = h;
  img.channels = 1;
  img.format = TexelFormat::f32;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.f32.push_back(float(value(x, y)));
  return img;
}

const ColorEncoding kLinear{ColorEncoding::Kind::linear};

TEST(MIPMap, LevelsHalveDownToOneTexelAndCostAtMostFourThirds) {
  const MIPMap m(u8_image(300, 77, 3, [](int x, int y, int c) { return (x + 3 * y + c) % 256; }),
                 ColorEncoding{});
  ASSERT_EQ(m.levels(), 10);  // 300 → 150 → 75 → 38 → 19 → 10 → 5 → 3 → 2 → 1
  EXPECT_EQ(m.width(2), 75);
  EXPECT_EQ(m.height(2), 20);
  EXPECT_EQ(m.width(9), 1);
  EXPECT_EQ(m.height(9), 1);
  EXPECT_EQ(m.format(), TexelFormat::u8);  // 8-bit stays 8-bit
  EXPECT_EQ(m.base_bytes(), 300u * 77u * 3u);
  EXPECT_LE(double(m.bytes()), 1.4 * double(m.base_bytes()));
}

TEST(MIPMap, EachLevelIsTheBoxAverageOfTheOneBelow) {
  const MIPMap m(f32_image(4, 2, [](int x, int y) { return x + 10 * y; }), kLinear);
  ASSERT_EQ(m.levels(), 3);
  EXPECT_DOUBLE_EQ(m.texel_scalar(1, 0, 0, WrapMode::clamp), (0 + 1 + 10 + 11) / 4.0);
  EXPECT_DOUBLE_EQ(m.texel_scalar(1, 1, 0, WrapMode::clamp), (2 + 3 + 12 + 13) / 4.0);
  EXPECT_DOUBLE_EQ(m.texel_scalar(2, 0, 0, WrapMode::clamp), 6.5);
}

TEST(MIPMap, SrgbTexelsDecodeToLinearAndLevelsAverageLinearValues) {
  const MIPMap m(u8_image(2, 1, 1, [](int x, int, int) { return x == 0 ? 0 : 255; }),
                 ColorEncoding{});
  EXPECT_DOUBLE_EQ(m.texel_scalar(0, 1, 0, WrapMode::clamp), 1.0);
  // The 1×1 level holds the linear mean ½, re-encoded to 8 bits (sRGB 188 ≈ 0.5029).
  EXPECT_NEAR(m.texel_scalar(1, 0, 0, WrapMode::clamp), 0.5, 0.004);
  const MIPMap g(u8_image(1, 1, 1, [](int, int, int) { return 128; }),
                 ColorEncoding{ColorEncoding::Kind::gamma, 2.2});
  EXPECT_NEAR(g.texel_scalar(0, 0, 0, WrapMode::clamp), std::pow(128 / 255.0, 2.2), 1e-6);
}

TEST(MIPMap, WrapModes) {
  const MIPMap m(f32_image(3, 2, [](int x, int y) { return 1 + x + 3 * y; }), kLinear);
  EXPECT_DOUBLE_EQ(m.texel_scalar(0, -1, 0, WrapMode::repeat), 3.0);
  EXPECT_DOUBLE_EQ(m.texel_scalar(0, 4, 3, WrapMode::repeat), 5.0);
  EXPECT_DOUBLE_EQ(m.texel_scalar(0, -1, 0, WrapMode::clamp), 1.0);
  EXPECT_DOUBLE_EQ(m.texel_scalar(0, 5, 1, WrapMode::clamp), 6.0);
  EXPECT_DOUBLE_EQ(m.texel_scalar(0, -1, 0, WrapMode::black), 0.0);
  EXPECT_DOUBLE_EQ(m.texel_scalar(0, 2, 1, WrapMode::black), 6.0);
  // Octahedral: leaving through the left edge re-enters mirrored (x → −x − 1, y → h − 1 − y).
  EXPECT_DOUBLE_EQ(m.texel_scalar(0, -1, 0, WrapMode::octahedral_sphere), 4.0);
}

TEST(MIPMap, BilinearHitsTexelCentresAndInterpolatesBetweenThem) {
  const MIPMap m(f32_image(4, 4, [](int x, int y) { return x + 4 * y; }), kLinear);
  const MIPMap::Footprint none;
  EXPECT_DOUBLE_EQ(
      m.filter_scalar({1.5 / 4, 2.5 / 4}, none, MipFilter::bilinear, WrapMode::clamp, 8), 1 + 8);
  EXPECT_DOUBLE_EQ(
      m.filter_scalar({2.0 / 4, 2.5 / 4}, none, MipFilter::bilinear, WrapMode::clamp, 8), 1.5 + 8);
  EXPECT_DOUBLE_EQ(m.filter_scalar({0.3, 0.6}, none, MipFilter::point, WrapMode::clamp, 8), 1 + 8);
}

TEST(MIPMap, EveryFilterOfAConstantImageIsThatConstant) {
  const MIPMap m(f32_image(37, 23, [](int, int) { return 0.25; }), kLinear);
  const MIPMap::Footprint wide{0.05, 0.01, -0.02, 0.03};
  for (MipFilter f : {MipFilter::point, MipFilter::bilinear, MipFilter::trilinear, MipFilter::ewa})
    for (WrapMode w : {WrapMode::repeat, WrapMode::clamp})
      EXPECT_NEAR(m.filter_scalar({0.41, 0.77}, wide, f, w, 8), 0.25, 1e-6) << int(f);
}

// A one-texel checker of 0 and 1 under a footprint many texels wide averages to ½ with
// trilinear and EWA filtering, while a tiny footprint still sees single texels.
TEST(MIPMap, WideFootprintsAverageAFinePattern) {
  const MIPMap m(f32_image(256, 256, [](int x, int y) { return (x + y) % 2; }), kLinear);
  const MIPMap::Footprint wide{16.0 / 256, 0, 0, 16.0 / 256};
  for (MipFilter f : {MipFilter::trilinear, MipFilter::ewa})
    EXPECT_NEAR(m.filter_scalar({0.3, 0.6}, wide, f, WrapMode::repeat, 8), 0.5, 1e-3) << int(f);
  const MIPMap::Footprint tiny{1e-5, 0, 0, 1e-5};
  const double v = m.filter_scalar({(10 + 0.5) / 256, (20 + 0.5) / 256}, tiny, MipFilter::ewa,
                                   WrapMode::repeat, 8);
  EXPECT_NEAR(v, 0.0, 1e-4);  // the neighbours' weights e^{−2r²} − e^{−2} vanish as r² → 1
}

}  // namespace
}  // namespace ruleta::render
