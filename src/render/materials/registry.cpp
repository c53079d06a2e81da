// The materials by name: one line each.
#include "render/materials/coated_conductor.h"
#include "render/materials/coated_diffuse.h"
#include "render/materials/conductor.h"
#include "render/materials/dielectric.h"
#include "render/materials/diffuse.h"
#include "render/materials/diffuse_transmission.h"
#include "render/materials/interface.h"
#include "render/materials/material_factory.h"
#include "render/materials/mix.h"
#include "render/materials/thin_dielectric.h"

namespace ruleta::render {

const PluginRegistry<MaterialFactory>& material_registry() {
  static const PluginRegistry<MaterialFactory> registry(
      "material",
      {
          {"diffuse", create_diffuse_material, "Lambertian reflection"},
          {"conductor", create_conductor_material,
           "metal: Fresnel reflection of eta + i k, smooth or rough"},
          {"dielectric", create_dielectric_material,
           "glass: Fresnel reflection and refraction, smooth or rough"},
          {"thindielectric", create_thin_dielectric_material,
           "a thin slab: Fresnel reflection and straight transmission, interreflections summed"},
          {"coateddiffuse", create_coated_diffuse_material,
           "a diffuse base under a dielectric coat (stochastic layered BSDF)"},
          {"coatedconductor", create_coated_conductor_material,
           "a conductor under a dielectric coat (stochastic layered BSDF)"},
          {"diffusetransmission", create_diffuse_transmission_material,
           "Lambertian reflection and transmission"},
          {"mix", create_mix_material, "one of two materials per hit, chosen by amount"},
          {"interface", create_interface_material,
           "no BSDF: rays cross the surface unchanged (a boundary between media)"},
          {"none", create_interface_material, "pbrt-v4's deprecated name for interface"},
      },
      {"hair", "measured", "subsurface"});
  return registry;
}

}  // namespace ruleta::render
