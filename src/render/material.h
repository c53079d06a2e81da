// Material: turns a surface hit into its BSDF (pbrt-v4's Material::GetBxDF). A material whose
// inputs are all constant holds its BSDF and returns it; one with a texture input evaluates the
// texture at the hit (textures/texture.h) and builds the BSDF in the caller's arena
// (bsdf_arena.h), valid until the integrator resets it at the next camera sample.
//
// Integrators call surface_bsdf(si, arena): it resolves the material that shades the hit (a
// `mix` chooses one), lets that material's bump or normal map replace si's shading normal and
// frame (materials/normal_perturbation.h), and returns the BSDF in the new frame. Every
// material gets bump and normal mapping there, in one place, before its BSDF is built.
#pragma once

#include <memory>

#include "render/bsdf.h"
#include "render/bsdf_arena.h"
#include "render/interaction.h"

namespace ruleta::render {

class NormalPerturbation;

class Material {
 public:
  virtual ~Material() = default;
  // The BSDF at si, in si.shading.
  virtual const Bsdf& bsdf(const SurfaceInteraction& si, BsdfArena& arena) const = 0;
  virtual const char* name() const = 0;
  // The material that shades si: this one, or the one a `mix` chooses there.
  virtual const Material& resolve(const SurfaceInteraction&) const { return *this; }
  // False for pbrt-v4's `interface` (materials/interface.h): rays cross the surface unchanged.
  virtual bool has_bsdf() const { return true; }

  // The bump or normal map of this material's surfaces (nullptr: none).
  const NormalPerturbation* perturbation() const { return perturbation_.get(); }
  void set_perturbation(std::shared_ptr<const NormalPerturbation> p) {
    perturbation_ = std::move(p);
  }

 private:
  std::shared_ptr<const NormalPerturbation> perturbation_;
};

// The BSDF of the hit si (si.material must be set): the resolved material's bump or normal map
// is applied to si.ns and si.shading first, so directions are taken into the perturbed frame.
const Bsdf& surface_bsdf(SurfaceInteraction& si, BsdfArena& arena);

}  // namespace ruleta::render
