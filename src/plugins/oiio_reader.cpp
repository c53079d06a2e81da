// libruleta_oiio.so: image files through OpenImageIO, loaded at run time by ruleta_render
// (render/textures/image_reader_module.h says why and how it is found).
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <exception>
#include <string>

#include "render/textures/image_reader_module.h"

namespace {

using ruleta::render::TexelFormat;
using ruleta::render::TexelImage;
using ruleta::render::TextureImageFile;

bool read(const char* path, TextureImageFile& out, std::string& error) {
  auto in = OIIO::ImageInput::open(path);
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
