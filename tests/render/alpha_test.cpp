// Alpha cut-outs (render/alpha.h): camera, bounce and shadow rays through a checkerboard alpha
// and a constant fractional alpha on meshes, bilinear patches and spheres, light sampling of a
// cut-out emitter (triangles, bilinear patches, a disk) against BSDF sampling and Lambert's
// closed form, alpha read in object space inside instances, and the scene-file forms of "alpha".
//
// The statistical checks are two-sided z-tests at |z| < 5.3 (a false alarm with probability
// 1.2e-7 each, at most 8 per test: ≤ 1e-6 per test), with fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/pbrt/parser.h"
#include "light_test_util.h"
#include "mc/rng.h"
#include "mc/warps.h"
#include "render/lights/diffuse_area.h"
#include "render/scene.h"
#include "render/scene_builder.h"
#include "render_scene_util.h"

namespace ruleta::render {
namespace {

constexpr double kZ = 5.3;

// A quad [-h, h]² at height z facing +z (uv = ((x + h)/2h, (y + h)/2h)), with extra shape
// parameters.
std::string quad(double h, double z, const std::string& extra = "", bool face_down = false) {
  const std::string H = std::to_string(h), M = std::to_string(-h), Z = std::to_string(z);
  const std::string idx = face_down ? "[0 2 1 0 3 2]" : "[0 1 2 0 2 3]";
  return "Shape \"trianglemesh\" \"point3 P\" [" + M + " " + M + " " + Z + " " + H + " " + M + " " +
         Z + " " + H + " " + H + " " + Z + " " + M + " " + H + " " + Z + "] \"integer indices\" " +
         idx + " \"point2 uv\" [0 0 1 0 1 1 0 1] " + extra + "\n";
}

// The same square [-h, h]² at height z as one bilinear patch (p00, p10, p01, p11), with the same
// uv and orientation (dp/du × dp/dv = +z; face down swaps the roles of u and v).
std::string patch(double h, double z, const std::string& extra = "", bool face_down = false) {
  const std::string H = std::to_string(h), M = std::to_string(-h), Z = std::to_string(z);
  const std::string along_x = H + " " + M + " " + Z + " ", along_y = M + " " + H + " " + Z + " ";
  const std::string corners = M + " " + M + " " + Z + " " +
                              (face_down ? along_y + along_x : along_x + along_y) + H + " " + H +
                              " " + Z;
  const std::string uv = face_down ? "[0 0 0 1 1 0 1 1]" : "[0 0 1 0 0 1 1 1]";
  return "Shape \"bilinearmesh\" \"point3 P\" [" + corners + "] \"point2 uv\" " + uv + " " + extra +
         "\n";
}

using SquareShape = std::string (*)(double, double, const std::string&, bool);

const char* kHeader =
    "Film \"rgb\" \"integer xresolution\" 8 \"integer yresolution\" 8\n"
    "Camera \"perspective\"\nWorldBegin\n";

// An emitting quad [-2, 2]² at z = −1 facing +z, behind whatever the test puts at z ≥ 0.
std::string backdrop() {
  return "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\n" + quad(2.0, -1.0) +
         "AttributeEnd\n";
}

std::unique_ptr<Scene> scene(const std::string& world, int* unsupported = nullptr) {
  BuildOptions b;
  if (unsupported)
    b.diag.unsupported = [unsupported](const io::SourceLocation&, const std::string&) {
      ++*unsupported;
    };
  return build_scene(io::parse_pbrt_string(kHeader + world, "test.pbrt", ".", b.diag), b);
}

// |k/n − p| in standard errors of a binomial proportion under the hypothesis p.
double binomial_z(long k, long n, double p) {
  return (double(k) / n - p) / std::sqrt(p * (1.0 - p) / n);
}

// The checkerboard of the tests: 4 × 4 cells over uv ∈ [0, 1]², tex2 (alpha 0) on odd cells.
const char* kCheckerAlpha =
    "Texture \"holes\" \"float\" \"checkerboard\" \"float uscale\" 4 \"float vscale\" 4 "
    "\"float tex1\" 1 \"float tex2\" 0\n";

// Whether (x, y) of the quad [-1, 1]² lies in an open cell (u = (x + 1)/2: 4u = 2(x + 1)), and
// its distance to the nearest cell edge.
bool open_cell(double x, double y, double& edge) {
  const double a = 2.0 * (x + 1.0), b = 2.0 * (y + 1.0);
  edge = std::min({a - std::floor(a), std::ceil(a) - a, b - std::floor(b), std::ceil(b) - b});
  return ((long(std::floor(a)) + long(std::floor(b))) & 1) != 0;
}

// Rays crossing the checkerboard quad at uniform points (x, y): camera rays straight down,
// or shadow segments slanted from z = 2 to z = −0.5. Each passes exactly where its crossing
// lies in an open cell (away from the cell edges), and half of them pass.
void expect_checkerboard_passes(SquareShape square, bool shadow, std::uint64_t seed) {
  const auto s = scene(std::string(kCheckerAlpha) +
                       square(1.0, 0.0, "\"texture alpha\" \"holes\"", false) + backdrop());
  mc::RandomStream rng(seed, 0);
  const long n = 200000;
  long passed = 0, wrong = 0;
  for (long i = 0; i < n; ++i) {
    const double x = 2.0 * rng.uniform53() - 1.0, y = 2.0 * rng.uniform53() - 1.0;
    bool through;
    if (shadow) {
      const Vec3 o{x + 0.5, y - 0.25, 2.0}, e{x - 0.125, y + 0.0625, -0.5};
      through = !s->accel.occluded(Ray{o, e - o, 1.0});
    } else {
      const auto si = s->intersect(Ray{{x, y, 2.0}, {0.0, 0.0, -1.0}, kInfinity});
      ASSERT_TRUE(si.has_value());
      through = si->area_light != nullptr;
    }
    passed += through;
    double edge;
    if (open_cell(x, y, edge) != through && edge > 1e-6) ++wrong;
  }
  EXPECT_EQ(wrong, 0) << "rays disagree with the alpha where they cross";
  EXPECT_LT(std::abs(binomial_z(passed, n, 0.5)), kZ) << passed << " of " << n;
}

TEST(Alpha, CheckerboardPassesCameraRaysThroughItsOpenCells) {
  expect_checkerboard_passes(quad, false, 11);
}

TEST(Alpha, CheckerboardPassesShadowRaysThroughItsOpenCells) {
  expect_checkerboard_passes(quad, true, 12);
}

TEST(Alpha, BilinearCheckerboardPassesCameraAndShadowRaysThroughItsOpenCells) {
  expect_checkerboard_passes(patch, false, 13);
  expect_checkerboard_passes(patch, true, 14);
}

// Camera rays and shadow rays through `layers` quads of constant alpha 0.3: each passes with
// probability 0.7, independently of the others.
void expect_transmission(const std::string& world, double expected, std::uint64_t seed) {
  const auto s = scene(world + backdrop());
  mc::RandomStream rng(seed, 0);
  const long n = 200000;
  long through = 0, unblocked = 0;
  for (long i = 0; i < n; ++i) {
    const double x = 1.2 * rng.uniform53() - 0.6, y = 1.2 * rng.uniform53() - 0.6;
    const Vec3 o{x, y, 3.0}, d{0.05 * rng.uniform53(), -0.05 * rng.uniform53(), -1.0};
    const auto si = s->intersect(Ray{o, d, kInfinity});
    ASSERT_TRUE(si.has_value());
    through += si->area_light != nullptr;
    unblocked += !s->accel.occluded(Ray{o, d, 3.5});  // ends at z = −0.5
  }
  EXPECT_LT(std::abs(binomial_z(through, n, expected)), kZ) << through << " of " << n;
  EXPECT_LT(std::abs(binomial_z(unblocked, n, expected)), kZ) << unblocked << " of " << n;
}

TEST(Alpha, ConstantAlphaTransmitsItsComplement) {
  expect_transmission(quad(1.0, 0.0, "\"float alpha\" 0.3"), 0.7, 21);
}

TEST(Alpha, StackedFractionalLayersDecideIndependently) {
  expect_transmission(quad(1.0, 0.0, "\"float alpha\" 0.3") + quad(1.0, 1.0, "\"float alpha\" 0.3"),
                      0.49, 22);
}

TEST(Alpha, BilinearPatchTransmitsTheComplementOfItsAlpha) {
  expect_transmission(patch(1.0, 0.0, "\"float alpha\" 0.3"), 0.7, 26);
  // Two patches along every ray decide independently: 0.7².
  expect_transmission(
      patch(1.0, 0.0, "\"float alpha\" 0.3") + patch(1.0, 1.0, "\"float alpha\" 0.3"), 0.49, 27);
}

TEST(Alpha, SphereTestsBothOfItsRoots) {
  // Every ray crosses the sphere (center z = 1.4, radius 1.35, above the backdrop) twice, each
  // crossing passing with probability 0.7.
  expect_transmission(
      "AttributeBegin\nTranslate 0 0 1.4\n"
      "Shape \"sphere\" \"float radius\" 1.35 \"float alpha\" 0.3\nAttributeEnd\n",
      0.49, 23);
}

TEST(Alpha, DiskAndCylinderTestTheirHits) {
  expect_transmission("Shape \"disk\" \"float radius\" 2 \"float alpha\" 0.3\n", 0.7, 24);
  // A cylinder along x (center z = 1.4, radius 1.35): every ray crosses it twice.
  expect_transmission(
      "AttributeBegin\nTranslate 0 0 1.4\nRotate 90 0 1 0\n"
      "Shape \"cylinder\" \"float radius\" 1.35 \"float zmin\" -2 "
      "\"float zmax\" 2 \"float alpha\" 0.3\nAttributeEnd\n",
      0.49, 25);
}

TEST(Alpha, ZeroAlphaIsInvisibleAndOneIsOpaque) {
  const auto invisible = scene(quad(1.0, 0.0, "\"float alpha\" 0") + backdrop());
  const auto opaque = scene(quad(1.0, 0.0, "\"float alpha\" 1") + backdrop());
  EXPECT_EQ(opaque->accel.mesh(0).alpha, nullptr);  // no test installed
  ASSERT_NE(invisible->accel.mesh(0).alpha, nullptr);
  mc::RandomStream rng(31, 0);
  for (int i = 0; i < 1000; ++i) {
    const Ray r{{1.8 * rng.uniform53() - 0.9, 1.8 * rng.uniform53() - 0.9, 2.0}, {0, 0, -1}};
    EXPECT_NE(invisible->intersect(r)->area_light, nullptr);
    EXPECT_EQ(opaque->intersect(r)->area_light, nullptr);
    EXPECT_FALSE(invisible->accel.occluded(Ray{r.o, {0, 0, -2.5}, 1.0}));
    EXPECT_TRUE(opaque->accel.occluded(Ray{r.o, {0, 0, -2.5}, 1.0}));
  }
}

TEST(Alpha, DecisionDependsOnTheRayOnly) {
  const auto s = scene(quad(1.0, 0.0, "\"float alpha\" 0.5") + backdrop());
  mc::RandomStream rng(41, 0);
  for (int i = 0; i < 1000; ++i) {
    const Ray r{{1.8 * rng.uniform53() - 0.9, 1.8 * rng.uniform53() - 0.9, 2.0}, {0, 0, -1}};
    const bool first = s->intersect(r)->area_light != nullptr;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s->intersect(r)->area_light != nullptr, first);
  }
}

// Lambert's irradiance at the origin (normal +z) from a polygon of radiance 1:
// E = ½ |Σ θ_i n·normalize(a_i × a_{i+1})|, a_i the unit vectors toward the vertices.
double polygon_irradiance(const std::vector<Vec3>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3 a = normalize(v[i]), b = normalize(v[(i + 1) % v.size()]);
    sum += std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * normalize(cross(a, b)).z;
  }
  return 0.5 * std::abs(sum);
}

