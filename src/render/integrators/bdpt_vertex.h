// BDPT path vertices: what a vertex of a camera or light sub-path keeps, and the densities
// between vertices in the measure BDPT's MIS uses — area at the vertex generated (solid angle
// for a vertex at infinity) — with the directional density converted by |cos θ_next|/d².
// A light vertex at infinity (infinite or distant light, origin on the disk of the scene's
// bounding sphere ⊥ its direction w) is itself measured in solid angle (its origin density is
// the directional one, light pmf × pdf_dir(w); 1 for a distant light's delta direction), and
// generates the next vertex with the disk's area density × |cos θ_next|.
//
// Density through a delta vertex: a specular BSDF (or a delta light direction) has no density
// to evaluate for a given pair of directions. Every density *through* such a vertex is taken
// as 1, from either side, in sampling and in evaluation alike, so all strategies see the same
// numbers (the strategies that would connect at the delta vertex are never used: their weight
// is 0, see bdpt_mis.h). This plays the role of pbrt's "0, remapped to 1".
#pragma once

#include <cmath>

#include "render/bsdf.h"
#include "render/cameras/camera.h"
#include "render/interaction.h"
#include "render/light.h"
#include "render/spectrum.h"

namespace ruleta::render::bdpt {

enum class VertexKind {
  camera,   // a point on the lens (the pinhole)
  light,    // a point sampled on a light (light sub-path origin, or next-event sample)
  surface,  // a scattering surface (may also emit: si.area_light)
  escaped,  // a camera ray that left the scene toward the infinite lights (direction `w`)
};

struct PathVertex {
  VertexKind kind = VertexKind::surface;
  Rgb beta;                      // throughput of the sub-path up to and including this vertex
  SurfaceInteraction si;         // p always; ng, ns, shading, wo for surfaces and surface lights
  const Bsdf* bsdf = nullptr;    // surfaces
  const Light* light = nullptr;  // light vertices: the light; surfaces: their emitter or null
  Vec3 w;                        // at infinity: the direction from the scene toward it
  bool delta_light = false;      // light vertex with a delta position or direction
  bool infinite = false;         // escaped, or a next-event sample of an infinite/distant light
  double pdf_fwd = 0.0;          // density of this vertex from the side its sub-path started
  double pdf_rev = 0.0;          // density from the other side
  double pdf_nee = 0.0;  // light sub-path origin: density of next-event sampling it from y_1
  // Cached when a surface vertex is made (set_bsdf), so connections make no virtual calls for them:
  bool delta = false;          // bsdf->is_specular()
  bool smooth = false;         // bsdf->has_smooth_part()
  bool sampled_delta = false;  // the sampled continuation was a delta lobe (mis_delta)
  // ω_o of a surface vertex in its shading frame: direction(*this, previous vertex of its own
  // sub-path) — the segment the path really has (si.wo, the ray's direction, starts from the
  // previous vertex's offset origin) — used alike for sampling, f and both densities.
  Vec3 wo_local;

  Vec3 p() const { return si.p; }
  bool on_surface() const { return length_squared(si.ng) > 0.0; }
  bool is_delta() const { return delta; }
  // For MIS: the walk left this vertex through a delta lobe (always, for a specular BSDF; for a
  // BSDF with delta and smooth parts — a smooth coat — when that sample chose the delta part).
  // Connections at the vertex use its smooth part and do not look at this.
  bool mis_delta() const { return delta || sampled_delta; }
  bool at_infinity() const { return infinite; }
  // Can a connection use this vertex (evaluate its BSDF or emission toward any point)?
  bool connectible() const {
    if (kind == VertexKind::surface) return smooth;
    return kind == VertexKind::light || kind == VertexKind::camera;
  }
  void set_bsdf(const Bsdf* b) {
    bsdf = b;
    delta = b && b->is_specular();
    smooth = b && b->has_smooth_part();
  }
};

// The same conversion for a segment d = ±(to − from), d2 = |d|² > 0, already at hand (`to` not
// at infinity): pdf/d² × |cos| at `to` if it is on a surface.
inline double area_density(double pdf_solid_angle, const PathVertex& to, Vec3 d, double d2) {
  double pdf = pdf_solid_angle / d2;
  if (to.on_surface()) pdf *= std::abs(dot(to.si.ng, d)) / std::sqrt(d2);
  return pdf;
}

// Directional density at `from` toward `to` (per sr) → density per unit area at `to`
// (|cos| at `to` if it is on a surface; 1/d² alone for a point; nothing for infinity).
inline double to_area_density(double pdf_solid_angle, const PathVertex& from,
                              const PathVertex& to) {
  if (to.at_infinity()) return pdf_solid_angle;
  const Vec3 d = to.p() - from.p();
  const double d2 = length_squared(d);
  if (!(d2 > 0.0)) return 0.0;
  return area_density(pdf_solid_angle, to, d, d2);
}

// Unit direction from vertex a toward vertex b (b may be at infinity).
inline Vec3 direction(const PathVertex& a, const PathVertex& b) {
  if (b.at_infinity()) return b.w;
  return normalize(b.p() - a.p());
}

// The density (area measure at `next`) with which `v` generates `next`, arrived at from
// `prev` (ignored for the sub-path origins: camera and light). `mode` is the transport of
// the side generating: radiance from the camera, importance from the lights.
inline double pdf_next(const PathVertex& v, const PathVertex* prev, const PathVertex& next,
                       const Camera& camera, Vec2 margin, TransportMode mode) {
  const Vec3 wn = direction(v, next);
  double pdf = 0.0;
  switch (v.kind) {
    case VertexKind::camera:
      pdf = camera.pdf_direction(v.p(), wn, margin);
      break;
    case VertexKind::light:
      if (v.at_infinity()) {
        // An infinite or distant light's origin lies on the disk ⊥ v.w (bounding sphere): rays
        // are parallel, so the disk's area density becomes area density at `next` by |cos θ_next|
        // alone (no 1/d²; pbrt-v4's BDPT, "infinite lights").
        pdf = v.light->pdf_le(Ray{v.p(), -v.w, kInfinity}, v.si.ng).area;
        if (next.on_surface()) pdf *= std::abs(dot(next.si.ng, v.w));
        return pdf;
      }
      pdf = v.light->pdf_le(Ray{v.p(), wn, kInfinity}, v.si.ng).direction;
      break;
    case VertexKind::surface:
      if (v.is_delta()) return 1.0;
      pdf = v.bsdf->pdf_solid_angle(v.si.shading.to_local(direction(v, *prev)),
                                    v.si.shading.to_local(wn), mode);
      break;
    case VertexKind::escaped:
      return 0.0;
  }
  return to_area_density(pdf, v, next);
}

}  // namespace ruleta::render::bdpt
