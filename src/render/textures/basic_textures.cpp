#include "render/textures/basic_textures.h"

#include <cmath>

#include "render/textures/mapping.h"
#include "render/textures/texture_kind.h"

namespace ruleta::render {

namespace {

template <class V>
struct Constant {
  static std::unique_ptr<TextureOf<V>> create(const TextureContext& ctx) {
    const TextureOf<V>* v = texture_input<V>(ctx, "value", V(1.0));
    if (const auto c = v->constant()) {
      if constexpr (std::is_same_v<V, double>)
        return std::make_unique<ConstantFloatTexture>(*c);
      else
        return std::make_unique<ConstantSpectrumTexture>(*c);
    }
    throw io::ParseError(ctx.loc, ctx.what + ": a constant texture's \"value\" must be a value");
  }
};

template <class V>
class Scale final : public TextureOf<V> {
 public:
  Scale(const TextureOf<V>* tex, const FloatTexture* scale) : tex_(tex), scale_(scale) {}
  V evaluate(const TextureEvalContext& ctx) const override {
    const double s = scale_->evaluate(ctx);
    return s == 0.0 ? V(0.0) : tex_->evaluate(ctx) * s;
  }
  static std::unique_ptr<TextureOf<V>> create(const TextureContext& ctx) {
    return std::make_unique<Scale>(texture_input<V>(ctx, "tex", V(1.0)),
                                   ctx.inputs.scalar(ctx.params, "scale", ctx.what, 1.0));
  }

 private:
  const TextureOf<V>* tex_;
  const FloatTexture* scale_;
};

template <class V>
class Mix final : public TextureOf<V> {
 public:
  Mix(const TextureOf<V>* t1, const TextureOf<V>* t2, const FloatTexture* amount)
      : t1_(t1), t2_(t2), amount_(amount) {}
  V evaluate(const TextureEvalContext& ctx) const override {
    const double a = amount_->evaluate(ctx);
    V v(0.0);
    if (a != 1.0) v = v + t1_->evaluate(ctx) * (1.0 - a);
    if (a != 0.0) v = v + t2_->evaluate(ctx) * a;
    return v;
  }
  static std::unique_ptr<TextureOf<V>> create(const TextureContext& ctx) {
    return std::make_unique<Mix>(texture_input<V>(ctx, "tex1", V(0.0)),
                                 texture_input<V>(ctx, "tex2", V(1.0)),
                                 ctx.inputs.scalar(ctx.params, "amount", ctx.what, 0.5));
  }

 private:
  const TextureOf<V>*t1_, *t2_;
  const FloatTexture* amount_;
};

template <class V>
class DirectionMix final : public TextureOf<V> {
 public:
  DirectionMix(const TextureOf<V>* t1, const TextureOf<V>* t2, Vec3 dir)
      : t1_(t1), t2_(t2), dir_(dir) {}
  V evaluate(const TextureEvalContext& ctx) const override {
    const double a = std::abs(dot(ctx.n, dir_));
    V v(0.0);
    if (a != 0.0) v = v + t1_->evaluate(ctx) * a;
    if (a != 1.0) v = v + t2_->evaluate(ctx) * (1.0 - a);
    return v;
  }
  static std::unique_ptr<TextureOf<V>> create(const TextureContext& ctx) {
    const auto d = ctx.params.get_vector3("dir", {0, 1, 0});
    // The direction is given in texture space; n is in world space: d̂ = (M⁻¹)ᵀ… for a
    // direction, world = M d with M the directive's CTM, the inverse of texture_from_world.
    Vec3 dir{d[0], d[1], d[2]};
    if (!(length_squared(dir) > 0.0))
      throw io::ParseError(ctx.params.find("dir")->loc, ctx.what + ": \"dir\" must not be zero");
    dir = normalize(world_direction(ctx.texture_from_world, dir));
    return std::make_unique<DirectionMix>(texture_input<V>(ctx, "tex1", V(0.0)),
                                          texture_input<V>(ctx, "tex2", V(1.0)), dir);
  }

 private:
  // M d for the inverse M of the affine map t (whose linear part is A): solve A x = d.
  static Vec3 world_direction(const Transform& t, Vec3 d) {
    const auto& m = t.m;
    const double det = t.determinant();
    if (!(std::abs(det) > 0.0)) return d;
    const Vec3 c0{m[0][0], m[1][0], m[2][0]}, c1{m[0][1], m[1][1], m[2][1]},
        c2{m[0][2], m[1][2], m[2][2]};
    // Cramer's rule.
    return Vec3{dot(d, cross(c1, c2)), dot(c0, cross(d, c2)), dot(c0, cross(c1, d))} * (1.0 / det);
  }
  const TextureOf<V>*t1_, *t2_;
  Vec3 dir_;
};

template <class V>
class Bilerp final : public TextureOf<V> {
 public:
  Bilerp(TextureMapping2D mapping, V v00, V v01, V v10, V v11)
      : mapping_(mapping), v00_(v00), v01_(v01), v10_(v10), v11_(v11) {}
  V evaluate(const TextureEvalContext& ctx) const override {
    const Vec2 st = mapping_.map(ctx).st;
    const double s = st.x, t = st.y;
    return v00_ * ((1 - s) * (1 - t)) + v01_ * ((1 - s) * t) + v10_ * (s * (1 - t)) +
           v11_ * (s * t);
  }
  static std::unique_ptr<TextureOf<V>> create(const TextureContext& ctx) {
    const auto value = [&](const char* name, double fallback) -> V {
      const TextureOf<V>* t = texture_input<V>(ctx, name, V(fallback));
      if (const auto c = t->constant()) return *c;
      throw io::ParseError(ctx.params.find(name)->loc,
                           ctx.what + ": bilerp's '" + name + "' must be a value, not a texture");
    };
    return std::make_unique<Bilerp>(
        TextureMapping2D::from_params(ctx.params, ctx.texture_from_world, ctx.what),
        value("v00", 0.0), value("v01", 1.0), value("v10", 0.0), value("v11", 1.0));
  }

 private:
  TextureMapping2D mapping_;
  V v00_, v01_, v10_, v11_;
};

}  // namespace

TextureFactory constant_texture_factory() { return texture_factory_pair<Constant>(); }
TextureFactory scale_texture_factory() { return texture_factory_pair<Scale>(); }
TextureFactory mix_texture_factory() { return texture_factory_pair<Mix>(); }
TextureFactory directionmix_texture_factory() { return texture_factory_pair<DirectionMix>(); }
TextureFactory bilerp_texture_factory() { return texture_factory_pair<Bilerp>(); }

}  // namespace ruleta::render
