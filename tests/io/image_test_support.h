// Helpers of the image tests: a deterministic pattern, the shape of an ImageError (one line
// naming the file), a folder listing, and a PNG chunk with its CRC.
#pragma once

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/image.h"

namespace ruleta::io::testing {

namespace fs = std::filesystem;

// A deterministic pattern with structure in x, y and c, values spread over [lo, hi).
inline Image pattern(int w, int h, float lo = 0.0f, float hi = 1.0f) {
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
inline void expect_image_error(const std::function<void()>& f, const std::string& path,
                               const std::string& needle = "") {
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

inline void expect_read_error(const std::string& path, const std::string& needle = "") {
  expect_image_error([&] { (void)read_image(path); }, path, needle);
}

// Only the files we put there: no temporary left behind.
inline std::vector<std::string> listing(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A PNG chunk with its CRC.
inline std::string png_chunk(const std::string& type, const std::string& data) {
  auto be32 = [](std::uint32_t v) {
    return std::string{char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff),
                       char(v & 0xff)};
  };
  const std::string body = type + data;
  const auto crc = static_cast<std::uint32_t>(
      crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size()));
  return be32(static_cast<std::uint32_t>(data.size())) + body + be32(crc);
}

}  // namespace ruleta::io::testing
