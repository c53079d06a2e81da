#include "render/textures/image_file.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <stdexcept>

#include "io/files.h"

namespace ruleta::render {

TextureImageFile read_texture_image(const std::string& path) {
  try {
    io::require_regular_file(path);
  } catch (const io::FileError& e) {
    throw std::invalid_argument("image '" + path + "': " + e.what());
  }
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string why = OIIO::geterror();
    if (why.empty()) why = "not an image OpenImageIO can read";
    throw std::invalid_argument("cannot read image '" + path + "': " + why);
  }
  const OIIO::ImageSpec& spec = in->spec();
  const long long w = spec.width, h = spec.height;
  if (w < 1 || h < 1 || w * h > (1LL << 28) || spec.nchannels < 1)
    throw std::invalid_argument("image '" + path + "' has an implausible size " +
                                std::to_string(w) + "×" + std::to_string(h) + "×" +
                                std::to_string(spec.nchannels));
  TextureImageFile out;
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
    std::string why = in->geterror();
    if (why.empty()) why = "read failed";
    throw std::invalid_argument("cannot read image '" + path + "': " + why);
  }
  if (img.format == TexelFormat::f32)
    for (float& v : img.f32)
      if (!std::isfinite(v)) v = 0.0f;  // a NaN or ∞ texel would poison every filter over it
  return out;
}

std::shared_ptr<const MIPMap> ImageCache::mipmap(const std::string& path,
                                                 const ColorEncoding& encoding) {
  const std::string key = path + '\n' + encoding.key();
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  TextureImageFile file = read_texture_image(path);
  ++files_read_;
  // As pbrt-v4 decodes: PNG by the requested encoding, other 8-bit formats (TGA, JPEG, BMP, …)
  // as sRGB whatever was requested, and deeper formats as linear values.
  const ColorEncoding effective = !file.eight_bit ? ColorEncoding{ColorEncoding::Kind::linear}
                                  : file.format == "png" ? encoding
                                                         : ColorEncoding{ColorEncoding::Kind::srgb};
  auto m = std::make_shared<const MIPMap>(std::move(file.image), effective);
  cache_[key] = m;
  return m;
}

}  // namespace ruleta::render
