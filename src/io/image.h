// Image files: linear RGB float images in and out. Formats by extension (case-insensitive):
//   .exr  OpenEXR: reads half/float/uint R,G,B(,A) or a lone Y (grey) channel, inside the
//         display window (data-window pixels outside it are dropped, display pixels outside
//         the data window are 0); writes 32-bit float R,G,B, ZIP compressed. Sides up to
//         2^20 pixels (data window), tiles up to 2^12.                         read + write
//   .pfm  portable float map: "PF" (RGB) or "Pf" (grey), little endian when the scale is
//         negative, big endian when positive; values are multiplied by |scale| as pbrt-v4
//         does; rows bottom-up on disk. Written little endian, scale -1.           read + write
//   .png  8-bit (or 16-bit) sRGB: written with the exact sRGB curve (IEC 61966-2-1), clamped
//         to [0,1], rounded to nearest; read 1–16-bit grey/RGB(A)/palette, decoded with the
//         same curve (gAMA/iCCP chunks are ignored; alpha is dropped).             read + write
//   .hdr  Radiance RGBE (also .pic): new-style run-length scanlines, flat and old-style RLE
//         scanlines; any of the 8 orientations ("-Y H +X W" is the usual one); EXPOSURE is
//         ignored; a pixel (R,G,B,E) decodes to (R+½)·2^(E−136) as Radiance does.  read
// In memory, rows run top to bottom and pixels left to right: rgb[3·(y·width + x) + c].
// Errors (unreadable file, bad header, unknown extension, truncated or corrupt data, a size
// above max_image_pixels) throw ImageError with one line "<path>: <message>". Writes are
// atomic: the image goes to a temporary file in the same folder, then is renamed over `path`,
// so a reader (or an interrupted render) never sees half an image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ruleta::io {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;  // 3 floats per pixel, linear
  float& at(int x, int y, int c) { return rgb[3 * (static_cast<std::size_t>(y) * width + x) + c]; }
  float at(int x, int y, int c) const {
    return rgb[3 * (static_cast<std::size_t>(y) * width + x) + c];
  }
};

// A black image of the given size (throws std::invalid_argument unless 0 < w·h ≤ max_image_pixels).
Image make_image(int width, int height);

// Headers that claim more pixels than this are refused before anything is allocated.
inline constexpr std::uint64_t max_image_pixels = std::uint64_t{1} << 28;

struct ImageWriteOptions {
  int png_bit_depth = 8;  // 8 or 16 (sRGB-encoded either way)
};

Image read_image(const std::string& path);
void write_image(const std::string& path, const Image& image);
void write_image(const std::string& path, const Image& image, const ImageWriteOptions& options);
// The extension names a format we can write (.exr, .pfm, .png).
bool is_writable_image(const std::string& path);
// The extension names a format we can read (.exr, .pfm, .png, .hdr, .pic).
bool is_readable_image(const std::string& path);

// The sRGB transfer curve (IEC 61966-2-1), exact piecewise form:
//   encode: 12.92·v for v ≤ 0.0031308, else 1.055·v^(1/2.4) − 0.055
//   decode: s/12.92 for s ≤ 0.04045,   else ((s + 0.055)/1.055)^2.4
float linear_to_srgb(float v);
float srgb_to_linear(float s);

}  // namespace ruleta::io
