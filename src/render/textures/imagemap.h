// pbrt-v4's `imagemap` texture: an image file (image_file.h) filtered over the hit's footprint
// (mipmap.h), through a 2-D mapping (mapping.h). Image row 0 is the top: t is flipped (image
// y = 1 − t). Parameters (pbrt-v4 defaults): "filename" (required), "filter" bilinear (point,
// bilinear, trilinear, ewa), "maxanisotropy" 8, "wrap" repeat (black, clamp, octahedralsphere),
// "encoding" sRGB (linear, "gamma g"; PNG only — other 8-bit files are sRGB, deeper ones
// linear), "scale" 1, "invert" false (v ↦ max(0, 1 − v) after scaling), and the mapping's.
#pragma once

#include <memory>

#include "render/textures/mapping.h"
#include "render/textures/mipmap.h"
#include "render/textures/texture_factory.h"

namespace ruleta::render {

struct ImageLookup {
  std::shared_ptr<const MIPMap> mipmap;
  TextureMapping2D mapping;
  MipFilter filter = MipFilter::bilinear;
  WrapMode wrap = WrapMode::repeat;
  double max_anisotropy = 8.0, scale = 1.0;
  bool invert = false;
};

class ImageSpectrumTexture final : public SpectrumTexture {
 public:
  explicit ImageSpectrumTexture(ImageLookup l) : l_(std::move(l)) {}
  Rgb evaluate(const TextureEvalContext& ctx) const override;
  const MIPMap& mipmap() const { return *l_.mipmap; }

 private:
  ImageLookup l_;
};

class ImageFloatTexture final : public FloatTexture {
 public:
  explicit ImageFloatTexture(ImageLookup l) : l_(std::move(l)) {}
  double evaluate(const TextureEvalContext& ctx) const override;

 private:
  ImageLookup l_;
};

std::unique_ptr<FloatTexture> create_imagemap_float_texture(const TextureContext& ctx);
std::unique_ptr<SpectrumTexture> create_imagemap_spectrum_texture(const TextureContext& ctx);

}  // namespace ruleta::render
