// pbrt-v4's `dots` (noise_textures.h).
#include <cmath>

#include "render/textures/mapping.h"
#include "render/textures/noise.h"
#include "render/textures/noise_textures.h"
#include "render/textures/texture_kind.h"

namespace ruleta::render {

bool inside_polka_dot(Vec2 st) {
  const double i = std::floor(st.x + 0.5), j = std::floor(st.y + 0.5);
  if (!(perlin_noise(i + 0.5, j + 0.5) > 0.0)) return false;
  constexpr double kRadius = 0.35, kMaxShift = 0.5 - kRadius;
  const Vec2 centre{i + kMaxShift * perlin_noise(i + 1.5, j + 2.8),
                    j + kMaxShift * perlin_noise(i + 4.5, j + 9.8)};
  const Vec2 d = st - centre;
  return d.x * d.x + d.y * d.y < kRadius * kRadius;
}

namespace {

template <class V>
class Dots final : public TextureOf<V> {
 public:
  Dots(TextureMapping2D m, const TextureOf<V>* inside, const TextureOf<V>* outside)
      : m_(m), inside_(inside), outside_(outside) {}

  V evaluate(const TextureEvalContext& ctx) const override {
    return inside_polka_dot(m_.map(ctx).st) ? inside_->evaluate(ctx) : outside_->evaluate(ctx);
  }

  static std::unique_ptr<TextureOf<V>> create(const TextureContext& ctx) {
    return std::make_unique<Dots>(
        TextureMapping2D::from_params(ctx.params, ctx.texture_from_world, ctx.what),
        texture_input<V>(ctx, "inside", V(1.0)), texture_input<V>(ctx, "outside", V(0.0)));
  }

 private:
  TextureMapping2D m_;
  const TextureOf<V>*inside_, *outside_;
};

}  // namespace

TextureFactory dots_texture_factory() { return texture_factory_pair<Dots>(); }

}  // namespace ruleta::render
