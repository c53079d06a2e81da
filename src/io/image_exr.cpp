// OpenEXR through the library's C++ API (Imf::InputFile / Imf::OutputFile with a FrameBuffer,
// so half, float and uint channels all arrive as float). The image we return covers the
// display window; the data window says which of its pixels the file stores (others are 0,
// stored pixels outside the display window are dropped). OpenEXR reports errors by throwing
// Iex exceptions (std::exception); image.cpp turns them into ImageError. A hostile header
// cannot make OpenEXR or us allocate more than the file can hold: before OpenEXR opens the
// bytes, the header alone is read and its data window (≤ 2^20 a side, tiles ≤ 2^12), its chunk
// count (8 bytes of offset table each) and its chunk size (≤ 1032 × the file, 16 MiB at least)
// are checked against the file's size (check_exr_header_fits); the stored rows then decode into
// a buffer that grows band by band, and the display-window image is allocated when they all have.
#include <Iex.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfTileDescription.h>
#include <ImfVersion.h>
#include <ImfXdr.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/image_formats.h"

namespace ruleta::io::detail {
namespace {

std::int64_t extent(int lo, int hi) { return static_cast<std::int64_t>(hi) - lo + 1; }

std::string channel_names(const Imf::ChannelList& channels) {
  std::string names;
  int n = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it, ++n) {
    if (n == 8) return names + ", …";
    names += (names.empty() ? "" : ", ") + std::string(it.name());
  }
  return names.empty() ? "none" : names;
}

// Hostile headers: OpenEXR sizes its line buffers and offset tables from the data window
// before we see it, so cap the window (and tile) sides library-wide, once. Header::sanityCheck
// then throws for a larger file, on reading and on writing.
constexpr int max_exr_side = 1 << 20, max_exr_tile_side = 1 << 12;

void limit_openexr_sizes() {
  static const bool once = [] {
    Imf::Header::setMaxImageSize(max_exr_side, max_exr_side);
    Imf::Header::setMaxTileSize(max_exr_tile_side, max_exr_tile_side);
    return true;
  }();
  (void)once;
}

// The file's bytes as an OpenEXR input stream.
class MemoryStream : public Imf::IStream {
 public:
  explicit MemoryStream(std::string_view bytes) : Imf::IStream("memory"), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (n < 0 || static_cast<std::uint64_t>(n) > bytes_.size() - at_)
      throw Iex::InputExc("unexpected end of file");
    std::memcpy(c, bytes_.data() + at_, static_cast<std::size_t>(n));
    at_ += static_cast<std::uint64_t>(n);
    return at_ < bytes_.size();
  }
  std::uint64_t tellg() override { return at_; }
  void seekg(std::uint64_t pos) override {
    if (pos > bytes_.size()) throw Iex::InputExc("seek beyond the end of the file");
    at_ = pos;
  }

 private:
  std::string_view bytes_;
  std::uint64_t at_ = 0;
};

// Bytes that OpenEXR 3.1's reader of a fixed-size attribute type consumes, whatever the size
// field says; 0 for the types it reads by content or by the size field.
std::size_t fixed_attribute_bytes(std::string_view type) {
  static const std::pair<std::string_view, std::size_t> fixed[] = {{"box2i", 16},
                                                                   {"box2f", 16},
                                                                   {"chromaticities", 32},
                                                                   {"compression", 1},
                                                                   {"deepImageState", 1},
                                                                   {"double", 8},
                                                                   {"envmap", 1},
                                                                   {"float", 4},
                                                                   {"int", 4},
                                                                   {"keycode", 28},
                                                                   {"lineOrder", 1},
                                                                   {"m33f", 36},
                                                                   {"m33d", 72},
                                                                   {"m44f", 64},
                                                                   {"m44d", 128},
                                                                   {"rational", 8},
                                                                   {"tiledesc", 9},
                                                                   {"timecode", 8},
                                                                   {"v2i", 8},
                                                                   {"v2f", 8},
                                                                   {"v2d", 16},
                                                                   {"v3i", 12},
                                                                   {"v3f", 12},
                                                                   {"v3d", 24}};
  for (const auto& [name, bytes] : fixed)
    if (name == type) return bytes;
  return 0;
}

