// Film: per-pixel accumulators of camera samples — the pixel value is the mean of its samples
// (filter importance sampling, see filter.h), and each pixel carries its own error: the
// sample variance gives the variance of the pixel mean, s²/n, per channel (--variance).
// A separate splat buffer collects light-tracing contributions, normalised by the
// number of light paths per pixel, so brightness does not depend on spp.
//
// Splats and the pixel filter: a camera sample of pixel j lands at c_j + δ with δ ~ p_f (the
// filter's normalised density, filter.h), so pixel j estimates ∫ p_f(x − c_j) L(x) dx. A light
// path reaching raster point x with contribution C (measured with the camera importance W_e of
// camera.h, normalised over the whole image) estimates the same integral for every pixel j as
// N_pixels·p_f(x − c_j)·C; with N light paths in all, pixel j gets Σ p_f(x − c_j) C / (N/N_pixels).
// add_splat(raster, …) adds p_f(x − c_j)·C to each pixel j whose filter covers x, and
// set_splat_normalisation(N/N_pixels) divides by the light paths per pixel.
//
// The film's sensor (sensor.h: exposure, white balance) maps every sample and splat as it is
// added, so the variances are those of the pixel values written; the default sensor is the
// identity and changes nothing.
//
// Every pixel is written by the one task that owns its tile, in sample-index order, so the
// sums are bit-identical for any thread count. Sums are in double.
#pragma once

#include <cstdint>
#include <vector>

#include "render/filters/filter.h"
#include "render/sensor.h"
#include "render/spectrum.h"

namespace ruleta::render {

class Film {
 public:
  Film(int width, int height, const Sensor& sensor = {});

  int width() const { return width_; }
  int height() const { return height_; }

  const Sensor& sensor() const { return sensor_; }

  // Adds one camera sample of radiance `radiance` to pixel (x, y).
  void add_sample(int x, int y, const Rgb& radiance) {
    const Rgb L = sensor_.apply(radiance);
    Pixel& p = pixels_[index(x, y)];
    p.sum += L;
    p.sum_squares += L * L;
    ++p.samples;
  }
  // Adds a splat (light tracing) to pixel (x, y).
  void add_splat(int x, int y, const Rgb& value) { splats_[index(x, y)] += sensor_.apply(value); }
  // Adds value·p_f(raster − c_j) to every pixel j of rows [y0, y1) whose filter covers the raster
  // point (c_j = (x_j + ½, y_j + ½)); the driver splits rows between threads.
  void add_splat(Vec2 raster, const Rgb& value, const Filter& filter, int y0, int y1);
  // Number of light sub-paths (per pixel) the splats are the sum over.
  void set_splat_normalisation(double paths_per_pixel) {
    splat_scale_ = paths_per_pixel > 0 ? 1.0 / paths_per_pixel : 0.0;
  }

  // Linear RGB, rows top to bottom: mean of camera samples + splats / paths_per_pixel.
  std::vector<float> image() const;
  // Per channel: the variance of each pixel's mean, s²/n (camera samples only).
  std::vector<float> variance_image() const;
  std::uint64_t samples(int x, int y) const { return pixels_[index(x, y)].samples; }
  Rgb mean(int x, int y) const;

 private:
  struct Pixel {
    Rgb sum, sum_squares;
    std::uint64_t samples = 0;
  };
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

  int width_, height_;
  Sensor sensor_;
  std::vector<Pixel> pixels_;
  std::vector<Rgb> splats_;
  double splat_scale_ = 0.0;
};

}  // namespace ruleta::render