// Irradiance at the origin (normal +z) from the scene's area lights: by light sampling (every
// light, one sample each) and by cosine-weighted directions that hit an emitter.
void irradiance_estimates(const Scene& s, std::uint64_t seed, test::Estimate& nee,
                          test::Estimate& bsdf) {
  const LightSampleContext ref{{0, 0, 0}, {0, 0, 1}, {0, 0, 1}};
  const int n = 400000;
  nee = test::estimate(n, seed, [&](mc::RandomStream& rng) {
    double e = 0.0;
    for (const auto& light : s.lights) {
      const auto ls = light->sample_li(ref, {rng.uniform53(), rng.uniform53()});
      if (!ls || ls->wi.z <= 0.0) continue;
      const Vec3 o{0, 0, 1e-9};
      if (s.accel.occluded(Ray{o, ls->p_light - o, 1.0 - 1e-6})) continue;
      e += ls->radiance.r * ls->wi.z / ls->pdf_solid_angle;
    }
    return e;
  });
  bsdf = test::estimate(n, seed + 1, [&](mc::RandomStream& rng) {
    const Vec3 w = mc::square_to_cosine_hemisphere({rng.uniform53(), rng.uniform53()});
    const auto si = s.intersect(Ray{{0, 0, 1e-9}, w, kInfinity});
    if (!si || !si->area_light) return 0.0;
    return si->area_light->radiance(*si, -w).r * kPi;  // cos θ / pdf = π
  });
}