// Reads the header(s) of an OpenEXR file the way OpenEXR 3.1's Header::readFrom does — attributes
// "name\0type\0" int32 size, then the value as each type's reader consumes it (a fixed number of
// bytes, a channel list up to its empty name, or `size` bytes), a header ending with an empty
// name, several in a multi-part file — and refuses whatever would make it allocate more than the
// rest of the file: readFrom sizes a string, an unknown (opaque) attribute, a string-vector
// entry or a preview image from the file's numbers before it reads them (a 29-byte file asked it
// for 1.8 GB).
void check_exr_attribute_sizes(std::string_view bytes, int version) {
  std::size_t at = 8;
  const auto fail = [&](const std::string& m) {
    throw ImageError("corrupt OpenEXR header at byte " + std::to_string(at) + ": " + m);
  };
  const auto need = [&](std::uint64_t n, const std::string& what) {
    if (n > bytes.size() - at)
      fail(what + " needs " + std::to_string(n) + " bytes, " + std::to_string(bytes.size() - at) +
           " remain");
  };
  // OpenEXR reads at most 31 characters of a name or type (255 with the long-names flag) and
  // then goes on reading wherever that left it: a longer one is refused, not reinterpreted.
  const std::size_t longest = (version & Imf::LONG_NAMES_FLAG) ? 255 : 31;
  const auto word = [&](const char* what) {
    const std::size_t end = bytes.find('\0', at);
    if (end == std::string_view::npos || end - at > longest)
      fail(std::string("no end to the ") + what + " within " + std::to_string(longest) +
           " characters");
    const std::string_view w = bytes.substr(at, end - at);
    at = end + 1;
    return w;
  };
  const auto int32 = [&]() {
    need(4, "a number");
    std::uint32_t u = 0;
    for (int k = 3; k >= 0; --k) u = (u << 8) | static_cast<unsigned char>(bytes[at + k]);
    at += 4;
    return static_cast<std::int32_t>(u);
  };
  const bool multipart = Imf::isMultiPart(version);
  for (int part = 0;; ++part) {
    if (part > 0 && (!multipart || (at < bytes.size() && bytes[at] == '\0'))) return;
    if (part > 10000) fail("too many parts");
    while (true) {
      const std::string_view name = word("attribute name");
      if (name.empty()) break;
      const std::string type(word("attribute type"));
      const std::int32_t size = int32();
      if (size < 0) fail("attribute '" + std::string(name) + "' has a negative size");
      if (const std::size_t n = fixed_attribute_bytes(type); n > 0) {
        need(n, "attribute '" + std::string(name) + "'");
        at += n;
      } else if (type == "chlist") {
        while (!word("channel name").empty()) {
          need(16, "a channel");  // type, pLinear + 3 reserved bytes, x and y sampling
          at += 16;
        }
      } else if (type == "preview") {
        const std::uint64_t w = static_cast<std::uint32_t>(int32()),
                            h = static_cast<std::uint32_t>(int32());
        need(4 * w * h, "the preview image");
        at += 4 * w * h;
      } else if (type == "stringvector") {
        for (std::int64_t read = 0; read < size;) {
          const std::int32_t n = int32();
          if (n < 0) fail("a negative string length");
          need(static_cast<std::uint64_t>(n), "a string");
          at += static_cast<std::size_t>(n);
          read += 4 + static_cast<std::int64_t>(n);
        }
      } else {  // string, floatvector, idmanifest, unknown (opaque) types: `size` bytes
        if (type == "floatvector" && size % 4 != 0)
          fail("a float vector of " + std::to_string(size) + " bytes");
        need(static_cast<std::uint64_t>(size), "attribute '" + std::string(name) + "'");
        at += static_cast<std::size_t>(size);
      }
    }
  }
}

// Scanlines per chunk of each compression (OpenEXR's file layout: ImfCompressor.cpp).
int lines_per_chunk(Imf::Compression c) {
  switch (c) {
    case Imf::NO_COMPRESSION:
    case Imf::RLE_COMPRESSION:
    case Imf::ZIPS_COMPRESSION:
      return 1;
    case Imf::ZIP_COMPRESSION:
    case Imf::PXR24_COMPRESSION:
      return 16;
    case Imf::DWAB_COMPRESSION:
      return 256;
    default:
      return 32;  // PIZ, B44, B44A, DWAA
  }
}

