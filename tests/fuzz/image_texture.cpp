// Fuzz target fuzz_image_texture: the texture reader of libruleta_oiio.so (src/plugins/
// oiio_reader.cpp, compiled in) on arbitrary bytes. The bytes are written to a file whose
// extension is the one their magic number names (TGA when none does), as a scene would name them;
// the reader returns an image whose buffer matches its size or false with a reason, and nothing
// else. OpenImageIO and its format libraries are not instrumented: what this finds is crashes,
// allocations beyond -malloc_limit_mb and slow inputs anywhere below the reader.
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "render/textures/image_reader_module.h"

extern "C" bool ruleta_oiio_read_image_v1(const char* path, ruleta::render::TextureImageFile* out,
                                          std::string* error);

namespace {

const char* extension_of(std::string_view b) {
  const auto starts = [&](std::string_view magic) { return b.substr(0, magic.size()) == magic; };
  if (starts("\x89PNG")) return ".png";
  if (starts("\x76\x2f\x31\x01")) return ".exr";
  if (starts("\xff\xd8")) return ".jpg";
  if (starts("II*") || starts("MM\0*")) return ".tif";
  if (starts("#?")) return ".hdr";
  if (starts("PF") || starts("Pf")) return ".pfm";
  if (starts("P5") || starts("P6")) return ".ppm";
  if (starts("BM")) return ".bmp";
  if (starts("GIF8")) return ".gif";
  return ".tga";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ruleta;
  static const std::filesystem::path dir = [] {
    OIIO::attribute("threads", 1);
    auto d = std::filesystem::temp_directory_path() /
             ("ruleta-fuzz-texture-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string_view bytes = fuzz::as_text(data, size);
  const std::filesystem::path file = dir / (std::string("input") + extension_of(bytes));
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  render::TextureImageFile image;
  std::string error;
  if (ruleta_oiio_read_image_v1(file.c_str(), &image, &error)) {
    const render::TexelImage& t = image.image;
    const std::size_t n = static_cast<std::size_t>(t.width) * t.height * t.channels;
    const std::size_t held = t.format == render::TexelFormat::u8    ? t.u8.size()
                             : t.format == render::TexelFormat::f16 ? t.f16.size()
                                                                    : t.f32.size();
    if (t.width < 1 || t.height < 1 || t.channels < 1 || t.channels > 4 || held != n) std::abort();
  } else if (error.empty()) {
    std::abort();  // a failure must say why
  }
  std::filesystem::remove(file);
  return 0;
}
