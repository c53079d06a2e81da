// Loop subdivision (pbrt-v4 `loopsubdiv`): the counts after k levels (F_k = 4ᵏ F,
// E_k = 2ᵏ E + 3F(4ᵏ − 2ᵏ)/2, V_k = V + Σ_{j<k} E_j), closed meshes stay closed and consistently
// oriented (every edge in two triangles, once each way), the limit positions of a regular
// (valence-6) torus against Loop's closed-form mask ½ v + (1/12) Σ v_i, limit points that do not
// move with further levels, a planar grid that stays planar, the normals' side, and the scene
// route (a subdivided emitter is one light per triangle; bad parameters are located errors).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "mc/warps.h"
#include "render/shapes/loop_subdivision.h"
#include "render/shapes/shape_test_util.h"

namespace ruleta::test {
namespace {

using render::kPi;
using render::LoopSurface;

struct Mesh {
  std::vector<Vec3> p;
  std::vector<std::uint32_t> idx;
};

// Counter-clockwise seen from outside: normals cross(p1 − p0, p2 − p0) point outward.
Mesh tetrahedron() {
  return {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2}};
}

Mesh cube() {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.p.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  // Quads counter-clockwise from outside, split along a diagonal.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads)
    for (int k : {q[0], q[1], q[2], q[0], q[2], q[3]}) m.idx.push_back(std::uint32_t(k));
  return m;
}

// An m × n torus grid, every vertex of valence 6; z perturbed so it is not a surface of
// revolution.
Mesh torus(int m, int n) {
  Mesh t;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      const double a = 2 * kPi * i / m, b = 2 * kPi * j / n;
      const double r = 2.0 + 0.7 * std::cos(b);
      t.p.push_back({r * std::cos(a), r * std::sin(a), 0.7 * std::sin(b) + 0.1 * std::sin(3 * a)});
    }
  auto id = [&](int i, int j) { return std::uint32_t(((i + m) % m) * n + (j + n) % n); };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      const auto a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      t.idx.insert(t.idx.end(), {a, b, c, a, c, d});
    }
  return t;
}

// Directed edge counts: a closed, consistently oriented mesh has each undirected edge once in
// each direction.
void expect_closed_and_oriented(const std::vector<std::uint32_t>& idx, std::size_t expected_edges) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t t = 0; t < idx.size(); t += 3)
    for (int k = 0; k < 3; ++k) ++directed[{idx[t + k], idx[t + (k + 1) % 3]}];
  std::size_t undirected = 0;
  for (const auto& [e, count] : directed) {
    ASSERT_EQ(count, 1) << "edge " << e.first << "-" << e.second << " twice in one direction";
    ASSERT_EQ(directed.count({e.second, e.first}), 1u)
        << "edge " << e.first << "-" << e.second << " has one triangle";
    undirected += e.first < e.second;
  }
  EXPECT_EQ(undirected, expected_edges);
}

TEST(LoopSubdivision, CountsAndClosedness) {
  for (const auto& [mesh, V, E, F] : {std::tuple{tetrahedron(), 4, 6, 4}, {cube(), 8, 18, 12}}) {
    std::size_t vk = V;
    for (int k = 0; k <= 4; ++k) {
      const LoopSurface s = render::loop_subdivide(mesh.p, mesh.idx, k);
      const std::size_t f = std::size_t(F) << (2 * k);
      const std::size_t e = (std::size_t(E) << k) + 3 * F * ((1u << (2 * k)) - (1u << k)) / 2;
      EXPECT_EQ(s.indices.size(), 3 * f) << "level " << k;
      EXPECT_EQ(s.positions.size(), vk) << "level " << k;
      EXPECT_EQ(s.normals.size(), vk);
      expect_closed_and_oriented(s.indices, e);
      vk += e;  // every edge gets one vertex at the next level
      EXPECT_EQ(vk - s.positions.size(), e);
    }
  }
}

// Levels 0 on a regular torus: the limit mask ½ v + (1/12) Σ v_i (γ = 1/(6 + 3/(8·(1/16))) = 1/12).
TEST(LoopSubdivision, RegularLimitMatchesClosedFormMask) {
  const int m = 8, n = 6;
  const Mesh t = torus(m, n);
  const LoopSurface s = render::loop_subdivide(t.p, t.idx, 0);
  ASSERT_EQ(s.positions.size(), t.p.size());
  auto at = [&](int i, int j) { return t.p[((i + m) % m) * n + (j + n) % n]; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 ring = at(i + 1, j) + at(i - 1, j) + at(i, j + 1) + at(i, j - 1) +
                        at(i + 1, j + 1) + at(i - 1, j - 1);
      const Vec3 expected = at(i, j) * 0.5 + ring * (1.0 / 12.0);
      EXPECT_LT(length(s.positions[i * n + j] - expected), 1e-14) << i << "," << j;
    }
}

