// Image comparison metrics: see image_metrics.h for the definitions.
#include "io/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ruleta::io {
namespace {

void check_consistent(const Image& image, const char* what) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() !=
          3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw std::invalid_argument(std::string(what) + " is empty or inconsistent (" +
                                std::to_string(image.width) + "×" + std::to_string(image.height) +
                                ", " + std::to_string(image.rgb.size()) + " floats)");
}

std::string size_text(const Image& image) {
  return std::to_string(image.width) + "×" + std::to_string(image.height);
}

}  // namespace

ImageComparison compare_images(const Image& image, const Image& reference) {
  check_consistent(image, "image");
  return compare_images(image, reference, whole(image));
}

namespace {
void check_rect(const Image& image, const Image& reference, const PixelRect& r) {
  check_consistent(image, "image");
  check_consistent(reference, "reference");
  if (image.width != reference.width || image.height != reference.height)
    throw std::invalid_argument("image sizes differ: " + size_text(image) + " vs reference " +
                                size_text(reference));
  if (!(0 <= r.x0 && r.x0 < r.x1 && r.x1 <= image.width && 0 <= r.y0 && r.y0 < r.y1 &&
        r.y1 <= image.height))
    throw std::invalid_argument("region [" + std::to_string(r.x0) + "," + std::to_string(r.x1) +
                                ")×[" + std::to_string(r.y0) + "," + std::to_string(r.y1) +
                                ") is empty or not inside the " + size_text(image) + " image");
}
}  // namespace

ImageComparison compare_images(const Image& image, const Image& reference, const PixelRect& rect) {
  check_rect(image, reference, rect);
  double sum_a = 0, sum_b = 0, sum_sq = 0, sum_rel = 0, sum_abs = 0;
  std::uint64_t nonfinite = 0;
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x)
      for (int c = 0; c < 3; ++c) {
        const double a = image.at(x, y, c), b = reference.at(x, y, c), d = a - b;
        nonfinite += !(std::isfinite(a) && std::isfinite(b));
        sum_a += a;
        sum_b += b;
        sum_sq += d * d;
        sum_rel += d * d / (b * b + relmse_epsilon);
        sum_abs += std::fabs(d);
      }
  const double n = 3.0 * (rect.x1 - rect.x0) * (rect.y1 - rect.y0);
  ImageComparison r;
  r.width = rect.x1 - rect.x0;
  r.height = rect.y1 - rect.y0;
  r.mean = sum_a / n;
  r.mean_reference = sum_b / n;
  r.mse = sum_sq / n;
  r.rmse = std::sqrt(r.mse);
  r.relmse = sum_rel / n;
  r.mae = sum_abs / n;
  r.nonfinite = nonfinite;
  return r;
}

double expected_relmse(const Image& variance, const Image& reference, const PixelRect& rect) {
  check_rect(variance, reference, rect);
  double sum = 0;
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x)
      for (int c = 0; c < 3; ++c) {
        const double v = variance.at(x, y, c), b = reference.at(x, y, c);
        if (v < 0)
          throw std::invalid_argument("expected_relmse: negative variance at pixel " +
                                      std::to_string(x) + "," + std::to_string(y));
        sum += v / (b * b + relmse_epsilon);
      }
  return sum / (3.0 * (rect.x1 - rect.x0) * (rect.y1 - rect.y0));
}

double image_mean(const Image& image) {
  check_consistent(image, "image");
  double sum = 0;
  for (float v : image.rgb) sum += v;
  return sum / static_cast<double>(image.rgb.size());
}

std::array<double, 3> channel_means(const Image& image) {
  check_consistent(image, "image");
  std::array<double, 3> sum{0, 0, 0};
  for (std::size_t i = 0; i < image.rgb.size(); ++i) sum[i % 3] += image.rgb[i];
  const double pixels = static_cast<double>(image.rgb.size() / 3);
  for (double& s : sum) s /= pixels;
  return sum;
}

std::vector<double> region_means(const Image& image, int nx, int ny) {
  check_consistent(image, "image");
  if (nx < 1 || ny < 1 || nx > image.width || ny > image.height)
    throw std::invalid_argument("region_means: a " + std::to_string(nx) + "×" + std::to_string(ny) +
                                " grid does not fit a " + size_text(image) + " image");
  std::vector<double> means(static_cast<std::size_t>(nx) * ny);
  for (int ry = 0; ry < ny; ++ry) {
    const int y0 = static_cast<int>(static_cast<std::int64_t>(ry) * image.height / ny);
    const int y1 = static_cast<int>(static_cast<std::int64_t>(ry + 1) * image.height / ny);
    for (int rx = 0; rx < nx; ++rx) {
      const int x0 = static_cast<int>(static_cast<std::int64_t>(rx) * image.width / nx);
      const int x1 = static_cast<int>(static_cast<std::int64_t>(rx + 1) * image.width / nx);
      double sum = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          for (int c = 0; c < 3; ++c) sum += image.at(x, y, c);
      means[static_cast<std::size_t>(ry) * nx + rx] = sum / (3.0 * (x1 - x0) * (y1 - y0));
    }
  }
  return means;
}

Image downsample_box(const Image& image, int factor) {
  check_consistent(image, "image");
  if (factor < 1)
    throw std::invalid_argument("downsample_box: factor must be at least 1, got " +
                                std::to_string(factor));
  const int w = (image.width + factor - 1) / factor, h = (image.height + factor - 1) / factor;
  Image out = make_image(w, h);
  for (int oy = 0; oy < h; ++oy) {
    const int y0 = oy * factor, y1 = std::min(image.height, y0 + factor);
    for (int ox = 0; ox < w; ++ox) {
      const int x0 = ox * factor, x1 = std::min(image.width, x0 + factor);
      double sum[3] = {0, 0, 0};
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          for (int c = 0; c < 3; ++c) sum[c] += image.at(x, y, c);
      const double count = static_cast<double>(x1 - x0) * (y1 - y0);
      for (int c = 0; c < 3; ++c) out.at(ox, oy, c) = static_cast<float>(sum[c] / count);
    }
  }
  return out;
}

}  // namespace ruleta::io
