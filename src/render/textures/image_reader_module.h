// The boundary between ruleta_render and libruleta_oiio.so, the module that reads image files
// through OpenImageIO (src/plugins/oiio_reader.cpp). Debian's OpenImageIO links about 250 shared
// libraries (GDAL, FFmpeg, OpenCV, …); loading and relocating them costs 0.3 s at every process
// start. ruleta_render loads the module with dlopen on the first image it reads, so a process
// that reads no image through it (integrate, solve, a render without image textures) does not
// pay that cost.
//
// Where the module is looked for: $RULETA_OIIO_MODULE alone when it is set; otherwise, in order,
// the executable's directory, <executable's directory>/../lib/ruleta/, and the build tree that
// compiled ruleta_render.
#pragma once

#include <string>

#include "render/textures/image_file.h"

namespace ruleta::render {

// Reads `path` into `out` (precision kept: u8, f16 or f32; at most 4 channels) or sets `error`
// to the reason and returns false. Never throws.
using ReadImageFunction = bool (*)(const char* path, TextureImageFile* out, std::string* error);

// The module's one exported symbol; its suffix changes whenever the signature or
// TextureImageFile's layout does.
inline constexpr char kReadImageSymbol[] = "ruleta_oiio_read_image_v1";
inline constexpr char kImageModuleFile[] = "libruleta_oiio.so";

}  // namespace ruleta::render
