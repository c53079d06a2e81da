// Values the scene builder must refuse, each with the location of the directive or parameter
// that carries it (what scripts/fuzz-scenes finds): positions beyond the range Embree can trace
// rays in (Embree aborts on a vertex at 1e30), optical constants whose Fresnel terms overflow
// (η = 1e308 gives NaN samples), negative colours.
// A reflectance above 1 is clamped with a warning, as pbrt-v4 clamps it. And a scene just inside
// the range renders without a NaN.
#include <gtest/gtest.h>

#include <string>
#include <typeinfo>
#include <vector>

#include "io/pbrt/diagnostics.h"
#include "render/render_scene_util.h"

namespace ruleta::test {
namespace {

// Lines 1–4 of every scene here.
const std::string kHeader =
    "LookAt 0 0 -5  0 0 0  0 1 0\n"
    "Camera \"perspective\" \"float fov\" [ 45 ]\n"
    "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\n"
    "WorldBegin\n";
const std::string kLight = "LightSource \"point\" \"point3 from\" [ 0 0 -4 ] \"rgb I\" [ 5 5 5 ]\n";
const std::string kTriangle = "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n";

// Builds `text` and returns the ParseError's what() ("" when it builds).
std::string build_error(const std::string& text) {
  try {
    render::BuildOptions b;
    b.diag = [](const io::SourceLocation&, const std::string&) {};
    render::build_scene(io::parse_pbrt_string(text, "test.pbrt", "."), b);
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& text, const std::string& where, const std::string& message) {
  const std::string what = build_error(text);
  EXPECT_EQ(what.rfind("test.pbrt:" + where + ": ", 0), 0u) << what;
  EXPECT_NE(what.find(message), std::string::npos) << what;
}

TEST(SceneValidation, PositionsBeyondTheTraceableRange) {
  const std::string range = "outside the range rays can be traced in";
  expect_error(
      kHeader + kLight + "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1e30 -1 0  0 1 0 ]\n",
      "6:1", "a vertex lies at (1e+30, -1, 0) in world space, " + range);
  // Finite in the file, beyond the range after the transform.
  expect_error(kHeader + kLight + "Translate 2e15 0 0\n" + kTriangle, "7:1", range);
  expect_error(kHeader + kLight + "Shape \"sphere\" \"float radius\" [ 1e16 ]\n", "6:1",
               "sphere: its bounding box");
  expect_error(kHeader + "LightSource \"point\" \"point3 from\" [ 0 0 -2e15 ]\n" + kTriangle, "5:1",
               "point light: its position");
  expect_error(
      "LookAt 0 0 -2e15  0 0 0  0 1 0\nCamera \"perspective\"\nWorldBegin\n" + kLight + kTriangle,
      "2:1", "camera: its position");
}

TEST(SceneValidation, OpticalConstantsAndColours) {
  expect_error(kHeader + kLight +
                   "Material \"conductor\" \"rgb eta\" [ 0.2 1e308 1.1 ] \"rgb k\" [ 3 2 2 ]\n" +
                   kTriangle,
               "6:22", "'eta' must lie in (0, 10000], got 1e+308");
  expect_error(kHeader + kLight +
                   "Material \"conductor\" \"rgb eta\" [ 0.2 0.9 1.1 ] \"rgb k\" [ 3 -2 2 ]\n" +
                   kTriangle,
               "6:48", "'k' must lie in [0, 10000], got -2");
  expect_error(kHeader + kLight + "Material \"conductor\" \"float eta\" [ 0 ]\n" + kTriangle,
               "6:22", "'eta' must lie in (0, 10000]");
  expect_error(kHeader + kLight + "Material \"dielectric\" \"float eta\" [ 1e5 ]\n" + kTriangle,
               "6:1", "eta must lie in (0, 10000], got 100000");
  expect_error(
      kHeader + kLight + "Material \"diffuse\" \"rgb reflectance\" [ 0.5 -0.1 0.5 ]\n" + kTriangle,
      "6:20", "'reflectance' must not be negative, got -0.1");
  expect_error(kHeader + "LightSource \"point\" \"rgb I\" [ -1 1 1 ]\n" + kTriangle, "5:21",
               "'I' must not be negative");
  expect_error(kHeader + kLight + "AreaLightSource \"diffuse\" \"rgb L\" [ 1 1 -3 ]\n" + kTriangle,
               "6:27", "'L' must not be negative");
  // In range, conductors and glass build.
  EXPECT_EQ(build_error(kHeader + kLight +
                        "Material \"conductor\" \"rgb eta\" [ 0.2 0.9 1.1 ] \"rgb k\" [ 0 2 2 ]\n" +
                        kTriangle),
            "");
  EXPECT_EQ(build_error(kHeader + kLight + "Material \"dielectric\" \"float eta\" [ 1.33 ]\n" +
                        kTriangle),
            "");
}

TEST(SceneValidation, BsdfChecksAreLocatedAndDegenerateEmittersSkipped) {
  // A constant roughness is checked at its parameter.
  expect_error(
      kHeader + kLight +
          "Material \"conductor\" \"float roughness\" [ -0.5 ] \"bool remaproughness\" false\n" +
          kTriangle,
      "6:22", "material 'conductor': 'roughness' must be finite and non-negative");
  // The pixel filter's own check, with the filter's location.
  expect_error(
      "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\"\nPixelFilter \"box\" \"float xradius\" "
      "[ -1 ]\n"
      "WorldBegin\n" +
          kLight + kTriangle,
      "3:1", "filter 'box': filter radius must be positive");
  // An emitting mesh with a zero-area triangle: that one emits nothing, with one warning.
  std::vector<std::string> warnings;
  render::BuildOptions b;
  b.diag = [&](const io::SourceLocation& loc, const std::string& m) {
    warnings.push_back(std::to_string(loc.line) + ":" + std::to_string(loc.column) + " " + m);
  };
  const auto scene = render::build_scene(
      io::parse_pbrt_string(
          kHeader + "AreaLightSource \"diffuse\" \"rgb L\" [ 1 1 1 ]\n"
                    "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0  2 2 0 ]\n"
                    "  \"integer indices\" [ 0 1 2  0 1 1 ]\n",
          "test.pbrt", "."),
      b);
  EXPECT_EQ(scene->lights.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "6:1 shape 'trianglemesh': 1 of 2 emitting triangles have no area and emit nothing");
}

TEST(SceneValidation, ReflectanceAboveOneIsClampedWithAWarning) {
  std::vector<std::string> warnings;
  render::BuildOptions b;
  b.diag = [&](const io::SourceLocation& loc, const std::string& m) {
    warnings.push_back(std::to_string(loc.line) + ":" + std::to_string(loc.column) + " " + m);
  };
  const auto scene = render::build_scene(
      io::parse_pbrt_string(kHeader + kLight +
                                "Material \"diffuse\" \"rgb reflectance\" [ 1.5 0.5 0.5 ]\n" +
                                kTriangle,
                            "test.pbrt", "."),
      b);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("6:20"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("reflectance above 1 clamped to it"), std::string::npos)
      << warnings[0];
}

TEST(SceneValidation, AFarButTraceableSceneRendersWithoutNaN) {
  // Camera, light and a huge triangle near the limit (1e14 of 1e15): every ray stays valid.
  const std::string text =
      "LookAt 0 0 -1e14  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 45 ]\n"
      "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n"
      "LightSource \"point\" \"point3 from\" [ 0 0 -9e13 ] \"rgb I\" [ 1e28 1e28 1e28 ]\n"
      "AreaLightSource \"diffuse\" \"rgb L\" [ 1 1 1 ]\n"
      "Shape \"trianglemesh\" \"point3 P\" [ -1e14 -1e14 0  1e14 -1e14 0  0 1e14 0 ]\n";
  const auto scene = scene_from_text(text);
  for (const char* integrator : {"path", "bdpt", "lighttracer"}) {
    render::IntegratorSettings s;
    s.maxdepth = 4;
    const Rendered r = render_scene(*scene, integrator, 2, s, 1, 1);
    EXPECT_EQ(r.stats.nan_samples, 0u) << integrator;
  }
}

// Every parameter the builder reads, given with an empty list or with one value too many for a
// single value, is refused with one ParseError at the parameter's declaration — never an
// std::out_of_range from an unchecked value, never a silent default. Each directive is placed
// on line 6 with the parameter's declaration at a known column.
TEST(SceneValidation, EveryParameterChecksItsValueCountAtItsLocation) {
  struct Site {
    std::string directive;  // up to the parameter list
    std::vector<std::string> names;
    bool before_world = false;
  };
  const std::vector<Site> sites = {
      {"Material \"diffuse\"", {"reflectance", "displacement", "normalmap"}},
      {"Material \"conductor\"",
       {"eta", "k", "reflectance", "roughness", "uroughness", "vroughness", "remaproughness"}},
      {"Material \"dielectric\"",
       {"eta", "roughness", "uroughness", "vroughness", "remaproughness"}},
      {"Material \"thindielectric\"", {"eta"}},
      {"Material \"coateddiffuse\"",
       {"reflectance", "roughness", "uroughness", "vroughness", "remaproughness", "thickness",
        "eta", "albedo", "g", "maxdepth", "nsamples"}},
      {"Material \"coatedconductor\"",
       {"interface.roughness", "interface.eta", "conductor.eta", "conductor.k",
        "conductor.roughness", "reflectance", "thickness", "albedo", "g", "maxdepth"}},
      {"Material \"diffusetransmission\"", {"reflectance", "transmittance", "scale"}},
      {"LightSource \"point\"", {"I", "scale", "power", "from"}},
      {"LightSource \"spot\"",
       {"I", "scale", "power", "from", "to", "coneangle", "conedeltaangle"}},
      {"LightSource \"distant\"", {"L", "scale", "from", "to", "illuminance"}},
      {"LightSource \"infinite\"", {"L", "scale", "filename", "illuminance"}},
      {"AreaLightSource \"diffuse\"", {"L", "scale", "twosided", "power"}},
      {"Shape \"sphere\"", {"radius", "zmin", "zmax", "phimax"}},
      {"Camera \"perspective\"", {"fov", "lensradius"}, true},
      {"Film \"rgb\"", {"xresolution", "yresolution", "filename"}, true},
      {"Sampler \"halton\"", {"pixelsamples"}, true},
      {"Integrator \"path\"", {"maxdepth"}, true},
      {"PixelFilter \"gaussian\"", {"xradius", "yradius", "sigma"}, true},
  };
  // Types whose empty list the parser itself accepts, and one-too-many lists per type.
  const std::vector<std::pair<std::string, std::string>> lists = {
      {"float", "[ ]"},
      {"integer", "[ ]"},
      {"bool", "[ ]"},
      {"string", "[ ]"},
      {"point3", "[ ]"},
      {"float", "[ 1 2 ]"},
      {"integer", "[ 1 2 ]"},
      {"bool", "[ true false ]"},
      {"string", "[ \"a\" \"b\" ]"},
      {"point3", "[ 0 0 0 1 1 1 ]"},
      {"rgb", "[ 1 1 1 1 1 1 ]"},
      {"spectrum", "[ ]"},
  };
  int refused = 0, cases = 0;
  for (const Site& site : sites)
    for (const std::string& name : site.names)
      for (const auto& [type, list] : lists) {
        const std::string param = "\"" + type + " " + name + "\" " + list;
        const std::string line = site.directive + " " + param + "\n";
        const std::string column = std::to_string(site.directive.size() + 2);
        // Line 6 holds the directive: before WorldBegin (line 7) for the options, after it
        // otherwise.
        const bool camera = site.directive.rfind("Camera", 0) == 0,
                   film = site.directive.rfind("Film", 0) == 0;
        const std::string text =
            site.before_world ? "LookAt 0 0 -5  0 0 0  0 1 0\n" +
                                    std::string(camera ? "#\n" : "Camera \"perspective\"\n") +
                                    (film ? "#\n"
                                          : "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer "
                                            "yresolution\" [ 4 ]\n") +
                                    "#\n#\n" + line + "WorldBegin\n" + kLight + kTriangle
                              : kHeader + "#\n" + line + kTriangle + kLight;
        ++cases;
        std::string what;
        bool warned_here = false;
        try {
          render::BuildOptions b;
          b.diag = [&](const io::SourceLocation& loc, const std::string&) {
            warned_here = warned_here || (loc.line == 6 && std::to_string(loc.column) == column);
          };
          render::build_scene(io::parse_pbrt_string(text, "test.pbrt", "."), b);
        } catch (const io::ParseError& e) {
          what = e.what();
        } catch (const std::exception& e) {
          ADD_FAILURE() << line << "escaped as " << typeid(e).name() << ": " << e.what();
          continue;
        }
        if (what.empty()) {
          // Built: only with a warning at the parameter (a type the directive does not read for
          // that name is ignored, loudly), never with a value read from a list of the wrong length.
          EXPECT_TRUE(warned_here) << line << "built without a word";
          continue;
        }
        ++refused;
        EXPECT_EQ(what.rfind("test.pbrt:6:" + column + ": ", 0), 0u) << line << "  got: " << what;
      }
  // A lower bound that fails if the checks were dropped: the right-typed empty and long lists
  // of every name (at least one per name and length) are refused.
  EXPECT_GE(refused, 2 * 44) << "of " << cases;
}

}  // namespace
}  // namespace ruleta::test
