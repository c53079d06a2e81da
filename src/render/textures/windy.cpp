// pbrt-v4's `windy` (noise_textures.h): wave height fbm(p) scaled by the local wind strength
// |fbm(p/10)|; it has no parameters but the directive's transform.
#include <cmath>

#include "render/textures/mapping.h"
#include "render/textures/noise.h"
#include "render/textures/noise_textures.h"

namespace ruleta::render {

namespace {

class WindyTexture final : public FloatTexture {
 public:
  explicit WindyTexture(TextureMapping3D m) : m_(m) {}

  double evaluate(const TextureEvalContext& ctx) const override {
    const TexCoord3D c = m_.map(ctx);
    const double wind = fbm(c.p * 0.1, c.dpdx * 0.1, c.dpdy * 0.1, 0.5, 3);
    const double height = fbm(c.p, c.dpdx, c.dpdy, 0.5, 6);
    return std::abs(wind) * height;
  }

 private:
  TextureMapping3D m_;
};

}  // namespace

TextureFactory windy_texture_factory() {
  return {[](const TextureContext& c) -> std::unique_ptr<FloatTexture> {
            return std::make_unique<WindyTexture>(TextureMapping3D(c.texture_from_world));
          },
          nullptr};
}

}  // namespace ruleta::render
