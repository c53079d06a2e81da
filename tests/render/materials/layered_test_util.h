// Shared pieces of the layered-BSDF tests: the configurations they run on, independent
// estimates (a BSDF per seed), cells over a hemisphere, and the comparison of two Monte Carlo
// estimates of the same per-cell integrals.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <numeric>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

#include "mc/accumulator.h"
#include "mc/rng.h"
#include "mc/statistics.h"
#include "render/materials/layered_bsdf.h"

namespace ruleta::render::testing {

struct LayeredCase {
  std::string name;
  std::variant<CoatedDiffuseParams, CoatedConductorParams> params;

  // This configuration with its per-call streams keyed by `seed`: different seeds give
  // independent estimates.
  std::unique_ptr<Bsdf> make(std::uint64_t seed = 0) const {
    return std::visit(
        [&](auto p) -> std::unique_ptr<Bsdf> {
          p.layer.seed = seed;
          if constexpr (std::is_same_v<decltype(p), CoatedDiffuseParams>)
            return std::make_unique<CoatedDiffuseBsdf>(p);
          else
            return std::make_unique<CoatedConductorBsdf>(p);
        },
        params);
  }
};

inline std::ostream& operator<<(std::ostream& os, const LayeredCase& c) { return os << c.name; }

inline CoatedDiffuseParams coated_diffuse(Rgb reflectance, double alpha_x, double alpha_y,
                                          double thickness, Rgb albedo, double g, double eta = 1.5,
                                          int maxdepth = 10) {
  CoatedDiffuseParams p;
  p.reflectance = reflectance;
  p.alpha_x = alpha_x;
  p.alpha_y = alpha_y;
  p.eta = eta;
  p.layer.thickness = thickness;
  p.layer.albedo = albedo;
  p.layer.g = g;
  p.layer.maxdepth = maxdepth;
  return p;
}

inline CoatedConductorParams coated_conductor(double interface_alpha, double conductor_alpha,
                                              double thickness, Rgb albedo, double g) {
  CoatedConductorParams p;
  p.interface_alpha_x = p.interface_alpha_y = interface_alpha;
  p.conductor_alpha_x = conductor_alpha;
  p.conductor_alpha_y = 0.7 * conductor_alpha;
  p.layer.thickness = thickness;
  p.layer.albedo = albedo;
  p.layer.g = g;
  return p;
}

// Every kind of path the estimators treat differently: smooth or rough (anisotropic)
// interface, Lambertian or conductor base (smooth or rough, η/k or reflectance), with and
// without scattering in the slab, forward and backward phase functions.
inline std::vector<LayeredCase> layered_cases() {
  std::vector<LayeredCase> c;
  c.push_back({"diffuse_defaults", CoatedDiffuseParams{}});
  c.push_back({"diffuse_rough", coated_diffuse({0.8, 0.5, 0.2}, 0.3, 0.3, 0.1, Rgb(0.0), 0.0)});
  c.push_back({"diffuse_rough_medium",
               coated_diffuse({0.7, 0.7, 0.4}, 0.15, 0.35, 0.3, {0.9, 0.6, 0.3}, 0.5)});
  c.push_back({"diffuse_smooth_medium_backward",
               coated_diffuse(Rgb(0.6), 0.0, 0.0, 0.5, Rgb(0.8), -0.7, 1.33)});
  c.push_back(
      {"conductor_smooth_smooth_medium", coated_conductor(0.0, 0.0, 0.2, {0.9, 0.7, 0.5}, 0.3)});
  c.push_back({"conductor_rough_rough", coated_conductor(0.2, 0.3, 0.01, Rgb(0.0), 0.0)});
  CoatedConductorParams r = coated_conductor(0.0, 0.2, 0.05, Rgb(0.5), 0.0);
  r.reflectance = Rgb(0.9, 0.6, 0.3);
  c.push_back({"conductor_smooth_rough_reflectance_medium", r});
  c.push_back({"conductor_rough_smooth_medium", coated_conductor(0.3, 0.0, 0.2, Rgb(0.6), 0.8)});
  return c;
}

// The hemisphere on the side of `up` (±z) cut into nz × nφ cells of equal solid angle
// (z = cosθ, φ uniform): cell index of a direction, and a uniform point in a cell.
struct HemisphereCells {
  int nz = 8, nphi = 16;
  double side = 1.0;  // +1: z > 0, −1: z < 0

