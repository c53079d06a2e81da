// Warps: for each triple, a chi-square goodness-of-fit test of square_to_X against X_pdf (which
// also checks that the pdf integrates to 1 and that no sample leaves the support), an inversion
// round trip, and edge cases (u = 0, u → 1, tiny cones). Each chi-square test case has a
// false-alarm rate ≤ 1e−6 (Šidák-corrected over its sub-tests, see support/chi_square.h).
#include "mc/warps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "mc/rng.h"
#include "support/chi_square.h"

namespace ruleta::mc {
namespace {

using test::chi_square_test;
using test::ChiSquareOptions;
using test::DiskDomain;
using test::SphereDomain;
using test::SquareDomain;
using test::TriangleDomain;

void expect_pass(const test::ChiSquareResult& r) {
  EXPECT_TRUE(r.passed()) << r.report();
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-6) << r.report();
}

ChiSquareOptions subtests(double m, std::uint64_t seed = 1) {
  ChiSquareOptions o;
  o.subtests = m;
  o.seed = seed;
  return o;
}

// Values of u that stress the maps: both ends of [0,1), the centre, tiny values.
const std::vector<double> edge_values = {0.0, 0x1p-53, 0x1p-32,       1e-300,           0.25,
                                         0.5, 0.75,    1.0 - 0x1p-32, one_minus_epsilon};

// Distance on the circle of circumference 1 (for the azimuth coordinate).
double periodic_distance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

// ---- Uniform disk ----------------------------------------------------------------------------

// The warps' own sine and cosine (no range reduction: their angles come from a uniform number)
// against glibc's in long double, over the whole range each is used on — |θ| ≤ π/4 for
// sincos_quarter, a full turn for sincos_turn: within 3e-16 absolute (≈ 2 ulp at 1), and exact
// at the quarter turns.
TEST(WarpSinCos, MatchesTheLibraryWithinTwoUlp) {
  RandomStream rng(11, 0);
  double worst_q = 0.0, worst_t = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double t = (2.0 * rng.uniform() - 1.0) * (std::numbers::pi / 4.0);
    double s, c;
    warp_detail::sincos_quarter(t, s, c);
    // References in long double: 2πv rounded to double alone is off by up to 7e-16 near 2π.
    const long double tl = t;
    worst_q =
        std::max({worst_q, double(std::abs(s - std::sin(tl))), double(std::abs(c - std::cos(tl)))});
    const double v = k == 0 ? 0.0 : (k == 1 ? one_minus_epsilon : rng.uniform());
    warp_detail::sincos_turn(v, s, c);
    const long double phi = 2.0L * std::numbers::pi_v<long double> * v;
    worst_t = std::max(
        {worst_t, double(std::abs(s - std::sin(phi))), double(std::abs(c - std::cos(phi)))});
  }
  EXPECT_LT(worst_q, 3e-16);
  EXPECT_LT(worst_t, 3e-16);
  for (int q = 0; q <= 4; ++q) {
    double s, c;
    warp_detail::sincos_turn(0.25 * q, s, c);
    const double es[] = {0, 1, 0, -1, 0}, ec[] = {1, 0, -1, 0, 1};
    EXPECT_EQ(s, es[q]) << q;
    EXPECT_EQ(c, ec[q]) << q;
  }
}

TEST(WarpUniformDisk, ChiSquare) {
  auto sample = [](Vec2 u) { return square_to_uniform_disk_concentric(u); };
  auto pdf = [](Vec2 p) { return uniform_disk_pdf_area(p); };
  // In (r², φ) cells (equal-area, the rim is a grid line) and in the square [-1,1]², whose
  // cells the rim cuts (exercises the quadrature at the pdf's jump).
  expect_pass(chi_square_test(DiskDomain(16, 32), sample, pdf, subtests(2, 1)));
  expect_pass(chi_square_test(SquareDomain({-1, -1}, {1, 1}, 24, 24), sample, pdf, subtests(2, 2)));
}

