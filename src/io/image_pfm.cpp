// Portable float map (PFM): "PF\n<w> <h>\n<scale>\n" (or "Pf" for one grey channel), one
// whitespace byte, then w·h·channels 32-bit IEEE floats, rows bottom to top. The sign of the
// scale gives the byte order (negative: little endian); its magnitude multiplies the values,
// as in pbrt-v4. We write little endian with scale −1.
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "io/image_formats.h"

namespace ruleta::io::detail {
namespace {

// A cursor over the header: tokens separated by whitespace.
struct HeaderCursor {
  std::string_view bytes;
  std::size_t at = 0;

  std::string token(const char* what) {
    while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
    const std::size_t start = at;
    while (at < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[at])) &&
           at - start < 64)
      ++at;
    if (at == start) throw ImageError(std::string("PFM header ends before the ") + what);
    return std::string(bytes.substr(start, at - start));
  }
};

std::int64_t parse_size(const std::string& s, const char* what) {
  if (s.empty() || s.size() > 12)
    throw ImageError(std::string("PFM header: bad ") + what + " '" + s + "'");
  std::int64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9')
      throw ImageError(std::string("PFM header: bad ") + what + " '" + s + "'");
    v = 10 * v + (c - '0');
  }
  return v;
}

std::uint32_t byte_swap(std::uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

}  // namespace

Image decode_pfm(std::string_view bytes) {
  HeaderCursor cursor{bytes};
  const std::string magic = cursor.token("magic number");
  if (magic != "PF" && magic != "Pf")
    throw ImageError("not a PFM file (magic '" + magic.substr(0, 8) + "', expected PF or Pf)");
  const int channels = magic == "PF" ? 3 : 1;
  const std::int64_t width = parse_size(cursor.token("width"), "width");
  const std::int64_t height = parse_size(cursor.token("height"), "height");
  check_image_size(width, height);
  const std::string scale_text = cursor.token("scale");
  char* end = nullptr;
  const double scale = std::strtod(scale_text.c_str(), &end);
  if (end != scale_text.c_str() + scale_text.size() || !std::isfinite(scale) || scale == 0.0)
    throw ImageError("PFM header: bad scale '" + scale_text +
                     "' (a nonzero number; its sign gives the byte order)");
  // Exactly one whitespace byte separates the header from the data.
  if (cursor.at >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[cursor.at])))
    throw ImageError("PFM header is not followed by pixel data");
  const std::size_t data = cursor.at + 1;
  const std::size_t count =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channels;
  if (bytes.size() - data < 4 * count)
    throw ImageError("truncated PFM data: " + std::to_string(bytes.size() - data) +
                     " bytes, expected " + std::to_string(4 * count));

  const bool file_little = scale < 0.0;
  const bool swap = file_little != (std::endian::native == std::endian::little);
  const float magnitude = static_cast<float>(std::fabs(scale));
  Image image = make_image(static_cast<int>(width), static_cast<int>(height));
  const int w = image.width, h = image.height;
  for (int row = 0; row < h; ++row) {
    const int y = h - 1 - row;  // bottom-up on disk
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        std::uint32_t u;
        std::memcpy(
            &u, bytes.data() + data + 4 * ((static_cast<std::size_t>(row) * w + x) * channels + c),
            4);
        if (swap) u = byte_swap(u);
        float v = std::bit_cast<float>(u);
        if (magnitude != 1.0f) v *= magnitude;
        if (channels == 3)
          image.at(x, y, c) = v;
        else
          image.at(x, y, 0) = image.at(x, y, 1) = image.at(x, y, 2) = v;
      }
  }
  return image;
}

void write_pfm(const std::string& path, const Image& image) {
  const int w = image.width, h = image.height;
  std::string out = "PF\n" + std::to_string(w) + " " + std::to_string(h) + "\n-1\n";
  const std::size_t header = out.size();
  out.resize(header + 12 * static_cast<std::size_t>(w) * h);
  char* p = out.data() + header;
  for (int row = 0; row < h; ++row) {
    const int y = h - 1 - row;
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        std::uint32_t u = std::bit_cast<std::uint32_t>(image.at(x, y, c));
        if constexpr (std::endian::native != std::endian::little) u = byte_swap(u);
        std::memcpy(p, &u, 4);
        p += 4;
      }
  }
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw ImageError(std::string("cannot open for writing: ") + std::strerror(errno));
  f.write(out.data(), static_cast<std::streamsize>(out.size()));
  f.close();
  if (!f) throw ImageError("cannot write the file (disk full?)");
}

}  // namespace ruleta::io::detail
