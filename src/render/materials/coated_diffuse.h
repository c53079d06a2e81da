// pbrt-v4's `coateddiffuse`: a Lambertian base under a dielectric coat, through an optional
// scattering layer — the layered BSDF (layered_bsdf.h), whose f and pdf are Monte Carlo
// estimates. Parameters (pbrt-v4 defaults; textures where pbrt-v4 allows them):
//   reflectance 0.5 (texture), roughness/uroughness/vroughness 0 (textures), remaproughness
//   true, thickness 0.01 (texture), eta 1.5 (a float or a spectrum), albedo 0 (texture), g 0
//   (texture), maxdepth 10, nsamples 1. A constant reflectance's repeated reflections inside the
//   layer take the colours of its spectrum's powers (render/spectra/albedo_spectrum.h).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "render/materials/layered_bsdf.h"
#include "render/materials/material_factory.h"
#include "render/materials/material_inputs.h"

namespace ruleta::render {

class CoatedDiffuseMaterial final : public Material {
 public:
  struct Inputs {
    ClampedSpectrum reflectance, albedo;
    RoughnessInputs roughness;
    const FloatTexture* thickness = nullptr;
    const FloatTexture* g = nullptr;
    const FloatTexture* eta = nullptr;
    int maxdepth = 10, nsamples = 1;
    bool constant() const;
    CoatedDiffuseBsdf at(const TextureEvalContext& ctx, const Rgb* reflectance_powers) const;
  };
  CoatedDiffuseMaterial(const Inputs& inputs, const TextureFootprint* footprint);

  const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const override;
  const char* name() const override { return "coateddiffuse"; }
  const CoatedDiffuseBsdf& constant_bsdf() const { return bsdf_; }

 private:
  const Rgb* powers() const { return powers_.empty() ? nullptr : powers_.data(); }

  Inputs inputs_;
  // The constant reflectance's power colours P_0 … P_{maxdepth+1} (layered_bsdf.h); empty when
  // the reflectance is a texture (its BSDFs multiply rgb instead).
  std::vector<Rgb> powers_;
  CoatedDiffuseBsdf bsdf_;
  bool textured_;
  const TextureFootprint* footprint_;
};

std::unique_ptr<Material> create_coated_diffuse_material(const MaterialContext& ctx);

// The layer's shared inputs of both coated materials, checked at their locations:
// maxdepth ≥ 0, nsamples ≥ 1, and (when constant) thickness ≥ 0, g ∈ [−1, 1].
struct LayerInputs {
  ClampedSpectrum albedo;
  const FloatTexture* thickness = nullptr;
  const FloatTexture* g = nullptr;
  int maxdepth = 10, nsamples = 1;
  bool constant() const { return albedo.constant() && thickness->constant() && g->constant(); }
  LayerParams at(const TextureEvalContext& ctx) const;
};
LayerInputs layer_inputs(const MaterialContext& ctx);

}  // namespace ruleta::render