void expect_agree(const test::Estimate& a, const test::Estimate& b, double exact) {
  EXPECT_LT(std::abs(a.mean - exact), kZ * a.se) << a.mean << " ± " << a.se << " vs " << exact;
  EXPECT_LT(std::abs(b.mean - exact), kZ * b.se) << b.mean << " ± " << b.se << " vs " << exact;
  EXPECT_LT(std::abs(a.mean - b.mean), kZ * std::hypot(a.se, b.se));
  EXPECT_LT(a.se, 0.01 * exact);
  EXPECT_LT(b.se, 0.01 * exact);
}

// The light [-1, 1]² at z = 1 facing down; u < ½ (x < 0) open, the rest cut away.
void expect_half_cut_out_light_agrees(SquareShape square, std::uint64_t seed) {
  const auto s = scene(
      "Texture \"half\" \"float\" \"checkerboard\" \"float uscale\" 2 \"float vscale\" 1 "
      "\"float tex1\" 1 \"float tex2\" 0\n"
      "AreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\n" +
      square(1.0, 1.0, "\"texture alpha\" \"half\"", true));
  test::Estimate nee, bsdf;
  irradiance_estimates(*s, seed, nee, bsdf);
  const double open_half = polygon_irradiance({{-1, -1, 1}, {0, -1, 1}, {0, 1, 1}, {-1, 1, 1}});
  expect_agree(nee, bsdf, open_half);
}

