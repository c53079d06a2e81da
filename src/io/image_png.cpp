// PNG through libpng. Written as 8- or 16-bit RGB with an sRGB chunk; values are encoded with
// the exact sRGB curve, clamped to [0,1] and rounded to nearest. Read: any bit depth and colour
// type libpng knows (palette and low-bit grey are expanded, alpha dropped), decoded with the
// exact sRGB curve whatever gAMA/iCCP says.
//
// libpng reports errors by longjmp. The functions that call setjmp hold only trivially
// destructible locals, and everything C++ lives in the caller's frame, so a longjmp never
// skips a destructor.
#include <png.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include "io/image_formats.h"

namespace ruleta::io::detail {
namespace {

struct PngErrorState {
  char message[256] = "";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {
}  // warnings (bad ancillary chunks) are not errors

// A FILE* that closes itself.
struct File {
  std::FILE* f = nullptr;
  File(const std::string& path, const char* mode) : f(std::fopen(path.c_str(), mode)) {}
  ~File() {
    if (f) std::fclose(f);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
};

bool write_png_rows(std::FILE* fp, int width, int height, int bit_depth, const unsigned char* data,
                    std::size_t row_bytes, PngErrorState* error) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
               bit_depth, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y)
    png_write_row(png, data + static_cast<std::size_t>(y) * row_bytes);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct PngPixels {
  int width = 0, height = 0, channels = 0, bit_depth = 0;
  std::vector<unsigned char> bytes;
  std::vector<png_bytep> rows;
};

// The file's bytes, handed to libpng as it asks for them.
struct PngSource {
  const unsigned char* data;
  std::size_t size, at = 0;
};

void read_png_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > src->size - src->at) png_error(png, "unexpected end of file");
  std::memcpy(out, src->data + src->at, n);
  src->at += n;
}

// Walks the chunk list (4-byte big-endian length, 4-byte type, the data, a 4-byte CRC) up to
// IEND and refuses a chunk longer than what follows it: libpng allocates an ancillary chunk
// from its length field before reading it (a 70-byte file claimed 788 MB of iTXt).
bool png_chunks_fit(std::string_view bytes, PngErrorState* error) {
  std::size_t at = 8;
  while (at + 8 <= bytes.size()) {
    std::uint32_t length = 0;
    for (int k = 0; k < 4; ++k) length = (length << 8) | static_cast<unsigned char>(bytes[at + k]);
    const std::string_view type = bytes.substr(at + 4, 4);
    if (length > bytes.size() - at - 8 || bytes.size() - at - 8 - length < 4) {
      std::snprintf(error->message, sizeof error->message,
                    "chunk at byte %zu claims %u bytes, the file has %zu after it", at,
                    static_cast<unsigned>(length), bytes.size() - at - 8);
      return false;
    }
    if (type == "IEND") return true;
    at += 12 + static_cast<std::size_t>(length);
  }
  return true;
}

// Deflate (RFC 1951) encodes at most 258 bytes in a length/distance pair of at least 2 bits, so
// n bytes of zlib data inflate to at most 1032·n bytes.
constexpr std::uint64_t kMaxInflateRatio = 1032;

bool read_png_rows(PngSource* source, PngPixels* out, PngErrorState* error) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, source, read_png_bytes);
  // A compressed ancillary chunk (zTXt, iTXt, iCCP) inflates to at most this much; beyond it
  // the chunk is dropped.
  png_set_chunk_malloc_max(
      png, static_cast<png_alloc_size_t>(std::max<std::size_t>(source->size, 4096)));
  png_read_info(png, info);
  {
    // The filtered rows (one filter byte each) come from the compressed data that follows the
    // header: a header that promises more than that data can inflate to is refused before any
    // row is allocated (a 68-byte file claiming 16384² 16-bit pixels asked for 1.6 GB).
    const std::uint64_t w0 = png_get_image_width(png, info), h0 = png_get_image_height(png, info);
    const std::uint64_t bits =
        static_cast<std::uint64_t>(png_get_channels(png, info)) * png_get_bit_depth(png, info);
    const std::uint64_t raw = h0 * (1 + (w0 * bits + 7) / 8);
    const std::uint64_t compressed = source->size - source->at;
    if (w0 == 0 || h0 == 0 || w0 * h0 > max_image_pixels || raw > kMaxInflateRatio * compressed) {
      std::snprintf(error->message, sizeof error->message,
                    "the header's %llu×%llu pixels need %llu bytes of rows, more than the %llu "
                    "bytes of data that "
                    "follow can hold",
                    static_cast<unsigned long long>(w0), static_cast<unsigned long long>(h0),
                    static_cast<unsigned long long>(raw),
                    static_cast<unsigned long long>(compressed));
      png_destroy_read_struct(&png, &info, nullptr);
      return false;
    }
  }
  png_set_expand(png);       // palette → RGB, grey < 8 bit → 8 bit, tRNS → alpha
  png_set_strip_alpha(png);  // we keep colour only
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  const int channels = png_get_channels(png, info), depth = png_get_bit_depth(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  if (w == 0 || h == 0 || static_cast<std::uint64_t>(w) * h > max_image_pixels ||
      (channels != 1 && channels != 3) || (depth != 8 && depth != 16) ||
      row_bytes != static_cast<std::size_t>(w) * channels * (depth / 8)) {
    std::snprintf(error->message, sizeof error->message,
                  "unsupported PNG (%u×%u, %d channels, %d bits)", static_cast<unsigned>(w),
                  static_cast<unsigned>(h), channels, depth);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  bool allocated = true;
  try {
    out->bytes.resize(row_bytes * h);
    out->rows.resize(h);
  } catch (...) {
    allocated = false;
  }
  if (!allocated) {
    std::snprintf(error->message, sizeof error->message, "out of memory");
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  for (png_uint_32 y = 0; y < h; ++y) out->rows[y] = out->bytes.data() + y * row_bytes;
  png_read_image(png, out->rows.data());
  png_read_end(png, nullptr);
  out->width = static_cast<int>(w);
  out->height = static_cast<int>(h);
  out->channels = channels;
  out->bit_depth = depth;
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void write_png(const std::string& path, const Image& image, int bit_depth) {
  const int w = image.width, h = image.height;
  const int bytes_per_sample = bit_depth / 8;
  const std::size_t row_bytes = static_cast<std::size_t>(w) * 3 * bytes_per_sample;
  std::vector<unsigned char> data(row_bytes * h);
  const double top = bit_depth == 16 ? 65535.0 : 255.0;
  unsigned char* p = data.data();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        double s = linear_to_srgb(image.at(x, y, c));  // NaN and v ≤ 0 give 0
        s = s > 1.0 ? 1.0 : s;
        const unsigned q = static_cast<unsigned>(std::floor(s * top + 0.5));
        if (bit_depth == 16)
          *p++ = static_cast<unsigned char>(q >> 8);  // PNG samples are big endian
        *p++ = static_cast<unsigned char>(q & 0xff);
      }
  File file(path, "wb");
  if (!file.f) throw ImageError(std::string("cannot open for writing: ") + std::strerror(errno));
  PngErrorState error;
  if (!write_png_rows(file.f, w, h, bit_depth, data.data(), row_bytes, &error))
    throw ImageError(std::string("PNG write failed: ") +
                     (error.message[0] ? error.message : "libpng could not start"));
  const bool flushed = std::fflush(file.f) == 0 && !std::ferror(file.f);
  const int closed = std::fclose(file.f);
  file.f = nullptr;
  if (!flushed || closed != 0) throw ImageError("cannot write the file (disk full?)");
}

Image decode_png(std::string_view bytes) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw ImageError("not a PNG file (bad signature)");
  PngSource source{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()};
  PngPixels pixels;
  PngErrorState error;
  if (!png_chunks_fit(bytes, &error) || !read_png_rows(&source, &pixels, &error))
    throw ImageError(std::string("corrupt or truncated PNG: ") +
                     (error.message[0] ? error.message : "libpng could not start"));

  // sRGB decode: a table for 8 bits, the formula for 16.
  std::array<float, 256> table8;
  for (int i = 0; i < 256; ++i) table8[i] = srgb_to_linear(static_cast<float>(i / 255.0));
  Image image = make_image(pixels.width, pixels.height);
  const int n = pixels.channels;
  for (int y = 0; y < pixels.height; ++y) {
    const unsigned char* row = pixels.rows[y];
    for (int x = 0; x < pixels.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const int k = x * n + (n == 3 ? c : 0);
        const float v = pixels.bit_depth == 8
                            ? table8[row[k]]
                            : srgb_to_linear(static_cast<float>(
                                  ((row[2 * k] << 8) | row[2 * k + 1]) / 65535.0));
        image.at(x, y, c) = v;
      }
  }
  return image;
}

}  // namespace ruleta::io::detail
