// BDPT's multiple importance sampling weights (Veach 1997, §10.2–10.3), by the ratio recurrence.
//
// A full path x_0 (on a light) … x_{n−1} (the camera) can be made by the strategies s = 0 … n−1
// (s light vertices, t = n − s camera vertices; t = 0 is impossible with a pinhole). With
//   pL_i  density of x_i generated from the light side (from x_{i−1}, x_{i−2}),
//   pE_i  density of x_i generated from the camera side (from x_{i+1}, x_{i+2}),
//   pO    density of x_0 as a light sub-path origin (light pmf × area density),
//   pN    density of x_0 by next-event estimation from x_1 (light pmf × Light::pdf_li, to area),
// the densities of the strategies are
//   p_0 = Π_{i≥0} pE_i,   p_1 = pN Π_{i≥1} pE_i,   p_s = pO Π_{1≤i<s} pL_i Π_{i≥s} pE_i (s ≥ 2),
// and the heuristic's weight of strategy s is  w_s = p_s^β / Σ_j p_j^β  (β = 1: balance) over
// the strategies j that can make the path. Only ratios r_j = p_j/p_s are formed, one factor at a
// time — Veach's recurrence p_{j+1}/p_j = pL_j/pE_j for j ≥ 2, and pN/pE_0, pO pL_1/(pN pE_1)
// at the light end. The plain ratios are tried first; if any comes within 1e±200 of the limits
// of double, the recurrence is redone on log r_j, so no product of densities overflows or
// underflows however long the path; w_s = 1/Σ_j r_j^β, 0 (never NaN) if that is +∞.
//
// A strategy j cannot make the path (and is left out of the sum) when it would connect at a
// delta vertex (x_{j−1} or x_j specular), when j = 0 and x_0 is a delta light, when j exceeds
// the max_light_vertices restriction, or when one of its densities is 0. Paths of depth 0 (an
// emitter seen directly, n = 2) are left to s = 0 alone unless x_0 is a delta light: s = 1,
// t = 1 (a light sample splatted through the pinhole) is not run for them — as in pbrt's BDPT
// (pbrt-v3 §16.3.4 skips (1, 1) and weights depth-0 paths 1). For an emitter of constant
// radiance the camera ray that hits it is already an exact estimate of what the pixel sees, so
// the splats only added noise, and they cost a light sample and a ray per camera sample.
//
// x_0 at infinity (infinite or distant light; x_0 stands for the direction w toward the light):
// x_0 is measured in solid angle — pE_0 and pN per sr at x_1, pO = light pmf × pdf_dir(w) (1 for
// a distant light's delta direction, whose j = 0 is excluded as a delta light) — and pL_1 is the
// area density 1/(πr²) of the origin disk of the bounding sphere × |cos θ_1|.
#pragma once

#include <span>

#include "mc/mis.h"

namespace ruleta::render::bdpt {

struct MisVertex {
  double pdf_light = 0.0;   // pL_i
  double pdf_camera = 0.0;  // pE_i
  bool delta = false;       // a specular vertex: no connection may use it
};

struct MisPath {
  std::span<const MisVertex> vertices;  // x_0 … x_{n−1}
  double pdf_origin = 0.0;              // pO
  double pdf_nee = 0.0;                 // pN
  bool delta_light = false;             // x_0 a delta position or direction
  bool light_at_infinity = false;       // x_0 on an infinite or distant light
  int max_light_vertices = -1;          // strategies s ≤ this only (< 0: all)
};

// Whether strategy s can make the path (by the rules above, not counting zero densities).
bool strategy_allowed(const MisPath& path, int s);
// The weight of strategy s (which made the path) under heuristic h (balance or power β).
double strategy_weight(const MisPath& path, int s, const mc::mis::Heuristic& h);

}  // namespace ruleta::render::bdpt
