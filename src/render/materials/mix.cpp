#include "render/materials/mix.h"

#include <bit>
#include <vector>

#include "mc/rng.h"

namespace ruleta::render {

namespace {
// A uniform number in [0, 1) from the bits of p and ω_o.
double hash_unit(Vec3 p, Vec3 w) {
  std::uint64_t h = 0x4d69784d6174ULL;
  for (double v : {p.x, p.y, p.z, w.x, w.y, w.z})
    h = mc::hash_combine(h, std::bit_cast<std::uint64_t>(v));
  return double(h >> 11) * 0x1p-53;
}
}  // namespace

const Material& MixMaterial::choose(const SurfaceInteraction& si) const {
  const double a = amount_->evaluate(texture_context(si, footprint_));
  if (!(a > 0.0)) return *first_;
  if (a >= 1.0) return *second_;
  return hash_unit(si.p, si.wo) < a ? *second_ : *first_;
}

const Bsdf& MixMaterial::bsdf(const SurfaceInteraction& si, BsdfArena& arena) const {
  return choose(si).bsdf(si, arena);
}

std::unique_ptr<Material> create_mix_material(const MaterialContext& ctx) {
  const io::Param* p = ctx.params.find("materials");
  if (!p) throw io::ParseError(ctx.loc, ctx.what + ": mix needs \"string materials\" [ a b ]");
  const std::vector<std::string> names = ctx.params.get_strings("materials");
  if (names.size() != 2)
    throw io::ParseError(p->loc, ctx.what + ": mix needs exactly two \"materials\", got " +
                                     std::to_string(names.size()));
  const Material* m[2];
  for (int i = 0; i < 2; ++i) {
    m[i] = ctx.named_material ? ctx.named_material(names[i]) : nullptr;
    if (!m[i])
      throw io::ParseError(
          p->loc, ctx.what + ": no material named '" + io::quote_for_message(names[i]) +
                      "' before it" +
                      (ctx.material_names ? io::did_you_mean(names[i], ctx.material_names())
                                          : std::string()));
  }
  return std::make_unique<MixMaterial>(m[0], m[1], float_input(ctx, "amount", 0.5),
                                       ctx.textures.footprint);
}

}  // namespace ruleta::render
