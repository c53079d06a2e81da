// read_image / write_image: choose the format by extension, name the file in every error,
// and write atomically (temporary file in the same folder, fsync, rename).
#include "io/image.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>

#include "io/files.h"
#include "io/image_formats.h"

namespace ruleta::io {
namespace {

enum class Format { exr, pfm, png, hdr, unknown };

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Format format_of(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".exr") return Format::exr;
  if (ext == ".pfm") return Format::pfm;
  if (ext == ".png") return Format::png;
  if (ext == ".hdr" || ext == ".pic") return Format::hdr;
  return Format::unknown;
}

// One line: the library messages (OpenEXR's especially) may hold newlines.
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw ImageError(path + ": " + one_line(message));
}

// Runs `f`, turning any failure into an ImageError "<path>: <message>".
template <class F>
auto naming_file(const std::string& path, F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    fail(path, "out of memory");
  } catch (const std::exception& e) {  // ImageError from the formats, Iex::BaseExc, …
    fail(path, e.what());
  }
}

// A fresh, empty file beside `path` (same folder, so rename() is atomic), created with
// O_EXCL and mode 0666 & ~umask, like the file it will become.
std::string create_temporary_beside(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path target(path);
  const std::filesystem::path folder =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  const auto tick =
      static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count());
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name(1, '.');  // (built by appending: GCC 12 warns falsely on "." + std::string)
    name += target.filename().string();
    name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
            std::to_string((tick + attempt) % 1000003);
    const std::string candidate = (folder / name).string();
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return candidate;
    }
    if (errno != EEXIST)
      throw ImageError("cannot create a temporary file in '" + folder.string() +
                       "': " + std::strerror(errno));
  }
  throw ImageError("cannot create a temporary file in '" + folder.string() + "'");
}

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw ImageError(std::string("cannot reopen the temporary file: ") + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw ImageError(std::string("cannot flush to disk: ") + std::strerror(err));
}

}  // namespace

namespace detail {

void check_image_size(std::int64_t width, std::int64_t height) {
  if (width <= 0 || height <= 0)
    throw ImageError("bad image size " + std::to_string(width) + "×" + std::to_string(height));
  if (static_cast<std::uint64_t>(width) > max_image_pixels / static_cast<std::uint64_t>(height))
    throw ImageError("image size " + std::to_string(width) + "×" + std::to_string(height) +
                     " exceeds the limit of 2^28 pixels");
}

}  // namespace detail

Image make_image(int width, int height) {
  if (width <= 0 || height <= 0 ||
      static_cast<std::uint64_t>(width) > max_image_pixels / static_cast<std::uint64_t>(height))
    throw std::invalid_argument("make_image: bad size " + std::to_string(width) + "×" +
                                std::to_string(height));
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.assign(3 * static_cast<std::size_t>(width) * height, 0.0f);
  return image;
}

Image read_image(const std::string& path) {
  const Format format = format_of(path);
  if (format == Format::unknown)
    fail(path, "unknown image extension '" + lower_extension(path) +
                   "' (expected .exr, .pfm, .png, .hdr)");
  return naming_file(path, [&] {
    const std::string bytes = read_regular_file(path);  // FileError: a directory, a device, …
    switch (format) {
      case Format::exr:
        return detail::decode_exr(bytes);
      case Format::pfm:
        return detail::decode_pfm(bytes);
      case Format::png:
        return detail::decode_png(bytes);
      default:
        return detail::decode_hdr(bytes);
    }
  });
}

void write_image(const std::string& path, const Image& image) {
  write_image(path, image, ImageWriteOptions{});
}

void write_image(const std::string& path, const Image& image, const ImageWriteOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() !=
          3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw std::invalid_argument(
        "write_image: image " + std::to_string(image.width) + "×" + std::to_string(image.height) +
        " holds " + std::to_string(image.rgb.size()) + " floats (expected 3 per pixel)");
  if (options.png_bit_depth != 8 && options.png_bit_depth != 16)
    throw std::invalid_argument("write_image: png_bit_depth must be 8 or 16");
  const Format format = format_of(path);
  if (format == Format::unknown || format == Format::hdr)
    fail(path, "cannot write images with extension '" + lower_extension(path) +
                   "' (expected .exr, .pfm, .png)");
  naming_file(path, [&] {
    detail::check_image_size(image.width, image.height);
    const std::string temporary = create_temporary_beside(path);
    try {
      switch (format) {
        case Format::exr:
          detail::write_exr(temporary, image);
          break;
        case Format::pfm:
          detail::write_pfm(temporary, image);
          break;
        default:
          detail::write_png(temporary, image, options.png_bit_depth);
          break;
      }
      sync_file(temporary);
      if (std::rename(temporary.c_str(), path.c_str()) != 0)
        throw ImageError(std::string("cannot rename the temporary file into place: ") +
                         std::strerror(errno));
    } catch (...) {
      std::remove(temporary.c_str());
      throw;
    }
  });
}

bool is_writable_image(const std::string& path) {
  const Format f = format_of(path);
  return f == Format::exr || f == Format::pfm || f == Format::png;
}

bool is_readable_image(const std::string& path) { return format_of(path) != Format::unknown; }

float linear_to_srgb(float v) {
  if (!(v > 0.0f)) return 0.0f;  // also NaN
  if (v <= 0.0031308f) return 12.92f * v;
  return static_cast<float>(1.055 * std::pow(static_cast<double>(v), 1.0 / 2.4) - 0.055);
}

float srgb_to_linear(float s) {
  if (!(s > 0.0f)) return 0.0f;
  if (s <= 0.04045f) return s / 12.92f;
  return static_cast<float>(std::pow((static_cast<double>(s) + 0.055) / 1.055, 2.4));
}

}  // namespace ruleta::io
