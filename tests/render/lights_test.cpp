// Lights: chi-square tests of sample_li's directions against pdf_li (pdf found by intersecting
// the light's geometry, as a BSDF-sampled ray would), of sample_le's origins and directions
// against pdf_le, emission-side conventions, power, delta lights, and LightSampler
// frequencies against its pmf.
// False-alarm rate: each chi-square test case uses α = 1e-6 split over its subtests (Šidák).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "mc/rng.h"
#include "mc/warps.h"
#include "render/lights/diffuse_area.h"
#include "render/lights/distant.h"
#include "render/lights/light_sampler.h"
#include "render/lights/point.h"
#include "render_test_util.h"
#include "support/chi_square.h"

namespace ruleta::test {
namespace {

using render::DiffuseAreaLight;
using render::Frame;
using render::LightSampleContext;
using render::Rgb;
using render::TriangleSampling;

// The geometry of an area light under test, to find what a direction from ref hits.
struct AreaLightUnderTest {
  std::optional<TriangleMeshShape> mesh;
  std::optional<SphereShape> sphere;
  std::unique_ptr<DiffuseAreaLight> light;

  std::optional<SurfaceInteraction> hit(Vec3 ref, Vec3 w) const {
    return mesh ? hit_triangle(*mesh, ref, w) : hit_sphere(*sphere, ref, w);
  }
};

AreaLightUnderTest triangle_light(bool twosided, TriangleSampling sampling, bool flip = false) {
  AreaLightUnderTest t;
  t.mesh = one_triangle_mesh({-0.5, -0.4, 1.0}, {0.6, -0.3, 1.1}, {0.0, 0.7, 0.9}, flip);
  t.light = std::make_unique<DiffuseAreaLight>(render::triangle(*t.mesh, 0), Rgb{1, 2, 3}, 1.5,
                                               twosided, sampling);
  return t;
}

AreaLightUnderTest sphere_light(bool twosided, bool reverse) {
  AreaLightUnderTest t;
  t.sphere = SphereShape{{0.2, 0.1, 1.5}, 0.5, nullptr, nullptr, reverse};
  t.light = std::make_unique<DiffuseAreaLight>(*t.sphere, Rgb{1, 1, 1}, 2.0, twosided);
  return t;
}

// sample_li directions from ref (full sphere of directions), against pdf_li of the hit point.
ChiSquareResult li_test(const AreaLightUnderTest& t, Vec3 ref, double subtests) {
  const LightSampleContext ctx{ref, {}, {}};
  ChiSquareOptions opt;
  opt.subtests = subtests;
  opt.samples = 300'000;
  // Aim the grid's pole at the light so its cells resolve the light's solid angle.
  const Vec3 aim =
      t.mesh ? normalize(Vec3{0.03, 0.0, 1.0} - ref) : normalize(t.sphere->center - ref);
  const Frame f = Frame::from_normal(length_squared(aim) > 0 ? aim : Vec3{0, 0, 1});
  auto sample = [&](Vec2 u) -> std::optional<Vec3> {
    const auto s = t.light->sample_li(ctx, u);
    if (!s) return std::nullopt;
    EXPECT_NEAR(length(s->wi), 1.0, 1e-12);
    // pdf_li of the sampled point is the pdf sample_li reported (the same function).
    const auto si = t.hit(ref, s->wi);
    if (si && std::abs(si->t - s->distance) < 1e-9 * (1 + s->distance)) {
      const double p = t.light->pdf_li(ctx, s->wi, *si);
      EXPECT_NEAR(p, s->pdf_solid_angle, 1e-6 * s->pdf_solid_angle);
    }
    return t.mesh ? s->wi : f.to_local(s->wi);
  };
  auto pdf = [&](Vec3 wl) {
    const Vec3 w = t.mesh ? wl : f.to_world(wl);
    const auto si = t.hit(ref, w);
    if (!si) return 0.0;
    // Only front-facing (emitting) points are returned by sample_li.
    if (t.light->radiance(*si, -w).is_black()) return 0.0;
    return t.light->pdf_li(ctx, w, *si);
  };
  if (t.mesh)
    return chi_square_test(TrianglePlaneDomain(render::triangle(*t.mesh, 0), ref, 32, 32), sample,
                           pdf, opt, "triangle light sample_li");
  return chi_square_test(SphereDomain(32, 48), sample, pdf, opt, "sphere light sample_li");
}

void triangle_li_tests(TriangleSampling sampling, bool twosided) {
  int runs = 0;
  {
    const auto t = triangle_light(twosided, sampling, /*flip=*/true);  // flip: emits toward −z
    const Triangle tri = render::triangle(*t.mesh, 0);
    const Vec3 n = tri.geometric_normal({0.3, 0.3}), c = (tri.p0 + tri.p1 + tri.p2) / 3.0;
    const Vec3 tangent = normalize(tri.p1 - tri.p0);
    // In front (the emitting side): above, oblique, very close, grazing; behind when two-sided.
    std::vector<Vec3> refs = {c + n, c + n * 0.3 + tangent * 1.5, c + n * 0.001, c + n * 0.08,
                              c + n * 0.03 + tangent * 4.0};
    if (twosided) refs.push_back(c - n * 0.5 + tangent * 0.2);
    for (Vec3 ref : refs) {
      ++runs;
      const auto r = li_test(t, ref, twosided ? 6.0 : 5.0);
      EXPECT_TRUE(r.passed()) << "twosided " << twosided << " ref (" << ref.x << "," << ref.y << ","
                              << ref.z << ")\n"
                              << r.report();
    }
  }
  EXPECT_EQ(runs, twosided ? 6 : 5);
}

TEST(DiffuseAreaLight, TriangleSolidAngleOneSidedSampleLiChiSquare) {
  triangle_li_tests(TriangleSampling::solid_angle, false);
}
TEST(DiffuseAreaLight, TriangleSolidAngleTwoSidedSampleLiChiSquare) {
  triangle_li_tests(TriangleSampling::solid_angle, true);
}
TEST(DiffuseAreaLight, TriangleAreaOneSidedSampleLiChiSquare) {
  triangle_li_tests(TriangleSampling::area, false);
}
TEST(DiffuseAreaLight, TriangleAreaTwoSidedSampleLiChiSquare) {
  triangle_li_tests(TriangleSampling::area, true);
}

TEST(DiffuseAreaLight, SphereSampleLiChiSquare) {
  // Outside (cone), grazing close to the surface, and inside with the inward-facing
  // (reverse_orientation) light.
  const std::vector<std::pair<Vec3, bool>> cases = {{{0.2, 0.1, -1.0}, false},
                                                    {{0.2, 0.61, 1.5}, false},
                                                    {{3.0, -2.0, 1.0}, false},
                                                    {{0.3, 0.0, 1.6}, true},
                                                    {{0.2, 0.1, 1.5}, true}};
  for (const auto& [ref, reverse] : cases) {
    const auto t = sphere_light(false, reverse);
    const auto r = li_test(t, ref, static_cast<double>(cases.size()));
    EXPECT_TRUE(r.passed()) << "reverse " << reverse << " ref (" << ref.x << "," << ref.y << ","
                            << ref.z << ")\n"
                            << r.report();
  }
}

TEST(DiffuseAreaLight, OneSidedIsDarkFromBehind) {
  const auto t = triangle_light(false, TriangleSampling::solid_angle);  // normal ≈ +z... check
  const Triangle tri = render::triangle(*t.mesh, 0);
  const Vec3 n = tri.geometric_normal({0.3, 0.3});
  const Vec3 c = (tri.p0 + tri.p1 + tri.p2) / 3.0;
  const Vec3 front = c + n, back = c - n;
  mc::RandomStream rng(2, 0);
  int front_ok = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 u{rng.uniform(), rng.uniform()};
    EXPECT_FALSE(t.light->sample_li({back, {}, {}}, u));
    const auto s = t.light->sample_li({front, {}, {}}, u);
    if (s) {
      ++front_ok;
      EXPECT_NEAR(s->radiance.g, 3.0, 1e-12);  // L·scale = (1.5, 3, 4.5)
      EXPECT_GT(s->pdf_emit_direction, 0.0);
      EXPECT_NEAR(s->pdf_emit_area, 1.0 / tri.area(), 1e-9);
      // p_light is offset to the reference's side of the light.
      EXPECT_GT(dot(s->p_light - c, n), 0.0);
    }
  }
  EXPECT_EQ(front_ok, 1000);
  const auto si_front = hit_triangle(*t.mesh, front, c - front);
  ASSERT_TRUE(si_front);
  EXPECT_FALSE(t.light->radiance(*si_front, front - c).is_black());
  EXPECT_TRUE(t.light->radiance(*si_front, back - c).is_black());
  EXPECT_EQ(t.light->pdf_le(Ray{c, -n}, n).direction, 0.0);
  // Two-sided: both.
  const auto t2 = triangle_light(true, TriangleSampling::solid_angle);
  EXPECT_FALSE(t2.light->radiance(*si_front, back - c).is_black());
  EXPECT_TRUE(t2.light->sample_li({back, {}, {}}, {0.3, 0.4}));
  // A reversed sphere emits inward only.
  const auto s = sphere_light(false, true);
  EXPECT_FALSE(s.light->sample_li({{0.2, 0.1, 3.0}, {}, {}}, {0.3, 0.4}));
  EXPECT_TRUE(s.light->sample_li({{0.2, 0.1, 1.4}, {}, {}}, {0.3, 0.4}));
}

TEST(DiffuseAreaLight, PowerAndEmissionNormalisation) {
  // Φ = ∫∫ L cos dA dω; each sample_le gives L|cos|/(p_A p_ω) = π A L exactly (×2 twosided).
  for (bool twosided : {false, true})
    for (int shape = 0; shape < 2; ++shape) {
      const auto t = shape == 0 ? triangle_light(twosided, TriangleSampling::area)
                                : sphere_light(twosided, false);
      const Rgb phi = t.light->power();
      EXPECT_NEAR(phi.r,
                  t.light->emitted(Vec3{0, 0, 1}, Vec3{0, 0, 1}).r * render::kPi * t.light->area() *
                      (twosided ? 2 : 1),
                  1e-9);
      mc::RandomStream rng(7, 0);
      for (int i = 0; i < 2000; ++i) {
        const auto le =
            t.light->sample_le({rng.uniform(), rng.uniform()}, {rng.uniform(), rng.uniform()});
        ASSERT_TRUE(le);
        const double cos = std::abs(dot(le->n_light, le->ray.d));
        const double est = le->radiance.r * cos / (le->pdf_area * le->pdf_direction);
        EXPECT_NEAR(est, phi.r, 1e-6 * phi.r);
        const auto pdf = t.light->pdf_le(le->ray, le->n_light);
        EXPECT_NEAR(pdf.area, le->pdf_area, 1e-12 * le->pdf_area);
        EXPECT_NEAR(pdf.direction, le->pdf_direction, 1e-9 * le->pdf_direction);
      }
    }
}

// sample_le directions in the frame of the origin's normal, against pdf_le.
TEST(DiffuseAreaLight, SampleLeDirectionChiSquare) {
  int runs = 0;
  for (bool twosided : {false, true})
    for (int shape = 0; shape < 2; ++shape) {
      const auto t = shape == 0 ? triangle_light(twosided, TriangleSampling::area)
                                : sphere_light(twosided, true);
      mc::RandomStream pos(9, static_cast<std::uint64_t>(runs));
      ChiSquareOptions opt;
      opt.subtests = 4;
      opt.samples = 400'000;
      const auto r = chi_square_test(
          SphereDomain(24, 48),
          [&](Vec2 u) {
            const auto le = t.light->sample_le({pos.uniform(), pos.uniform()}, u);
            return Frame::from_normal(le->n_light).to_local(le->ray.d);
          },
          [&](Vec3 wl) {
            return t.light->pdf_le(Ray{{}, wl}, Vec3{0, 0, 1}).direction;
          },
          opt, "sample_le direction");
      EXPECT_TRUE(r.passed()) << r.report();
      ++runs;
    }
}

TEST(DiffuseAreaLight, SampleLePositionChiSquare) {
  {  // Triangle: uniform in barycentrics (density 2 on the reference triangle).
    const auto t = triangle_light(false, TriangleSampling::area);
    const Triangle tri = render::triangle(*t.mesh, 0);
    ChiSquareOptions opt;
    opt.subtests = 2;
    const auto r = chi_square_test(
        TriangleDomain(16, 16),
        [&](mc::RandomStream& rng) {
          const auto le =
              t.light->sample_le({rng.uniform(), rng.uniform()}, {rng.uniform(), rng.uniform()});
          const Vec3 e0 = tri.p0 - tri.p2, e1 = tri.p1 - tri.p2, d = le->ray.o - tri.p2;
          const double a = dot(e0, e0), b = dot(e0, e1), c = dot(e1, e1), x = dot(d, e0),
                       y = dot(d, e1);
          const double det = a * c - b * b;
          return Vec2{(c * x - b * y) / det, (a * y - b * x) / det};
        },
        [&](Vec2) {
          return t.light->pdf_le(Ray{tri.p0, {0, 0, 1}}, tri.geometric_normal({0.3, 0.3})).area *
                 2.0 * tri.area();
        },
        opt, "sample_le position (triangle)");
    EXPECT_TRUE(r.passed()) << r.report();
  }
  {  // Sphere: the direction of the origin from the center, density p_A r² per steradian.
    const auto t = sphere_light(false, false);
    ChiSquareOptions opt;
    opt.subtests = 2;
    const auto r = chi_square_test(
        SphereDomain(24, 48),
        [&](mc::RandomStream& rng) {
          const auto le =
              t.light->sample_le({rng.uniform(), rng.uniform()}, {rng.uniform(), rng.uniform()});
          return normalize(le->ray.o - t.sphere->center);
        },
        [&](Vec3) {
          return t.light->pdf_le(Ray{}, Vec3{0, 0, 1}).area * t.sphere->radius * t.sphere->radius;
        },
        opt, "sample_le position (sphere)");
    EXPECT_TRUE(r.passed()) << r.report();
  }
}

TEST(PointLight, InverseSquareAndEmission) {
  render::PointLight light({1, 2, 3}, Rgb{2, 4, 6}, 0.5);
  const auto s = light.sample_li({{1, 2, 1}, {}, {}}, {0.5, 0.5});
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->delta);
  EXPECT_NEAR(s->wi.z, 1.0, 1e-15);
  EXPECT_NEAR(s->distance, 2.0, 1e-15);
  EXPECT_NEAR(s->radiance.g, 2.0 / 4.0, 1e-15);
  EXPECT_EQ(s->pdf_solid_angle, 1.0);
  EXPECT_NEAR(light.power().r, 4 * render::kPi, 1e-12);
  EXPECT_TRUE(light.is_delta());
  ChiSquareOptions opt;
  const auto r = chi_square_test(
      SphereDomain(20, 40),
      [&](Vec2 u) {
        return light.sample_le({0.1, 0.2}, u)->ray.d;
      },
      [&](Vec3 w) {
        return light.pdf_le(Ray{{1, 2, 3}, w}, {}).direction;
      },
      opt, "point sample_le");
  EXPECT_TRUE(r.passed()) << r.report();
  const auto le = light.sample_le({0.1, 0.2}, {0.3, 0.4});
  EXPECT_TRUE(le->delta_position);
  EXPECT_EQ(le->ray.o.z, 3.0);
}

