// Files that lie: a name that is a device or a FIFO rather than a file, and image headers that
// promise more pixels than the bytes after them can encode. Each is refused with one line at
// once — no read of an unbounded stream, no wait for a writer that never comes, no allocation
// sized by the header before the data is there. The peak resident memory of the test process
// (each test runs in a process of its own under CTest) must stay far below what the headers
// claim (3.2 GB for 16384² RGB floats).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "image_test_support.h"
#include "io/image.h"
#include "io/pbrt/parser.h"
#include "io/pbrt/shape_mesh.h"
#include "io/ply.h"
#include "io_test_util.h"
#include "render/scene_builder.h"
#include "render/textures/image_file.h"

namespace ruleta::io {
namespace {

using testing::Deadline;
using testing::png_chunk;
using testing::ScratchDir;
using testing::slurp;
namespace fs = std::filesystem;

// Peak resident memory of this process so far, in MiB.
double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(HostileFiles, NamesThatAreNotRegularFilesAreRefused) {
  const Deadline deadline(60);
  ScratchDir dir;
  // A character device under every extension a scene or command can name, and a FIFO.
  for (const char* name : {"zero.ply", "zero.exr", "zero.png", "zero.pfm", "zero.hdr", "zero.pbrt"})
    fs::create_symlink("/dev/zero", dir.path() / name);
  for (const char* name : {"fifo.ply", "fifo.exr", "fifo.pbrt"})
    ASSERT_EQ(mkfifo(dir.file(name).c_str(), 0600), 0);
  fs::create_directory(dir.path() / "folder.png");

  for (const char* ext : {"exr", "png", "pfm", "hdr"}) {
    const std::string path = dir.file(std::string("zero.") + ext);
    const std::string e = error_of([&] { (void)read_image(path); });
    EXPECT_EQ(e, path + ": not a regular file (a character device)");
  }
  EXPECT_EQ(error_of([&] { (void)read_image(dir.file("fifo.exr")); }),
            dir.file("fifo.exr") + ": not a regular file (a FIFO)");
  EXPECT_EQ(error_of([&] { (void)read_image(dir.file("folder.png")); }),
            dir.file("folder.png") + ": is a directory");
  EXPECT_EQ(error_of([&] { (void)read_ply(dir.file("zero.ply")); }),
            dir.file("zero.ply") + ": not a regular file (a character device)");
  EXPECT_EQ(error_of([&] { (void)read_ply(dir.file("fifo.ply")); }),
            dir.file("fifo.ply") + ": not a regular file (a FIFO)");
  EXPECT_TRUE(contains(error_of([&] { (void)parse_pbrt_file(dir.file("fifo.pbrt")); }),
                       "not a regular file (a FIFO)"));
  EXPECT_TRUE(contains(error_of([&] { (void)parse_pbrt_file(dir.file("zero.pbrt")); }),
                       "not a regular file"));

  // The same names in a scene: one error at the directive that names them.
  const std::string scene = dir.write("s.pbrt",
                                      "WorldBegin\n"
                                      "Shape \"plymesh\" \"string filename\" \"zero.ply\"\n");
  SceneDescription d = parse_pbrt_file(scene);
  EXPECT_EQ(error_of([&] { (void)shape_triangle_mesh(d.shapes.at(0)); }),
            scene + ":2:1: " + dir.file("zero.ply") + ": not a regular file (a character device)");
  const std::string lit = dir.write(
      "l.pbrt", "WorldBegin\nLightSource \"infinite\" \"string filename\" \"fifo.exr\"\n");
  EXPECT_EQ(
      error_of([&] { (void)render::build_scene(parse_pbrt_file(lit), render::BuildOptions{}); }),
      lit + ":2:1: " + dir.file("fifo.exr") + ": not a regular file (a FIFO)");
  const std::string inc = dir.write("i.pbrt", "Include \"fifo.pbrt\"\n");
  EXPECT_TRUE(contains(error_of([&] { (void)parse_pbrt_file(inc); }), inc + ":1:1: "));
}

std::string png_header(std::uint32_t w, std::uint32_t h, int bit_depth, int colour_type) {
  std::string ihdr;
  for (std::uint32_t v : {w, h})
    for (int s = 24; s >= 0; s -= 8) ihdr += static_cast<char>((v >> s) & 0xff);
  ihdr += {static_cast<char>(bit_depth), static_cast<char>(colour_type), 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr);
}

// zlib data of `n` zero bytes.
std::string deflated_zeros(std::size_t n) {
  const std::string raw(n, '\0');
  uLongf size = compressBound(static_cast<uLong>(n));
  std::string out(size, '\0');
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                      reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(n), 9),
            Z_OK);
  out.resize(size);
  return out;
}