void expect_fractional_light_agrees(SquareShape square, std::uint64_t seed) {
  const auto s = scene("AreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\n" +
                       square(1.0, 1.0, "\"float alpha\" 0.3", true));
  test::Estimate nee, bsdf;
  irradiance_estimates(*s, seed, nee, bsdf);
  const double full = polygon_irradiance({{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}});
  expect_agree(nee, bsdf, 0.3 * full);
}

TEST(Alpha, HalfCutOutLightSampledAndHitAlike) { expect_half_cut_out_light_agrees(quad, 51); }

TEST(Alpha, FractionalAlphaLightSampledAndHitAlike) { expect_fractional_light_agrees(quad, 61); }

// A rectangle patch light is sampled by its spherical rectangle (cosine-warped): the alpha of
// a sampled point is read at its patch parameters.
TEST(Alpha, HalfCutOutBilinearLightSampledAndHitAlike) {
  expect_half_cut_out_light_agrees(patch, 53);
}

TEST(Alpha, FractionalBilinearLightSampledAndHitAlike) {
  expect_fractional_light_agrees(patch, 63);
}

TEST(Alpha, FractionalDiskLightSampledAndHitAlike) {
  // A disk of radius 1 at height 1 facing down: E = π R²/(h² + R²) = π/2 without alpha.
  const auto s = scene(
      "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\nTranslate 0 0 1\n"
      "Rotate 180 1 0 0\nShape \"disk\" \"float radius\" 1 \"float alpha\" 0.3\nAttributeEnd\n");
  test::Estimate nee, bsdf;
  irradiance_estimates(*s, 91, nee, bsdf);
  expect_agree(nee, bsdf, 0.3 * kPi / 2.0);
}