// OpenEXR sizes its chunk buffers from the header when the file is opened, before any pixel is
// read. A file holds an 8-byte offset for every chunk (or tile) and each chunk's compressed data,
// which inflates at most 1032-fold (deflate) in practice: a header that needs more chunks than
// the file has room for, or one chunk larger than the file could inflate to (with a floor of
// 16 MiB, which any real image fits), is refused before OpenEXR allocates.
void check_exr_header_fits(std::string_view bytes) {
  MemoryStream stream(bytes);
  char magic[4];
  stream.read(magic, 4);
  if (!Imf::isImfMagic(magic)) throw ImageError("not an OpenEXR file (bad magic number)");
  int version = 0;
  Imf::Xdr::read<Imf::StreamIO>(stream, version);
  check_exr_attribute_sizes(bytes, version);
  Imf::Header header;
  header.readFrom(stream, version);
  const Imath::Box2i data = header.dataWindow();
  const std::uint64_t w =
      static_cast<std::uint64_t>(std::max<std::int64_t>(0, extent(data.min.x, data.max.x)));
  const std::uint64_t h =
      static_cast<std::uint64_t>(std::max<std::int64_t>(0, extent(data.min.y, data.max.y)));
  if (w == 0 || h == 0) throw ImageError("OpenEXR data window is empty");
  if (w > max_exr_side || h > max_exr_side)
    throw ImageError("OpenEXR data window " + std::to_string(w) + "×" + std::to_string(h) +
                     " exceeds the limit of 2^20 pixels a side");
  // Display pixels outside the data window are zeros the file does not store: up to 2^24 of them,
  // or 64 times the stored ones (a render region inside a large frame), not 2^28 from a few bytes.
  const Imath::Box2i display = header.displayWindow();
  const std::int64_t dw = extent(display.min.x, display.max.x),
                     dh = extent(display.min.y, display.max.y);
  check_image_size(dw, dh);
  if (static_cast<std::uint64_t>(dw * dh) >
      std::max<std::uint64_t>(std::uint64_t{1} << 24, 64 * w * h))
    throw ImageError("OpenEXR display window " + std::to_string(dw) + "×" + std::to_string(dh) +
                     " is more than 64 times the " + std::to_string(w) + "×" + std::to_string(h) +
                     " pixels the file stores");
  std::uint64_t pixel_bytes = 0;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
    pixel_bytes += it.channel().type == Imf::HALF ? 2 : 4;
  std::uint64_t chunks = 0, chunk_bytes = 0;
  if (header.hasTileDescription()) {
    const Imf::TileDescription& t = header.tileDescription();
    const std::uint64_t tx = std::max(1u, t.xSize), ty = std::max(1u, t.ySize);
    chunks = ((w + tx - 1) / tx) * ((h + ty - 1) / ty);  // the full-resolution level alone
    chunk_bytes = tx * ty * pixel_bytes;
  } else {
    const std::uint64_t lines = static_cast<std::uint64_t>(lines_per_chunk(header.compression()));
    chunks = (h + lines - 1) / lines;
    chunk_bytes = w * lines * pixel_bytes;
  }
  const std::uint64_t size = bytes.size();
  if (chunks > size / 8)
    throw ImageError("truncated OpenEXR file: its header needs " + std::to_string(chunks) +
                     " chunks, the " + std::to_string(size) +
                     " bytes of the file have room for the offsets of " + std::to_string(size / 8));
  if (chunk_bytes > std::max<std::uint64_t>(std::uint64_t{16} << 20, 1032 * size))
    throw ImageError("OpenEXR chunks of " + std::to_string(chunk_bytes) +
                     " bytes cannot come from a file of " + std::to_string(size) + " bytes");
}

}  // namespace

