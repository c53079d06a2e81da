// The footprint textures filter over, from the camera (pbrt-v4's Camera::Approximate_dp_dxy):
// how far the hit point moves between neighbouring pixels, scaled by max(1/8, 1/√spp) because
// spp samples per pixel each see a proportionally smaller footprint. The render driver sets the
// sample count before the first pass.
#pragma once

#include <algorithm>

#include "render/cameras/camera.h"
#include "render/textures/texture.h"

namespace ruleta::render {

class CameraFootprint final : public TextureFootprint {
 public:
  CameraFootprint(const Camera& camera, int samples_per_pixel)
      : camera_(camera), spp_(std::max(1, samples_per_pixel)) {}
  // Before rendering starts (not while threads evaluate textures).
  void set_samples_per_pixel(int spp) const { spp_ = std::max(1, spp); }
  void dp_dxy(Vec3 p, Vec3 n, Vec3& dpdx, Vec3& dpdy) const override {
    const PositionDifferentials d = camera_.approximate_dp_dxy(p, n, spp_);
    dpdx = d.dpdx;
    dpdy = d.dpdy;
  }

 private:
  const Camera& camera_;
  mutable int spp_;
};

}  // namespace ruleta::render
