// Bump and normal mapping (materials/normal_perturbation.h): a linear ramp d = a·u tilts the
// shading normal of a plane by atan(a); the forward-difference step follows the footprint; a
// constant displacement and the flat normal-map colour (0.5, 0.5, 1) change nothing; a tilted
// colour gives its normal in the frame of ∂p/∂u; the perturbed normal stays on ng's side with
// an orthonormal frame; path, bdpt and the light tracer render the tilted normal's radiance; a
// white bumped sphere in a furnace returns at most 1; the scene route reads "displacement" and
// "normalmap" without an unsupported finding, and wrong input is a located io::ParseError.
#include "render/materials/normal_perturbation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/image.h"
#include "mc/rng.h"
#include "mc/statistics.h"
#include "render/material.h"
#include "render/render_scene_util.h"
#include "render/textures/image_file.h"
#include "render/textures/texture_test_util.h"

namespace ruleta::render {
namespace {

namespace fs = std::filesystem;

// A hit on the plane z = 0 with uv = (x, y), normal `n` (±z).
SurfaceInteraction plane_hit(Vec2 uv, Vec3 n = {0, 0, 1}, Vec3 dpdu = {1, 0, 0},
                             Vec3 dpdv = {0, 1, 0}) {
  SurfaceInteraction si;
  si.p = {uv.x, uv.y, 0.0};
  si.ng = si.ns = n;
  si.uv = uv;
  si.dpdu = dpdu;
  si.dpdv = dpdv;
  si.shading = Frame::from_normal_tangent(n, dpdu);
  si.wo = n;
  return si;
}

class Polynomial final : public FloatTexture {
 public:
  // a·u^k + b·v
  Polynomial(double a, int k, double b = 0.0) : a_(a), b_(b), k_(k) {}
  double evaluate(const TextureEvalContext& c) const override {
    return a_ * std::pow(c.uv.x, k_) + b_ * c.uv.y;
  }

 private:
  double a_, b_;
  int k_;
};

// dp/dx = (w, 0, 0), dp/dy = (0, w, 0) everywhere.
class FixedFootprint final : public TextureFootprint {
 public:
  explicit FixedFootprint(double w) : w_(w) {}
  void dp_dxy(Vec3, Vec3, Vec3& dpdx, Vec3& dpdy) const override {
    dpdx = {w_, 0, 0};
    dpdy = {0, w_, 0};
  }

