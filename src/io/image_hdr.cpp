// Radiance RGBE (.hdr, .pic), after Greg Ward's format (Graphics Gems II, "Real pixels", and
// Radiance's color.c): "#?PROGRAM" line, KEY=value lines, an empty line, a resolution line
// such as "-Y H +X W", then one scanline after another. A scanline is new-style run-length
// encoded when it starts with bytes 2, 2, len>>8, len&255 (8 ≤ len < 32768): four channel
// planes of runs (count > 128: the next byte count−128 times) and literals (count ≤ 128: count
// bytes). Otherwise it is flat 4-byte pixels, where (1,1,1,n) repeats the previous pixel
// n·256^k times (old-style RLE, k = number of directly preceding repeat pixels).
// (R,G,B,E) decodes to (R+½)·2^(E−136) per channel, 0 when E = 0, as Radiance's colr_color.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/image_formats.h"

namespace ruleta::io::detail {
namespace {

struct Reader {
  std::string_view bytes;
  std::size_t at = 0;

  bool done() const { return at >= bytes.size(); }
  std::uint8_t byte() {
    if (at >= bytes.size()) throw ImageError("truncated Radiance HDR pixel data");
    return static_cast<std::uint8_t>(bytes[at++]);
  }
  // One header line without its '\n' (header lines are short; refuse megabyte-long ones).
  std::string line() {
    const std::size_t end = bytes.find('\n', at);
    if (end == std::string_view::npos) throw ImageError("truncated Radiance HDR header");
    if (end - at > 4096) throw ImageError("Radiance HDR header line too long");
    std::string s(bytes.substr(at, end - at));
    at = end + 1;
    return s;
  }
};

float decode(std::uint8_t mantissa, std::uint8_t exponent) {
  return exponent == 0
             ? 0.0f
             : std::ldexp(static_cast<float>(mantissa) + 0.5f, static_cast<int>(exponent) - 136);
}

// One axis of the resolution line: "-Y", "+Y", "-X" or "+X", then a count.
struct Axis {
  char name = 0;
  bool positive = false;
  std::int64_t count = 0;
};

Axis parse_axis(const std::string& sign_axis, const std::string& count) {
  Axis a;
  if (sign_axis.size() != 2 || (sign_axis[0] != '+' && sign_axis[0] != '-') ||
      (sign_axis[1] != 'X' && sign_axis[1] != 'Y'))
    throw ImageError("bad Radiance HDR resolution line");
  a.positive = sign_axis[0] == '+';
  a.name = sign_axis[1];
  if (count.empty() || count.size() > 10) throw ImageError("bad Radiance HDR resolution line");
  for (char c : count) {
    if (c < '0' || c > '9') throw ImageError("bad Radiance HDR resolution line");
    a.count = 10 * a.count + (c - '0');
  }
  return a;
}

// Reads one scanline of `length` RGBE pixels into `out` (4 bytes per pixel).
void read_scanline(Reader& r, std::size_t length, std::uint8_t* out, std::uint8_t* previous) {
  const bool rle_possible = length >= 8 && length < 32768 && r.at + 4 <= r.bytes.size() &&
                            static_cast<std::uint8_t>(r.bytes[r.at]) == 2 &&
                            static_cast<std::uint8_t>(r.bytes[r.at + 1]) == 2 &&
                            (static_cast<std::uint8_t>(r.bytes[r.at + 2]) & 0x80) == 0;
  if (rle_possible) {
    r.at += 2;
    const std::size_t high = r.byte();
    const std::size_t encoded = (high << 8) | r.byte();
    if (encoded != length)
      throw ImageError("corrupt Radiance HDR scanline (length " + std::to_string(encoded) +
                       ", expected " + std::to_string(length) + ")");
    for (int c = 0; c < 4; ++c) {
      std::size_t x = 0;
      while (x < length) {
        std::size_t count = r.byte();
        if (count > 128) {
          count -= 128;
          if (count > length - x) throw ImageError("corrupt Radiance HDR scanline (run overflows)");
          const std::uint8_t v = r.byte();
          for (std::size_t i = 0; i < count; ++i) out[4 * (x++) + c] = v;
        } else {
          if (count == 0 || count > length - x)
            throw ImageError("corrupt Radiance HDR scanline (bad count)");
          for (std::size_t i = 0; i < count; ++i) out[4 * (x++) + c] = r.byte();
        }
      }
    }
    return;
  }
  // Flat pixels, with old-style repeat pixels (1,1,1,n).
  int shift = 0;
  std::size_t x = 0;
  while (x < length) {
    std::uint8_t p[4];  // braced initialisers run left to right, but be plain about it
    for (auto& b : p) b = r.byte();
    if (p[0] == 1 && p[1] == 1 && p[2] == 1) {
      if (shift > 16) throw ImageError("corrupt Radiance HDR scanline (repeat too long)");
      const std::size_t count = std::size_t{p[3]} << shift;
      if (count > length - x) throw ImageError("corrupt Radiance HDR scanline (repeat overflows)");
      const std::uint8_t* from = x > 0 ? out + 4 * (x - 1) : previous;
      if (!from) throw ImageError("corrupt Radiance HDR scanline (repeat before the first pixel)");
      for (std::size_t i = 0; i < count; ++i, ++x)
        for (int c = 0; c < 4; ++c) out[4 * x + c] = from[c];
      shift += 8;
    } else {
      for (int c = 0; c < 4; ++c) out[4 * x + c] = p[c];
      ++x;
      shift = 0;
    }
  }
}

}  // namespace

Image decode_hdr(std::string_view bytes) {
  Reader r{bytes};
  if (bytes.substr(0, 2) != "#?") throw ImageError("not a Radiance HDR file (no '#?' signature)");
  r.line();
  for (int lines = 0;; ++lines) {
    if (lines > 10000) throw ImageError("Radiance HDR header too long");
    std::string s = r.line();
    if (!s.empty() && s.back() == '\r') s.pop_back();
    if (s.empty()) break;
    if (s.rfind("FORMAT=", 0) == 0) {
      const std::string format = s.substr(7);
      if (format != "32-bit_rle_rgbe")
        throw ImageError("unsupported Radiance HDR format '" + format.substr(0, 40) +
                         "' (expected 32-bit_rle_rgbe)");
    }
    // EXPOSURE, GAMMA, PRIMARIES, comments and the rest: ignored.
  }
  std::string resolution = r.line();
  if (!resolution.empty() && resolution.back() == '\r') resolution.pop_back();
  std::string words[4];
  {
    std::size_t i = 0, n = 0;
    while (n < 4) {
      while (i < resolution.size() && resolution[i] == ' ') ++i;
      const std::size_t start = i;
      while (i < resolution.size() && resolution[i] != ' ') ++i;
      if (i == start) throw ImageError("bad Radiance HDR resolution line");
      words[n++] = resolution.substr(start, i - start);
    }
    while (i < resolution.size() && resolution[i] == ' ') ++i;
    if (i != resolution.size()) throw ImageError("bad Radiance HDR resolution line");
  }
  const Axis slow = parse_axis(words[0], words[1]), fast = parse_axis(words[2], words[3]);
  if (slow.name == fast.name) throw ImageError("bad Radiance HDR resolution line");
  const std::int64_t width = slow.name == 'Y' ? fast.count : slow.count;
  const std::int64_t height = slow.name == 'Y' ? slow.count : fast.count;
  check_image_size(width, height);
  // Every scanline takes at least 4 bytes (one pixel or one run header): a header that promises
  // more scanlines than that is refused at once. The scanlines then decode into a buffer that
  // grows with them, and the image is allocated only when all are there, so a truncated file
  // costs the memory of what it holds, not of what its header claims.
  const std::size_t length = static_cast<std::size_t>(fast.count);
  const std::size_t remaining = bytes.size() - r.at;
  if (static_cast<std::uint64_t>(slow.count) > remaining / 4)
    throw ImageError("truncated Radiance HDR pixel data: " + std::to_string(slow.count) +
                     " scanlines in " + std::to_string(remaining) + " bytes");
  std::vector<std::uint8_t> rgbe;
  for (std::int64_t i = 0; i < slow.count; ++i) {
    const std::size_t at = rgbe.size();
    rgbe.resize(at + 4 * length);
    read_scanline(r, length, rgbe.data() + at, i > 0 ? rgbe.data() + at - 4 : nullptr);
  }

  Image image = make_image(static_cast<int>(width), static_cast<int>(height));
  for (std::int64_t i = 0; i < slow.count; ++i)
    for (std::size_t j = 0; j < length; ++j) {
      // Radiance's Y axis points up (memory rows run down); −Y scans top to bottom.
      const std::int64_t along_slow = slow.positive == (slow.name == 'X') ? i : slow.count - 1 - i;
      const std::int64_t along_fast = fast.positive == (fast.name == 'X')
                                          ? static_cast<std::int64_t>(j)
                                          : fast.count - 1 - static_cast<std::int64_t>(j);
      const int x = static_cast<int>(slow.name == 'X' ? along_slow : along_fast);
      const int y = static_cast<int>(slow.name == 'Y' ? along_slow : along_fast);
      const std::uint8_t* p = &rgbe[4 * (static_cast<std::size_t>(i) * length + j)];
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = decode(p[c], p[3]);
    }
  return image;
}

}  // namespace ruleta::io::detail
