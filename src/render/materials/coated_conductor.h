// pbrt-v4's `coatedconductor`: a conductor base under a dielectric coat, through an optional
// scattering layer (layered_bsdf.h). Parameters (pbrt-v4 defaults; textures where pbrt-v4
// allows them): interface.roughness/uroughness/vroughness 0, interface.eta 1.5 (a float or a
// spectrum), conductor.eta/conductor.k (copper's spectra) or reflectance (not both),
// conductor.roughness/uroughness/vroughness 0, remaproughness true, and the layer's thickness
// 0.01, albedo 0, g 0, maxdepth 10, nsamples 1 (coated_diffuse.h, LayerInputs).
#pragma once

#include <memory>
#include <optional>

#include "render/materials/coated_diffuse.h"

namespace ruleta::render {

class CoatedConductorMaterial final : public Material {
 public:
  struct Inputs {
    RoughnessInputs interface_roughness, conductor_roughness;
    const FloatTexture* interface_eta = nullptr;
    std::optional<ClampedSpectrum> reflectance;
    const SpectrumTexture* conductor_eta = nullptr;
    const SpectrumTexture* conductor_k = nullptr;
    LayerInputs layer;
    bool constant() const;
    CoatedConductorBsdf at(const TextureEvalContext& ctx) const;
  };
  CoatedConductorMaterial(const Inputs& inputs, const TextureFootprint* footprint);

  const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const override;
  const char* name() const override { return "coatedconductor"; }
  const CoatedConductorBsdf& constant_bsdf() const { return bsdf_; }

 private:
  Inputs inputs_;
  CoatedConductorBsdf bsdf_;
  bool textured_;
  const TextureFootprint* footprint_;
};

std::unique_ptr<Material> create_coated_conductor_material(const MaterialContext& ctx);

}  // namespace ruleta::render
