// Helpers of the analytic-shape and subdivision tests: object frames from a transform, scenes
// built with their findings collected, located parse errors, and the Monte Carlo estimate of
// what an area light delivers at a point through sample_li.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/parser.h"
#include "mc/rng.h"
#include "render/light.h"
#include "render/render_scene_util.h"
#include "render/scene.h"
#include "render/scene_builder.h"
#include "render/shapes/analytic_shape.h"

namespace ruleta::test {

using render::ObjectFrame;
using render::Transform;
using render::Vec2;
using render::Vec3;

// The inverse of an invertible affine transform (adjugate over determinant).
inline Transform inverse(const Transform& t) {
  const auto& m = t.m;
  const double det = t.determinant();
  Transform r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      r.m[i][j] = (m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]) / det;
    }
  for (int i = 0; i < 3; ++i)
    r.m[i][3] = -(r.m[i][0] * m[0][3] + r.m[i][1] * m[1][3] + r.m[i][2] * m[2][3]);
  return r;
}

// x ↦ s R x + c with R a rotation by `angle` about the unit `axis` (Rodrigues).
inline Transform similarity(double s, Vec3 axis, double angle, Vec3 c) {
  const double co = std::cos(angle), si = std::sin(angle);
  const double a[3] = {axis.x, axis.y, axis.z};
  Transform t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double r = (i == j ? co : 0.0) + (1.0 - co) * a[i] * a[j];
      if (i != j) {
        const int k = 3 - i - j;
        const double sign = ((i + 1) % 3 == j) ? -1.0 : 1.0;
        r += sign * si * a[k];
      }
      t.m[i][j] = s * r;
    }
  t.m[0][3] = c.x;
  t.m[1][3] = c.y;
  t.m[2][3] = c.z;
  return t;
}

inline ObjectFrame frame_of(const Transform& to_world, bool reverse = false) {
  return {to_world, inverse(to_world), reverse != (to_world.determinant() < 0.0)};
}

// A scene built from text, with every note and unsupported finding collected.
struct BuiltScene {
  std::unique_ptr<render::Scene> scene;
  std::vector<std::string> notes, unsupported;
};
inline BuiltScene build_collecting(const std::string& text) {
  BuiltScene b;
  render::BuildOptions o;
  o.diag = io::Diagnostics(
      [&](const io::SourceLocation& l, const std::string& m) {
        b.notes.push_back(std::to_string(l.line) + ":" + std::to_string(l.column) + " " + m);
      },
      [&](const io::SourceLocation& l, const std::string& m) {
        b.unsupported.push_back(std::to_string(l.line) + ":" + std::to_string(l.column) + " " + m);
      });
  b.scene = render::build_scene(io::parse_pbrt_string(text, "test.pbrt", "."), o);
  return b;
}

// A scene of one emitting shape that fills the camera's view: it builds with no unsupported
// finding, has one light, and every pixel of an 8 × 8 path-traced render is L.
inline void expect_single_light_renders_as(const std::string& text, double L) {
  const BuiltScene b = build_collecting(text);
  EXPECT_TRUE(b.unsupported.empty()) << b.unsupported.front();
  ASSERT_EQ(b.scene->lights.size(), 1u);
  const auto r = render_scene(*b.scene, "path", 4, {}, 1, 1);
  EXPECT_NEAR(region_mean(*r.film, 0, 0, 8, 8).mean, L, 1e-9);
}

// The ParseError building `text` raises, as "line:column message" ("" when it builds).
inline std::string located_build_error(const std::string& text) {
  try {
    build_collecting(text);
  } catch (const io::ParseError& e) {
    return std::to_string(e.location().line) + ":" + std::to_string(e.location().column) + " " +
           e.message();
  }
  return "";
}

// Mean and standard error of L cos θ_ref / p_ω over n light samples at a reference point with
// normal n_ref (irradiance; with n_ref = 0 the weight cos θ_ref is 1 and the estimate is
// ∫ L dω).
struct Estimate {
  double mean = 0.0, standard_error = 0.0;
};
inline Estimate light_estimate(const render::Light& light, Vec3 ref, Vec3 n_ref, int n,
                               std::uint64_t seed) {
  mc::RandomStream rng(seed, 0);
  double s = 0.0, s2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto ls = light.sample_li({ref, n_ref, n_ref}, {rng.uniform(), rng.uniform()});
    double f = 0.0;
    if (ls && ls->pdf_solid_angle > 0.0) {
      const double c = length_squared(n_ref) > 0.0 ? std::max(0.0, dot(ls->wi, n_ref)) : 1.0;
      f = ls->radiance.g * c / ls->pdf_solid_angle;
    }
    s += f;
    s2 += f * f;
  }
  const double mean = s / n;
  return {mean, std::sqrt(std::max(0.0, s2 / n - mean * mean) / (n - 1.0))};
}

// The means of the cell × cell pixel regions of a w × h film, row by row (the integrator
// agreement tests compare them), and a region's name for their failure messages.
inline std::vector<RegionMean> cell_means(const render::Film& film, int w, int h, int cell = 4) {
  std::vector<RegionMean> means;
  for (int y = 0; y < h; y += cell)
    for (int x = 0; x < w; x += cell) means.push_back(region_mean(film, x, y, x + cell, y + cell));
  return means;
}
inline std::string cell_name(std::size_t k, int columns) {
  return "region " + std::to_string(k % columns) + "," + std::to_string(k / columns);
}

// The camera of the integrator agreement scenes (16 × 12 pixels, looking down at the origin
// from (0, −7, 3), z up), up to WorldBegin.
inline constexpr const char* kAgreementCamera =
    "LookAt 0 -7 3  0 0 0.6  0 0 1\n"
    "Camera \"perspective\" \"float fov\" [ 40 ]\n"
    "Film \"rgb\" \"integer xresolution\" [ 16 ] \"integer yresolution\" [ 12 ]\n"
    "WorldBegin\n";

// One render of the integrator agreement tests: its name, the integrator, its strategy, spp.
struct IntegratorVariant {
  std::string name, integrator;
  render::Strategy strategy = render::Strategy::mis;
  int spp = 128;
};

// The 4 × 4-pixel region means of each variant's render of the w × h `scene` at `maxdepth`
// (seeds first_seed, first_seed + 1, …), and the variants' names: what expect_regions_agree takes.
inline std::vector<std::vector<RegionMean>> variant_cell_means(
    const render::Scene& scene, const std::vector<IntegratorVariant>& variants, int maxdepth,
    std::uint64_t first_seed, int w, int h, std::vector<std::string>& names) {
  std::vector<std::vector<RegionMean>> regions;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    render::IntegratorSettings s;
    s.maxdepth = maxdepth;
    s.strategy = variants[v].strategy;
    const auto r =
        render_scene(scene, variants[v].integrator, variants[v].spp, s, first_seed + v, 0);
    regions.push_back(cell_means(*r.film, w, h));
    names.push_back(variants[v].name);
  }
  return regions;
}

// |z| below this is a two-sided test at α = 1.2e-7 (≤ 1e-6 per test with a few per case).
inline constexpr double kZThreshold = 5.3;

}  // namespace ruleta::test
