// Textures: functions on a surface point, evaluated per hit (pbrt-v4's FloatTexture and
// SpectrumTexture). A texture sees the point, its surface parameterisation and its footprint —
// how p and (u, v) change from one pixel to the next (ray differentials, approximated as pbrt-v4
// does from the camera: TextureFootprint) — so image textures can filter over the footprint and
// checkerboards can antialias.
//
// Spectrum textures return linear RGB in the scene's colour space. What a value may be depends
// on its use (pbrt-v4's SpectrumType): an albedo (reflectance, transmittance) is clamped to
// [0, 1] by the material that reads it; an unbounded value (a conductor's η, k) is not.
#pragma once

#include <optional>

#include "render/geometry.h"
#include "render/spectrum.h"

namespace ruleta::render {

struct SurfaceInteraction;

// The footprint of one pixel at a hit: dp/dx, dp/dy (world space, per raster pixel) and the
// matching du/dx … dv/dy of the surface parameterisation.
struct TextureEvalContext {
  Vec3 p;
  Vec3 n;  // shading normal
  Vec2 uv;
  Vec3 dpdx, dpdy;
  double dudx = 0.0, dudy = 0.0, dvdx = 0.0, dvdy = 0.0;
};

// Where the footprint of a hit comes from: the camera (pbrt-v4's Approximate_dp_dxy, scaled for
// the sample count). Null: the footprint is zero (point sampling, no antialiasing).
class TextureFootprint {
 public:
  virtual ~TextureFootprint() = default;
  // dp/dx and dp/dy at the point p with normal n.
  virtual void dp_dxy(Vec3 p, Vec3 n, Vec3& dpdx, Vec3& dpdy) const = 0;
};

// The context of `si` with its footprint from `footprint` (may be null). du/dx… solve
// dp/dx = dp/du·du/dx + dp/dv·dv/dx in the least-squares sense (pbrt-v4's
// SurfaceInteraction::ComputeDifferentials), clamped to ±1e8.
TextureEvalContext texture_context(const SurfaceInteraction& si, const TextureFootprint* footprint);

class FloatTexture {
 public:
  virtual ~FloatTexture() = default;
  virtual double evaluate(const TextureEvalContext& ctx) const = 0;
  // The value when it does not depend on the point (a constant texture), else nullopt:
  // materials with only constant inputs build their BSDF once.
  virtual std::optional<double> constant() const { return std::nullopt; }
};

class SpectrumTexture {
 public:
  virtual ~SpectrumTexture() = default;
  virtual Rgb evaluate(const TextureEvalContext& ctx) const = 0;
  virtual std::optional<Rgb> constant() const { return std::nullopt; }
};

class ConstantFloatTexture final : public FloatTexture {
 public:
  explicit ConstantFloatTexture(double v) : v_(v) {}
  double evaluate(const TextureEvalContext&) const override { return v_; }
  std::optional<double> constant() const override { return v_; }

 private:
  double v_;
};

class ConstantSpectrumTexture final : public SpectrumTexture {
 public:
  explicit ConstantSpectrumTexture(Rgb v) : v_(v) {}
  Rgb evaluate(const TextureEvalContext&) const override { return v_; }
  std::optional<Rgb> constant() const override { return v_; }

 private:
  Rgb v_;
};

}  // namespace ruleta::render