TEST(DistantLight, DirectionPowerAndEmissionDisk) {
  render::DistantLight light({0, 0, 2}, Rgb{1, 1, 1}, 3.0);
  light.preprocess({1, 0, 0}, 2.0);
  const auto s = light.sample_li({{0, 0, 0}, {}, {}}, {0.5, 0.5});
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->delta);
  EXPECT_NEAR(s->wi.z, 1.0, 1e-15);
  EXPECT_EQ(s->radiance.r, 3.0);
  EXPECT_GT(s->p_light.z, 2.0);  // outside the bounding sphere
  EXPECT_NEAR(light.power().r, 3.0 * render::kPi * 4.0, 1e-12);
  // Emission origins: uniform on the disk of radius 2 at z = 2 around (1, 0), travelling −z.
  ChiSquareOptions opt;
  const auto r = chi_square_test(
      DiskDomain(16, 32),
      [&](Vec2 u) {
        const auto le = light.sample_le(u, {0.5, 0.5});
        EXPECT_NEAR(le->ray.d.z, -1.0, 1e-15);
        EXPECT_NEAR(le->ray.o.z, 2.0, 1e-12);
        return Vec2{(le->ray.o.x - 1.0) / 2.0, le->ray.o.y / 2.0};
      },
      [&](Vec2) { return light.pdf_le(Ray{}, {}).area * 4.0; }, opt, "distant sample_le");
  EXPECT_TRUE(r.passed()) << r.report();
}

