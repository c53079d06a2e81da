// Material: turns a surface hit into its BSDF (pbrt-v4's Material::GetBxDF). A material whose
// inputs are all constant holds its BSDF and returns it; one with a texture input evaluates the
// texture at the hit (textures/texture.h) and builds the BSDF in the caller's arena
// (bsdf_arena.h), valid until the integrator resets it at the next camera sample.
#pragma once

#include "render/bsdf.h"
#include "render/bsdf_arena.h"
#include "render/interaction.h"

namespace ruleta::render {

class Material {
 public:
  virtual ~Material() = default;
  virtual const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const = 0;
  virtual const char* name() const = 0;
};

}  // namespace ruleta::render