// The limit point of an input vertex is where further subdivision converges: the same at
// every level (the first V vertices of every level are the input's), on closed meshes of
// valences 3 to 6.
TEST(LoopSubdivision, LimitPointsDoNotMoveWithLevels) {
  for (const Mesh& mesh : {tetrahedron(), cube(), torus(6, 5)}) {
    const LoopSurface s0 = render::loop_subdivide(mesh.p, mesh.idx, 0);
    for (int k = 1; k <= 3; ++k) {
      const LoopSurface sk = render::loop_subdivide(mesh.p, mesh.idx, k);
      for (std::size_t v = 0; v < mesh.p.size(); ++v)
        EXPECT_LT(length(sk.positions[v] - s0.positions[v]), 1e-12)
            << "vertex " << v << " level " << k;
    }
  }
}

// Normals of a CCW-outward closed convex mesh all point to one side, against the winding (as
// pbrt-v4's one-ring order makes them), and the tetrahedron's limit surface shrinks toward its
// centre.
TEST(LoopSubdivision, NormalsSideAndShrinkage) {
  for (const Mesh& mesh : {tetrahedron(), cube()}) {
    const LoopSurface s = render::loop_subdivide(mesh.p, mesh.idx, 3);
    for (std::size_t v = 0; v < s.positions.size(); ++v) {
      const double c = dot(normalize(s.normals[v]), normalize(s.positions[v]));
      EXPECT_LT(c, -0.5) << "vertex " << v;
      EXPECT_LT(length(s.positions[v]), std::sqrt(3.0));
    }
  }
}

TEST(LoopSubdivision, PlanarGridStaysPlanar) {
  Mesh g;
  const int n = 5;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g.p.push_back({double(i) + 0.1 * j, double(j), 0.0});
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const auto a = std::uint32_t(i * n + j), b = a + n, c = a + n + 1, d = a + 1;
      g.idx.insert(g.idx.end(), {a, b, c, a, c, d});
    }
  const LoopSurface s = render::loop_subdivide(g.p, g.idx, 2);
  for (std::size_t v = 0; v < s.positions.size(); ++v) {
    EXPECT_EQ(s.positions[v].z, 0.0);
    const Vec3 nn = normalize(s.normals[v]);
    EXPECT_NEAR(std::abs(nn.z), 1.0, 1e-12) << "vertex " << v;
    EXPECT_GE(s.positions[v].y, -1e-12);  // the boundary stays inside the grid
  }
}

TEST(LoopSubdivision, BadTopologyThrows) {
  const Mesh t = tetrahedron();
  EXPECT_THROW(render::loop_subdivide(t.p, {0, 1}, 1), std::invalid_argument);
  EXPECT_THROW(render::loop_subdivide(t.p, {0, 1, 4}, 1), std::invalid_argument);
  EXPECT_THROW(render::loop_subdivide(t.p, {0, 1, 1}, 1), std::invalid_argument);
  EXPECT_THROW(render::loop_subdivide(t.p, {0, 1, 2, 0, 1, 3}, 1), std::invalid_argument);
  EXPECT_THROW(render::loop_subdivide(t.p, {0, 1, 2, 1, 0, 3, 0, 1, 3}, 1), std::invalid_argument);
  EXPECT_THROW(render::loop_subdivide(t.p, t.idx, -1), std::invalid_argument);
  // An unused vertex is dropped.
  std::vector<Vec3> extra = t.p;
  extra.push_back({5, 5, 5});
  EXPECT_EQ(render::loop_subdivide(extra, t.idx, 0).positions.size(), 4u);
}

const std::string kHeader =
    "LookAt 0 0 6  0 0 0  0 1 0\n"
    "Camera \"perspective\" \"float fov\" [ 30 ]\n"
    "Film \"rgb\" \"integer xresolution\" [ 8 ] \"integer yresolution\" [ 8 ]\n"
    "WorldBegin\n";
const std::string kTetra =
    "\"point3 P\" [ 1 1 1  1 -1 -1  -1 1 -1  -1 -1 1 ]\n"
    "  \"integer indices\" [ 0 1 2  0 3 1  0 2 3  1 3 2 ]\n";

