// Spot, goniometric and projection lights (render/lights/): emitted directions (sample_le)
// against pdf_le by chi-square; sample_li's radiance integrated over a plane against the power
// (the spot's irradiance, z-test); power against independent Monte Carlo estimates (z-tests);
// pbrt-v4's orientation conventions, defaults and the scene route; the goniometric and
// projection lights under the whole light transform (translation, rotation, scale, shear).
// False-alarm rates: each chi-square test case α = 1e-6 (Šidák over its subtests); each z-test
// at 5σ (two-sided 5.7e-7), its relative standard error asserted below a bound first so that it
// can fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "io/image.h"
#include "io/io_test_util.h"
#include "light_test_util.h"
#include "mc/rng.h"
#include "mc/warps.h"
#include "render/lights/goniometric.h"
#include "render/lights/projection.h"
#include "render/lights/spot.h"
#include "render/render_scene_util.h"
#include "support/chi_square.h"

namespace ruleta::test {
namespace {

using render::Frame;
using render::Ray;
using render::Rgb;

constexpr double kPi = 3.14159265358979323846;

// 4π · mean Y(I(ω)) over uniform directions: the emitted (luminous) power.
Estimate sphere_power(const render::PositionalLight& light, int n, std::uint64_t seed) {
  return estimate(n, seed, [&](mc::RandomStream& rng) {
    const Vec3 w = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    return 4.0 * kPi * light.intensity(w).luminance();
  });
}

// ---- spot ------------------------------------------------------------------------------------

TEST(SpotLight, EmissionMatchesPdfChiSquare) {
  struct Case {
    double cone, delta;
    Vec3 axis;
  };
  const Case cases[] = {{30, 5, {0, 0, 1}},
                        {60, 30, {0.3, -0.5, 0.8}},
                        {20, 0, {0, 1, 0}},
                        {120, 40, {-1, 0.2, -0.3}}};
  int run = 0;
  for (const Case& c : cases) {
    const render::SpotLight light({1, 2, 3}, c.axis, Rgb{1, 2, 3}, 1.5, c.cone, c.delta);
    const Frame f = Frame::from_normal(normalize(c.axis));
    ChiSquareOptions opt;
    opt.subtests = 4;
    opt.samples = 400'000;
    opt.seed = 11 + run++;
    const auto r = chi_square_test(
        SphereDomain(48, 24, std::max(-1.0, light.cos_falloff_end() - 1e-9), 1.0),
        [&](Vec2 u) -> std::optional<Vec3> {
          const auto le = light.sample_le({0.3, 0.3}, u);
          if (!le) return std::nullopt;
          EXPECT_TRUE(le->delta_position);
          EXPECT_NEAR(le->pdf_direction, light.pdf_le(le->ray, {}).direction,
                      1e-9 * le->pdf_direction);
          // Sampling ∝ I(ω): every sample carries the power.
          EXPECT_NEAR(le->radiance.g / le->pdf_direction, light.power().g, 1e-6 * light.power().g);
          return f.to_local(le->ray.d);
        },
        [&](Vec3 wl) {
          return light.pdf_le(Ray{{1, 2, 3}, f.to_world(wl)}, {}).direction;
        },
        opt, "spot sample_le");
    EXPECT_TRUE(r.passed()) << "cone " << c.cone << " delta " << c.delta << "\n" << r.report();
  }
}

// sample_li from points of the plane z = 0 below a spot at height h pointing down: the
// irradiance E(r) = I S(cos θ) cos θ / d² (cos θ = h/d), and ∫ E dA over a disk holding the
// cone's footprint is the power.
TEST(SpotLight, IrradianceOnAPlaneIntegratesToItsPower) {
  const double h = 2.0, cone = 35.0;
  const render::SpotLight light({0.5, -0.2, h}, {0, 0, -1}, Rgb{3, 1, 2}, 2.0, cone, 12.0);
  const double radius = 1.05 * h * std::tan(cone * kPi / 180.0);
  const Estimate e = estimate(200'000, 3, [&](mc::RandomStream& rng) {
    const Vec2 d = mc::square_to_uniform_disk_concentric({rng.uniform(), rng.uniform()});
    const Vec3 x{0.5 + radius * d.x, -0.2 + radius * d.y, 0.0};
    const auto s = light.sample_li({x, {0, 0, 1}, {0, 0, 1}}, {rng.uniform(), rng.uniform()});
    const double dist = std::sqrt(h * h + radius * radius * (d.x * d.x + d.y * d.y));
    const double closed = 3.0 * 2.0 * light.falloff(h / dist) * (h / dist) / (dist * dist);
    if (!s) {
      EXPECT_EQ(closed, 0.0);
      return 0.0;
    }
    EXPECT_TRUE(s->delta);
    EXPECT_EQ(s->pdf_solid_angle, 1.0);
    const double irradiance = s->radiance.r * s->wi.z;
    EXPECT_NEAR(irradiance, closed, 1e-9 * closed);
    return kPi * radius * radius * irradiance;
  });
  expect_z(e, light.power().r, 0.01, "spot: ∫ E dA");
}

TEST(SpotLight, SceneDefaultsPowerAndErrors) {
  const std::string head =
      "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\"\n"
      "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n";
  const std::string tri = "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n";
  {  // pbrt-v4's defaults: from (0,0,0) to (0,0,1), coneangle 30, conedeltaangle 5, I 1.
    const auto scene = scene_from_text(head + "LightSource \"spot\"\n" + tri);
    const auto* spot = dynamic_cast<const render::SpotLight*>(scene->lights.at(0).get());
    ASSERT_TRUE(spot);
    EXPECT_NEAR(spot->axis().z, 1.0, 1e-15);
    EXPECT_NEAR(spot->cos_falloff_end(), std::cos(30 * kPi / 180), 1e-15);
    EXPECT_NEAR(spot->cos_falloff_start(), std::cos(25 * kPi / 180), 1e-15);
    EXPECT_NEAR(spot->intensity({0, 0, 1}).g, 1.0, 1e-15);
  }
  {  // "power": the luminance of the emitted power; an rgb I multiplies on top (pbrt-v4).
    for (const auto& [I, factor] : std::vector<std::pair<std::string, double>>{
             {"", 1.0}, {"\"rgb I\" [ 2 2 2 ]", 2.0}, {"\"blackbody I\" [ 3000 ]", 1.0}}) {
      const auto scene = scene_from_text(
          head +
          "Translate 1 2 3\nLightSource \"spot\" \"point3 from\" [ 0 1 0 ] \"point3 to\" "
          "[ 1 1 0 ] \"float coneangle\" [ 50 ] \"float conedeltaangle\" [ 20 ] "
          "\"float power\" [ 10 ] \"float scale\" [ 3 ] " +
          I + "\n" + tri);
      const auto* spot = dynamic_cast<const render::SpotLight*>(scene->lights.at(0).get());
      ASSERT_TRUE(spot);
      EXPECT_NEAR(spot->position().y, 3.0, 1e-15);
      EXPECT_NEAR(spot->axis().x, 1.0, 1e-15);
      // (a blackbody's Y is 1; Rgb::luminance's rounded weights are within 1e-4 of Y)
      EXPECT_NEAR(spot->power().luminance(), 30.0 * factor, 30e-4) << I;
      expect_z(sphere_power(*spot, 400'000, 5), 30.0 * factor, 0.01, "spot power " + I);
    }
  }
  for (const char* bad : {"\"float coneangle\" [ 200 ]", "\"float conedeltaangle\" [ 40 ]",
                          "\"float scale\" [ -1 ]"}) {
    try {
      scene_from_text(head + "LightSource \"spot\" " + bad + "\n" + tri);
      ADD_FAILURE() << bad << " built";
    } catch (const io::ParseError& e) {
      EXPECT_NE(std::string(e.what()).find("test.pbrt:5:20"), std::string::npos) << e.what();
    }
  }
}

// ---- goniometric -----------------------------------------------------------------------------

io::Image pattern(int w, int h, double base) {
  io::Image img = io::make_image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double fx = (x + 0.5) / w, fy = (y + 0.5) / h;
      img.at(x, y, 0) = float(base + 3.0 * std::exp(-((fx - 0.3) * (fx - 0.3) + fy * fy) / 0.05));
      img.at(x, y, 1) = float(base + fx);
      img.at(x, y, 2) = float(base + 0.5 * fy);
    }
  return img;
}

Frame rotated_frame() {
  render::Transform t;  // a rotation about (1, 1, 0) by 40°
  const Vec3 a = normalize(Vec3{1, 1, 0});
  const double c = std::cos(0.7), s = std::sin(0.7);
  const double m[3][3] = {
      {c + a.x * a.x * (1 - c), a.x * a.y * (1 - c) - a.z * s, a.x * a.z * (1 - c) + a.y * s},
      {a.y * a.x * (1 - c) + a.z * s, c + a.y * a.y * (1 - c), a.y * a.z * (1 - c) - a.x * s},
      {a.z * a.x * (1 - c) - a.y * s, a.z * a.y * (1 - c) + a.x * s, c + a.z * a.z * (1 - c)}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = m[i][j];
  return render::light_frame(t);
}

TEST(GoniometricLight, OrientationAsPbrtV4) {
  // One bright pixel at the image's centre: pbrt-v4's image centre is the light's +y.
  io::Image img = io::make_image(9, 9);
  for (float& v : img.rgb) v = 0.1f;
  for (int c = 0; c < 3; ++c) img.at(4, 4, c) = 5.0f;
  img.at(0, 0, 0) = 0.4f;  // a corner (−y), channels averaged: (0.4 + 0.1 + 0.1)/3
  const render::GoniometricLight light({0, 0, 0}, Frame{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                                       Rgb{1, 2, 3}, 2.0, img);
  EXPECT_NEAR(light.intensity({0, 1, 0}).r, 2.0 * 5.0, 1e-6);
  EXPECT_NEAR(light.intensity({0, 1, 0}).b, 6.0 * 5.0, 1e-5);
  EXPECT_NEAR(light.intensity(normalize(Vec3{-1e-3, -1, -1e-3})).r, 2.0 * 0.2, 1e-6);
  EXPECT_NEAR(light.intensity({0, 0, 1}).r, 2.0 * 0.1, 1e-6);
  // Power: 4π I·scale mean(Y).
  double mean = 0;
  for (double y : render::goniometric_y(img)) mean += y / 81.0;
  EXPECT_NEAR(light.power().g, 4 * kPi * 4.0 * mean, 1e-9);
  expect_z(sphere_power(light, 400'000, 7), light.power().luminance(), 0.01, "goniometric power");
}

TEST(GoniometricLight, EmissionMatchesPdfChiSquare) {
  const io::Image img = pattern(16, 16, 0.05);
  const render::GoniometricLight light({0, 1, 0}, rotated_frame(), Rgb{1, 1, 1}, 1.0, img);
  ChiSquareOptions opt;
  opt.samples = 500'000;
  const auto r = emission_chi_square(light, SphereDomain(32, 64), opt, "goniometric sample_le");
  EXPECT_TRUE(r.passed()) << r.report();
}

// ---- projection ------------------------------------------------------------------------------

// Directions through the projection light's image, parameterised by the plane z = 1 of
// projection space: dω = (1 + X² + Y²)^(−3/2) dX dY.
struct ProjectionDomain {
  using Point = Vec3;
  const render::ProjectionLight* light;
  std::size_t nx, ny;
  Grid grid() const { return {{light->x0(), light->y0()}, {light->x1(), light->y1()}, nx, ny}; }
  std::optional<Vec2> parameter(Vec3 w) const {
    const Vec3 p = light->to_projection(w);
    if (!(p.z > 0)) return std::nullopt;
    const Vec2 s{p.x / p.z, p.y / p.z};
    if (!(s.x >= light->x0() && s.x <= light->x1() && s.y >= light->y0() && s.y <= light->y1()))
      return std::nullopt;
    return s;
  }
  Vec3 point(Vec2 s) const { return light->from_projection({s.x, s.y, 1.0}); }
  double jacobian(Vec2 s) const { return std::pow(1.0 + s.x * s.x + s.y * s.y, -1.5); }
  std::string name() const { return "projection plane"; }
};

TEST(ProjectionLight, OrientationAndFieldOfViewAsPbrtV4) {
  io::Image img = io::make_image(4, 2);  // aspect 2: fov spans the shorter (vertical) side
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) img.at(x, y, 0) = float(1 + x + 4 * y);
  const render::ProjectionLight light({0, 0, 0}, Frame{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, img, 2.0,
                                      60.0);
  const double t = std::tan(30 * kPi / 180);
  EXPECT_NEAR(light.y1(), t, 1e-15);
  EXPECT_NEAR(light.x1(), 2 * t, 1e-15);
  // The image's top-left pixel lies toward light-space (−x, +y); top-right toward (+x, +y).
  EXPECT_NEAR(light.intensity(normalize(Vec3{-1.9 * t, 0.9 * t, 1})).r, 2.0 * 1, 1e-6);
  EXPECT_NEAR(light.intensity(normalize(Vec3{1.9 * t, 0.9 * t, 1})).r, 2.0 * 4, 1e-6);
  EXPECT_NEAR(light.intensity(normalize(Vec3{-1.9 * t, -0.9 * t, 1})).r, 2.0 * 5, 1e-6);
  EXPECT_EQ(light.intensity(normalize(Vec3{0, 1.01 * t, 1})).r, 0.0);
  EXPECT_EQ(light.intensity(normalize(Vec3{2.01 * t, 0, 1})).r, 0.0);
  EXPECT_EQ(light.intensity({0, 0, -1}).r, 0.0);
}

TEST(ProjectionLight, EmissionMatchesPdfAndPowerIsItsIntegral) {
  const io::Image img = pattern(12, 7, 0.02);
  const render::ProjectionLight light({1, 0, 0}, rotated_frame(), img, 1.5, 50.0);
  ChiSquareOptions opt;
  opt.samples = 500'000;
  const auto r =
      emission_chi_square(light, ProjectionDomain{&light, 30, 20}, opt, "projection sample_le");
  EXPECT_TRUE(r.passed()) << r.report();
  // Φ = ∫ I dω, estimated by points uniform on the image's plane rectangle (cos³θ dA).
  const double area = (light.x1() - light.x0()) * (light.y1() - light.y0());
  for (int c = 0; c < 3; ++c) {
    const Estimate e = estimate(400'000, 9 + c, [&](mc::RandomStream& rng) {
      const double x = light.x0() + rng.uniform() * (light.x1() - light.x0());
      const double y = light.y0() + rng.uniform() * (light.y1() - light.y0());
      return area * light.intensity(light.from_projection({x, y, 1}))[c] *
             std::pow(1 + x * x + y * y, -1.5);
    });
    expect_z(e, light.power()[c], 0.01, "projection power, channel " + std::to_string(c));
  }
}

TEST(ProjectionAndGoniometric, SceneRoutePowerAndErrors) {
  io::testing::ScratchDir dir;
  const std::string square = dir.file("gonio.pfm"), wide = dir.file("slide.pfm");
  io::write_image(square, pattern(8, 8, 0.1));
  io::write_image(wide, pattern(6, 4, 0.1));
  const std::string head =
      "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\"\n"
      "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n";
  const std::string tri = "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n";
  const auto light_of = [&](const std::string& directive) {
    auto scene = scene_from_text(head + directive + "\n" + tri);
    return scene;
  };
  {
    const auto scene = light_of("LightSource \"goniometric\" \"string filename\" \"" + square +
                                "\" \"float power\" [ 7 ]");
    const auto& l = dynamic_cast<const render::PositionalLight&>(*scene->lights.at(0));
    EXPECT_NEAR(l.power().luminance(), 7.0, 1e-9);
    expect_z(sphere_power(l, 400'000, 13), 7.0, 0.01, "goniometric 'power'");
  }
  {
    const auto scene = light_of(
        "AttributeBegin\nTranslate 0 0 -2\nLightSource \"projection\" "
        "\"string filename\" \"" +
        wide + "\" \"float fov\" [ 40 ] \"float power\" [ 3 ]\nAttributeEnd");
    const auto& l = dynamic_cast<const render::ProjectionLight&>(*scene->lights.at(0));
    EXPECT_NEAR(l.position().z, -2.0, 1e-15);
    EXPECT_NEAR(l.power().luminance(), 3.0, 1e-9);
    EXPECT_NEAR(l.y1(), std::tan(20 * kPi / 180), 1e-15);  // default fov 90, here 40
  }
  for (const std::string& bad :
       {std::string("LightSource \"goniometric\""), std::string("LightSource \"projection\""),
        "LightSource \"goniometric\" \"string filename\" \"" + wide + "\"",
        "LightSource \"projection\" \"string filename\" \"" + wide + "\" \"float fov\" [ 180 ]"}) {
    try {
      light_of(bad);
      ADD_FAILURE() << bad << " built";
    } catch (const io::ParseError& e) {
      EXPECT_NE(std::string(e.what()).find("test.pbrt:5:"), std::string::npos) << e.what();
    }
  }
}

// ---- the whole light transform ----------------------------------------------------------------

// pbrt-v4 looks a goniometric or projection light's emission up at normalize(M⁻¹ω), M the light
// transform's linear part (scale and shear included), and puts the light at its translation.
// Light-space directions l through a light built in light space (identity transform, at the
// origin) leave the scene's light along normalize(M l), M built here from the scene's
// Translate/Rotate/Scale; the scene's light must emit there what the light-space one emits
// along l, and deliver radiance I/d² to a point along that direction from its position.
struct TransformCase {
  std::string ctm;
  double m[3][3];  // the linear part of ctm
};
std::vector<TransformCase> transform_cases() {
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);  // Rotate 30 about z
  return {{"Translate 1 2 3\nRotate 30 0 0 1\nScale 1 2 0.5\n",
           {{c, -2 * s, 0}, {s, 2 * c, 0}, {0, 0, 0.5}}},
          {"Translate -1 0 2\nScale 3 3 3\n", {{3, 0, 0}, {0, 3, 0}, {0, 0, 3}}},
          {"Translate 0.5 0.5 0.5\nConcatTransform [ 1 0 0 0  0.4 1 0 0  0 0 1 0  0 0 0 1 ]\n",
           {{1, 0.4, 0}, {0, 1, 0}, {0, 0, 1}}}};  // a shear (pbrt matrices are column-major)
}
Vec3 apply(const double m[3][3], Vec3 v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}
Vec3 translation_of(const std::string& ctm) {
  double x, y, z;
  EXPECT_EQ(std::sscanf(ctm.c_str(), "Translate %lf %lf %lf", &x, &y, &z), 3);
  return {x, y, z};
}

void expect_light_space_emission(const render::PositionalLight& light,
                                 const render::PositionalLight& reference, const double m[3][3],
                                 Vec3 position, bool image_cone, const std::string& what) {
  EXPECT_NEAR(length(light.position() - position), 0.0, 1e-12) << what;
  mc::RandomStream rng(77, 0);
  int lit = 0;
  for (int i = 0; i < 4000; ++i) {
    Vec3 l = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
    if (image_cone) l = normalize(Vec3{l.x, l.y, std::abs(l.z) + 1.0});  // toward the slide
    const Vec3 w = normalize(apply(m, l));
    const Rgb want = reference.intensity(l), got = light.intensity(w);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-9 * (1 + want[c])) << what;
    if (want.luminance() > 0) ++lit;
    const Vec3 ref = position + w * 2.5;  // a point 2.5 away along w
    const auto li = light.sample_li({ref, {}, {}}, {0.5, 0.5});
    if (want.luminance() > 0) {
      ASSERT_TRUE(li) << what;
      EXPECT_NEAR(li->radiance.g, want.g / (2.5 * 2.5), 1e-9 * (1 + want.g)) << what;
    }
  }
  EXPECT_GT(lit, 1000) << what;
}

TEST(GoniometricAndProjection, FullLightTransformAsPbrtV4) {
  io::testing::ScratchDir dir;
  const std::string square = dir.file("gonio.pfm"), wide = dir.file("slide.pfm");
  const io::Image gimg = pattern(16, 16, 0.05), pimg = pattern(12, 7, 0.02);
  io::write_image(square, gimg);
  io::write_image(wide, pimg);
  const std::string head =
      "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\"\n"
      "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n";
  const std::string tri = "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n";
  const Frame id{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const render::GoniometricLight gref({0, 0, 0}, id, Rgb{1, 1, 1}, 1.0, gimg);
  const render::ProjectionLight pref({0, 0, 0}, id, pimg, 1.0, 70.0);
  for (const TransformCase& tc : transform_cases()) {
    const Vec3 pos = translation_of(tc.ctm);
    {
      const auto scene = scene_from_text(head + "AttributeBegin\n" + tc.ctm +
                                         "LightSource \"goniometric\" \"string filename\" \"" +
                                         square + "\"\nAttributeEnd\n" + tri);
      expect_light_space_emission(
          dynamic_cast<const render::PositionalLight&>(*scene->lights.at(0)), gref, tc.m, pos,
          false, "goniometric under " + tc.ctm);
    }
    {
      const auto scene = scene_from_text(head + "AttributeBegin\n" + tc.ctm +
                                         "LightSource \"projection\" \"string filename\" \"" +
                                         wide + "\" \"float fov\" [ 70 ]\nAttributeEnd\n" + tri);
      expect_light_space_emission(
          dynamic_cast<const render::PositionalLight&>(*scene->lights.at(0)), pref, tc.m, pos, true,
          "projection under " + tc.ctm);
    }
  }
  // A singular light transform is an error at the LightSource.
  try {
    scene_from_text(head + "Scale 1 0 1\nLightSource \"goniometric\" \"string filename\" \"" +
                    square + "\"\n" + tri);
    ADD_FAILURE() << "a singular goniometric light built";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("test.pbrt:"), std::string::npos) << e.what();
  }
}

// Under a non-uniform scale and a shear, sample_le's directions still follow pdf_le (its
// light-space density times dω_light/dω_world).
TEST(GoniometricAndProjection, EmissionMatchesPdfUnderScaleAndShear) {
  render::Transform t;
  const double m[3][3] = {{0.8, 0.5, 0.1}, {-0.2, 1.7, 0.3}, {0.3, -0.4, 0.6}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = m[i][j];
  const render::LightDirections dirs(t);
  const render::GoniometricLight gonio({0, 1, 0}, dirs, Rgb{1, 1, 1}, 1.0, pattern(16, 16, 0.05));
  ChiSquareOptions opt;
  opt.samples = 500'000;
  opt.seed = 5;
  const auto g = emission_chi_square(gonio, SphereDomain(32, 64), opt, "sheared goniometric");
  EXPECT_TRUE(g.passed()) << g.report();
  const render::ProjectionLight proj({1, 0, 0}, dirs, pattern(12, 7, 0.02), 1.5, 100.0);
  opt.seed = 6;
  const auto p = emission_chi_square(proj, SphereDomain(48, 96), opt, "sheared projection");
  EXPECT_TRUE(p.passed()) << p.report();
}

}  // namespace
}  // namespace ruleta::test