// A diffuse floor lit by a half-cut-out light (x < −1.5 open) and a light of alpha 0.3, both
// facing down, seen through their cut-outs: path (MIS, light sampling only, BSDF sampling
// only) and randomwalk agree on 2 × 2 region means (Bonferroni z-tests, 1e-6 in all).
void expect_integrators_agree_under_cut_out_lights(SquareShape square, std::uint64_t seed) {
  const std::string light = "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [4 4 4]\n";
  const auto s = test::scene_from_text(
      "LookAt 0 0 5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" 70\n"
      "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\nWorldBegin\n"
      "Texture \"half\" \"float\" \"checkerboard\" \"float uscale\" 2 \"float vscale\" 1 "
      "\"float tex1\" 1 \"float tex2\" 0\n" +
      light + "Translate -1.5 0 0\n" + square(1.0, 1.5, "\"texture alpha\" \"half\"", true) +
      "AttributeEnd\n" + light + "Translate 1.5 0 0\n" +
      square(1.0, 1.5, "\"float alpha\" 0.3", true) + "AttributeEnd\n" + quad(4.0, 0.0));
  const std::vector<std::pair<std::string, Strategy>> variants = {{"path", Strategy::mis},
                                                                  {"path", Strategy::light},
                                                                  {"path", Strategy::bsdf},
                                                                  {"randomwalk", Strategy::mis}};
  std::vector<std::vector<test::RegionMean>> regions;
  std::vector<std::string> names;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    IntegratorSettings settings;
    settings.maxdepth = 3;
    settings.strategy = variants[v].second;
    const auto r = test::render_scene(*s, variants[v].first, 2048, settings, seed + v);
    auto& rv = regions.emplace_back();
    for (int k = 0; k < 4; ++k) {
      rv.push_back(
          test::region_mean(*r.film, 8 * (k % 2), 8 * (k / 2), 8 * (k % 2) + 8, 8 * (k / 2) + 8));
      EXPECT_LT(rv.back().standard_error, 0.03 * rv.back().mean) << v << " region " << k;
    }
    names.push_back(variants[v].first + " " + std::to_string(v));
  }
  test::expect_regions_agree(regions, 0, names,
                             [](std::size_t k) { return "region " + std::to_string(k); });
}

TEST(Alpha, IntegratorsAgreeUnderCutOutLights) {
  expect_integrators_agree_under_cut_out_lights(quad, 81);
}

TEST(Alpha, IntegratorsAgreeUnderCutOutBilinearLights) {
  expect_integrators_agree_under_cut_out_lights(patch, 85);
}

