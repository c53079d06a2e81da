// The swatch scenes of scenes/swatches/ (rendered by scripts/swatches into docs/images/swatches/):
// each parses and builds with no unsupported finding and renders a finite, non-black image at
// 16×12 with one sample per pixel, so the docs' swatches can always be regenerated.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/pbrt/parser.h"
#include "render/render_scene_util.h"
#include "render/scene_builder.h"

namespace ruleta::render {
namespace {

const std::filesystem::path kFolder = std::filesystem::path(RULETA_SOURCE_DIR) / "scenes/swatches";

std::vector<std::filesystem::path> swatch_scenes() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(kFolder)) {
    const auto stem = e.path().stem().string();
    if (e.path().extension() == ".pbrt" && stem != "setup" && stem != "object") out.push_back(e);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SwatchScenes, EveryMaterialAndTextureHasOne) {
  std::vector<std::string> names;
  for (const auto& p : swatch_scenes()) names.push_back(p.stem().string());
  for (const char* want : {"diffuse",
                           "conductor",
                           "conductor-rough",
                           "dielectric",
                           "thindielectric",
                           "coateddiffuse",
                           "coatedconductor",
                           "diffusetransmission",
                           "mix",
                           "bump",
                           "normalmap",
                           "interface",
                           "texture-imagemap",
                           "texture-checkerboard",
                           "texture-scale",
                           "texture-mix",
                           "texture-directionmix",
                           "texture-bilerp",
                           "texture-constant",
                           "texture-dots",
                           "texture-fbm",
                           "texture-wrinkled",
                           "texture-windy",
                           "texture-marble"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
}

TEST(SwatchScenes, BuildWithoutUnsupportedFindingsAndRender) {
  for (const auto& path : swatch_scenes()) {
    SCOPED_TRACE(path.string());
    int unsupported = 0;
    std::string first;
    io::Diagnostics diag{[](const io::SourceLocation&, const std::string&) {},
                         [&](const io::SourceLocation& loc, const std::string& m) {
                           if (unsupported++ == 0) first = io::format_warning(loc, m);
                         }};
    BuildOptions b;
    b.resolution = std::make_pair(16, 12);
    b.diag = diag;
    const auto scene = build_scene(io::parse_pbrt_file(path.string(), diag), b);
    EXPECT_EQ(unsupported, 0) << first;
    IntegratorSettings s;
    s.maxdepth = scene->settings.maxdepth;
    const auto r = test::render_scene(*scene, scene->settings.integrator, 1, s, 1, 1);
    const auto img = r.film->image();
    double sum = 0.0;
    for (const float v : img) {
      ASSERT_TRUE(std::isfinite(v));
      sum += v;
    }
    EXPECT_GT(sum, 0.0);
  }
}

}  // namespace
}  // namespace ruleta::render
