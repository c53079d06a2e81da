// What light tracing and BDPT share: the connection of a surface point to the pinhole camera
// (importance W_e, raster point, visibility), and the shading-normal correction of the adjoint
// BSDF (Veach 1997, §5.3).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "render/cameras/perspective.h"
#include "render/filters/filter.h"
#include "render/interaction.h"

namespace ruleta::render {

// How far outside the image a splat still reaches a pixel through the filter (raster units).
inline Vec2 splat_margin(const Filter& f) {
  return {std::max(0.0, f.radius().x - 0.5), std::max(0.0, f.radius().y - 0.5)};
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

// A direction w leaving the pinhole: the raster point it lands on, W_e(w) and pdf_dir(w) — the
// same numbers as PerspectiveCamera::raster_of_direction, importance and pdf_direction
// (W_e = 1/(A cos⁴θ), pdf_dir = 1/(A cos³θ), camera.h), with the projection done once.
struct CameraDirection {
  Vec2 raster;
  double importance = 0.0, pdf_direction = 0.0;
};

inline std::optional<CameraDirection> camera_direction(const PerspectiveCamera& camera, Vec3 w,
                                                       Vec2 margin) {
  const auto raster = camera.raster_of_direction(w, margin);
  if (!raster) return std::nullopt;
  const double c = dot(normalize(w), camera.forward()), area = camera.image_plane_area();
  return CameraDirection{*raster, 1.0 / (area * c * c * c * c), 1.0 / (area * c * c * c)};
}

// A point p seen from the pinhole: wi (unit, from p toward the camera), distance, the raster
// point it lands on, W_e of the direction leaving the camera, its pdf_dir (per solid angle) and
// the cosine at the camera. W_e·cos_camera/distance² is the camera's side of the measurement
// contribution.
struct CameraConnection {
  Vec3 wi;
  double distance = 0.0;
  Vec2 raster;
  double importance = 0.0, pdf_direction = 0.0, cos_camera = 0.0;
};

inline std::optional<CameraConnection> connect_to_camera(const PerspectiveCamera& camera, Vec3 p,
                                                         Vec2 margin) {
  const Vec3 d = camera.position() - p;
  const double dist = length(d);
  if (!(dist > 0.0)) return std::nullopt;
  CameraConnection c;
  c.wi = d / dist;
  c.distance = dist;
  const auto dir = camera_direction(camera, -c.wi, margin);
  if (!dir) return std::nullopt;
  c.raster = dir->raster;
  c.importance = dir->importance;
  c.pdf_direction = dir->pdf_direction;
  c.cos_camera = dot(-c.wi, camera.forward());
  if (!(c.importance > 0.0 && c.cos_camera > 0.0)) return std::nullopt;
  return c;
}

}  // namespace ruleta::render
