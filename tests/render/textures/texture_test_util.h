// Shared pieces of the texture and shading tests: a small TGA writer, a unit quad with uv = (x, y)
// facing a camera on −z, scene building that counts unsupported findings, and the check that a
// scene is one located io::ParseError.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/pbrt/parser.h"
#include "render/scene_builder.h"

namespace ruleta::test {

// A fresh folder for the running test's files (named after the test), removed with it.
inline std::filesystem::path test_folder(const std::string& prefix) {
  const auto* t = ::testing::UnitTest::GetInstance();
  const auto dir =
      std::filesystem::temp_directory_path() /
      (prefix + std::to_string(t->random_seed()) + "-" + t->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

// An uncompressed 24-bit TGA, rows top to bottom; pixel (x, y) = (r, g, b) of `rgb(x, y)`, each
// in 0–255.
inline void write_tga(const std::filesystem::path& path, int w, int h, auto rgb) {
  std::vector<unsigned char> bytes = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  bytes.insert(bytes.end(), {(unsigned char)(w & 255), (unsigned char)(w >> 8),
                             (unsigned char)(h & 255), (unsigned char)(h >> 8), 24, 0x20});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto [r, g, b] = rgb(x, y);
      bytes.insert(bytes.end(), {(unsigned char)b, (unsigned char)g, (unsigned char)r});
    }
  std::ofstream(path, std::ios::binary)
      .write((const char*)bytes.data(), std::streamsize(bytes.size()));
}

// A camera at z = −5 looking at the origin, `pixels` square, then WorldBegin (4 lines: the
// world starts on line 5).
inline std::string quad_camera(int pixels = 8, double fov = 45) {
  const std::string n = std::to_string(pixels);
  return "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" [ " +
         std::to_string(fov) + " ]\nFilm \"rgb\" \"integer xresolution\" [ " + n +
         " ] \"integer yresolution\" [ " + n + " ]\nWorldBegin\n";
}

// The unit square z = 0 with uv = (x, y) on [0,1]² (its geometric normal is +z).
inline constexpr const char* kUnitQuad =
    "Shape \"trianglemesh\" \"point3 P\" [ 0 0 0  1 0 0  1 1 0  0 1 0 ]\n"
    "  \"integer indices\" [ 0 1 2  0 2 3 ] \"point2 uv\" [ 0 0  1 0  1 1  0 1 ]\n";

// The scene of `text` (files relative to `dir`), adding its unsupported findings to *unsupported.
inline std::unique_ptr<render::Scene> build_counting(const std::string& text,
                                                     const std::string& dir,
                                                     int* unsupported = nullptr) {
  io::Diagnostics diag{[](const io::SourceLocation&, const std::string&) {},
                       [=](const io::SourceLocation&, const std::string&) {
                         if (unsupported) ++*unsupported;
                       }};
  render::BuildOptions b;
  b.diag = diag;
  return render::build_scene(io::parse_pbrt_string(text, "test.pbrt", dir, diag), b);
}

// `build` throws one io::ParseError whose message holds `where` (file:line:column) and `what`.
inline void expect_parse_error(const std::function<void()>& build, const std::string& where,
                               const std::string& what) {
  try {
    build();
    ADD_FAILURE() << "accepted; expected an error at " << where << ": " << what;
  } catch (const io::ParseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(where), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

}  // namespace ruleta::test
