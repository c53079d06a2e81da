#include "render/film.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ruleta::render {

Film::Film(int width, int height, const Sensor& sensor)
    : width_(width), height_(height), sensor_(sensor) {
  if (width < 1 || height < 1 || double(width) * height > double(1u << 28))
    throw std::invalid_argument("film: resolution must be positive and at most 2^28 pixels");
  pixels_.resize(static_cast<std::size_t>(width) * height);
  splats_.resize(pixels_.size());
}

void Film::add_splat(Vec2 raster, const Rgb& radiance, const Filter& filter, int y0, int y1) {
  const Rgb value = sensor_.apply(radiance);
  const Vec2 r = filter.radius();
  // Pixels j with |raster − (j + ½)| ≤ r per axis.
  const int xa = std::max(0, int(std::ceil(raster.x - 0.5 - r.x))),
            xb = std::min(width_ - 1, int(std::floor(raster.x - 0.5 + r.x)));
  const int ya = std::max(y0, int(std::ceil(raster.y - 0.5 - r.y))),
            yb = std::min(y1 - 1, int(std::floor(raster.y - 0.5 + r.y)));
  // The filter is separable: its column factors once, then one product per pixel.
  constexpr int kMaxColumns = 32;
  double wx[kMaxColumns];
  const bool table = xb - xa + 1 <= kMaxColumns;
  if (table)
    for (int x = xa; x <= xb; ++x) wx[x - xa] = filter.pdf_axis(0, raster.x - (x + 0.5));
  for (int y = ya; y <= yb; ++y) {
    const double wy = filter.pdf_axis(1, raster.y - (y + 0.5));
    if (!(wy > 0.0)) continue;
    for (int x = xa; x <= xb; ++x) {
      const double w = (table ? wx[x - xa] : filter.pdf_axis(0, raster.x - (x + 0.5))) * wy;
      if (w > 0.0) splats_[index(x, y)] += value * w;
    }
  }
}

Rgb Film::mean(int x, int y) const {
  const Pixel& p = pixels_[index(x, y)];
  const Rgb m = p.samples ? p.sum / double(p.samples) : Rgb{};
  return m + splats_[index(x, y)] * splat_scale_;
}

std::vector<float> Film::image() const {
  std::vector<float> out(pixels_.size() * 3);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const Rgb m = mean(x, y);
      float* o = &out[3 * index(x, y)];
      o[0] = float(m.r), o[1] = float(m.g), o[2] = float(m.b);
    }
  return out;
}

std::vector<float> Film::variance_image() const {
  std::vector<float> out(pixels_.size() * 3);
  for (std::size_t i = 0; i < pixels_.size(); ++i) {
    const Pixel& p = pixels_[i];
    const double n = double(p.samples);
    for (int c = 0; c < 3; ++c) {
      double v = 0.0;
      if (p.samples > 1) {
        const double mean = p.sum[c] / n;
        v = std::max(0.0, (p.sum_squares[c] - n * mean * mean) / (n - 1)) / n;
      }
      out[3 * i + c] = float(v);
    }
  }
  return out;
}

}  // namespace ruleta::render
