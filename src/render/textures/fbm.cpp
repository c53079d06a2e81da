// pbrt-v4's `fbm` and `wrinkled` (noise_textures.h): the two fractal sums of noise.h over the
// texture-space point, with the same parameters.
#include <cmath>

#include "render/textures/mapping.h"
#include "render/textures/noise.h"
#include "render/textures/noise_textures.h"

namespace ruleta::render {

namespace {

enum class Sum { fbm, turbulence };

class FractalNoiseTexture final : public FloatTexture {
 public:
  FractalNoiseTexture(Sum sum, TextureMapping3D m, int octaves, double omega)
      : sum_(sum), m_(m), octaves_(octaves), omega_(omega) {}

  double evaluate(const TextureEvalContext& ctx) const override {
    const TexCoord3D c = m_.map(ctx);
    return sum_ == Sum::fbm ? fbm(c.p, c.dpdx, c.dpdy, omega_, octaves_)
                            : turbulence(c.p, c.dpdx, c.dpdy, omega_, octaves_);
  }

 private:
  Sum sum_;
  TextureMapping3D m_;
  int octaves_;
  double omega_;
};

std::unique_ptr<FloatTexture> create(const TextureContext& ctx, Sum sum) {
  const int octaves = ctx.params.get_int("octaves", 8);
  if (octaves < 0 || octaves > 64)
    throw io::ParseError(ctx.params.find("octaves")->loc,
                         ctx.what + ": \"octaves\" must lie in [0, 64]");
  const double omega = ctx.params.get_float("roughness", 0.5);
  if (!std::isfinite(omega))
    throw io::ParseError(ctx.params.find("roughness")->loc,
                         ctx.what + ": \"roughness\" must be finite");
  return std::make_unique<FractalNoiseTexture>(sum, TextureMapping3D(ctx.texture_from_world),
                                               octaves, omega);
}

}  // namespace

TextureFactory fbm_texture_factory() {
  return {[](const TextureContext& c) { return create(c, Sum::fbm); }, nullptr};
}

TextureFactory wrinkled_texture_factory() {
  return {[](const TextureContext& c) { return create(c, Sum::turbulence); }, nullptr};
}

}  // namespace ruleta::render
