#include "render/materials/coated_diffuse.h"

#include <algorithm>
#include <cmath>

#include "render/materials/material_params.h"
#include "render/spectra/albedo_spectrum.h"

namespace ruleta::render {

LayerParams LayerInputs::at(const TextureEvalContext& ctx) const {
  LayerParams l;
  const double t = thickness->evaluate(ctx), gv = g->evaluate(ctx);
  l.thickness = std::isfinite(t) ? std::max(t, 0.0) : 0.0;
  l.g = std::isfinite(gv) ? std::clamp(gv, -1.0, 1.0) : 0.0;
  l.albedo = albedo.at(ctx);
  l.maxdepth = maxdepth;
  l.nsamples = nsamples;
  return l;
}

LayerInputs layer_inputs(const MaterialContext& ctx) {
  LayerInputs l;
  const auto albedo = reflectance_input(ctx, 1.0, "albedo");
  l.albedo = albedo ? *albedo : ClampedSpectrum{ctx.textures.constant(Rgb(0.0)), 1.0};
  l.thickness = float_input(ctx, "thickness", 0.01);
  l.g = float_input(ctx, "g", 0.0);
  l.maxdepth = ctx.params.get_int("maxdepth", 10);
  l.nsamples = ctx.params.get_int("nsamples", 1);
  const auto at = [&](const char* name) {
    const io::Param* p = ctx.params.find(name);
    return p ? p->loc : ctx.loc;
  };
  if (l.maxdepth < 0 || l.maxdepth > 10000)
    throw io::ParseError(at("maxdepth"), ctx.what + ": maxdepth must lie in [0, 10000]");
  if (l.nsamples < 1 || l.nsamples > 10000)
    throw io::ParseError(at("nsamples"), ctx.what + ": nsamples must lie in [1, 10000]");
  if (const auto t = l.thickness->constant(); t && !(*t >= 0.0 && std::isfinite(*t)))
    throw io::ParseError(at("thickness"), ctx.what + ": thickness must be finite and ≥ 0");
  if (const auto g = l.g->constant(); g && !(*g >= -1.0 && *g <= 1.0))
    throw io::ParseError(at("g"), ctx.what + ": g must lie in [−1, 1]");
  return l;
}

bool CoatedDiffuseMaterial::Inputs::constant() const {
  return reflectance.constant() && albedo.constant() && roughness.constant() &&
         thickness->constant() && g->constant() && eta->constant();
}

CoatedDiffuseBsdf CoatedDiffuseMaterial::Inputs::at(const TextureEvalContext& ctx,
                                                    const Rgb* reflectance_powers) const {
  CoatedDiffuseParams p;
  p.reflectance = reflectance.at(ctx);
  p.reflectance_powers = reflectance_powers;
  const Roughness a = roughness.at(ctx);
  p.alpha_x = a.alpha_x;
  p.alpha_y = a.alpha_y;
  p.eta = eta_at(*eta, ctx);
  p.layer = LayerInputs{albedo, thickness, g, maxdepth, nsamples}.at(ctx);
  return CoatedDiffuseBsdf(p);
}

CoatedDiffuseMaterial::CoatedDiffuseMaterial(const Inputs& inputs,
                                             const TextureFootprint* footprint)
    : inputs_(inputs),
      powers_(inputs.reflectance.constant()
                  ? spectra::albedo_powers(inputs.reflectance.at(constant_context()),
                                           inputs.maxdepth + 2)
                  : std::vector<Rgb>{}),
      bsdf_(inputs.at(constant_context(), powers())),
      textured_(!inputs.constant()),
      footprint_(footprint) {}

const Bsdf& CoatedDiffuseMaterial::bsdf(const SurfaceInteraction& si, BsdfArena& arena) const {
  if (!textured_) return bsdf_;
  return arena.make<CoatedDiffuseBsdf>(inputs_.at(texture_context(si, footprint_), powers()));
}

std::unique_ptr<Material> create_coated_diffuse_material(const MaterialContext& ctx) {
  CoatedDiffuseMaterial::Inputs in;
  const auto r = reflectance_input(ctx, 1.0);
  in.reflectance = r ? *r : ClampedSpectrum{ctx.textures.constant(Rgb(0.5)), 1.0};
  in.roughness = roughness_inputs(ctx);
  in.eta = eta_input(ctx);
  const LayerInputs l = layer_inputs(ctx);
  in.albedo = l.albedo;
  in.thickness = l.thickness;
  in.g = l.g;
  in.maxdepth = l.maxdepth;
  in.nsamples = l.nsamples;
  return std::make_unique<CoatedDiffuseMaterial>(in, ctx.textures.footprint);
}

}  // namespace ruleta::render
