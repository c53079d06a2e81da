#include "render/material.h"

#include "render/materials/normal_perturbation.h"

namespace ruleta::render {

const Bsdf& surface_bsdf(SurfaceInteraction& si, BsdfArena& arena) {
  const Material& m = si.material->resolve(si);
  if (const NormalPerturbation* p = m.perturbation()) p->apply(si);
  return m.bsdf(si, arena);
}

}  // namespace ruleta::render