TEST(Alpha, ImagesDoNotDependOnTheThreadCount) {
  const auto s = test::scene_from_text(
      "LookAt 0 0 5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" 70\n"
      "Film \"rgb\" \"integer xresolution\" 24 \"integer yresolution\" 24\nWorldBegin\n"
      "LightSource \"infinite\" \"rgb L\" [1 1 1]\n" +
      std::string(kCheckerAlpha) + quad(1.0, 1.0, "\"texture alpha\" \"holes\"") +
      "Shape \"sphere\" \"float radius\" 0.8 \"float alpha\" 0.4\n" +
      quad(3.0, -1.0, "\"float alpha\" 0.6"));
  IntegratorSettings settings;
  settings.maxdepth = 4;
  const auto one = test::render_scene(*s, "path", 8, settings, 5, 1);
  const auto two = test::render_scene(*s, "path", 8, settings, 5, 2);
  EXPECT_EQ(one.film->image(), two.film->image());
}

// pbrt-v4's invisible area light: no ray hits it, light sampling sees all of it, unweighted.
void expect_zero_alpha_light_invisible_but_sampled(SquareShape square, std::uint64_t seed) {
  const auto s = scene("AreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\n" +
                       square(1.0, 1.0, "\"float alpha\" 0", true));
  test::Estimate nee, bsdf;
  irradiance_estimates(*s, seed, nee, bsdf);
  const double full = polygon_irradiance({{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}});
  EXPECT_LT(std::abs(nee.mean - full), kZ * nee.se) << nee.mean << " ± " << nee.se;
  EXPECT_LT(nee.se, 0.01 * full);
  EXPECT_EQ(bsdf.mean, 0.0);
  const auto ls = s->lights.at(0)->sample_li({{0, 0, 0}, {0, 0, 1}, {0, 0, 1}}, {0.3, 0.3});
  ASSERT_TRUE(ls.has_value());
  EXPECT_TRUE(ls->delta);
}

TEST(Alpha, ZeroAlphaLightIsInvisibleButSampled) {
  expect_zero_alpha_light_invisible_but_sampled(quad, 71);
  expect_zero_alpha_light_invisible_but_sampled(patch, 73);
}

TEST(Alpha, SceneFileFormsParseWithoutUnsupportedFindings) {
  int unsupported = 0;
  const auto a = scene(quad(1.0, 0.0, "\"float alpha\" 0.5"), &unsupported);
  const auto b = scene(std::string(kCheckerAlpha) + quad(1.0, 0.0, "\"texture alpha\" \"holes\""),
                       &unsupported);
  const auto c = scene("Shape \"sphere\" \"float alpha\" 0.25\n", &unsupported);
  const auto d = scene(std::string(kCheckerAlpha) + patch(1.0, 0.0, "\"texture alpha\" \"holes\""),
                       &unsupported);
  const auto opaque_patch = scene(patch(1.0, 0.0, "\"float alpha\" 1"), &unsupported);
  EXPECT_EQ(unsupported, 0);
  EXPECT_NE(a->accel.mesh(0).alpha, nullptr);
  EXPECT_NE(b->accel.mesh(0).alpha, nullptr);
  EXPECT_NE(c->accel.sphere(0).alpha, nullptr);
  EXPECT_NE(d->accel.analytic(0).alpha, nullptr);
  EXPECT_EQ(opaque_patch->accel.analytic(0).alpha, nullptr);  // no test installed
}

// An alpha that depends on the point, not on uv: stripes of width ½ across x (planar mapping
// s = 2x, t = 0; the checkerboard keeps the hit where ⌊s⌋ is even and cuts it where ⌊s⌋ is odd).
const char* kStripeAlpha =
    "Texture \"stripes\" \"float\" \"checkerboard\" \"string mapping\" \"planar\" "
    "\"vector v1\" [2 0 0] \"vector v2\" [0 0 0] \"float tex1\" 1 \"float tex2\" 0\n";

