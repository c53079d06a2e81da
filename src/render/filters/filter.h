// Pixel reconstruction filters, used by importance sampling (pbrt-v4's approach): a camera
// sample lands at pixel centre + δ with δ drawn with density |f(δ)|/∫|f|, and carries weight
// f/p = ∫f (a constant for these non-negative filters), so each sample belongs to exactly
// one pixel and the pixel value is the plain mean of its samples.
//   box       f = 1 on [−r, r]²
//   triangle  f = max(0, 1 − |x|/r_x) · max(0, 1 − |y|/r_y)   (sampled by the inverse tent CDF)
//   gaussian  f = max(0, e^{−x²/2σ²} − e^{−r²/2σ²}) per axis   (tabulated inverse CDF)
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "mc/distribution1d.h"
#include "render/geometry.h"

namespace ruleta::render {

class Filter {
 public:
  enum class Kind { box, triangle, gaussian };
  static Filter box(Vec2 radius);
  static Filter triangle(Vec2 radius);
  static Filter gaussian(Vec2 radius, double sigma);

  // An offset δ ∈ [−r, r]² from the pixel centre, distributed ∝ f. Inline: returned across a
  // call, the two halves come back in two registers and are packed through memory by one
  // 16-byte load over two 8-byte stores, which the store buffer cannot forward (veach-mis +3 %
  // inline, bench/render_bench).
  Vec2 sample(Vec2 u) const {
    switch (kind_) {
      case Kind::box:
        return {(2 * u.x - 1) * radius_.x, (2 * u.y - 1) * radius_.y};
      case Kind::triangle:
        return {sample_tent(u.x) * radius_.x, sample_tent(u.y) * radius_.y};
      case Kind::gaussian:
        return {gx_->sample_continuous(u.x).x, gy_->sample_continuous(u.y).x};
    }
    return {};
  }
  // The filter's normalised density at δ: a product pdf_axis(0, δx) · pdf_axis(1, δy), since
  // all three filters are separable (splats use the factors: one per column and row).
  double pdf(Vec2 delta) const { return pdf_axis(0, delta.x) * pdf_axis(1, delta.y); }
  double pdf_axis(int axis, double d) const;
  Kind kind() const { return kind_; }
  Vec2 radius() const { return radius_; }

 private:
  // Inverse CDF of the tent density (1 − |x|)/1 on [−1, 1]: √(2u) − 1 below u = ½, 1 − √(2 − 2u)
  // above, written without a branch (which mispredicts half the time: u is uniform) and with the
  // same bits (2(1 − u) = 2 − 2u exactly for u ≥ ½, and fl(s − 1) = −fl(1 − s)).
  static double sample_tent(double u) {
    const double s = std::sqrt(2.0 * std::min(u, 1.0 - u));
    return std::copysign(1.0 - s, u - 0.5);
  }

  Filter(Kind kind, Vec2 radius) : kind_(kind), radius_(radius) {}
  Kind kind_;
  Vec2 radius_;
  double sigma_ = 0.5;
  std::shared_ptr<const mc::Distribution1D> gx_, gy_;  // gaussian tables per axis
};

}  // namespace ruleta::render
