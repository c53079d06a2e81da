// BDPT sub-paths: the camera sub-path z_0 (on the lens) … and the light sub-path y_0 (on a light)
// …, each a random walk by BSDF sampling (radiance from the camera, importance from the lights)
// that stores, at every vertex, its density from its own side (pdf_fwd) and — once the walk
// has gone one step further — from the other side (pdf_rev), both per unit area.
//
// Light sub-paths start on every kind of light (light ∝ power by the scene's light sampler,
// Light::sample_le). For infinite and distant lights y_0 is a vertex at infinity (direction w
// toward the light, origin on the disk of the scene's bounding sphere ⊥ w): its origin density
// is light pmf × pdf_dir(w) per sr (1 for a distant light's delta direction) and y_1's pdf_fwd
// the disk's area density × |cos θ_1| (Veach 1997 §10.3; pbrt-v4's BDPT).
#pragma once

#include <vector>

#include "render/integrators/bdpt_vertex.h"
#include "render/integrators/integrator.h"

namespace ruleta::render::bdpt {

struct Context {
  const Scene& scene;
  const IntegratorSettings& settings;
  Vec2 margin;  // splat_margin of the scene's filter
};

// z_0 … : at most maxdepth + 2 vertices (escaped rays end it with an `escaped` vertex when the
// scene has infinite lights).
void camera_subpath(const Context& ctx, const Ray& ray, PixelSampler& sampler, PathStats& stats,
                    std::vector<PathVertex>& path);
// y_0 … : at most maxdepth + 1 vertices.
void light_subpath(const Context& ctx, PixelSampler& sampler, PathStats& stats,
                   std::vector<PathVertex>& path);

// The density (area at x0, or solid angle when x0 is at infinity) of next-event estimation
// choosing the light point x0 seen from x1 — light pmf × Light::pdf_li (1 for delta lights).
double nee_density(const Context& ctx, const PathVertex& x0, const PathVertex& x1);
// The light-sub-path origin density of x0 (pmf × area density; pmf × directional density per sr
// when x0 is at infinity) and the emission density from x0 toward x1 (per area at x1; from
// infinity the disk's area density × |cos θ_1|). x0 is a light vertex, an emitting surface or an
// escaped vertex.
double origin_density(const Context& ctx, const PathVertex& x0, const PathVertex& x1);
double emission_density(const Context& ctx, const PathVertex& x0, const PathVertex& x1);
// The same with the light given apart from x0's geometry (x0 then need not be a light vertex:
// an emitting surface or an escaped vertex serves as it is, without a copy as a light vertex).
double nee_density(const Context& ctx, const Light& light, const PathVertex& x0,
                   const PathVertex& x1);
double origin_density(const Context& ctx, const Light& light, const PathVertex& x0,
                      const PathVertex& x1);
double emission_density(const Context& ctx, const Light& light, const PathVertex& x0,
                        const PathVertex& x1);
// x as a light: the light vertex itself, or an emitting surface seen as a light vertex.
PathVertex as_light_vertex(const PathVertex& x, const Light* light);

}  // namespace ruleta::render::bdpt
