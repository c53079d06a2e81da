#include "render/materials/coated_conductor.h"

#include <algorithm>
#include <cmath>

#include "render/materials/material_params.h"

namespace ruleta::render {

bool CoatedConductorMaterial::Inputs::constant() const {
  if (!interface_roughness.constant() || !conductor_roughness.constant() || !layer.constant() ||
      !interface_eta->constant())
    return false;
  if (reflectance) return reflectance->constant();
  return conductor_eta->constant() && conductor_k->constant();
}

CoatedConductorBsdf CoatedConductorMaterial::Inputs::at(const TextureEvalContext& ctx) const {
  CoatedConductorParams p;
  const Roughness ia = interface_roughness.at(ctx), ca = conductor_roughness.at(ctx);
  p.interface_alpha_x = ia.alpha_x;
  p.interface_alpha_y = ia.alpha_y;
  p.interface_eta = eta_at(*interface_eta, ctx);
  p.conductor_alpha_x = ca.alpha_x;
  p.conductor_alpha_y = ca.alpha_y;
  if (reflectance) {
    p.reflectance = reflectance->at(ctx);
  } else {
    p.conductor_eta = clamp_optical_constant(conductor_eta->evaluate(ctx), true);
    p.conductor_k = clamp_optical_constant(conductor_k->evaluate(ctx), false);
  }
  p.layer = layer.at(ctx);
  return CoatedConductorBsdf(p);
}

CoatedConductorMaterial::CoatedConductorMaterial(const Inputs& inputs,
                                                 const TextureFootprint* footprint)
    : inputs_(inputs),
      bsdf_(inputs.at(constant_context())),
      textured_(!inputs.constant()),
      footprint_(footprint) {}

const Bsdf& CoatedConductorMaterial::bsdf(const SurfaceInteraction& si, BsdfArena& arena) const {
  if (!textured_) return bsdf_;
  return arena.make<CoatedConductorBsdf>(inputs_.at(texture_context(si, footprint_)));
}

std::unique_ptr<Material> create_coated_conductor_material(const MaterialContext& ctx) {
  CoatedConductorMaterial::Inputs in;
  in.interface_roughness = roughness_inputs(ctx, "interface.");
  in.conductor_roughness = roughness_inputs(ctx, "conductor.");
  in.interface_eta = eta_input(ctx, "interface.eta");
  in.reflectance = reflectance_input(ctx, 0.9999);
  if (in.reflectance) {
    for (const char* name : {"conductor.eta", "conductor.k"})
      if (const io::Param* p = ctx.params.find(name))
        throw io::ParseError(p->loc, ctx.what +
                                         ": give either \"reflectance\" or "
                                         "\"conductor.eta\" and \"conductor.k\", not both");
  } else {
    in.conductor_eta =
        conductor_spectrum_input(ctx, "conductor.eta", true, ConductorMaterial::kCopperEta);
    in.conductor_k =
        conductor_spectrum_input(ctx, "conductor.k", false, ConductorMaterial::kCopperK);
  }
  in.layer = layer_inputs(ctx);
  return std::make_unique<CoatedConductorMaterial>(in, ctx.textures.footprint);
}

}  // namespace ruleta::render