TEST(HostileFiles, ImageHeadersThatPromiseMoreThanTheDataAllocateNothing) {
  const double before = peak_mib();
  ScratchDir dir;
  // Radiance HDR: 16384² pixels and no data (53 bytes); then the same with 64 KB of pixels.
  const std::string hdr = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 16384 +X 16384\n";
  EXPECT_TRUE(
      contains(error_of([&] { (void)read_image(dir.write("empty.hdr", hdr)); }), "truncated"));
  std::string some = hdr;
  for (int i = 0; i < 16384; ++i) some += std::string{char(100), char(100), char(100), char(128)};
  EXPECT_TRUE(
      contains(error_of([&] { (void)read_image(dir.write("some.hdr", some)); }), "truncated"));
  // PNG: 16384² 16-bit RGB and an empty IDAT (69 bytes); 4096² 8-bit grey rows from 30 bytes
  // of zlib data.
  const std::string png =
      png_header(16384, 16384, 16, 2) + png_chunk("IDAT", "") + png_chunk("IEND", "");
  EXPECT_TRUE(
      contains(error_of([&] { (void)read_image(dir.write("empty.png", png)); }), "more than the"));
  const std::string zlib = deflated_zeros(4096);
  const std::string grey =
      png_header(4096, 4096, 8, 0) + png_chunk("IDAT", zlib) + png_chunk("IEND", "");
  EXPECT_TRUE(
      contains(error_of([&] { (void)read_image(dir.write("grey.png", grey)); }), "more than the"));
  // PNG: a valid 3×2 header, then an iTXt chunk whose length claims 788 MB (70 bytes in all).
  const std::string text = png_header(3, 2, 16, 2) + std::string("\x2f\x00\x00\x20iTXt", 8);
  EXPECT_TRUE(
      contains(error_of([&] { (void)read_image(dir.write("text.png", text)); }), "text.png: "))
      << text.size();
  // PFM: 16384² RGB floats promised, none there.
  EXPECT_TRUE(
      contains(error_of([&] { (void)read_image(dir.write("empty.pfm", "PF\n16384 16384\n-1\n")); }),
               "truncated"));
  // OpenEXR: a valid 4×4 file whose display and data windows are patched to 16384².
  write_image(dir.file("small.exr"), make_image(4, 4));
  std::string exr = slurp(dir.file("small.exr"));
  for (const std::string window : {"displayWindow", "dataWindow"}) {
    const std::size_t at = exr.find(window + std::string("\0box2i\0", 7));
    ASSERT_NE(at, std::string::npos) << window;
    const std::size_t box =
        at + window.size() + 7 + 4;  // name\0 box2i\0 size, then xmin ymin xmax ymax
    for (int k = 2; k < 4; ++k)
      for (int i = 0; i < 4; ++i)
        exr[box + 4 * k + i] = static_cast<char>((16383u >> (8 * i)) & 0xff);
  }
  const std::string e = error_of([&] { (void)read_image(dir.write("wide.exr", exr)); });
  EXPECT_TRUE(contains(e, dir.file("wide.exr") + ": ")) << e;
  EXPECT_LT(peak_mib() - before, 256.0) << "peak resident memory grew from " << before << " MiB";
}

