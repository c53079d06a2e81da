// What light tracing and BDPT share: the connection of a surface point to the camera (a lens
// point, importance W_e, raster point, visibility), the refusal of cameras without importance,
// and the shading-normal correction of the adjoint BSDF (Veach 1997, §5.3).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "io/pbrt/diagnostics.h"
#include "render/cameras/camera.h"
#include "render/filters/filter.h"
#include "render/interaction.h"
#include "render/pixel_sampler.h"
#include "render/scene.h"

namespace ruleta::render {

// How far outside the image a splat still reaches a pixel through the filter (raster units).
inline Vec2 splat_margin(const Filter& f) {
  return {std::max(0.0, f.radius().x - 0.5), std::max(0.0, f.radius().y - 0.5)};
}

// Light tracing and BDPT connect paths to the camera through its importance, which pbrt-v4
// defines for the perspective camera only: any other is a ParseError at the Camera directive.
inline void require_camera_importance(const Scene& scene, const std::string& integrator) {
  if (!scene.camera || scene.camera->supports_importance()) return;
  throw io::ParseError(scene.camera_loc,
                       "integrator '" + integrator +
                           "' needs the camera's importance W_e, which pbrt-v4 defines for the "
                           "perspective camera only: render this orthographic camera with 'path' "
                           "or 'randomwalk'");
}

// The lens sample of a connection to the camera: drawn only when there is a lens, so a pinhole
// camera's paths see the same random numbers as they would without this call.
inline Vec2 lens_sample(const Camera& camera, PixelSampler& sampler) {
  return camera.has_lens() ? sampler.get2d() : Vec2{0.5, 0.5};
}

// Veach's adjoint BSDF with shading normals: importance transported along a light path sees
//   f*(wo → wi) · |wo·n_s||wi·n_g| / (|wo·n_g||wi·n_s|)
// (wo toward the previous vertex of the light path, wi toward the next) so that the estimate
// of the radiance-transport path is the same from either end. 0 when a denominator vanishes.
inline double shading_normal_correction(const SurfaceInteraction& si, Vec3 wo, Vec3 wi) {
  const double num = std::abs(dot(wo, si.ns)) * std::abs(dot(wi, si.ng));
  const double den = std::abs(dot(wo, si.ng)) * std::abs(dot(wi, si.ns));
  return den > 0.0 ? num / den : 0.0;
}

// A direction w leaving lens point p_lens: the raster point it lands on, the importance per
// unit density of the lens point, W_e/p_lens = W_e·L = 1/(A cos⁴θ) (for a pinhole, W_e itself),
// and pdf_dir(w) = 1/(A cos³θ) (camera.h). A lens point sampled uniformly contributes
// W_e/p_lens, which is what every connection below multiplies by.
struct CameraDirection {
  Vec2 raster;
  double importance = 0.0, pdf_direction = 0.0;
};

inline std::optional<CameraDirection> camera_direction(const Camera& camera, Vec3 p_lens, Vec3 w,
                                                       Vec2 margin) {
  const auto c = camera.importance_of(p_lens, w, margin);
  if (!c) return std::nullopt;
  return CameraDirection{c->raster, c->importance * camera.lens_area(), c->pdf_direction};
}

// A point p seen from a lens point chosen by u_lens (the pinhole without a lens): the lens point,
// wi (unit, from p toward it), distance, the raster point, W_e/p_lens of the direction leaving
// the camera, its pdf_dir (per solid angle) and the cosine at the camera.
// (W_e/p_lens)·cos_camera/distance² is the camera's side of the measurement contribution.
struct CameraConnection {
  Vec3 p_lens, wi;
  double distance = 0.0;
  Vec2 raster;
  double importance = 0.0, pdf_direction = 0.0, cos_camera = 0.0;
};

// Always inlined, as it was when it was smaller: out of line, passing the result through memory
// costs light tracing 3 % of its instructions (callgrind, Cornell box).
[[gnu::always_inline]] inline std::optional<CameraConnection> connect_to_camera(
    const Camera& camera, Vec3 p, Vec2 u_lens, Vec2 margin) {
  // Camera::sample_wi's lens point and direction, without its density (not needed here).
  CameraConnection c;
  c.p_lens = camera.lens_point(u_lens);
  const Vec3 d = c.p_lens - p;
  c.distance = length(d);
  if (!(c.distance > 0.0)) return std::nullopt;
  c.wi = d / c.distance;
  const auto dir = camera_direction(camera, c.p_lens, -c.wi, margin);
  if (!dir) return std::nullopt;
  c.raster = dir->raster;
  c.importance = dir->importance;
  c.pdf_direction = dir->pdf_direction;
  c.cos_camera = dot(-c.wi, camera.forward());
  if (!(c.importance > 0.0 && c.cos_camera > 0.0)) return std::nullopt;
  return c;
}

}  // namespace ruleta::render