TEST(LightSampler, FrequenciesMatchPmf) {
  render::PointLight a({0, 0, 0}, Rgb{1, 1, 1}), b({0, 0, 0}, Rgb{0, 0, 0}),
      c({0, 0, 0}, Rgb{5, 1, 0});
  const auto tri = triangle_light(false, TriangleSampling::area);
  std::vector<render::Light*> lights = {&a, &b, &c, tri.light.get()};
  for (auto selection : {render::LightSelection::power, render::LightSelection::uniform}) {
    render::LightSampler sampler(lights, selection);
    EXPECT_EQ(b.index, 1);
    ChiSquareOptions opt;
    opt.subtests = 2;
    const auto r = chi_square_discrete_test(
        lights.size(),
        [&](double u) { return static_cast<std::size_t>(sampler.sample(u)->light->index); },
        [&](std::size_t i) { return sampler.pmf(*lights[i]); }, opt, "light selection");
    EXPECT_TRUE(r.passed()) << r.report();
    // The pmf returned with a sample is pmf(light).
    for (double u : {0.0, 0.3, 0.7, 0.999}) {
      const auto s = sampler.sample(u);
      EXPECT_EQ(s->pmf, sampler.pmf(*s->light));
    }
    if (selection == render::LightSelection::power) {
      EXPECT_EQ(sampler.pmf(b), 0.0);  // zero power: never chosen
      const double ya = a.power().luminance(), yc = c.power().luminance(),
                   yt = tri.light->power().luminance();
      EXPECT_NEAR(sampler.pmf(c), yc / (ya + yc + yt), 1e-12);
    } else {
      EXPECT_EQ(sampler.pmf(b), 0.25);
    }
  }
  render::PointLight other({0, 0, 0}, Rgb{1, 1, 1});
  render::LightSampler sampler(lights);
  EXPECT_EQ(sampler.pmf(other), 0.0);
  render::LightSampler empty(std::vector<render::Light*>{});
  EXPECT_FALSE(empty.sample(0.5));
}

}  // namespace
}  // namespace ruleta::test