TEST(WarpUniformDisk, InversionRoundTrip) {
  RandomStream rng(7, 0);
  for (int k = 0; k < 100000; ++k) {
    const Vec2 u{rng.uniform53(), rng.uniform53()};
    const Vec2 back = invert_uniform_disk_concentric(square_to_uniform_disk_concentric(u));
    ASSERT_NEAR(back.x, u.x, 1e-12) << u.x << " " << u.y;
    ASSERT_NEAR(back.y, u.y, 1e-12) << u.x << " " << u.y;
  }
  // The diagonals separate the wedges: both sides must agree there.
  for (double t : {0.1, 0.3, 0.7, 0.9}) {
    const Vec2 u{t, t}, back = invert_uniform_disk_concentric(square_to_uniform_disk_concentric(u));
    EXPECT_NEAR(back.x, t, 1e-14);
    EXPECT_NEAR(back.y, t, 1e-14);
  }
  const Vec2 centre = invert_uniform_disk_concentric({0.0, 0.0});
  EXPECT_EQ(centre.x, 0.5);
  EXPECT_EQ(centre.y, 0.5);
}

TEST(WarpUniformDisk, EdgeValues) {
  for (double a : edge_values)
    for (double b : edge_values) {
      const Vec2 p = square_to_uniform_disk_concentric({a, b});
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << a << " " << b;
      EXPECT_LE(length_squared(p), 1.0 + 1e-15) << a << " " << b;
      const Vec2 u = invert_uniform_disk_concentric(p);
      EXPECT_TRUE(u.x >= 0.0 && u.x < 1.0 && u.y >= 0.0 && u.y < 1.0);
    }
  EXPECT_DOUBLE_EQ(uniform_disk_pdf_area({0.3, 0.4}), std::numbers::inv_pi);
  EXPECT_EQ(uniform_disk_pdf_area({0.8, 0.8}), 0.0);
}

// ---- Cosine-weighted hemisphere --------------------------------------------------------------

// Both maps onto the cosine-weighted hemisphere: Malley's method on the concentric disk, and
// the polar one the diffuse BSDF uses.
struct CosineMap {
  const char* name;
  Vec3 (*sample)(Vec2);
  Vec2 (*invert)(Vec3);
};
class WarpCosineHemisphere : public ::testing::TestWithParam<CosineMap> {};

TEST_P(WarpCosineHemisphere, ChiSquare) {
  const auto sample = GetParam().sample;
  auto pdf = [](Vec3 w) { return cosine_hemisphere_pdf_solid_angle(w); };
  // On the whole sphere: nothing may land below the horizon, where the pdf is 0.
  expect_pass(chi_square_test(SphereDomain(20, 40), sample, pdf, subtests(2, 1)));
  expect_pass(chi_square_test(SphereDomain(16, 32, 0.0, 1.0), sample, pdf, subtests(2, 2)));
}

TEST_P(WarpCosineHemisphere, InversionRoundTrip) {
  RandomStream rng(8, 0);
  for (int k = 0; k < 100000; ++k) {
    const Vec2 u{rng.uniform53(), rng.uniform53()};
    const Vec2 back = GetParam().invert(GetParam().sample(u));
    ASSERT_NEAR(back.x, u.x, 1e-12);
    ASSERT_NEAR(back.y, u.y, 1e-12);
  }
}

TEST_P(WarpCosineHemisphere, EdgeValuesHavePositivePdf) {
  for (double a : edge_values)
    for (double b : edge_values) {
      const Vec3 w = GetParam().sample({a, b});
      ASSERT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z));
      EXPECT_NEAR(length(w), 1.0, 1e-15) << a << " " << b;
      EXPECT_GT(cosine_hemisphere_pdf_solid_angle(w), 0.0) << a << " " << b;  // even on the rim
    }
  EXPECT_EQ(cosine_hemisphere_pdf_solid_angle({0.0, 0.0, -1.0}), 0.0);
  EXPECT_DOUBLE_EQ(cosine_hemisphere_pdf_solid_angle({0.0, 0.0, 1.0}), std::numbers::inv_pi);
}

INSTANTIATE_TEST_SUITE_P(Maps, WarpCosineHemisphere,
                         ::testing::Values(CosineMap{"concentric", square_to_cosine_hemisphere,
                                                     invert_cosine_hemisphere},
                                           CosineMap{"polar", square_to_cosine_hemisphere_polar,
                                                     invert_cosine_hemisphere_polar}),
                         [](const auto& info) { return std::string(info.param.name); });

// ---- Uniform hemisphere and sphere ------------------------------------------------------------

