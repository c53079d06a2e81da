// Image error metrics for comparing a render against a reference (ruleta compare, reference
// tests). With a = image, b = reference, and the average ⟨·⟩ taken over all pixels and all
// three channels (N = 3·width·height values):
//   mean            ⟨a⟩,  mean_reference ⟨b⟩
//   mse             ⟨(a − b)²⟩,            rmse = √mse
//   relmse          ⟨(a − b)² / (b² + ε)⟩, ε = 1e-2: the regularised relative MSE of
//                   Rousselle et al. 2011 and pbrt's imgtool; ε keeps black reference pixels
//                   from dominating. Tools differ in ε (1e-3 and 1e-2 are both in use), so
//                   compare relmse figures only between runs of the same tool.
//   mae             ⟨|a − b|⟩
// Sums are in double. A NaN or infinity in either image propagates into the metrics (they are
// then NaN: JSON null) and is counted in `nonfinite`.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "io/image.h"

namespace ruleta::io {

inline constexpr double relmse_epsilon = 1e-2;

struct ImageComparison {
  int width = 0, height = 0;
  double mean = 0, mean_reference = 0;
  double mse = 0, rmse = 0, relmse = 0, mae = 0;
  std::uint64_t nonfinite = 0;  // values (pixel·channel) that are NaN or ±∞ in either image
};

// Throws std::invalid_argument when the sizes differ (or an image is empty or inconsistent).
ImageComparison compare_images(const Image& image, const Image& reference);

// A rectangle of pixels [x0, x1) × [y0, y1) (x to the right, y down from the top left).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// compare_images over the pixels of `rect` only (width, height are the rectangle's). Throws
// std::invalid_argument when the rectangle is empty or does not lie inside the images.
ImageComparison compare_images(const Image& image, const Image& reference, const PixelRect& rect);

// The relative MSE the noise of an image alone is expected to give against the truth:
//   ⟨σ² / (b² + ε)⟩ over the pixels of `rect` and the three channels,
// with σ² = `variance` (the per-pixel variance of the image's mean, what `ruleta render
// --variance` writes) and b = `reference`. Since E[(a − μ)²] = σ² for an unbiased pixel a of
// mean μ, this is E[relmse] when b = μ; with b = the image itself it estimates that image's
// own error as a reference. (A sample variance misses fireflies it has not met yet, so for
// heavy-tailed estimators it is a lower bound in practice.)
double expected_relmse(const Image& variance, const Image& reference, const PixelRect& rect);

// ⟨a⟩ over all pixels and channels.
double image_mean(const Image& image);
// ⟨a⟩ per channel (R, G, B) over all pixels.
std::array<double, 3> channel_means(const Image& image);

// Means (over pixels and channels) of an nx × ny grid of regions, row-major from the top
// left: result[ry·nx + rx]. Region rx spans columns [⌊rx·W/nx⌋, ⌊(rx+1)·W/nx⌋), likewise in y;
// needs 1 ≤ nx ≤ W and 1 ≤ ny ≤ H (std::invalid_argument otherwise).
std::vector<double> region_means(const Image& image, int nx, int ny);

// The whole image as a rectangle.
inline PixelRect whole(const Image& image) { return {0, 0, image.width, image.height}; }

// Box-filtered image, ⌈W/f⌉ × ⌈H/f⌉: each output pixel is the average of the f × f block it
// covers (the blocks on the right and bottom edge average only the pixels that exist).
// factor 1 returns a copy; factor < 1 throws std::invalid_argument.
Image downsample_box(const Image& image, int factor);

}  // namespace ruleta::io