TEST(LoopSubdivision, SceneRoute) {
  const auto b = build_collecting(kHeader + "AttributeBegin\nAreaLightSource \"diffuse\"\n" +
                                  "Shape \"loopsubdiv\" \"integer levels\" [ 2 ] \"string scheme\" "
                                  "\"loop\"\n  " +
                                  kTetra + "AttributeEnd\n");
  EXPECT_TRUE(b.unsupported.empty()) << b.unsupported.front();
  ASSERT_EQ(b.scene->accel.geometry_count(), 1);
  const auto& mesh = b.scene->accel.mesh(0);
  EXPECT_EQ(mesh.triangle_count(), 64u);
  EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
  EXPECT_EQ(b.scene->lights.size(), 64u);
  // The default of 3 levels.
  const auto d = build_collecting(kHeader + "Shape \"loopsubdiv\" " + kTetra);
  EXPECT_EQ(d.scene->accel.mesh(0).triangle_count(), 256u);
  // Watertight: every ray from the centre (inside the closed surface) meets it.
  mc::RandomStream rng(21, 0);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 w = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    ASSERT_TRUE(d.scene->intersect({{0.01, -0.02, 0.03}, w, render::kInfinity})) << "ray " << i;
  }
  // A ray from outside meets the surface; the hit's normal follows the limit normals.
  const auto si = d.scene->intersect({{0, 0, 6}, {0, 0, -1}, render::kInfinity});
  ASSERT_TRUE(si);
  EXPECT_LT(si->ng.z, 0.0);
  EXPECT_GT(dot(si->ng, si->ns), 0.0);
}

// ReverseOrientation turns the shading normals around (pbrt-v4's TriangleMesh), and the
// geometric normal follows them: for loopsubdiv and for a trianglemesh with "N".
TEST(LoopSubdivision, ReverseOrientationTurnsTheNormals) {
  const render::Ray down{{0.1, 0.2, 6}, {0, 0, -1}, render::kInfinity};
  const auto plain = build_collecting(kHeader + "Shape \"loopsubdiv\" " + kTetra);
  const auto reversed =
      build_collecting(kHeader + "ReverseOrientation\nShape \"loopsubdiv\" " + kTetra);
  const auto a = plain.scene->intersect(down), b = reversed.scene->intersect(down);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(length(a->p - b->p), 0.0, 1e-12);
  EXPECT_NEAR(length(a->ng + b->ng), 0.0, 1e-12);
  EXPECT_NEAR(length(a->ns + b->ns), 0.0, 1e-6);
  const std::string tri =
      "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n"
      "  \"normal N\" [ 0 0 1  0 0 1  0 0 1 ]\n";
  const auto t0 = build_collecting(kHeader + tri),
             t1 = build_collecting(kHeader + "ReverseOrientation\n" + tri);
  EXPECT_NEAR(t0.scene->intersect(down)->ng.z, 1.0, 1e-12);
  EXPECT_NEAR(t1.scene->intersect(down)->ng.z, -1.0, 1e-12);
  EXPECT_NEAR(t1.scene->intersect(down)->ns.z, -1.0, 1e-6);
}

TEST(LoopSubdivision, BadParametersAreLocatedErrors) {
  EXPECT_EQ(
      located_build_error(kHeader + "Shape \"loopsubdiv\" \"integer levels\" [ -1 ] " + kTetra),
      "5:20 loopsubdiv: 'levels' must lie in [0, 10], got -1");
  EXPECT_EQ(
      located_build_error(kHeader + "Shape \"loopsubdiv\" \"point3 P\" [ 0 0 0  1 0 0  0 1 0 ]\n"
                                    "  \"integer indices\" [ 0 1 3 ]\n"),
      "6:3 loopsubdiv: index 3 out of range (3 vertices)");
  EXPECT_EQ(
      located_build_error(kHeader + "Shape \"loopsubdiv\" \"point3 P\" [ 0 0 0  1 0 0  0 1 0 ]\n"
                                    "  \"integer indices\" [ 0 1 2 0 ]\n"),
      "6:3 loopsubdiv: the index count 4 is not a multiple of 3");
  EXPECT_EQ(located_build_error(kHeader +
                                "Shape \"loopsubdiv\" \"point3 P\" [ 0 0 0  1 0 0  0 1 0  1 1 0 ]\n"
                                "  \"integer indices\" [ 0 1 2  1 2 3 ]\n"),
            "6:3 loopsubdiv: triangles 0 and 1 share an edge in the same direction (inconsistent "
            "orientation)");
  EXPECT_EQ(located_build_error(kHeader + "Shape \"loopsubdiv\" \"integer indices\" [ 0 1 2 ]\n"),
            "5:1 loopsubdiv: vertex positions \"P\" are missing");
}

}  // namespace
}  // namespace ruleta::test
