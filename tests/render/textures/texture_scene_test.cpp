// Textures from scene files to BSDFs: an image texture (a TGA file, read by OpenImageIO) drives
// a diffuse reflectance per hit; each file is read once; bad texture input is one located error.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/pbrt/parser.h"
#include "render/materials/diffuse.h"
#include "render/scene_builder.h"
#include "render/textures/image_file.h"
#include "render/textures/texture_test_util.h"

namespace ruleta::render {
namespace {

namespace fs = std::filesystem;

using test::write_tga;

double srgb(int code) {
  const double v = code / 255.0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

class TextureScene : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::test_folder("ruleta-texture-");
    // 4×2 texels: red ramp along x, green 40 on the top row and 200 on the bottom one.
    write_tga(dir_ / "ramp.tga", 4, 2, [](int x, int y) {
      return std::tuple{60 * x, y == 0 ? 40 : 200, 7};
    });
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `pixels` across: the footprint of one pixel on the quad is 2·5·tan(22.5°)/pixels wide.
  std::unique_ptr<Scene> build(const std::string& world, int pixels = 8) {
    const std::string text =
        "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 45 ]\n"
        "Film \"rgb\" \"integer xresolution\" [ " +
        std::to_string(pixels) + " ] \"integer yresolution\" [ " + std::to_string(pixels) +
        " ]\nWorldBegin\n" + world;
    BuildOptions b;
    return build_scene(io::parse_pbrt_string(text, "test.pbrt", dir_.string()), b);
  }

  // The unit square z = 0 with uv = (x, y) on [0,1]², facing the camera at z = −5.
  static constexpr const char* kQuad = test::kUnitQuad;

  // The reflectance at (u, v) of the quad's material, by a ray straight at it.
  static Rgb reflectance_at(const Scene& scene, double u, double v) {
    const auto hit = scene.intersect(Ray{{u, v, -1.0}, {0, 0, 1}, kInfinity});
    EXPECT_TRUE(hit.has_value());
    if (!hit) return {};
    BsdfArena arena;
    const Bsdf& bsdf = hit->material->bsdf(*hit, arena);
    return bsdf.f({0, 0, 1}, {0, 0, 1}, TransportMode::radiance) * kPi;
  }

  fs::path dir_;
};

TEST_F(TextureScene, ImageTextureDrivesTheReflectancePerHit) {
  const auto scene = build(
      "Texture \"ramp\" \"spectrum\" \"imagemap\" \"string filename\" \"ramp.tga\" "
      "\"string filter\" \"point\"\n"
      "Material \"diffuse\" \"texture reflectance\" \"ramp\"\n" +
      std::string(kQuad));
  // Texel (x, y) covers u ∈ [x/4, (x+1)/4), and v = 1 is the image's top row (t is flipped).
  for (int x = 0; x < 4; ++x) {
    const Rgb top = reflectance_at(*scene, (x + 0.5) / 4, 0.75);
    EXPECT_NEAR(top.r, srgb(60 * x), 1e-6) << x;
    EXPECT_NEAR(top.g, srgb(40), 1e-6);
    EXPECT_NEAR(top.b, srgb(7), 1e-6);
    EXPECT_NEAR(reflectance_at(*scene, (x + 0.5) / 4, 0.25).g, srgb(200), 1e-6);
  }
}

TEST_F(TextureScene, ScaleAndCheckerboardComposeNamedTextures) {
  const std::string world =
      "Texture \"c\" \"spectrum\" \"checkerboard\" \"float uscale\" 2 \"float vscale\" 2 "
      "\"rgb tex1\" [ 0.8 0.6 0.4 ] \"rgb tex2\" [ 0.1 0.2 0.3 ]\n"
      "Texture \"half\" \"spectrum\" \"scale\" \"texture tex\" \"c\" \"float scale\" 0.5\n"
      "Material \"diffuse\" \"texture reflectance\" \"half\"\n" +
      std::string(kQuad);
  // 1024 pixels: a footprint of ~0.003 in (s, t) = (2u, 2v) at 16 spp, far inside the squares.
  const auto fine = build(world, 1024);
  EXPECT_NEAR(reflectance_at(*fine, 0.1, 0.1).r, 0.4, 1e-12);
  EXPECT_NEAR(reflectance_at(*fine, 0.6, 0.1).b, 0.15, 1e-12);
  EXPECT_NEAR(reflectance_at(*fine, 0.6, 0.6).g, 0.3, 1e-12);
  // 8 pixels: each pixel covers about a square, so the board is box-filtered toward the mean
  // of its two textures (strictly between them).
  const double r = reflectance_at(*build(world, 8), 0.1, 0.1).r;
  EXPECT_GT(r, 0.05 + 1e-3);
  EXPECT_LT(r, 0.4 - 1e-3);
}

TEST_F(TextureScene, EachFileIsReadOnce) {
  ImageCache cache;
  const std::string path = (dir_ / "ramp.tga").string();
  const auto a = cache.mipmap(path, ColorEncoding{});
  const auto b = cache.mipmap(path, ColorEncoding{});
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(cache.files_read(), 1u);
  EXPECT_EQ(a->format(), TexelFormat::u8);
}

// Each bad input is one ParseError at the parameter or directive that holds it.
TEST_F(TextureScene, BadTextureInputIsALocatedError) {
  const auto expect_error = [&](const std::string& world, const std::string& where,
                                const std::string& what) {
    test::expect_parse_error([&] { build(world); }, where, what);
  };
  expect_error("Texture \"t\" \"spectrum\" \"imagemap\" \"string filename\" \"missing.png\"\n",
               "test.pbrt:5:1", "missing.png");
  std::ofstream(dir_ / "garbage.png") << "not a png at all";
  expect_error("Texture \"t\" \"spectrum\" \"imagemap\" \"string filename\" \"garbage.png\"\n",
               "test.pbrt:5:1", "garbage.png");
  // The extension picks the reader, as in pbrt-v4: a TGA named .png is an error, and so is an
  // extension no image reader claims.
  fs::copy_file(dir_ / "ramp.tga", dir_ / "ramp-tga.png");
  expect_error("Texture \"t\" \"spectrum\" \"imagemap\" \"string filename\" \"ramp-tga.png\"\n",
               "test.pbrt:5:1", "ramp-tga.png");
  fs::copy_file(dir_ / "ramp.tga", dir_ / "ramp.mp4");
  expect_error("Texture \"t\" \"spectrum\" \"imagemap\" \"string filename\" \"ramp.mp4\"\n",
               "test.pbrt:5:1", "'.mp4' is not an image extension");
  expect_error("Texture \"t\" \"spectrum\" \"imagemapp\" \"string filename\" \"ramp.tga\"\n",
               "test.pbrt:5:1", "did you mean 'imagemap'");
  expect_error(
      "Texture \"f\" \"float\" \"constant\" \"float value\" 0.5\n"
      "Material \"diffuse\" \"texture reflectance\" \"f\"\n",
      "test.pbrt:6:20", "'f' is a float texture");
  expect_error(
      "Texture \"wood\" \"spectrum\" \"constant\" \"rgb value\" [ 0.5 0.4 0.3 ]\n"
      "Material \"diffuse\" \"texture reflectance\" \"woood\"\n",
      "test.pbrt:6:20", "did you mean 'wood'");
  expect_error(
      "Texture \"t\" \"spectrum\" \"imagemap\" \"string filename\" \"ramp.tga\" "
      "\"string wrap\" \"mirror\"\n",
      "test.pbrt:5:", "unknown wrap 'mirror'");
}

}  // namespace
}  // namespace ruleta::render