TEST(WarpUniformHemisphere, ChiSquare) {
  expect_pass(chi_square_test(
      SphereDomain(20, 40), [](Vec2 u) { return square_to_uniform_hemisphere(u); },
      [](Vec3 w) { return uniform_hemisphere_pdf_solid_angle(w); }));
}

TEST(WarpUniformSphere, ChiSquare) {
  expect_pass(chi_square_test(
      SphereDomain(20, 40), [](Vec2 u) { return square_to_uniform_sphere(u); },
      [](Vec3 w) { return uniform_sphere_pdf_solid_angle(w); }));
}

TEST(WarpUniformHemisphereAndSphere, InversionRoundTrip) {
  RandomStream rng(9, 0);
  for (int k = 0; k < 100000; ++k) {
    const Vec2 u{rng.uniform53(), rng.uniform53()};
    // Near the poles the azimuth is ill-conditioned (error ~ ε / sinθ); skip u.x within 1e-6.
    if (u.x < 1e-6 || u.x > 1.0 - 1e-6) continue;
    const Vec2 h = invert_uniform_hemisphere(square_to_uniform_hemisphere(u));
    ASSERT_NEAR(h.x, u.x, 1e-12);
    ASSERT_LT(periodic_distance(h.y, u.y), 1e-9);
    const Vec2 s = invert_uniform_sphere(square_to_uniform_sphere(u));
    ASSERT_NEAR(s.x, u.x, 1e-12);
    ASSERT_LT(periodic_distance(s.y, u.y), 1e-9);
  }
}

TEST(WarpUniformHemisphereAndSphere, EdgeValues) {
  for (double a : edge_values)
    for (double b : edge_values) {
      for (const Vec3 w :
           {square_to_uniform_hemisphere({a, b}), square_to_uniform_sphere({a, b})}) {
        ASSERT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z));
        EXPECT_NEAR(length(w), 1.0, 1e-15) << a << " " << b;
      }
      EXPECT_GE(square_to_uniform_hemisphere({a, b}).z, 0.0);
      const Vec2 u = invert_uniform_sphere(square_to_uniform_sphere({a, b}));
      EXPECT_TRUE(u.x >= 0.0 && u.x < 1.0 && u.y >= 0.0 && u.y < 1.0);
    }
  EXPECT_EQ(uniform_hemisphere_pdf_solid_angle({0.0, 0.6, -0.8}), 0.0);
  EXPECT_DOUBLE_EQ(uniform_sphere_pdf_solid_angle({0.0, 0.6, -0.8}), 0.25 * std::numbers::inv_pi);
}

// ---- Uniform cone ------------------------------------------------------------------------------

TEST(WarpUniformCone, ChiSquare) {
  // A wide cone on the whole sphere (its rim cuts through cells; nothing may land outside),
  // one wider than a hemisphere, and narrow ones resolved on their own cap.
  struct Case {
    double cos_max;
    SphereDomain domain;
  };
  const std::vector<Case> cases = {{0.3, SphereDomain(20, 40)},
                                   {-0.5, SphereDomain(20, 40)},
                                   {0.99, SphereDomain(10, 40, 0.99, 1.0)},
                                   {1.0 - 1e-6, SphereDomain(10, 40, 1.0 - 1e-6, 1.0)}};
  std::uint64_t seed = 1;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.cos_max);
    expect_pass(chi_square_test(
        c.domain, [&](Vec2 u) { return square_to_uniform_cone(u, c.cos_max); },
        [&](Vec3 w) { return uniform_cone_pdf_solid_angle(w, c.cos_max); },
        subtests(static_cast<double>(cases.size()), seed++)));
  }
}

TEST(WarpUniformCone, InversionRoundTrip) {
  RandomStream rng(10, 0);
  for (double cos_max : {-1.0, -0.5, 0.0, 0.3, 0.99, 1.0 - 1e-9}) {
    SCOPED_TRACE(cos_max);
    for (int k = 0; k < 20000; ++k) {
      const Vec2 u{rng.uniform53(), rng.uniform53()};
      if (u.x < 1e-6) continue;  // the azimuth at the apex is ill-conditioned
      const Vec2 back = invert_uniform_cone(square_to_uniform_cone(u, cos_max), cos_max);
      ASSERT_NEAR(back.x, u.x, 1e-9) << u.x << " " << u.y;
      ASSERT_LT(periodic_distance(back.y, u.y), 1e-9) << u.x << " " << u.y;
    }
  }
}

