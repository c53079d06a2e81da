#include "render/alpha.h"

#include <bit>

#include "mc/rng.h"

namespace ruleta::render {

double alpha_hash(const Ray& ray, std::uint64_t geometry, std::uint64_t primitive,
                  std::uint64_t instance) {
  std::uint64_t h = 0x416c706861ULL;
  for (double v : {ray.o.x, ray.o.y, ray.o.z, ray.d.x, ray.d.y, ray.d.z})
    h = mc::hash_combine(h, std::bit_cast<std::uint64_t>(v));
  h = mc::hash_combine(h, geometry);
  h = mc::hash_combine(h, primitive);
  h = mc::hash_combine(h, instance);
  return double(h >> 11) * 0x1p-53;
}

double alpha_value(const FloatTexture& alpha, Vec3 p, Vec3 n, Vec2 uv) {
  TextureEvalContext ctx;
  ctx.p = p;
  ctx.n = n;
  ctx.uv = uv;
  return alpha.evaluate(ctx);
}

double ObjectSpaceAlpha::evaluate(const TextureEvalContext& ctx) const {
  TextureEvalContext local = ctx;
  local.p = object_from_world_.point(ctx.p);
  local.n = normalize(world_from_object_.transpose_vector(ctx.n)) * normal_sign_;
  local.dpdx = object_from_world_.vector(ctx.dpdx);
  local.dpdy = object_from_world_.vector(ctx.dpdy);
  return alpha_->evaluate(local);
}

}  // namespace ruleta::render
