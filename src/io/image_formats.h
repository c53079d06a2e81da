// The per-format decoders and writers behind read_image / write_image (image.h). Internal to
// ruleta_io (and its fuzz targets): they throw ImageError with a message that does not name the
// file; image.cpp prefixes the path. Decoders take the file's bytes (read_image reads them with
// io::read_regular_file) and allocate no more than the bytes can hold: a header that promises
// more pixels than the data can encode is refused before the image is allocated (PFM, PNG), or
// the image grows only as its rows decode (HDR, EXR). Writers write to the path they are given
// (image.cpp gives a temporary).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "io/image.h"

namespace ruleta::io::detail {

Image decode_exr(std::string_view bytes);
void write_exr(const std::string& path, const Image& image);

Image decode_png(std::string_view bytes);
void write_png(const std::string& path, const Image& image, int bit_depth);

Image decode_pfm(std::string_view bytes);
void write_pfm(const std::string& path, const Image& image);

Image decode_hdr(std::string_view bytes);

// Throws ImageError unless 0 < width, 0 < height and width·height ≤ max_image_pixels.
void check_image_size(std::int64_t width, std::int64_t height);

}  // namespace ruleta::io::detail
