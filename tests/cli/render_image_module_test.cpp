// The OpenImageIO module (render/textures/image_reader_module.h) from the user's side: a scene
// with an image texture renders through it; with the module missing the same scene is one
// located error line and exit code 2; a scene with no image file never needs it; and the
// executable itself does not link OpenImageIO (a process that reads no image never loads it).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support/run_command.h"

namespace ruleta::test {
namespace {

namespace fs = std::filesystem;

const char* kMissing = "RULETA_OIIO_MODULE=/nonexistent/libruleta_oiio.so ";

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("ruleta-module-" + name)).string();
}

// A quad under a uniform environment, its reflectance an image texture read from `image`.
std::string textured_scene(const std::string& image) {
  const std::string path = temp_path("scene.pbrt");
  std::ofstream(path) << "Camera \"perspective\" \"float fov\" [40]\n"
                         "WorldBegin\n"
                         "LightSource \"infinite\" \"rgb L\" [1 1 1]\n"
                         "Texture \"t\" \"spectrum\" \"imagemap\" \"string filename\" \""
                      << image
                      << "\"\n"
                         "Material \"diffuse\" \"texture reflectance\" \"t\"\n"
                         "Shape \"trianglemesh\" \"integer indices\" [0 1 2 0 2 3]\n"
                         "  \"point3 P\" [-1 -1 5  1 -1 5  1 1 5  -1 1 5]\n"
                         "  \"point2 uv\" [0 0 1 0 1 1 0 1]\n";
  return path;
}

// A small PNG, written by ruleta itself (libpng, not OpenImageIO).
std::string small_png() {
  const std::string png = temp_path("texture.png");
  const auto r = ruleta("render --resolution 8x8 --spp 1 --quiet --outfile " + png);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return png;
}

TEST(ImageModule, ImageTextureRendersThroughTheModule) {
  const std::string scene = textured_scene(small_png());
  const auto r =
      ruleta("render " + scene + " --resolution 8x8 --spp 1 --strict --quiet --outfile " +
             temp_path("ok.pfm"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(ImageModule, MissingModuleIsOneLocatedErrorAndExitTwo) {
  const std::string scene = textured_scene(small_png());
  const auto r = run_command(std::string(kMissing) + RULETA_EXE + " render " + scene +
                             " --resolution 8x8 --spp 1 --quiet --outfile " + temp_path("no.pfm"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(scene + ":4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("OpenImageIO module libruleta_oiio.so is missing"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(ImageModule, ScenesWithoutImagesDoNotNeedIt) {
  const auto r = run_command(std::string(kMissing) + RULETA_EXE +
                             " render --resolution 16x9 --spp 1 --quiet --outfile " +
                             temp_path("builtin.pfm"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto i =
      run_command(std::string(kMissing) + RULETA_EXE + " integrate 'x*x' --samples 1000");
  EXPECT_EQ(i.exit_code, 0) << i.err;
}

TEST(ImageModule, TheExecutableDoesNotLinkOpenImageIO) {
  const auto r = run_command("ldd " + std::string(RULETA_EXE));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("libOpenImageIO"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace ruleta::test