  int count() const { return nz * nphi; }
  double solid_angle() const { return 2.0 * kPi / count(); }
  int index(Vec3 w) const {
    const double z = side * w.z;
    if (!(z > 0.0)) return -1;
    double phi = std::atan2(w.y, w.x);
    if (phi < 0.0) phi += 2.0 * kPi;
    const int iz = std::min(nz - 1, static_cast<int>(z * nz));
    const int ip = std::min(nphi - 1, static_cast<int>(phi / (2.0 * kPi) * nphi));
    return iz * nphi + ip;
  }
  Vec3 point(int cell, Vec2 u) const {
    const double z = (cell / nphi + u.x) / nz, phi = 2.0 * kPi * (cell % nphi + u.y) / nphi;
    const double r = std::sqrt(std::max(0.0, (1.0 - z) * (1.0 + z)));
    return {r * std::cos(phi), r * std::sin(phi), side * z};
  }
};

// Two independent Monte Carlo estimates a_c ± √va_c and b_c ± √vb_c of the same integral over
// each cell. Cells are pooled in the order of their `weight` (hits of the sampler) until a
// group has min_weight, so each group's estimates are close to normal; then
//   X² = Σ_groups (a − b)² / (va + vb),  p = Q_χ²(X²; groups).
// With va an upper bound of the covariance of the a's (the uncentered second moment over N:
// the centered covariance (diag(m₂) − a aᵀ)/N is below it) and independent b's, the standardised
// differences have a covariance ≤ I, so X² is stochastically below χ²(groups) under the null
// hypothesis: p > α holds with probability ≥ 1 − α.
struct CellEstimates {
  std::vector<double> a, va, b, vb, weight;
  explicit CellEstimates(int n) : a(n), va(n), b(n), vb(n), weight(n) {}
};

struct CellComparison {
  double statistic = 0.0, dof = 0.0, p_value = 1.0;
  std::string table;  // the groups, for failure messages
};

inline CellComparison compare_cells(const CellEstimates& e, double min_weight = 200.0) {
  std::vector<std::size_t> order(e.a.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return e.weight[i] < e.weight[j]; });
  struct Group {
    double a = 0, va = 0, b = 0, vb = 0, w = 0;
  };
  std::vector<Group> groups;
  Group open;
  for (const std::size_t c : order) {
    open.a += e.a[c];
    open.va += e.va[c];
    open.b += e.b[c];
    open.vb += e.vb[c];
    open.w += e.weight[c];
    if (open.w >= min_weight) {
      groups.push_back(open);
      open = {};
    }
  }
  if (groups.empty()) {
    groups.push_back(open);
  } else {  // the light leftover joins the last (heaviest) group
    Group& g = groups.back();
    g.a += open.a;
    g.va += open.va;
    g.b += open.b;
    g.vb += open.vb;
    g.w += open.w;
  }
  CellComparison r;
  for (const Group& g : groups) {
    const double v = g.va + g.vb;
    if (!(v > 0.0)) {
      if (g.a != g.b) r.statistic = kInfinity;  // two exact values that differ
      continue;
    }
    r.statistic += (g.a - g.b) * (g.a - g.b) / v;
    r.dof += 1.0;
    char line[160];
    std::snprintf(line, sizeof line, "    %.6g ± %.2g vs %.6g ± %.2g (z = %.2f, weight %.0f)\n",
                  g.a, std::sqrt(g.va), g.b, std::sqrt(g.vb), (g.a - g.b) / std::sqrt(v), g.w);
    r.table += line;
  }
  r.p_value = r.dof > 0.0 ? mc::chi_square_survival(r.statistic, r.dof) : 0.0;
  return r;
}

// z quantile of a two-sided test at false-alarm rate α over m comparisons (Bonferroni).
inline double z_threshold(double alpha, double m) {
  return mc::normal_quantile(1.0 - alpha / (2.0 * m));
}

}  // namespace ruleta::render::testing
