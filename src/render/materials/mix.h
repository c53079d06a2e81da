// pbrt-v4's `mix`: at each hit one of two named materials, the second with probability
// "amount" (a float texture, default 0.5), chosen by a hash of the hit point and ω_o — the same
// choice every time that point is seen from that direction, so f, its density and its samples
// all belong to one material (pbrt-v4's MixMaterial::ChooseMaterial). Over a surface this is an
// unbiased estimate of the blend (1 − a) f₁ + a f₂ without evaluating both.
#pragma once

#include <memory>

#include "render/materials/material_factory.h"
#include "render/materials/material_inputs.h"

namespace ruleta::render {

class MixMaterial final : public Material {
 public:
  MixMaterial(const Material* first, const Material* second, const FloatTexture* amount,
              const TextureFootprint* footprint)
      : first_(first), second_(second), amount_(amount), footprint_(footprint) {}

  const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const override;
  const char* name() const override { return "mix"; }
  // The material `si` sees.
  const Material& choose(const SurfaceInteraction& si) const;
  // The chosen material, itself resolved (a mix of mixes): its bump or normal map applies.
  const Material& resolve(const SurfaceInteraction& si) const override {
    return choose(si).resolve(si);
  }

 private:
  const Material* first_;
  const Material* second_;
  const FloatTexture* amount_;
  const TextureFootprint* footprint_;
};

std::unique_ptr<Material> create_mix_material(const MaterialContext& ctx);

}  // namespace ruleta::render
