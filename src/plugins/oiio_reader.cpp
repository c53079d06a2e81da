// libruleta_oiio.so: image files through OpenImageIO, loaded at run time by ruleta_render
// (render/textures/image_reader_module.h says why and how it is found).
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include "render/textures/image_reader_module.h"

namespace {

using ruleta::render::TexelFormat;
using ruleta::render::TexelImage;
using ruleta::render::TextureImageFile;

// What a file of n bytes can decode to. Deflate (PNG, TIFF, EXR) encodes at most 258 bytes in a
// length/distance pair of at least 2 bits (1032:1); a palette or 1-bit image expands each stored
// bit to up to four 32-bit channels (×32 more). LZW, JPEG's 2 bits per 8×8 block and the
// run-length codes of TGA and HDR stay below that. A header that promises more pixels than this
// is refused before OpenImageIO or this module allocates them (OpenImageIO's PNG reader
// allocates the whole image on the first row). Below the floor every image is accepted.
constexpr std::uint64_t kMaxDecodedPerFileByte = 1032 * 32;
constexpr std::uint64_t kAlwaysAcceptedBytes = std::uint64_t{64} << 20;

// The OpenImageIO readers this module uses, by extension (lower case). pbrt-v4 picks an image's
// reader by its extension, and so does this: a file of another format than its name says is an
// error, not a search through every plugin OpenImageIO has (FFmpeg, GDAL, camera raw, … would be
// handed whatever a scene names).
const char* reader_for(std::string ext) {
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  static const std::pair<const char*, const char*> kReaders[] = {
      {".png", "png"},  {".tga", "targa"}, {".jpg", "jpeg"},  {".jpeg", "jpeg"},
      {".jpe", "jpeg"}, {".tif", "tiff"},  {".tiff", "tiff"}, {".exr", "openexr"},
      {".hdr", "hdr"},  {".rgbe", "hdr"},  {".pfm", "pnm"},   {".ppm", "pnm"},
      {".pgm", "pnm"},  {".bmp", "bmp"},   {".gif", "gif"},   {".webp", "webp"}};
  for (const auto& [e, reader] : kReaders)
    if (ext == e) return reader;
  return nullptr;
}

// OpenImageIO's GIF reader allocates its RGBA canvas, the logical screen of the file's first
// 10 bytes, when it opens the file: that size is checked first.
bool gif_screen_fits(const char* path, std::uint64_t most, std::string& error) {
  unsigned char h[10] = {};
  if (std::FILE* f = std::fopen(path, "rb")) {
    const std::size_t n = std::fread(h, 1, sizeof h, f);
    std::fclose(f);
    if (n < sizeof h) {
      error = "truncated GIF header";
      return false;
    }
  }
  const std::uint64_t w = h[6] | (h[7] << 8), hh = h[8] | (h[9] << 8);
  if (4 * w * hh <= most) return true;
  error = "the GIF screen of " + std::to_string(w) + "×" + std::to_string(hh) +
          " pixels needs more than a file of this size can hold";
  return false;
}

bool read(const char* path, TextureImageFile& out, std::string& error) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const char* reader = reader_for(ext);
  if (!reader) {
    error = "'" + ext +
            "' is not an image extension this reads (png, tga, jpg, jpeg, tif, tiff, exr, hdr, "
            "pfm, ppm, pgm, bmp, gif, webp)";
    return false;
  }
  std::error_code ec;
  const std::uint64_t file_bytes = std::filesystem::file_size(path, ec);
  if (ec) {
    error = ec.message();
    return false;
  }
  const std::uint64_t most = std::max(kAlwaysAcceptedBytes, kMaxDecodedPerFileByte * file_bytes);
  if (std::string(reader) == "gif" && !gif_screen_fits(path, most, error)) return false;
  auto in = OIIO::ImageInput::create(reader);
  OIIO::ImageSpec opened;
  if (in && !in->open(path, opened)) {
    error = in->geterror();
    if (error.empty()) error = std::string("not a ") + reader + " file";
    return false;
  }
  if (!in) {
    error = OIIO::geterror();
    if (error.empty()) error = "not an image OpenImageIO can read";
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  const long long w = spec.width, h = spec.height;
  if (w < 1 || h < 1 || w * h > (1LL << 28) || spec.nchannels < 1) {
    error = "implausible size " + std::to_string(w) + "×" + std::to_string(h) + "×" +
            std::to_string(spec.nchannels);
    return false;
  }
  const std::uint64_t texel_bytes = spec.format == OIIO::TypeDesc::UINT8  ? 1
                                    : spec.format == OIIO::TypeDesc::HALF ? 2
                                                                          : 4;
  const std::uint64_t decoded = std::max<std::uint64_t>(
      spec.image_bytes(true), std::uint64_t(w) * h * std::min(spec.nchannels, 4) * texel_bytes);
  if (decoded > most) {
    error = "the header's " + std::to_string(w) + "×" + std::to_string(h) + "×" +
            std::to_string(spec.nchannels) + " pixels need " + std::to_string(decoded) +
            " bytes, more than a file of " + std::to_string(file_bytes) + " bytes can hold";
    return false;
  }
  out.format = in->format_name();
  TexelImage& img = out.image;
  img.width = int(w);
  img.height = int(h);
  img.channels = std::min(spec.nchannels, 4);
  const std::size_t n = std::size_t(w) * h * img.channels;
  bool ok = false;
  if (spec.format == OIIO::TypeDesc::UINT8) {
    out.eight_bit = true;
    img.format = TexelFormat::u8;
    img.u8.resize(n);
    ok = in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::UINT8, img.u8.data());
  } else if (spec.format == OIIO::TypeDesc::HALF) {
    img.format = TexelFormat::f16;
    img.f16.resize(n);
    ok = in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::HALF, img.f16.data());
  } else {
    img.format = TexelFormat::f32;
    img.f32.resize(n);
    ok = in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.f32.data());
  }
  if (!ok) {
    error = in->geterror();
    if (error.empty()) error = "read failed";
  }
  return ok;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) bool ruleta_oiio_read_image_v1(
    const char* path, TextureImageFile* out, std::string* error) {
  try {
    return read(path, *out, *error);
  } catch (const std::exception& e) {
    *error = e.what();
  } catch (...) {
    *error = "OpenImageIO failed";
  }
  return false;
}

// The exported function has the signature ruleta_render calls it with.
[[maybe_unused]] static constexpr ruleta::render::ReadImageFunction kSignatureCheck =
    &ruleta_oiio_read_image_v1;
