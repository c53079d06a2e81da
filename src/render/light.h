// Light interface: emitters as sampling techniques, each returning what the *other*
// strategies need (SmallVCM's Illuminate / Emit / GetRadiance), so MIS never needs a second
// query:
//   sample_li   next-event estimation: a point on the light seen from a reference point,
//               with pdf in solid angle at the reference point, plus the light's emission
//               pdfs of that ray (pdf_emit_area, pdf_emit_direction) for bidirectional MIS
//   pdf_li      the solid-angle density sample_li would have drawn a given light point with
//               (for MIS of BSDF-sampled hits on the light)
//   radiance    emitted radiance L_e(p_light, n_light, w) leaving the light toward w
//   sample_le   light tracing / BDPT: an emitted ray, pdf of its origin (per area) and of its
//               direction (per solid angle)
//   pdf_le      those two densities for a given emitted ray
// Delta lights (point, spot, goniometric, projection, distant) have pdf_li = 0 for any given
// direction: a BSDF sample can never hit them, and their samples carry `delta`.
#pragma once

#include <optional>

#include "render/geometry.h"
#include "render/interaction.h"
#include "render/spectrum.h"

namespace ruleta::render {

// Where light is sampled from: a point and (for surfaces) its normals; n = 0 in free space.
struct LightSampleContext {
  Vec3 p;
  Vec3 ng;  // geometric normal, or zero
  Vec3 ns;  // shading normal, or zero
};

struct LightLiSample {
  Vec3 wi;                          // unit direction from the reference point to the light
  Vec3 p_light;                     // the sampled point (offset off the light's surface)
  Vec3 n_light;                     // its surface normal (zero for point/distant/infinite)
  double distance = kInfinity;      // |p_light − p| (∞ for distant and infinite lights)
  Rgb radiance;                     // L_e arriving along −wi (intensity/d² for a point light)
  double pdf_solid_angle = 0.0;     // at the reference point; for delta lights: 1
  double pdf_emit_area = 0.0;       // density of p_light among emission origins (per area)
  double pdf_emit_direction = 0.0;  // density of −wi among emitted directions (per sr)
  bool delta = false;
};

struct LightLeSample {
  Ray ray;                     // origin on the light, unit direction
  Vec3 n_light;                // surface normal at the origin (zero if none)
  Rgb radiance;                // L_e(origin, direction)
  double pdf_area = 0.0;       // origin density (per area; for delta positions: 1)
  double pdf_direction = 0.0;  // direction density (per sr; for delta directions: 1)
  bool delta_position = false, delta_direction = false;
};

struct LightLePdf {
  double area = 0.0, direction = 0.0;
};

class Light {
 public:
  virtual ~Light() = default;
  virtual std::optional<LightLiSample> sample_li(const LightSampleContext& ref, Vec2 u) const = 0;
  // Density in solid angle at ref of sampling the light point `on_light` (a hit found by a ray
  // from ref in direction wi). 0 for delta lights.
  virtual double pdf_li(const LightSampleContext& ref, Vec3 wi,
                        const SurfaceInteraction& on_light) const = 0;
  // Emitted radiance leaving `on_light` in direction w (surface lights; 0 on the back of a
  // one-sided emitter).
  virtual Rgb radiance(const SurfaceInteraction& on_light, Vec3 w) const { return {}; }
  // Radiance arriving along a ray that escapes the scene (infinite lights; 0 for others).
  virtual Rgb escaped_radiance(const Ray& ray) const { return {}; }
  // Density in solid angle at ref of sampling an escaping direction wi (infinite lights).
  virtual double pdf_li_escaped(const LightSampleContext& ref, Vec3 wi) const { return 0.0; }
  virtual std::optional<LightLeSample> sample_le(Vec2 u_position, Vec2 u_direction) const = 0;
  virtual LightLePdf pdf_le(const Ray& ray, Vec3 n_light) const = 0;
  // Total emitted power Φ (for power-proportional light selection).
  virtual Rgb power() const = 0;
  virtual bool is_delta() const { return false; }
  virtual bool is_infinite() const { return false; }
  // Infinite and distant lights need the scene's bounding sphere to sample emission.
  virtual void preprocess(Vec3 scene_center, double scene_radius) {}

  // Position in the scene's light list (set when the scene is built): light selection pmfs
  // are looked up by it.
  int index = -1;
};

}  // namespace ruleta::render