// pbrt-v4 tests an instanced shape's alpha at its point in object space (TransformedPrimitive::
// Intersect maps the ray into the instance, GeometricPrimitive::Intersect tests alpha on that hit
// before mapping it back: cpu/primitive.cpp). An object of one striped shape, instanced at
// Translate ½ 0 0, must then pass a ray at world (x, y) exactly where the same shape without
// instancing, left in object space, passes the ray at (x − ½, y) — camera rays and shadow rays.
// Read at world points instead, the stripes would not move with the instance: the shape placed
// at Translate ½ 0 0 without instancing shows that reading, which disagrees wherever the ray
// meets the shape away from a stripe edge (the stripes move by a whole stripe).
void expect_instanced_alpha_in_object_space(const std::string& shape, std::uint64_t seed) {
  const std::string texture(kStripeAlpha);
  const auto instanced = scene(texture + "ObjectBegin \"card\"\n" + shape +
                               "ObjectEnd\nAttributeBegin\nTranslate 0.5 0 0\n"
                               "ObjectInstance \"card\"\nAttributeEnd\n" +
                               backdrop());
  const auto in_object_space = scene(texture + shape + backdrop());
  const auto placed = scene(texture + "AttributeBegin\nTranslate 0.5 0 0\n" + shape +
                            "AttributeEnd\n" + backdrop());
  auto passes = [](const Scene& s, double x, double y, bool shadow) {
    if (shadow) return !s.accel.occluded(Ray{{x, y, 2.0}, {0.0, 0.0, -1.0}, 2.5});
    const auto si = s.intersect(Ray{{x, y, 2.0}, {0.0, 0.0, -1.0}, kInfinity});
    return si && si->area_light != nullptr;
  };
  mc::RandomStream rng(seed, 0);
  const long n = 20000;
  long wrong = 0, world_space_disagrees = 0, cut = 0;
  for (long i = 0; i < n; ++i) {
    const double x = 2.0 * rng.uniform53() - 0.5, y = 2.0 * rng.uniform53() - 1.0;
    const double stripe = 2.0 * (x - 0.5);  // s in object space
    if (std::min(stripe - std::floor(stripe), std::ceil(stripe) - stripe) < 1e-6) continue;
    for (bool shadow : {false, true}) {
      const bool through = passes(*instanced, x, y, shadow);
      wrong += through != passes(*in_object_space, x - 0.5, y, shadow);
      world_space_disagrees += through != passes(*placed, x, y, shadow);
      cut += through && (long(std::floor(stripe)) & 1) != 0;
    }
  }
  EXPECT_EQ(wrong, 0) << "instanced alpha not read in object space";
  // Most rays meet the shape (the square all, the disk π/4, the sphere 0.81 π/4 of them), and
  // each of those disagrees.
  EXPECT_GT(world_space_disagrees, n / 4);
  EXPECT_GT(cut, n / 4);  // rays through the cut-away stripes
}

TEST(Alpha, InstancedShapesReadTheirAlphaInObjectSpace) {
  expect_instanced_alpha_in_object_space(quad(1.0, 0.0, "\"texture alpha\" \"stripes\""), 101);
  expect_instanced_alpha_in_object_space(patch(1.0, 0.0, "\"texture alpha\" \"stripes\""), 102);
  expect_instanced_alpha_in_object_space(
      "Shape \"disk\" \"float radius\" 1 \"texture alpha\" \"stripes\"\n", 103);
  expect_instanced_alpha_in_object_space(
      "Shape \"sphere\" \"float radius\" 0.9 \"texture alpha\" \"stripes\"\n", 104);
}

void expect_located_error(const std::string& world, const std::string& needle) {
  try {
    scene(world);
    ADD_FAILURE() << "no error for: " << world;
  } catch (const io::ParseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test.pbrt:"), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(Alpha, UnknownOrSpectrumTextureIsALocatedError) {
  expect_located_error(std::string(kCheckerAlpha) + quad(1.0, 0.0, "\"texture alpha\" \"hole\""),
                       "no float texture named 'hole'");
  expect_located_error("Texture \"red\" \"spectrum\" \"constant\" \"rgb value\" [1 0 0]\n" +
                           quad(1.0, 0.0, "\"texture alpha\" \"red\""),
                       "is a spectrum texture");
}

}  // namespace
}  // namespace ruleta::render
