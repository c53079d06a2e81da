// pbrt-v4's `marble` (noise_textures.h): bands along y, displaced by fbm, coloured by a spline.
#include <algorithm>
#include <cmath>

#include "render/textures/mapping.h"
#include "render/textures/noise.h"
#include "render/textures/noise_textures.h"

namespace ruleta::render {

Rgb marble_colour(double t) {
  // pbrt-v4's control points: six cubic Bézier segments over nine colours (overlapping by
  // three), scaled by 1.5.
  static constexpr double kC[9][3] = {{.58, .58, .6}, {.58, .58, .6}, {.58, .58, .6},
                                      {.5, .5, .5},   {.6, .59, .58}, {.58, .58, .6},
                                      {.58, .58, .6}, {.2, .2, .33},  {.58, .58, .6}};
  constexpr int kSegments = 9 - 3;
  t = std::clamp(t, 0.0, 1.0);
  const int first = std::min(int(std::floor(t * kSegments)), kSegments - 1);
  const double x = t * kSegments - first, y = 1.0 - x;
  // Bernstein weights of the cubic: (1 − x)³, 3x(1 − x)², 3x²(1 − x), x³.
  const double w[4] = {y * y * y, 3 * x * y * y, 3 * x * x * y, x * x * x};
  double c[3] = {0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int ch = 0; ch < 3; ++ch) c[ch] += w[k] * kC[first + k][ch];
  return Rgb{c[0], c[1], c[2]} * 1.5;
}

namespace {

class MarbleTexture final : public SpectrumTexture {
 public:
  MarbleTexture(TextureMapping3D m, int octaves, double omega, double scale, double variation)
      : m_(m), octaves_(octaves), omega_(omega), scale_(scale), variation_(variation) {}

  Rgb evaluate(const TextureEvalContext& ctx) const override {
    const TexCoord3D c = m_.map(ctx);
    const Vec3 p = c.p * scale_;
    const double m = p.y + variation_ * fbm(p, c.dpdx * scale_, c.dpdy * scale_, omega_, octaves_);
    return marble_colour(0.5 + 0.5 * std::sin(m));
  }

 private:
  TextureMapping3D m_;
  int octaves_;
  double omega_, scale_, variation_;
};

std::unique_ptr<SpectrumTexture> create_marble(const TextureContext& ctx) {
  const int octaves = ctx.params.get_int("octaves", 8);
  if (octaves < 0 || octaves > 64)
    throw io::ParseError(ctx.params.find("octaves")->loc,
                         ctx.what + ": \"octaves\" must lie in [0, 64]");
  const double omega = ctx.params.get_float("roughness", 0.5);
  const double scale = ctx.params.get_float("scale", 1.0);
  const double variation = ctx.params.get_float("variation", 0.2);
  for (const char* name : {"roughness", "scale", "variation"})
    if (const double v = ctx.params.get_float(name, 0.0); !std::isfinite(v))
      throw io::ParseError(ctx.params.find(name)->loc,
                           ctx.what + ": \"" + name + "\" must be finite");
  return std::make_unique<MarbleTexture>(TextureMapping3D(ctx.texture_from_world), octaves, omega,
                                         scale, variation);
}

}  // namespace

TextureFactory marble_texture_factory() { return {nullptr, create_marble}; }

}  // namespace ruleta::render
