// Accel: agreement with brute-force double-precision intersection, and robustness of the
// self-intersection offset at scene scales 1e-2, 1 and 1e4 (spawned rays never re-hit the
// surface they leave, rays from inside a closed box never leak out, shadow rays between points
// of a box are never blocked by the box itself, grazing rays included). These are
// deterministic (fixed seeds) and exact: zero failures are required.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mc/rng.h"
#include "mc/warps.h"
#include "render/accel.h"
#include "render_test_util.h"

namespace ruleta::test {
namespace {

using render::Accel;
using render::Frame;

Vec2 u2(mc::RandomStream& r) { return {r.uniform(), r.uniform()}; }
Vec3 random_point(mc::RandomStream& r, double lo, double hi) {
  return {lo + (hi - lo) * r.uniform(), lo + (hi - lo) * r.uniform(), lo + (hi - lo) * r.uniform()};
}

TEST(Accel, AgreesWithBruteForce) {
  mc::RandomStream rng(11, 0);
  TriangleMeshShape mesh;
  const int n_tri = 300;
  for (int i = 0; i < n_tri; ++i) {
    const Vec3 c = random_point(rng, -1, 1);
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = c + random_point(rng, -0.3, 0.3);
      mesh.positions.insert(mesh.positions.end(), {float(p.x), float(p.y), float(p.z)});
      mesh.indices.push_back(static_cast<std::uint32_t>(3 * i + k));
    }
  }
  std::vector<SphereShape> spheres;
  for (int i = 0; i < 20; ++i)
    spheres.push_back({random_point(rng, -1, 1), 0.02 + 0.2 * rng.uniform()});
  Accel accel;
  const int mesh_id = accel.add_mesh(mesh);
  for (const auto& s : spheres) accel.add_sphere(s);
  accel.commit();
  EXPECT_EQ(mesh_id, 0);
  EXPECT_EQ(accel.geometry_count(), 21);

