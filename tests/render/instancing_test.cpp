// Object instancing through Embree instances (accel.h, "Instancing"): an object instanced N
// times gives the hits and the image of the same geometry written out N times (up to float
// rounding: Embree maps the ray into the object in single precision), its triangles are stored
// once whatever N is, spheres in objects are placed per instance, area lights in objects are an
// unsupported finding, and misused or unknown object names are located errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/pbrt/parser.h"
#include "mc/rng.h"
#include "mc/warps.h"
#include "render/scene.h"
#include "render/scene_builder.h"
#include "render_scene_util.h"

namespace ruleta::render {
namespace {

const char* kHeader =
    "LookAt 0 0 -14  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" 50\n"
    "Film \"rgb\" \"integer xresolution\" 48 \"integer yresolution\" 48\n"
    "Sampler \"independent\" \"integer pixelsamples\" 4\nWorldBegin\n"
    "LightSource \"point\" \"point3 from\" [2 3 -6] \"rgb I\" [20 20 20]\n"
    "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [2 2 2] \"bool twosided\" true\n"
    "Shape \"trianglemesh\" \"point3 P\" [-3 5 -9  3 5 -9  3 7 -9  -3 7 -9]"
    " \"integer indices\" [0 1 2 0 2 3]\nAttributeEnd\n";

// The object's shapes: a quad with uvs and varying vertex normals (red diffuse, moved inside the
// object) and a triangle without normals (a conductor).
const char* kObjectShapes =
    "AttributeBegin\n"
    "Material \"diffuse\" \"rgb reflectance\" [0.8 0.2 0.2]\n"
    "Translate 0 0 0.5\n"
    "Shape \"trianglemesh\" \"point3 P\" [-1 -1 0  1 -1 0  1 1 0  -1 1 0]\n"
    "  \"integer indices\" [0 1 2 0 2 3] \"point2 uv\" [0 0 1 0 1 1 0 1]\n"
    "  \"normal N\" [-0.3 -0.3 -1  0.3 -0.3 -1  0.3 0.3 -1  -0.3 0.3 -1]\n"
    "AttributeEnd\n"
    "Material \"conductor\"\n"
    "Shape \"trianglemesh\" \"point3 P\" [-1.2 -1.2 -0.2  1.2 -1.2 -0.4  0 1.3 -0.3]\n"
    "  \"integer indices\" [0 1 2]\n";

const std::vector<std::string> kPlacements = {
    "", "Translate 3 0 0\nRotate 30 0 1 0\n", "Translate -3 1 0\nScale 1 2 0.5\n",
    "Translate 0 -3 0\nScale -1 1 1\n", "Translate 0 3 1\nRotate 70 1 1 0\nScale 0.7 0.7 0.7\n"};

std::string instanced(std::size_t n) {
  std::string s = std::string("ObjectBegin \"thing\"\n") + kObjectShapes + "ObjectEnd\n";
  for (std::size_t i = 0; i < n; ++i)
    s += "AttributeBegin\n" + kPlacements[i % kPlacements.size()] +
         "ObjectInstance \"thing\"\nAttributeEnd\n";
  return s;
}

std::string written_out(std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i)
    s +=
        "AttributeBegin\n" + kPlacements[i % kPlacements.size()] + kObjectShapes + "AttributeEnd\n";
  return s;
}

std::unique_ptr<Scene> scene(const std::string& world, int* unsupported = nullptr,
                             std::string* first = nullptr) {
  BuildOptions b;
  b.diag.unsupported = [=](const io::SourceLocation& loc, const std::string& msg) {
    if (unsupported && (*unsupported)++ == 0 && first) *first = io::format_warning(loc, msg);
  };
  return build_scene(io::parse_pbrt_string(kHeader + world, "test.pbrt", ".", b.diag), b);
}

double max_difference(Vec3 a, Vec3 b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

TEST(Instancing, HitsMatchTheGeometryWrittenOut) {
  const auto inst = scene(instanced(kPlacements.size()));
  const auto flat = scene(written_out(kPlacements.size()));
  EXPECT_EQ(inst->accel.object_count(), 1);
  mc::RandomStream rng(3, 0);
  int hits = 0, disagreements = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Vec3 o{12.0 * rng.uniform53() - 6.0, 12.0 * rng.uniform53() - 6.0, -10.0};
    const Vec3 target{8.0 * rng.uniform53() - 4.0, 8.0 * rng.uniform53() - 4.0, 0.0};
    const Ray r{o, target - o, kInfinity};
    const auto a = inst->intersect(r), b = flat->intersect(r);
    if (a.has_value() != b.has_value()) {
      ++disagreements;  // a ray grazing an edge, decided by float rounding
      continue;
    }
    if (!a) continue;
    ++hits;
    const double tol = 1e-5;
    if (max_difference(a->p, b->p) > tol) {  // another surface, as above
      ++disagreements;
      continue;
    }
    EXPECT_STREQ(a->material->name(), b->material->name());
    EXPECT_LT(max_difference(a->ng, b->ng), tol);
    EXPECT_LT(max_difference(a->ns, b->ns), tol);
    EXPECT_LT(max_difference(a->shading.s, b->shading.s), tol);
    EXPECT_LT(max_difference(a->dpdu, b->dpdu), tol * (1.0 + length(b->dpdu)));
    EXPECT_LT(max_difference(a->dpdv, b->dpdv), tol * (1.0 + length(b->dpdv)));
    EXPECT_NEAR(a->uv.x, b->uv.x, tol);
    EXPECT_NEAR(a->uv.y, b->uv.y, tol);
    EXPECT_NEAR(a->t, b->t, tol * b->t);
    EXPECT_NEAR(a->offset, b->offset, 1e-6 * b->offset);
    EXPECT_LT(max_difference(a->wo, b->wo), 1e-12);
    // Shadow rays agree too.
    const Vec3 below = a->p + a->ng * 0.01;
    const Ray s{below, Vec3{2, 3, -6} - below, 1.0};
    EXPECT_EQ(inst->accel.occluded(s), flat->accel.occluded(s));
  }
  EXPECT_GT(hits, n / 5);
  EXPECT_LE(disagreements, n / 1000) << "of " << n;
}

TEST(Instancing, RendersLikeTheGeometryWrittenOut) {
  const auto inst = scene(instanced(kPlacements.size()));
  const auto flat = scene(written_out(kPlacements.size()));
  IntegratorSettings settings;
  settings.maxdepth = 4;
  const auto a = test::render_scene(*inst, "path", 4, settings, 9);
  const auto b = test::render_scene(*flat, "path", 4, settings, 9);
  const auto ia = a.film->image(), ib = b.film->image();
  ASSERT_EQ(ia.size(), ib.size());
  std::size_t differ = 0;
  double sa = 0.0, sb = 0.0;
  for (std::size_t i = 0; i < ia.size(); ++i) {
    sa += ia[i];
    sb += ib[i];
    if (std::abs(ia[i] - ib[i]) > 1e-4 * (std::abs(ib[i]) + 1e-3)) ++differ;
  }
  // Every value within float rounding but for the few samples that float rounding sends along
  // another path (a grazing edge).
  EXPECT_LE(differ, ia.size() / 100) << "of " << ia.size();
  EXPECT_NEAR(sa, sb, 2e-3 * sb);
}

TEST(Instancing, TrianglesAreStoredOncePerObject) {
  const auto one = scene(instanced(1));
  const auto many = scene(instanced(200));
  // The header's light quad: 2 triangles; the object: 3.
  EXPECT_EQ(one->accel.stored_triangle_count(), 2u + 3u);
  EXPECT_EQ(many->accel.stored_triangle_count(), 2u + 3u);
  EXPECT_EQ(many->accel.geometry_count(), 1 + 200);
  EXPECT_EQ(scene(written_out(200))->accel.stored_triangle_count(), 2u + 600u);
}

TEST(Instancing, SpheresInObjectsArePlacedPerInstance) {
  // The unread parameter is reported once, at the first instance.
  int unsupported = 0;
  const auto s = scene(
      "ObjectBegin \"ball\"\nTranslate 0 0 1\n"
      "Shape \"sphere\" \"float radius\" 0.5 \"float bogus\" 1\nObjectEnd\n"
      "AttributeBegin\nTranslate 2 0 0\nObjectInstance \"ball\"\nAttributeEnd\n"
      "AttributeBegin\nTranslate -2 0 0\nScale 2 2 2\nObjectInstance \"ball\"\nAttributeEnd\n",
      &unsupported);
  EXPECT_EQ(unsupported, 1);
  const auto a = s->intersect(Ray{{2, 0, -5}, {0, 0, 1}, kInfinity});
  const auto b = s->intersect(Ray{{-2, 0, -5}, {0, 0, 1}, kInfinity});
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(a->p.z, 0.5, 1e-9);
  EXPECT_NEAR(b->p.z, 1.0, 1e-9);  // center z = 2, radius 1
  EXPECT_FALSE(s->intersect(Ray{{0, 0, -5}, {0, 0, 1}, kInfinity}).has_value());
}

TEST(Instancing, AlphaCutOutsWorkThroughInstances) {
  // Two instances of a quad of alpha 0.3 along the rays: 0.7² of them pass both (binomial
  // z-test, |z| < 5.3).
  const auto s = scene(
      "ObjectBegin \"veil\"\nShape \"trianglemesh\" \"point3 P\" [-1 -1 0  1 -1 0  1 1 0  -1 1 0]"
      " \"integer indices\" [0 1 2 0 2 3] \"float alpha\" 0.3\nObjectEnd\n"
      "AttributeBegin\nObjectInstance \"veil\"\nAttributeEnd\n"
      "AttributeBegin\nTranslate 0 0 1\nScale 2 2 1\nObjectInstance \"veil\"\nAttributeEnd\n");
  mc::RandomStream rng(17, 0);
  const long n = 100000;
  long through = 0, unblocked = 0;
  for (long i = 0; i < n; ++i) {
    const Vec3 o{1.6 * rng.uniform53() - 0.8, 1.6 * rng.uniform53() - 0.8, -3.0};
    const Vec3 d{0.0, 0.0, 1.0};
    through += !s->intersect(Ray{o, d, kInfinity}).has_value();
    unblocked += !s->accel.occluded(Ray{o, d, 6.0});
  }
  const double p = 0.49, se = std::sqrt(p * (1 - p) / n);
  EXPECT_LT(std::abs(double(through) / n - p), 5.3 * se) << through;
  EXPECT_LT(std::abs(double(unblocked) / n - p), 5.3 * se) << unblocked;
}

TEST(Instancing, AreaLightsInObjectsAreUnsupportedAndDropped) {
  int unsupported = 0;
  std::string first;
  const auto s = scene(
      "ObjectBegin \"lamp\"\nAreaLightSource \"diffuse\"\nShape \"sphere\"\nObjectEnd\n"
      "ObjectInstance \"lamp\"\n",
      &unsupported, &first);
  EXPECT_EQ(unsupported, 1);
  EXPECT_EQ(first.rfind("test.pbrt:", 0), 0u) << first;
  EXPECT_NE(first.find("area lights are not supported with object instancing"), std::string::npos);
  const auto hit = s->intersect(Ray{{0, 0, -5}, {0, 0, 1}, kInfinity});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->area_light, nullptr);
}

std::string error_of(const std::string& world) {
  try {
    scene(world);
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(Instancing, MisusedOrUnknownObjectsAreLocatedErrors) {
  // kHeader has 10 lines: the world starts at line 11.
  const std::pair<const char*, const char*> cases[] = {
      {"ObjectInstance \"nothing\"\n", "test.pbrt:11:1: object 'nothing' is not defined"},
      {"ObjectBegin \"a\"\nObjectBegin \"b\"\n", "test.pbrt:12:1: ObjectBegin inside"},
      {"ObjectBegin \"a\"\nObjectInstance \"a\"\nObjectEnd\n",
       "test.pbrt:12:1: ObjectInstance inside the definition of 'a'"},
      {"ObjectBegin \"a\"\nObjectEnd\nObjectBegin \"a\"\nObjectEnd\n",
       "test.pbrt:13:1: object 'a' redefined"},
      {"ObjectBegin \"a\"\nObjectEnd\nScale 0 1 1\nObjectInstance \"a\"\n",
       "test.pbrt:14:1: ObjectInstance: its transform is singular"},
  };
  for (const auto& [world, error] : cases)
    EXPECT_EQ(error_of(world).rfind(error, 0), 0u) << error_of(world);
}

}  // namespace
}  // namespace ruleta::render
