// Image files in general: the sRGB curve, choice of format by extension, errors that name the
// file on one line, atomic writes that leave no temporary, and the shared reference image.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/image_metrics.h"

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
namespace fs = std::filesystem;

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
  expect_image_error([&] { write_image(dir.file("out.jpg"), pattern(2, 2)); }, dir.file("out.jpg"),
                     ".jpg");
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
  EXPECT_THROW(write_image(dir.file("bad.png"), pattern(2, 2), ImageWriteOptions{12}),
               std::invalid_argument);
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