  int disagreements = 0, hits = 0, near_edge = 0;
  for (int k = 0; k < 100000; ++k) {
    Ray ray{random_point(rng, -1.5, 1.5), mc::square_to_uniform_sphere(u2(rng)), render::kInfinity};
    if (k % 3 == 0) ray.tmax = 0.5 + rng.uniform();
    // Brute force in double.
    double best = ray.tmax;
    int best_geom = -1, best_prim = -1;
    double min_bary = 1.0;
    for (int i = 0; i < n_tri; ++i) {
      const auto h = render::intersect(render::triangle(mesh, i), Ray{ray.o, ray.d, best});
      if (h) {
        best = h->t;
        best_geom = 0;
        best_prim = i;
        min_bary = std::min({h->b.x, h->b.y, 1.0 - h->b.x - h->b.y});
      }
    }
    for (int i = 0; i < 20; ++i) {
      const auto t = render::intersect(spheres[i], Ray{ray.o, ray.d, best});
      if (t) {
        best = *t;
        best_geom = 1 + i;
        best_prim = 0;
        min_bary = 1.0;
      }
    }
    const auto si = accel.intersect(ray);
    const bool occ = accel.occluded(ray);
    const bool ambiguous = best_geom == 0 && min_bary < 1e-5;  // float vs double at an edge
    if (ambiguous) ++near_edge;
    if (best_geom >= 0) ++hits;
    bool agree;
    if (best_geom < 0) {
      agree = !si && !occ;
    } else {
      agree = si && occ && si->geometry == best_geom && si->primitive == best_prim &&
              std::abs(si->t - best) <= 1e-5 * (1.0 + best);
      // Two surfaces at (almost) the same distance: either is right.
      if (!agree && si && std::abs(si->t - best) <= 1e-5 * (1.0 + best)) agree = true;
    }
    if (!agree && !ambiguous) ++disagreements;
    if (si) {
      EXPECT_NEAR(length(si->wo), 1.0, 1e-12);
      EXPECT_NEAR(length(si->ng), 1.0, 1e-12);
    }
  }
  EXPECT_EQ(disagreements, 0) << hits << " hits, " << near_edge << " near edges";
  EXPECT_GT(hits, 20000);
}

TEST(Accel, BoundsAndShapeAccess) {
  Accel accel;
  accel.add_sphere({{1, 1, 1}, 1.0});
  accel.add_mesh(one_triangle_mesh({-1, 0, 0}, {0, -1, 0}, {0, 0, -1}));
  accel.commit();
  EXPECT_NEAR(accel.bounds_center().x, 0.5, 1e-12);
  EXPECT_NEAR(accel.bounds_radius(), 0.5 * std::sqrt(27.0), 1e-12);
  EXPECT_EQ(accel.kind(0), render::GeometryKind::sphere);
  EXPECT_EQ(accel.sphere(0).radius, 1.0);
  EXPECT_EQ(accel.mesh(1).triangle_count(), 1u);
  EXPECT_THROW(accel.mesh(0), std::invalid_argument);
  EXPECT_THROW(accel.add_sphere({{0, 0, 0}, 1.0}), std::logic_error);
}

TEST(Accel, MaterialAndEmitterComeFromTheShape) {
  Accel accel;
  auto m = one_triangle_mesh({-1, -1, 0}, {1, -1, 0}, {0, 1, 0});
  const auto* fake_light = reinterpret_cast<const render::Light*>(&m);  // only compared
  m.emitters = {fake_light};
  accel.add_mesh(m);
  SphereShape s{{0, 0, 5}, 1.0};
  s.emitter = fake_light;
  accel.add_sphere(s);
  accel.commit();
  auto si = accel.intersect({{0, 0, -3}, {0, 0, 1}});
  ASSERT_TRUE(si);
  EXPECT_EQ(si->area_light, fake_light);
  EXPECT_EQ(si->geometry, 0);
  si = accel.intersect({{0, 0, 10}, {0, 0, -1}});
  ASSERT_TRUE(si);
  EXPECT_EQ(si->geometry, 1);
  EXPECT_EQ(si->area_light, fake_light);
  EXPECT_NEAR(si->t, 4.0, 1e-12);
}

class OffsetRobustness : public ::testing::TestWithParam<double> {};

// A flat quad far from the origin: hit it from random points above and below, then spawn rays
// in uniform directions over the whole sphere and in grazing directions: none may hit the quad
// (it is the only geometry).
TEST_P(OffsetRobustness, FlatQuadNeverReHit) {
  const double S = GetParam();
  const Vec3 c{0.37 * S, -0.61 * S, 0.23 * S};
  const Vec3 a{1.1 * S, 0.13 * S, 0.2 * S}, b{-0.07 * S, 0.9 * S, 0.31 * S};  // not axis aligned
  TriangleMeshShape quad;
  const Vec3 v[4] = {c - a - b, c + a - b, c + a + b, c - a + b};
  for (const Vec3& p : v)
    quad.positions.insert(quad.positions.end(), {float(p.x), float(p.y), float(p.z)});
  quad.indices = {0, 1, 2, 0, 2, 3};
  Accel accel;
  accel.add_mesh(quad);
  accel.commit();
  const Vec3 n = normalize(cross(a, b));
  mc::RandomStream rng(3, static_cast<std::uint64_t>(std::log10(S) + 10));
  int self_hits = 0, origins = 0;
  for (int k = 0; k < 60000; ++k) {
    // A random point of the quad, found by a ray from above or below.
    const Vec3 target = c + a * (1.8 * rng.uniform() - 0.9) + b * (1.8 * rng.uniform() - 0.9);
    const Vec3 from =
        target + n * ((rng.uniform() < 0.5 ? 1.0 : -1.0) * S) + a * (0.5 * rng.uniform());
    const auto si = accel.intersect({from, target - from, render::kInfinity});
    if (!si) continue;
    ++origins;
    const Frame f = Frame::from_normal(si->ng);
    for (int j = 0; j < 8; ++j) {
      Vec3 w;
      if (j < 4) {
        w = mc::square_to_uniform_sphere(u2(rng));
      } else {  // grazing: elevation ±1e-2 … ±1e-5 rad
        const double phi = 2 * render::kPi * rng.uniform();
        const double e = std::pow(10.0, -2.0 - (j - 4)) * (rng.uniform() < 0.5 ? 1 : -1);
        w = f.to_world(normalize(Vec3{std::cos(phi), std::sin(phi), e}));
      }
      if (accel.intersect(si->spawn_ray(w))) ++self_hits;
      if (accel.occluded(si->spawn_ray(w))) ++self_hits;
    }
  }
  EXPECT_GT(origins, 55000);
  EXPECT_EQ(self_hits, 0);
}

// A sphere: rays leaving outward never hit it; rays leaving inward hit its far side (not the
// point they left).
TEST_P(OffsetRobustness, SphereNeverReHit) {
  const double S = GetParam();
  const SphereShape s{{0.41 * S, -0.77 * S, 0.19 * S}, 0.6 * S};
  Accel accel;
  accel.add_sphere(s);
  accel.commit();
  mc::RandomStream rng(4, static_cast<std::uint64_t>(std::log10(S) + 10));
  int failures = 0;
  for (int k = 0; k < 60000; ++k) {
    const Vec3 dir = mc::square_to_uniform_sphere(u2(rng));
    const bool from_inside = rng.uniform() < 0.5;
    const Vec3 from =
        from_inside ? s.center + random_point(rng, -0.3, 0.3) * S : s.center - dir * (3.0 * S);
    const auto si = accel.intersect({from, dir, render::kInfinity});
    if (!si) continue;
    const Vec3 outward = normalize(si->p - s.center);
    const Frame f = Frame::from_normal(outward);
    for (int j = 0; j < 6; ++j) {
      Vec3 local = j < 3 ? mc::square_to_uniform_sphere(u2(rng)) : Vec3{};
      if (j >= 3) {
        const double phi = 2 * render::kPi * rng.uniform();
        const double e = std::pow(10.0, -2.0 - 1.5 * (j - 3)) * (rng.uniform() < 0.5 ? 1 : -1);
        local = normalize(Vec3{std::cos(phi), std::sin(phi), e});
      }
      const Vec3 w = f.to_world(local);
      const auto h = accel.intersect(si->spawn_ray(w));
      const bool occ = accel.occluded(si->spawn_ray(w));
      if (local.z > 0.0) {
        if (h || occ) ++failures;  // outward: nothing to hit
      } else {
        // Inward: the far side, at chord length 2r√(cos²θ + 2δ/r) from an origin δ = offset
        // below the surface — never a point next to the one it left.
        const double chord =
            2.0 * s.radius * std::sqrt(local.z * local.z + 2.0 * si->offset / s.radius);
        if (!h || !occ || length(h->p - si->p) < 1000.0 * si->offset || h->t > 2.0 * chord)
          ++failures;
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

// The inside of a closed box (12 triangles): rays from its walls always hit another wall (never
// leak out, never hit their own wall), shadow rays between two wall points (same wall, adjacent
// walls near their edge, opposite walls) are never blocked, and shadow rays from a wall point to
// a point outside the box are always blocked.
TEST_P(OffsetRobustness, ClosedBoxNeverLeaks) {
  const double S = GetParam();
  const Vec3 lo{-0.3 * S, 0.2 * S, -0.9 * S}, hi{0.8 * S, 1.1 * S, 0.35 * S};
  TriangleMeshShape box;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p{(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    box.positions.insert(box.positions.end(), {float(p.x), float(p.y), float(p.z)});
  }
  box.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  Accel accel;
  accel.add_mesh(box);
  accel.commit();
  const Vec3 center = (lo + hi) * 0.5;
  mc::RandomStream rng(5, static_cast<std::uint64_t>(std::log10(S) + 10));
  auto wall_point = [&](bool near_edge) {
    // From near the center toward a random direction (or toward an edge), the wall hit.
    Vec3 dir = mc::square_to_uniform_sphere(u2(rng));
    if (near_edge) {
      const Vec3 edge{rng.uniform() < 0.5 ? lo.x : hi.x,
                      center.y + (hi.y - lo.y) * (rng.uniform() - 0.5),
                      rng.uniform() < 0.5 ? lo.z : hi.z};
      dir = normalize(edge + mc::square_to_uniform_sphere(u2(rng)) * (1e-4 * S) - center);
    }
    return accel.intersect({center + random_point(rng, -0.1, 0.1) * S, dir, render::kInfinity});
  };
  int leaks = 0, own_wall = 0, blocked = 0, unblocked = 0, points = 0;
  for (int k = 0; k < 40000; ++k) {
    const auto p1 = wall_point(k % 4 == 0);
    const auto p2 = wall_point(k % 4 == 1);
    if (!p1 || !p2) {
      ++leaks;
      continue;
    }
    ++points;
    // Bounce rays: cosine-weighted about the inward normal, plus a grazing one.
    const Vec3 inward = render::face_forward(p1->ng, center - p1->p);
    const Frame f = Frame::from_normal(inward);
    for (int j = 0; j < 3; ++j) {
      Vec3 local = mc::square_to_cosine_hemisphere(u2(rng));
      if (j == 2) local = normalize(Vec3{local.x, local.y, 1e-4});
      const auto h = accel.intersect(p1->spawn_ray(f.to_world(local)));
      if (!h)
        ++leaks;
      else if (std::abs(dot(h->p - p1->p, inward)) < 1e-7 * S)
        ++own_wall;
    }
    // Shadow ray p1 → p2 (p2 offset toward p1, as a light sample is).
    const Vec3 target = p2->offset_origin(p1->p - p2->p);
    if (accel.occluded(p1->spawn_ray_to(target))) ++blocked;
    // Same wall: a second point on p1's wall.
    const Vec3 along = normalize(cross(inward, Vec3{0.3, 0.5, 0.7}));
    const auto q = accel.intersect(
        {p1->p + inward * (0.01 * S) + along * (0.05 * S), -inward, render::kInfinity});
    if (q && std::abs(dot(q->p - p1->p, inward)) < 1e-6 * S) {
      if (accel.occluded(p1->spawn_ray_to(q->offset_origin(p1->p - q->p)))) ++blocked;
    }
    // A point outside the box in front of p1's wall: the segment crosses another wall.
    Vec3 outside = center + mc::square_to_uniform_sphere(u2(rng)) * (2.0 * S);
    if (dot(outside - p1->p, inward) < 0.0)
      outside = outside - inward * (2.0 * dot(outside - p1->p, inward));
    if (!accel.occluded(p1->spawn_ray_to(outside))) ++unblocked;
  }
  EXPECT_GT(points, 39000);
  EXPECT_EQ(leaks, 0);
  EXPECT_EQ(own_wall, 0);
  EXPECT_EQ(blocked, 0);
  EXPECT_EQ(unblocked, 0);
}

INSTANTIATE_TEST_SUITE_P(Scales, OffsetRobustness, ::testing::Values(1e-2, 1.0, 1e4),
                         [](const auto& info) {
                           return info.param < 0.1  ? std::string("centi")
                                  : info.param > 10 ? std::string("tenthousand")
                                                    : std::string("unit");
                         });

}  // namespace
}  // namespace ruleta::test
