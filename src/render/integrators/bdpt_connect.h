// BDPT connections: strategy (s, t) joins the first s vertices of the light sub-path and the
// first t of the camera sub-path (Veach 1997, §10.2):
//   s = 0        the camera sub-path reached an emitter (or escaped to an infinite light)
//   s = 1        next-event estimation: a fresh light sample (Light::sample_li) at z_{t−1}
//   t = 1        the light sub-path's y_{s−1} is joined to the camera and splatted
//   otherwise    y_{s−1} and z_{t−1} are joined by a visibility ray; G with shading normals
// The contribution is f(x̄)/p_{s,t}(x̄) = α^L_s · c_{s,t} · α^E_t; the MIS weight comes from the
// densities of the full path (bdpt_mis.h), built from the sub-paths' stored densities with
// the four that the connection changes recomputed (those at y_{s−1}, y_{s−2}, z_{t−1}, z_{t−2}).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "render/integrators/bdpt_mis.h"
#include "render/integrators/bdpt_subpaths.h"

namespace ruleta::render {
class BdptRecorder;
}

namespace ruleta::render::bdpt {

struct Contribution {
  Rgb unweighted;
  double weight = 0.0;
  bool splat = false;  // t = 1: to `raster`
  Vec2 raster;
};

// Per-thread scratch space (no allocation per sample once warm).
struct Scratch {
  std::vector<PathVertex> camera, light, full;
  std::vector<MisVertex> mis;
  PathVertex nee;   // s = 1: the next-event sample of the current connection
  PathVertex lens;  // t = 1 with a lens: the camera vertex at the connection's lens point
};

// Strategy (s, t) for this pair of sub-paths; `escaped_light` picks the infinite light when
// s = 0 and z_{t−1} escaped. nullopt when it contributes nothing. Reports to `recorder` if set.
std::optional<Contribution> connect(const Context& ctx, std::span<const PathVertex> light, int s,
                                    std::span<const PathVertex> camera, int t,
                                    const Light* escaped_light, PixelSampler& sampler,
                                    PathStats& stats, Scratch& scratch, BdptRecorder* recorder,
                                    const CameraSample& cs);

// For tests and --verbose: the densities of a full path x_0 … x_{n−1} (x_0 a light vertex, or an
// emitter / escaped vertex seen as one; x_{n−1} the camera) recomputed from its vertices.
MisPath full_path_densities(const Context& ctx, std::span<const PathVertex> full,
                            std::vector<MisVertex>& out);

}  // namespace ruleta::render::bdpt