 private:
  double w_;
};

void expect_frame_consistent(const SurfaceInteraction& si) {
  EXPECT_NEAR(length(si.ns), 1.0, 1e-12);
  EXPECT_GT(dot(si.ns, si.ng), 0.0);
  EXPECT_NEAR(dot(si.shading.n, si.ns), 1.0, 1e-12);
  EXPECT_NEAR(dot(si.shading.s, si.shading.t), 0.0, 1e-12);
  EXPECT_NEAR(dot(si.shading.s, si.ns), 0.0, 1e-12);
  EXPECT_NEAR(dot(cross(si.shading.s, si.shading.t), si.ns), 1.0, 1e-12);
}

TEST(BumpMap, LinearRampTiltsTheNormalByAtanOfTheSlope) {
  for (double a : {0.1, 0.5, 2.0, -3.0}) {
    const Polynomial ramp(a, 1);
    SurfaceInteraction si = plane_hit({0.3, 0.4});
    BumpMap(&ramp, nullptr).apply(si);
    EXPECT_NEAR(std::acos(std::min(1.0, dot(si.ns, si.ng))), std::atan(std::abs(a)), 1e-9) << a;
    EXPECT_NEAR(si.ns.x, -a / std::sqrt(1 + a * a), 1e-9) << a;  // away from the rising side
    EXPECT_NEAR(si.ns.y, 0.0, 1e-12);
    expect_frame_consistent(si);
  }
  // d = b·v tilts about the other axis; a plane facing −z tilts the mirrored way.
  const Polynomial vramp(0.0, 1, 0.7);
  SurfaceInteraction si = plane_hit({0.3, 0.4});
  BumpMap(&vramp, nullptr).apply(si);
  EXPECT_NEAR(si.ns.y, -0.7 / std::sqrt(1 + 0.49), 1e-9);
  const Polynomial ramp(0.5, 1);
  SurfaceInteraction back = plane_hit({0.3, 0.4}, {0, 0, -1});
  BumpMap(&ramp, nullptr).apply(back);
  EXPECT_NEAR(back.ns.z, -1.0 / std::sqrt(1.25), 1e-9);
  EXPECT_NEAR(back.ns.x, -0.5 / std::sqrt(1.25), 1e-9);
  expect_frame_consistent(back);
}

// d = a·u²: the forward difference (d(u + Δu) − d(u))/Δu = a(2u + Δu) shows the step Δu:
// 0.0005 without a footprint, ½(|du/dx| + |du/dy|) = w/2 with one.
// pbrt-v4's shading ∂p/∂v: the projected ∂p/∂v, or ns × ∂p/∂u⊥ on a mesh with vertex normals.
// With |∂p/∂u| = 1 and |∂p/∂v| = 2, a ramp d = a·v tilts the normal by atan(a/2) on its own and by
// atan(a) when the shading normal comes from vertex normals.
TEST(BumpMap, VertexNormalsTakeTheShadingDerivativeAlongVFromDpdu) {
  for (double a : {0.1, 0.5, 2.0, -3.0}) {
    const Polynomial ramp(0.0, 1, a);
    for (bool vertex_normals : {false, true}) {
      SurfaceInteraction si = plane_hit({0.3, 0.4}, {0, 0, 1}, {1, 0, 0}, {0, 2, 0});
      si.vertex_normals = vertex_normals;
      BumpMap(&ramp, nullptr).apply(si);
      const double tilt = std::atan(std::abs(a) / (vertex_normals ? 1.0 : 2.0));
      EXPECT_NEAR(std::acos(std::min(1.0, dot(si.ns, si.ng))), tilt, 1e-9) << a;
      EXPECT_NEAR(si.ns.x, 0.0, 1e-12);
      EXPECT_LT(si.ns.y * a, 0.0);  // tilted against the slope
      expect_frame_consistent(si);
    }
  }
}

TEST(BumpMap, StepFollowsTheFootprint) {
  const Polynomial quad(1.0, 2);
  const double u = 0.3;
  for (double w : {0.0, 0.02, 0.2}) {
    const FixedFootprint fp(w);
    SurfaceInteraction si = plane_hit({u, 0.4});
    BumpMap(&quad, w > 0 ? &fp : nullptr).apply(si);
    const double du = w > 0 ? w / 2 : 0.0005;
    const double slope = 2 * u + du;
    EXPECT_NEAR(si.ns.x, -slope / std::sqrt(1 + slope * slope), 1e-9) << w;
  }
}

TEST(BumpMap, ConstantDisplacementLeavesTheNormal) {
  const ConstantFloatTexture c(0.3);
  SurfaceInteraction si = plane_hit({0.3, 0.4}, {0, 0, 1}, {2, 0, 0}, {0.5, 3, 0});
  BumpMap(&c, nullptr).apply(si);
  EXPECT_EQ(si.ns.x, 0.0);
  EXPECT_EQ(si.ns.y, 0.0);
  EXPECT_EQ(si.ns.z, 1.0);
  EXPECT_NEAR(si.shading.s.x, 1.0, 1e-15);
}

// A w×h float image of one colour.
std::shared_ptr<const MIPMap> flat_image(Rgb c, int w = 2, int h = 2) {
  TexelImage img;
  img.width = w;
  img.height = h;
  img.channels = 3;
  img.format = TexelFormat::f32;
  for (int i = 0; i < w * h; ++i)
    img.f32.insert(img.f32.end(), {float(c.r), float(c.g), float(c.b)});
  return std::make_shared<const MIPMap>(std::move(img), ColorEncoding{ColorEncoding::Kind::linear});
}

TEST(NormalMap, FlatColourLeavesTheNormal) {
  const NormalMap map(flat_image({0.5, 0.5, 1.0}));
  SurfaceInteraction si = plane_hit({0.3, 0.4}, {0, 0, 1}, {0.6, 0.8, 0}, {-2, 1.5, 0});
  map.apply(si);
  EXPECT_NEAR(si.ns.z, 1.0, 1e-15);
  EXPECT_NEAR(si.shading.s.x, 0.6, 1e-15);  // s stays along ∂p/∂u
  expect_frame_consistent(si);
}

// n_t = (sin θ, 0, cos θ) in the frame x = ∂p/∂u/|∂p/∂u|: the world normal turns by θ towards
// ∂p/∂u, whichever way ∂p/∂u points in the plane.
TEST(NormalMap, TiltedColourGivesTheNormalInTheTangentFrame) {
  for (double theta : {0.2, 0.7, 1.2}) {
    const NormalMap map(flat_image({(1 + std::sin(theta)) / 2, 0.5, (1 + std::cos(theta)) / 2}));
    for (const Vec3 dpdu : {Vec3{1, 0, 0}, Vec3{0, 2, 0}, Vec3{-0.6, 0.8, 0}}) {
      const Vec3 x = normalize(dpdu);
      SurfaceInteraction si = plane_hit({0.3, 0.4}, {0, 0, 1}, dpdu, cross({0, 0, 1}, dpdu));
      map.apply(si);
      EXPECT_NEAR(si.ns.z, std::cos(theta), 1e-6) << theta;
      EXPECT_NEAR(dot(si.ns, x), std::sin(theta), 1e-6) << theta;
      expect_frame_consistent(si);
    }
  }
  EXPECT_THROW(NormalMap(nullptr), std::invalid_argument);
}

// d = 0.2 sin(9u) cos(7v) on a plane, on both sides: the normal is unit, on ng's side, its frame
// orthonormal, at random points.
class Wavy final : public FloatTexture {
 public:
  double evaluate(const TextureEvalContext& c) const override {
    return 0.2 * std::sin(9 * c.uv.x) * std::cos(7 * c.uv.y);
  }
};

TEST(BumpMap, PerturbedNormalStaysOnTheGeometricSide) {
  const Wavy wavy;
  mc::RandomStream rng(5, 0);
  for (int i = 0; i < 2000; ++i) {
    SurfaceInteraction si = plane_hit({rng.uniform(), rng.uniform()}, {0, 0, i % 2 ? 1.0 : -1.0});
    BumpMap(&wavy, nullptr).apply(si);
    expect_frame_consistent(si);
  }
}

const std::string kQuad = test::kUnitQuad;

class BumpScene : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::test_folder("ruleta-bump-"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::unique_ptr<Scene> build(const std::string& world, int* unsupported = nullptr) {
    return test::build_counting(test::quad_camera(8, 30) + world, dir_.string(), unsupported);
  }

  // The shading normal surface_bsdf leaves at (u, v) of the quad, hit straight on.
  static Vec3 shading_normal_at(const Scene& scene, double u, double v) {
    auto hit = scene.intersect(Ray{{u, v, -1.0}, {0, 0, 1}, kInfinity});
    EXPECT_TRUE(hit.has_value());
    if (!hit) return {};
    BsdfArena arena;
    surface_bsdf(*hit, arena);
    return hit->ns;
  }

  fs::path dir_;
};

TEST_F(BumpScene, DisplacementAndNormalMapParseAndShade) {
  int unsupported = 0;
  // bilerp v00 = v01 = 0, v10 = v11 = 0.5: d = 0.5 u, a tilt of atan(0.5) (the quad's ng is +z).
  const auto bumped = build(
      "Texture \"ramp\" \"float\" \"bilerp\" \"float v00\" 0 \"float v01\" 0 \"float v10\" 0.5 "
      "\"float v11\" 0.5\n"
      "Material \"coateddiffuse\" \"texture displacement\" \"ramp\"\n" +
          kQuad,
      &unsupported);
  EXPECT_EQ(unsupported, 0);
  const Vec3 n = shading_normal_at(*bumped, 0.4, 0.6);
  EXPECT_NEAR(n.x, -0.5 / std::sqrt(1.25), 1e-6);
  EXPECT_NEAR(n.z, 1.0 / std::sqrt(1.25), 1e-6);

  // pbrt-v4's decoding (Image::Read, asked for linear values): an 8-bit PNG's codes are c/255;
  // a TGA's, read by stb_image there, are sRGB-decoded whatever was asked.
  test::write_tga(dir_ / "tilt.tga", 2, 2, [](int, int) { return std::tuple{200, 128, 230}; });
  const auto tga =
      build("Material \"diffuse\" \"string normalmap\" \"tilt.tga\"\n" + kQuad, &unsupported);
  EXPECT_EQ(unsupported, 0);
  const auto srgb = [](int c) {
    const double v = c / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const Vec3 t = normalize(Vec3{2 * srgb(200) - 1, 2 * srgb(128) - 1, 2 * srgb(230) - 1});
  const Vec3 m = shading_normal_at(*tga, 0.4, 0.6);
  EXPECT_NEAR(m.x, t.x, 1e-6);
  EXPECT_NEAR(m.y, t.y, 1e-6);
  EXPECT_NEAR(m.z, t.z, 1e-6);

  io::Image tilt = io::make_image(2, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      for (int c = 0; c < 3; ++c) tilt.at(x, y, c) = c == 0 ? 0.6f : c == 1 ? 0.2f : 0.8f;
  io::write_image((dir_ / "tilt.png").string(), tilt);  // 8-bit codes
  const TexelImage codes = read_texture_image((dir_ / "tilt.png").string()).image;
  ASSERT_EQ(codes.format, TexelFormat::u8);
  const auto png =
      build("Material \"diffuse\" \"string normalmap\" \"tilt.png\"\n" + kQuad, &unsupported);
  const Vec3 l = normalize(
      Vec3{2 * codes.u8[0] / 255.0 - 1, 2 * codes.u8[1] / 255.0 - 1, 2 * codes.u8[2] / 255.0 - 1});
  const Vec3 q = shading_normal_at(*png, 0.4, 0.6);
  EXPECT_NEAR(q.x, l.x, 1e-6);
  EXPECT_NEAR(q.y, l.y, 1e-6);
  EXPECT_NEAR(q.z, l.z, 1e-6);
  const Vec3 ls = normalize(
      Vec3{2 * srgb(codes.u8[0]) - 1, 2 * srgb(codes.u8[1]) - 1, 2 * srgb(codes.u8[2]) - 1});
  EXPECT_GT(std::abs(l.x - ls.x), 0.01);  // the two rules differ on these codes
}

// Two materials naming one normal map share its image, read once.
TEST_F(BumpScene, NormalMapFileIsReadOnce) {
  test::write_tga(dir_ / "n.tga", 2, 2, [](int, int) { return std::tuple{128, 128, 255}; });
  const auto scene = build(
      "MakeNamedMaterial \"a\" \"string type\" \"diffuse\" \"string normalmap\" \"n.tga\"\n"
      "MakeNamedMaterial \"b\" \"string type\" \"conductor\" \"string normalmap\" \"n.tga\"\n");
  const auto& m = scene->materials;  // the default material, then a and b
  ASSERT_GE(m.size(), 2u);
  const auto* a = dynamic_cast<const NormalMap*>(m[m.size() - 2]->perturbation());
  const auto* b = dynamic_cast<const NormalMap*>(m[m.size() - 1]->perturbation());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(&a->image(), &b->image());
}

// A mix shades with the chosen material's bump map.
TEST_F(BumpScene, MixUsesTheChosenMaterialsBumpMap) {
  const auto scene = build(
      "Texture \"ramp\" \"float\" \"bilerp\" \"float v00\" 0 \"float v01\" 0 \"float v10\" 1 "
      "\"float v11\" 1\n"
      "MakeNamedMaterial \"a\" \"string type\" \"diffuse\" \"texture displacement\" \"ramp\"\n"
      "MakeNamedMaterial \"b\" \"string type\" \"diffuse\"\n"
      "Material \"mix\" \"string materials\" [ \"a\" \"b\" ] \"float amount\" 0\n" +
      kQuad);
  EXPECT_NEAR(shading_normal_at(*scene, 0.5, 0.5).x, -1.0 / std::sqrt(2.0), 1e-6);
}

TEST_F(BumpScene, WrongInputIsALocatedError) {
  const auto expect_error = [&](const std::string& world, const std::string& where,
                                const std::string& what) {
    test::expect_parse_error([&] { build(world); }, where, what);
  };
  expect_error(
      "Texture \"c\" \"spectrum\" \"constant\" \"rgb value\" [ 1 0 0 ]\n"
      "Material \"diffuse\" \"texture displacement\" \"c\"\n",
      "test.pbrt:6:20", "'c' is a spectrum texture");
  expect_error("Material \"diffuse\" \"string normalmap\" \"missing.png\"\n", "test.pbrt:5:20",
               "missing.png");
  std::ofstream(dir_ / "garbage.png") << "not a png";
  expect_error("Material \"conductor\" \"string normalmap\" \"garbage.png\"\n", "test.pbrt:5:22",
               "garbage.png");
}

// A diffuse plane (R = 0.5) bumped by d = 0.5 u, lit by a distant light of L = 3 from
// l = (−1, 0, −2)/√5 on the camera's side: every integrator sees the tilted normal
// ns = (−0.5, 0, 1)/√1.25, so the radiance is R L |l·ns|/π = 0.5·3·0.6/π (untilted it would be
// 0.5·3·0.894/π). The path tracer's estimate has no variance (float film: 1e-6); bdpt and the light
// tracer are tested by a Student t-test over 12 replicate renders (two-sided, false alarm 1e-6
// each).
TEST_F(BumpScene, EveryIntegratorSeesTheTiltedNormal) {
  const auto scene = build(
      "LightSource \"distant\" \"point3 from\" [ -1 0 -2 ] \"point3 to\" [ 0 0 0 ] "
      "\"rgb L\" [ 3 3 3 ]\n"
      "Texture \"ramp\" \"float\" \"bilerp\" \"float v00\" 0 \"float v01\" 0 \"float v10\" 0.5 "
      "\"float v11\" 0.5\n"
      "Material \"diffuse\" \"rgb reflectance\" [ 0.5 0.5 0.5 ] \"texture displacement\" \"ramp\"\n"
      "Shape \"trianglemesh\" \"point3 P\" [ -2 -2 0  2 -2 0  2 2 0  -2 2 0 ]\n"
      "  \"integer indices\" [ 0 1 2  0 2 3 ] \"point2 uv\" [ -2 -2  2 -2  2 2  -2 2 ]\n");
  const double expected = 0.5 * 3.0 * 0.6 / kPi;
  IntegratorSettings settings;
  settings.maxdepth = 1;
  const auto path = test::render_scene(*scene, "path", 4, settings, 1);
  EXPECT_NEAR(test::region_mean(*path.film, 0, 0, 8, 8).mean, expected,
              1e-6 * expected);  // float film
  for (const char* integrator : {"bdpt", "lighttracer"}) {
    constexpr int kReplicates = 12;
    double s = 0.0, s2 = 0.0;
    for (int k = 0; k < kReplicates; ++k) {
      const double m =
          test::region_mean(*test::render_scene(*scene, integrator, 16, settings, 100 + k).film, 1,
                            1, 7, 7)
              .mean;
      s += m;
      s2 += m * m;
    }
    const double mean = s / kReplicates;
    const double sd = std::sqrt(std::max(0.0, (s2 - s * mean) / (kReplicates - 1)));
    const double t = (mean - expected) / (sd / std::sqrt(double(kReplicates)));
    EXPECT_LT(std::abs(t), mc::student_t_quantile(1 - 0.5e-6, kReplicates - 1))
        << integrator << ": " << mean << " vs " << expected;
  }
}

// A white diffuse sphere with a strong bump map under a uniform environment of radiance 1: the
// path tracer's pixel means stay ≤ 1 (|z| < 5 per pixel region, false alarm < 3e-7).
TEST_F(BumpScene, WhiteBumpedSphereInAFurnaceReturnsAtMostOne) {
  const auto scene = build(
      "LightSource \"infinite\" \"rgb L\" [ 1 1 1 ]\n"
      "Texture \"ramp\" \"float\" \"bilerp\" \"float v00\" 0 \"float v01\" 0.3 \"float v10\" 0.2 "
      "\"float v11\" 0\n"
      "Material \"diffuse\" \"rgb reflectance\" [ 1 1 1 ] \"texture displacement\" \"ramp\"\n"
      "Shape \"sphere\" \"float radius\" 1\n");
  IntegratorSettings settings;
  settings.maxdepth = 20;
  const auto r = test::render_scene(*scene, "path", 64, settings, 3);
  const auto m = test::region_mean(*r.film, 2, 2, 6, 6);
  EXPECT_LT(m.mean, 1.0 + 5 * m.standard_error + 1e-12) << m.mean;
  EXPECT_GT(m.mean, 0.5);
}

}  // namespace
}  // namespace ruleta::render
