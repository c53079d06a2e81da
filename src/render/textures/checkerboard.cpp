#include "render/textures/checkerboard.h"

#include <cmath>

#include "render/textures/mapping.h"
#include "render/textures/texture_kind.h"

namespace ruleta::render {

namespace {
double square_wave_integral(double x) {
  const double h = std::floor(x / 2.0);
  return h + 2.0 * std::max(x / 2.0 - h - 0.5, 0.0);
}
bool odd_square(double a, double b) {
  return ((static_cast<long long>(std::floor(a)) + static_cast<long long>(std::floor(b))) & 1) != 0;
}
}  // namespace

double checkerboard_tex2_fraction(Vec2 st, double ds, double dt) {
  if (std::floor(st.x - ds) == std::floor(st.x + ds) &&
      std::floor(st.y - dt) == std::floor(st.y + dt))
    return odd_square(st.x, st.y) ? 1.0 : 0.0;
  const auto fraction = [](double x, double d) {
    if (!(d > 0.0)) return std::floor(x) - 2.0 * std::floor(x / 2.0);  // 1 on odd ⌊x⌋
    return (square_wave_integral(x + d) - square_wave_integral(x - d)) / (2.0 * d);
  };
  const double fs = fraction(st.x, ds), ft = fraction(st.y, dt);
  return fs + ft - 2.0 * fs * ft;
}

namespace {

template <class V>
class Checkerboard final : public TextureOf<V> {
 public:
  Checkerboard(int dimension, TextureMapping2D m2, TextureMapping3D m3, const TextureOf<V>* t1,
               const TextureOf<V>* t2)
      : dimension_(dimension), m2_(m2), m3_(m3), t1_(t1), t2_(t2) {}

  V evaluate(const TextureEvalContext& ctx) const override {
    double w2;
    if (dimension_ == 2) {
      const TexCoord2D c = m2_.map(ctx);
      const double ds = 1.5 * std::max(std::abs(c.dsdx), std::abs(c.dsdy));
      const double dt = 1.5 * std::max(std::abs(c.dtdx), std::abs(c.dtdy));
      w2 = checkerboard_tex2_fraction(c.st, ds, dt);
    } else {
      const Vec3 p = m3_.map(ctx).p;
      const long long sum = static_cast<long long>(std::floor(p.x)) +
                            static_cast<long long>(std::floor(p.y)) +
                            static_cast<long long>(std::floor(p.z));
      w2 = (sum & 1) ? 1.0 : 0.0;
    }
    V v(0.0);
    if (w2 != 1.0) v = v + t1_->evaluate(ctx) * (1.0 - w2);
    if (w2 != 0.0) v = v + t2_->evaluate(ctx) * w2;
    return v;
  }

  static std::unique_ptr<TextureOf<V>> create(const TextureContext& ctx) {
    const int dimension = ctx.params.get_int("dimension", 2);
    if (dimension != 2 && dimension != 3)
      throw io::ParseError(ctx.params.find("dimension")->loc,
                           ctx.what + ": checkerboard \"dimension\" must be 2 or 3");
    TextureMapping2D m2 = TextureMapping2D::uv();
    if (dimension == 2)
      m2 = TextureMapping2D::from_params(ctx.params, ctx.texture_from_world, ctx.what);
    return std::make_unique<Checkerboard>(dimension, m2, TextureMapping3D(ctx.texture_from_world),
                                          texture_input<V>(ctx, "tex1", V(1.0)),
                                          texture_input<V>(ctx, "tex2", V(0.0)));
  }

 private:
  int dimension_;
  TextureMapping2D m2_;
  TextureMapping3D m3_;
  const TextureOf<V>*t1_, *t2_;
};

}  // namespace

TextureFactory checkerboard_texture_factory() { return texture_factory_pair<Checkerboard>(); }

}  // namespace ruleta::render