TEST(WarpUniformCone, TinyConesStayInsideAndAccurate) {
  for (double h : {1e-6, 1e-9, 1e-12, 1e-15}) {
    const double cos_max = 1.0 - h;  // exact: h is representable next to 1 to ~1e−16
    const double one_minus_cos = 1.0 - cos_max;
    for (double a : edge_values)
      for (double b : edge_values) {
        const Vec3 w = square_to_uniform_cone({a, b}, cos_max);
        ASSERT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z));
        EXPECT_NEAR(length(w), 1.0, 1e-15);
        EXPECT_GE(w.z, cos_max);
        EXPECT_GT(uniform_cone_pdf_solid_angle(w, cos_max), 0.0);
        // sin²θ = t(2 − t) with t = u.x(1 − cosθmax): no cancellation, relative accuracy kept.
        const double t = a * one_minus_cos;
        const double sin2 = w.x * w.x + w.y * w.y;
        EXPECT_NEAR(sin2, t * (2.0 - t), 1e-14 * t + 1e-300) << h << " " << a;
      }
    // The inverse recovers u.x from a direction deep inside a tiny cone.
    const Vec2 back = invert_uniform_cone(square_to_uniform_cone({0.37, 0.61}, cos_max), cos_max);
    EXPECT_NEAR(back.x, 0.37, 1e-12) << h;
    EXPECT_NEAR(back.y, 0.61, 1e-12) << h;
  }
  // The delta limit.
  const Vec3 w = square_to_uniform_cone({0.5, 0.5}, 1.0);
  EXPECT_EQ(w.z, 1.0);
  EXPECT_TRUE(std::isinf(uniform_cone_pdf_solid_angle(w, 1.0)));
  EXPECT_DOUBLE_EQ(uniform_cone_pdf_solid_angle({0, 0, 1}, -1.0), 0.25 * std::numbers::inv_pi);
  EXPECT_EQ(uniform_cone_pdf_solid_angle({0, 0.8, 0.6}, 0.7), 0.0);
}

// ---- Uniform triangle --------------------------------------------------------------------------

TEST(WarpUniformTriangle, ChiSquare) {
  auto sample = [](Vec2 u) { return square_to_uniform_triangle(u); };
  auto pdf = [](Vec2 b) { return uniform_triangle_pdf_barycentric(b); };
  // In Duffy cells (the edges are grid lines) and in the unit square (the hypotenuse runs
  // through cell corners; the other half must stay empty).
  expect_pass(chi_square_test(TriangleDomain(24, 24), sample, pdf, subtests(2, 1)));
  expect_pass(chi_square_test(SquareDomain({0, 0}, {1, 1}, 25, 25), sample, pdf, subtests(2, 2)));
}

TEST(WarpUniformTriangle, InversionRoundTrip) {
  RandomStream rng(11, 0);
  for (int k = 0; k < 100000; ++k) {
    const Vec2 u{rng.uniform53(), rng.uniform53()};
    const Vec2 back = invert_uniform_triangle(square_to_uniform_triangle(u));
    ASSERT_NEAR(back.x, u.x, 1e-15);
    ASSERT_NEAR(back.y, u.y, 1e-15);
  }
}

TEST(WarpUniformTriangle, EdgeValuesAndArea) {
  for (double a : edge_values)
    for (double b : edge_values) {
      const Vec2 p = square_to_uniform_triangle({a, b});
      EXPECT_GE(p.x, 0.0);
      EXPECT_GE(p.y, 0.0);
      EXPECT_LE(p.x + p.y, 1.0);
      EXPECT_EQ(uniform_triangle_pdf_barycentric(p), 2.0);
    }
  // A 3×4 right triangle has area 6.
  EXPECT_DOUBLE_EQ(uniform_triangle_pdf_area({1, 1, 1}, {4, 1, 1}, {1, 5, 1}), 1.0 / 6.0);
  EXPECT_EQ(uniform_triangle_pdf_barycentric({0.7, 0.4}), 0.0);
}

}  // namespace
}  // namespace ruleta::mc