// Textures read through OpenImageIO (every format, libruleta_oiio.so) are bounded the same way:
// OpenImageIO's PNG and TGA readers allocate the whole image on the first row, so a header that
// promises more than its file can decode to is refused before that.
TEST(HostileFiles, TextureHeadersThatPromiseMoreThanTheFileAllocateNothing) {
  const double before = peak_mib();
  ScratchDir dir;
  const auto texture_error = [&](const std::string& name, const std::string& bytes) {
    return error_of([&] { (void)render::read_texture_image(dir.write(name, bytes)); });
  };
  const std::string png =
      png_header(16384, 16384, 16, 2) + png_chunk("IDAT", "") + png_chunk("IEND", "");
  std::string e = texture_error("empty.png", png);
  EXPECT_TRUE(contains(e, "16384×16384×3 pixels need")) << e;
  // TGA: an 18-byte header, uncompressed 32-bit BGRA 16384×16384, then 4 KB of pixels.
  std::string tga(18, '\0');
  tga[2] = 2;  // uncompressed true colour
  tga[12] = tga[14] = 0;
  tga[13] = tga[15] = static_cast<char>(16384 >> 8);
  tga[16] = 32;
  tga[17] = 8;  // 8 alpha bits
  e = texture_error("empty.tga", tga + std::string(4096, '\x7f'));
  EXPECT_TRUE(contains(e, "16384×16384×4 pixels need")) << e;
  // GIF: OpenImageIO allocates the logical screen (here 16129×18770 RGBA) when it opens the file.
  e = texture_error("screen.gif", std::string("GIF89a\x01\x3f\x52\x49\x00\x00\x00;", 14));
  EXPECT_TRUE(contains(e, "16129×18770 pixels needs more")) << e;
  EXPECT_LT(peak_mib() - before, 256.0) << "peak resident memory grew from " << before << " MiB";
  // A 2048² constant 8-bit TGA (run-length coded in 64 KB) still reads: below the floor.
  std::string rle(18, '\0');
  rle[2] = 10;  // run-length true colour
  rle[13] = rle[15] = static_cast<char>(2048 >> 8);
  rle[16] = 24;
  for (int i = 0; i < 2048 * 2048 / 128; ++i) rle += std::string{char(0xff), 10, 20, 30};
  const render::TextureImageFile flat = render::read_texture_image(dir.write("flat.tga", rle));
  EXPECT_EQ(flat.image.width, 2048);
  EXPECT_EQ(flat.image.height, 2048);
}

// The checks cost nothing real files need: a 16-bit PNG of constant rows (maximally
// compressible) and a long run-length HDR still read.
TEST(HostileFiles, HighlyCompressedValidImagesStillRead) {
  ScratchDir dir;
  const std::uint32_t w = 512, h = 512;
  const std::string zlib = deflated_zeros(static_cast<std::size_t>(h) * (1 + 6 * w));
  const std::string png = png_header(w, h, 16, 2) + png_chunk("IDAT", zlib) + png_chunk("IEND", "");
  const Image im = read_image(dir.write("zeros.png", png));
  EXPECT_EQ(im.width, 512);
  EXPECT_EQ(im.height, 512);
  std::string hdr = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 64 +X 1024\n";
  for (int y = 0; y < 64; ++y) {
    hdr += std::string{2, 2, char(1024 >> 8), char(1024 & 255)};
    for (int c = 0; c < 4; ++c)
      for (int left = 1024; left > 0; left -= 127) {  // runs of up to 127 equal bytes
        const int n = left < 127 ? left : 127;
        hdr += std::string{static_cast<char>(128 + n), static_cast<char>(c == 3 ? 129 : 128)};
      }
  }
  const Image flat = read_image(dir.write("runs.hdr", hdr));
  ASSERT_EQ(flat.width, 1024);
  ASSERT_EQ(flat.height, 64);
  EXPECT_EQ(flat.at(1023, 63, 2), (128 + 0.5f) / 128.0f);  // (m + ½)·2^(e − 136), e = 129
}

}  // namespace
}  // namespace ruleta::io
