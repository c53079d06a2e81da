// pbrt-v4's `interface`: a surface with no BSDF, which marks the boundary between two media
// (pbrt-v4's Material::Create gives it no material, and SurfaceInteraction::GetBSDF an empty
// BSDF). Rays cross it unchanged: the integrators continue from the hit in the same direction
// (pbrt-v4's SurfaceInteraction::SkipIntersection) without counting a bounce — one shared rule,
// integrators/interface_crossing.h, which also says where shadow rays see it.
#pragma once

#include <memory>

#include "render/materials/material_factory.h"

namespace ruleta::render {

class InterfaceMaterial final : public Material {
 public:
  // A BSDF that scatters nothing (f = 0, no sample): what a caller that does not skip the
  // surface sees, so the surface absorbs rather than shades.
  const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const override;
  const char* name() const override { return "interface"; }
  bool has_bsdf() const override { return false; }
};

std::unique_ptr<Material> create_interface_material(const MaterialContext& ctx);

}  // namespace ruleta::render
