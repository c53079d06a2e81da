// Writes the binary seed inputs of the fuzz targets into FOLDER/<target>/: small valid files of
// every image format and PLY flavour, made with the project's own writers and, for the formats
// only OpenImageIO reads (JPEG, TIFF, BMP, TGA), with OpenImageIO's (scripts/fuzz adds the text
// seeds of tests/fuzz/seeds/ and the scenes).
//   fuzz_make_seeds FOLDER
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "io/image.h"

namespace {

namespace fs = std::filesystem;
using ruleta::io::Image;

Image pattern(int w, int h) {
  Image im = ruleta::io::make_image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        im.at(x, y, c) = static_cast<float>(0.1 * (x + 1) + 0.2 * y + 0.3 * c);
  return im;
}

void put(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

template <class T>
void append(std::string& out, T v, bool little) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (!little)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

std::string binary_quad(bool little) {
  std::string s =
      std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
      " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "property float u\nproperty float v\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  const float p[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& q : p) {
    for (float f : {q[0], q[1], 0.0f, q[0], q[1]}) append<float>(s, f, little);
  }
  s += char(4);
  for (int i = 0; i < 4; ++i) append<std::int32_t>(s, i, little);
  return s;
}

// A 6×4 8-bit RGB gradient in `file`'s format, written by OpenImageIO with `compression`.
void write_with_oiio(const fs::path& file, const char* compression) {
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out) return;
  OIIO::ImageSpec spec(6, 4, 3, OIIO::TypeDesc::UINT8);
  if (*compression) spec.attribute("compression", compression);
  unsigned char pixels[6 * 4 * 3];
  for (int i = 0; i < 6 * 4 * 3; ++i) pixels[i] = static_cast<unsigned char>(11 * i);
  if (out->open(file.string(), spec)) out->write_image(OIIO::TypeDesc::UINT8, pixels);
  out->close();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds FOLDER\n");
    return 2;
  }
  const fs::path out(argv[1]);
  fs::create_directories(out / "image_exr");
  fs::create_directories(out / "image_png");
  fs::create_directories(out / "image_pfm");
  ruleta::io::write_image((out / "image_exr" / "pattern.exr").string(), pattern(5, 3));
  ruleta::io::write_image((out / "image_exr" / "one.exr").string(), pattern(1, 1));
  ruleta::io::write_image((out / "image_png" / "pattern8.png").string(), pattern(5, 3));
  ruleta::io::write_image((out / "image_png" / "pattern16.png").string(), pattern(3, 2),
                          ruleta::io::ImageWriteOptions{16});
  ruleta::io::write_image((out / "image_pfm" / "pattern.pfm").string(), pattern(4, 3));
  std::string grey = "Pf\n2 1\n1.0\n";
  for (float f : {0.25f, 2.0f}) append<float>(grey, f, false);
  put(out / "image_pfm" / "grey_big_endian.pfm", grey);

  // Radiance HDR: flat pixels (2×2), an old-style repeat, and one new-style run-length scanline.
  std::string flat = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1.0\n\n-Y 2 +X 2\n";
  flat += std::string{char(128), char(64), char(32), char(129)} +
          std::string{char(1), char(1), char(1), char(3)};
  flat += std::string{char(200), char(100), char(50), char(130),
                      char(10),  char(20),  char(30), char(128)};
  put(out / "image_hdr" / "flat.hdr", flat);
  std::string rle = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 1 -X 10\n" + std::string{2, 2, 0, 10};
  for (int c = 0; c < 4; ++c)
    rle += std::string{char(128 + 6), char(100 + c)} +
           std::string{char(4), char(1), char(2), char(3), char(4)};
  put(out / "image_hdr" / "rle.hdr", rle);

  put(out / "ply" / "ascii.ply",
      "ply\nformat ascii 1.0\ncomment seed\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nelement face 2\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n"
      "0 1 0 0 0 1\n3 0 1 2\n4 0 1 2 3\n");
  put(out / "ply" / "little.ply", binary_quad(true));
  put(out / "ply" / "big.ply", binary_quad(false));

  fs::create_directories(out / "image_texture");
  write_with_oiio(out / "image_texture" / "gradient.jpg", "");
  write_with_oiio(out / "image_texture" / "gradient-lzw.tif", "lzw");
  write_with_oiio(out / "image_texture" / "gradient-zip.tif", "zip");
  write_with_oiio(out / "image_texture" / "gradient.bmp", "");
  write_with_oiio(out / "image_texture" / "gradient.tga", "");
  write_with_oiio(out / "image_texture" / "gradient-rle.tga", "rle");
  for (const char* format : {"image_exr", "image_png", "image_pfm", "image_hdr"})
    for (const auto& entry : fs::directory_iterator(out / format))
      fs::copy_file(entry.path(), out / "image_texture" / entry.path().filename());
  return 0;
}