Image decode_exr(std::string_view bytes) {
  limit_openexr_sizes();
  check_exr_header_fits(bytes);
  MemoryStream stream(bytes);
  Imf::InputFile file(stream);
  const Imf::Header& header = file.header();
  const Imath::Box2i display = header.displayWindow(), data = header.dataWindow();
  const std::int64_t width = extent(display.min.x, display.max.x),
                     height = extent(display.min.y, display.max.y);
  check_image_size(width, height);
  const std::int64_t data_width = extent(data.min.x, data.max.x),
                     data_height = extent(data.min.y, data.max.y);
  if (data_width <= 0 || data_height <= 0) throw ImageError("OpenEXR data window is empty");
  if (data_width > max_exr_side || data_height > max_exr_side)
    throw ImageError("OpenEXR data window " + std::to_string(data_width) + "×" +
                     std::to_string(data_height) + " exceeds the limit of 2^20 pixels a side");

  const Imf::ChannelList& channels = header.channels();
  const char* rgb_names[3] = {"R", "G", "B"};
  bool has_rgb = false;
  for (const char* name : rgb_names) has_rgb |= channels.findChannel(name) != nullptr;
  const bool grey = !has_rgb && channels.findChannel("Y") != nullptr;
  if (!has_rgb && !grey)
    throw ImageError(
        "OpenEXR file has no R, G, B or Y channel (channels: " + channel_names(channels) + ")");
  if (grey && (channels.findChannel("RY") || channels.findChannel("BY")))
    throw ImageError("OpenEXR luminance/chroma (Y, RY, BY) images are not supported");
  for (const char* name :
       grey ? std::vector<const char*>{"Y"} : std::vector<const char*>{"R", "G", "B"})
    if (const Imf::Channel* c = channels.findChannel(name);
        c && (c->xSampling != 1 || c->ySampling != 1))
      throw ImageError(std::string("OpenEXR channel ") + name + " is subsampled (not supported)");

  // Rows and columns both stored and displayed.
  const int y_lo = std::max(data.min.y, display.min.y), y_hi = std::min(data.max.y, display.max.y);
  const int x_lo = std::max(data.min.x, display.min.x), x_hi = std::min(data.max.x, display.max.x);
  if (y_lo > y_hi || x_lo > x_hi)
    return make_image(static_cast<int>(width), static_cast<int>(height));

  // Read a band of scanlines at a time into a buffer spanning the data window's width, and keep
  // the displayed part of each band (columns x_lo..x_hi) in `rows`, which grows with them.
  const std::size_t kept_width = static_cast<std::size_t>(x_hi - x_lo + 1);
  std::vector<float> rows;
  const int band =
      static_cast<int>(std::clamp<std::int64_t>((std::int64_t{1} << 20) / data_width, 1, 64));
  std::vector<float> buffer(3 * static_cast<std::size_t>(data_width) * band);
  const std::size_t x_stride = 3 * sizeof(float),
                    y_stride = x_stride * static_cast<std::size_t>(data_width);
  for (int y0 = y_lo; y0 <= y_hi; y0 += band) {
    const int y1 = std::min(y_hi, y0 + band - 1);
    // The FrameBuffer addresses pixel (x, y) at base + x·xStride + y·yStride: shift the base
    // so that (data.min.x, y0) lands on buffer[0]. Computed in integers, as OpenEXR does.
    const std::intptr_t origin =
        reinterpret_cast<std::intptr_t>(buffer.data()) -
        static_cast<std::intptr_t>(data.min.x) * static_cast<std::intptr_t>(x_stride) -
        static_cast<std::intptr_t>(y0) * static_cast<std::intptr_t>(y_stride);
    Imf::FrameBuffer frame;
    if (grey) {
      frame.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(origin), x_stride, y_stride,
                                   1, 1, 0.0));
    } else {
      for (int c = 0; c < 3; ++c)
        frame.insert(rgb_names[c],
                     Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(origin + c * sizeof(float)),
                                x_stride, y_stride, 1, 1, 0.0));
    }
    file.setFrameBuffer(frame);
    file.readPixels(y0, y1);
    std::size_t at = rows.size();
    rows.resize(at + 3 * kept_width * static_cast<std::size_t>(y1 - y0 + 1));
    for (int y = y0; y <= y1; ++y)
      for (int x = x_lo; x <= x_hi; ++x, at += 3) {
        const float* p =
            &buffer[3 * (static_cast<std::size_t>(y - y0) * data_width + (x - data.min.x))];
        for (int c = 0; c < 3; ++c) rows[at + c] = grey ? p[0] : p[c];
      }
  }
  if (y_lo == display.min.y && y_hi == display.max.y && x_lo == display.min.x &&
      x_hi == display.max.x) {
    Image image;  // the stored rows are the whole image
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    image.rgb = std::move(rows);
    return image;
  }
  Image image = make_image(static_cast<int>(width), static_cast<int>(height));
  for (int y = y_lo; y <= y_hi; ++y)
    std::copy_n(&rows[3 * kept_width * static_cast<std::size_t>(y - y_lo)], 3 * kept_width,
                &image.at(x_lo - display.min.x, y - display.min.y, 0));
  return image;
}

void write_exr(const std::string& path, const Image& image) {
  limit_openexr_sizes();
  Imf::Header header(image.width, image.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  const char* names[3] = {"R", "G", "B"};
  for (const char* name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  Imf::FrameBuffer frame;
  const std::size_t x_stride = 3 * sizeof(float),
                    y_stride = x_stride * static_cast<std::size_t>(image.width);
  char* base =
      reinterpret_cast<char*>(const_cast<float*>(image.rgb.data()));  // OpenEXR only reads it
  for (int c = 0; c < 3; ++c)
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), x_stride, y_stride));
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(image.height);
}

}  // namespace ruleta::io::detail
