// Image files for textures and image-driven lights, read through OpenImageIO (TGA, PNG, JPEG,
// BMP, EXR, HDR, PFM, TIFF, …), keeping the precision of the file: 8-bit files stay 8-bit,
// half-float files stay half, everything else becomes float. ImageCache loads each
// (file, encoding) once and shares its MIPMap among every texture that names it.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "render/textures/mipmap.h"

namespace ruleta::render {

struct TextureImageFile {
  TexelImage image;
  bool eight_bit = false;  // stored in 8 bits per channel (its encoding applies)
  std::string format;      // OpenImageIO's format name: "targa", "png", "openexr", …
};

// std::invalid_argument naming the file for a missing, unreadable or implausible file (more
// than 2^28 texels, or a channel count outside 1–4 after dropping channels past the fourth).
TextureImageFile read_texture_image(const std::string& path);

// How pbrt-v4 decodes a file's texels when `requested` is asked for (Image::Read): 8-bit PNG
// by `requested`, other 8-bit formats (TGA, JPEG, BMP, …, read by stb_image there) as sRGB
// whatever was requested, and deeper formats as linear values.
ColorEncoding texel_decoding(const TextureImageFile& file, const ColorEncoding& requested);

class ImageCache {
 public:
  // The pyramid of `path`: 8-bit PNG decoded with `encoding`, other 8-bit files as sRGB, deeper
  // ones as linear values (pbrt-v4's rules).
  std::shared_ptr<const MIPMap> mipmap(const std::string& path, const ColorEncoding& encoding);
  std::size_t files_read() const { return files_read_; }

 private:
  std::map<std::string, std::shared_ptr<const MIPMap>> cache_;
  std::size_t files_read_ = 0;
};

}  // namespace ruleta::render
