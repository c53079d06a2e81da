#include "render/materials/interface.h"

namespace ruleta::render {

namespace {
class NoScatteringBsdf final : public Bsdf {
 public:
  Rgb f(Vec3, Vec3, TransportMode) const override { return {}; }
  double pdf_solid_angle(Vec3, Vec3, TransportMode) const override { return 0.0; }
  std::optional<BsdfSample> sample(Vec3, double, Vec2, TransportMode) const override {
    return std::nullopt;
  }
  bool has_smooth_part() const override { return false; }
};
}  // namespace

const Bsdf& InterfaceMaterial::bsdf(const SurfaceInteraction&, BsdfArena&) const {
  static const NoScatteringBsdf none;
  return none;
}

// pbrt-v4's `interface` takes no parameters (and neither `displacement` nor `normalmap` has a
// surface to perturb; the scene builder reports them as unused).
std::unique_ptr<Material> create_interface_material(const MaterialContext&) {
  return std::make_unique<InterfaceMaterial>();
}

}  // namespace ruleta::render
