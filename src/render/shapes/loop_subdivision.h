// Loop subdivision surfaces (pbrt-v4's `loopsubdiv`; Loop 1987, "Smooth subdivision surfaces
// based on triangles"; the rules as pbrt-v4 applies them, pbrt 3rd ed. §3.8 / 4th ed. online
// chapter): `levels` steps of 1-to-4 triangle refinement, then every vertex pushed to its
// limit position with its limit normal, as a triangle mesh with shading normals.
//
// With n the valence of a vertex v and v_1 … v_n its one-ring (in pbrt-v4's traversal order):
//   even (old) vertex, interior:   (1 − n β) v + β Σ v_i,   β = 3/16 (n = 3), 3/(8n) otherwise
//   even vertex on the boundary:   3/4 v + 1/8 (v_1 + v_n)   (its two boundary neighbours)
//   odd (edge) vertex, interior:   3/8 (a + b) + 1/8 (c + d), c and d opposite the edge ab
//   odd vertex on the boundary:    1/2 (a + b)
//   limit position, interior:      (1 − n γ) v + γ Σ v_i,   γ = 1/(n + 3/(8β))
//   limit position, boundary:      3/5 v + 1/5 (v_1 + v_n)
//   limit normal, interior:        S × T,  S = Σ cos(2πi/n) v_i,  T = Σ sin(2πi/n) v_i
//   limit normal, boundary:        S × T,  S = v_n − v_1 and T by the valence: n = 2:
//                                  v_1 + v_2 − 2v; n = 3: v_2 − v; n = 4: −v_1 + 2v_2 + 2v_3 −
//                                  v_4 − 2v; otherwise −(sin θ (v_1 + v_n) + Σ_{i=2}^{n−1}
//                                  (2 cos θ − 2) sin((i−1)θ) v_i), θ = π/(n − 1)
// (the rings and tangents of the limit positions). The ring of an interior vertex runs
// clockwise seen from the side its faces' counter-clockwise winding faces, so S × T points to
// the other side, as pbrt-v4's normals do; the triangle mesh's geometric normal follows them.
// A boundary vertex has valence = faces + 1; an edge is on the boundary when one face has it.
//
// After k levels a closed mesh of V vertices, E edges and F faces has
//   F_k = 4ᵏ F,  E_k = 2ᵏ E + 3 F (4ᵏ − 2ᵏ)/2,  V_k = V + Σ_{j<k} E_j.
#pragma once

#include <cstdint>
#include <vector>

#include "render/geometry.h"

namespace ruleta::render {

struct LoopSurface {
  std::vector<Vec3> positions;  // limit positions
  std::vector<Vec3> normals;    // limit normals S × T (not normalised; zero where degenerate)
  std::vector<std::uint32_t> indices;  // 3 per triangle
};

// The limit surface after `levels` ≥ 0 steps. Vertices no triangle uses are dropped first (the
// others keep their order, and the first vertices of every level are those of the input).
// Throws std::invalid_argument for an index count that is not a multiple of 3, an index out of
// range, a triangle with a repeated vertex, an edge of more than two triangles, or two
// triangles that share an edge in the same direction (inconsistent orientation) — meshes
// pbrt-v4's subdivision does not handle.
LoopSurface loop_subdivide(const std::vector<Vec3>& positions,
                           const std::vector<std::uint32_t>& indices, int levels);

struct ShapeContext;
// pbrt-v4's `loopsubdiv`: "levels" (3), "indices", "P" (both required), "scheme" ("loop", read
// and otherwise ignored, as pbrt-v4 ignores it). The surface goes the triangle mesh's way
// (add_triangle_mesh): materials, area lights (one per triangle), orientation. A vertex whose
// limit normal is degenerate gets the sum of its triangles' normals. ParseError at the
// parameter for levels < 0 or > 10 (4¹⁰ triangles per input triangle) and for bad indices.
void create_loop_subdivision(const ShapeContext& ctx);

}  // namespace ruleta::render
