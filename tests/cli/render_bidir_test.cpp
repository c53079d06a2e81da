// `ruleta render` with the bidirectional tools: --write-strategies writes one image per BDPT
// strategy (weighted and unweighted) and the weighted ones sum to the bdpt image; --verbose
// with --pixel prints the camera samples and every strategy's vertices, densities and weights.
// The same for lighttracer: its strategies are (s, 1) with weight 1 and sum to its image.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/image.h"
#include "render/bidir_scenes.h"
#include "support/run_command.h"

namespace ruleta::test {
namespace {

namespace fs = std::filesystem;

std::string scene_file(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("ruleta-bidir-" + name + ".pbrt");
  std::ofstream(p) << bidir_scene(BidirLight::area, BidirObject::glass, 16, 12);
  return p.string();
}

TEST(RenderBidirCli, WeightedStrategyImagesSumToTheImage) {
  const std::string scene = scene_file("strategies");
  const fs::path dir = fs::temp_directory_path() / "ruleta-bidir-strategies";
  fs::remove_all(dir);
  const std::string out = (fs::temp_directory_path() / "ruleta-bidir-image.exr").string();
  const auto r =
      ruleta("render " + scene + " --integrator bdpt --spp 4 --maxdepth 4 --quiet --outfile " +
             out + " --write-strategies " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::Image image = io::read_image(out);
  std::vector<double> sum(image.rgb.size(), 0.0);
  int weighted = 0, unweighted = 0;
  bool differs = false;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find("_unweighted") != std::string::npos) {
      ++unweighted;
      const io::Image u = io::read_image(e.path().string());
      const io::Image w =
          io::read_image((dir / (name.substr(0, name.find("_unweighted")) + ".exr")).string());
      differs = differs || u.rgb != w.rgb;
      continue;
    }
    const io::Image im = io::read_image(e.path().string());
    ASSERT_EQ(im.rgb.size(), image.rgb.size()) << name;
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += im.rgb[i];
    ++weighted;
  }
  // maxdepth 4: strategies with s + t − 2 ≤ 4, t ≥ 1: s0_t2…s0_t6, s1_t1…, up to s5_t1.
  EXPECT_TRUE(fs::exists(dir / "s0_t2.exr"));
  EXPECT_TRUE(fs::exists(dir / "s1_t2.exr"));
  EXPECT_TRUE(fs::exists(dir / "s2_t1_unweighted.exr"));
  EXPECT_GE(weighted, 15);
  EXPECT_EQ(weighted, unweighted);
  EXPECT_TRUE(differs) << "MIS weights must change some strategy image";
  double total = 0.0;
  for (std::size_t i = 0; i < sum.size(); ++i) {
    EXPECT_NEAR(sum[i], image.rgb[i], 1e-4 * std::abs(image.rgb[i]) + 1e-6) << "value " << i;
    total += image.rgb[i];
  }
  EXPECT_GT(total, 0.0);
}

TEST(RenderBidirCli, VerbosePrintsVerticesPdfsAndWeights) {
  const std::string scene = scene_file("verbose");
  const std::string out = (fs::temp_directory_path() / "ruleta-bidir-verbose.pfm").string();
  const auto r = ruleta(
      "render " + scene +
      " --integrator bdpt --maxdepth 3 --pixel 8,6 --sample 2 --verbose --quiet --outfile " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("camera sample: pixel 8,6 sample 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("strategy s=1 t=2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("weight"), std::string::npos);
  EXPECT_NE(r.err.find("x0 light"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pL"), std::string::npos);
  EXPECT_EQ(r.err.find("sample 3"), std::string::npos) << "only sample 2";
  const auto p =
      ruleta("render " + scene +
             " --integrator path --pixel 8,6 --sample 2 --verbose --quiet --outfile " + out);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.err.find("camera sample: pixel 8,6 sample 2"), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("path vertex 1 p ("), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("light sample: p ("), std::string::npos) << p.err;
  const auto bad = ruleta("render " + scene + " --verbose --quiet --outfile " + out);
  EXPECT_EQ(bad.exit_code, 2);
  const auto bad2 = ruleta("render " + scene +
                           " --integrator path --write-strategies /tmp/x --quiet --outfile " + out);
  EXPECT_EQ(bad2.exit_code, 2);
  EXPECT_NE(bad2.err.find("needs --integrator bdpt or lighttracer"), std::string::npos) << bad2.err;
  const auto bad3 =
      ruleta("render " + scene +
             " --integrator randomwalk --write-strategies /tmp/x --quiet --outfile " + out);
  EXPECT_EQ(bad3.exit_code, 2);
  EXPECT_NE(bad3.err.find("randomwalk records no strategies"), std::string::npos) << bad3.err;
}

TEST(RenderBidirCli, LightTracerStrategyImagesSumToTheImage) {
  const std::string scene = scene_file("lt-strategies");
  const fs::path dir = fs::temp_directory_path() / "ruleta-lt-strategies";
  fs::remove_all(dir);
  const std::string out = (fs::temp_directory_path() / "ruleta-lt-image.exr").string();
  const auto r = ruleta("render " + scene +
                        " --integrator lighttracer --spp 4 --maxdepth 4 --quiet --outfile " + out +
                        " --write-strategies " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::Image image = io::read_image(out);
  std::vector<double> sum(image.rgb.size(), 0.0);
  int weighted = 0, unweighted = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    // Light tracing has only the strategies (s, 1), s = 1 … maxdepth + 1.
    EXPECT_NE(name.find("_t1"), std::string::npos) << name;
    if (name.find("_unweighted") != std::string::npos) {
      ++unweighted;
      const io::Image u = io::read_image(e.path().string());
      const io::Image w =
          io::read_image((dir / (name.substr(0, name.find("_unweighted")) + ".exr")).string());
      EXPECT_EQ(u.rgb, w.rgb) << name << ": light tracing weighs every strategy by 1";
      continue;
    }
    const io::Image im = io::read_image(e.path().string());
    ASSERT_EQ(im.rgb.size(), image.rgb.size()) << name;
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += im.rgb[i];
    ++weighted;
  }
  for (int s = 1; s <= 5; ++s)
    EXPECT_TRUE(fs::exists(dir / ("s" + std::to_string(s) + "_t1.exr"))) << "s=" << s;
  EXPECT_FALSE(fs::exists(dir / "s6_t1.exr")) << "maxdepth 4: s ≤ 5";
  EXPECT_EQ(weighted, 5);
  EXPECT_EQ(weighted, unweighted);
  double total = 0.0;
  for (std::size_t i = 0; i < sum.size(); ++i) {
    EXPECT_NEAR(sum[i], image.rgb[i], 1e-4 * std::abs(image.rgb[i]) + 1e-6) << "value " << i;
    total += image.rgb[i];
  }
  EXPECT_GT(total, 0.0);
}

TEST(RenderBidirCli, LightTracerVerbosePrintsStrategiesAndVertices) {
  const std::string scene = scene_file("lt-verbose");
  const std::string out = (fs::temp_directory_path() / "ruleta-lt-verbose.pfm").string();
  // 8 light paths (the pixel's samples); their splats land anywhere in the image.
  const auto r = ruleta(
      "render " + scene +
      " --integrator lighttracer --maxdepth 3 --spp 8 --pixel 8,6 --verbose --quiet --outfile " +
      out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("camera sample: pixel 8,6 sample 7"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("strategy s=1 t=1  weight 1 (light tracing)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("strategy s=2 t=1  weight 1 (light tracing)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("splat at raster"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("x0 light"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("x1 surface"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("x2 camera"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("t=2"), std::string::npos) << "light tracing has only t = 1";
  EXPECT_EQ(r.err.find("pL"), std::string::npos) << "no MIS densities for light tracing";
  EXPECT_EQ(r.err.find("sample 8"), std::string::npos) << "only the pixel's 8 samples";
}

// pbrt-v4 defines the camera's importance for the perspective camera only: light tracing and
// BDPT of an orthographic camera are one located error line and exit code 2, whether the
// integrator comes from the scene or from --integrator; path renders it.
TEST(RenderBidirCli, OrthographicCameraIsALocatedErrorForLightTracingAndBdpt) {
  std::string text = bidir_scene(BidirLight::area, BidirObject::diffuse, 12, 9);
  const std::string camera = "Camera \"perspective\" \"float fov\" [ 40 ]";
  text.replace(text.find(camera), camera.size(),
               "Camera \"orthographic\" \"float screenwindow\" [ -1.2 1.2 -0.9 0.9 ]");
  const fs::path p = fs::temp_directory_path() / "ruleta-ortho.pbrt";
  std::ofstream(p) << "Integrator \"bdpt\"\n" << text;  // the camera on line 3
  const std::string out = (fs::temp_directory_path() / "ruleta-ortho.pfm").string();
  for (const std::string integrator : {"", " --integrator lighttracer", " --integrator bdpt"}) {
    const auto r =
        ruleta("render " + p.string() + integrator + " --spp 1 --quiet --outfile " + out);
    EXPECT_EQ(r.exit_code, 2) << integrator << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind(p.string() + ":3:1: integrator '", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("perspective camera only"), std::string::npos) << r.err;
  }
  const auto r =
      ruleta("render " + p.string() + " --integrator path --spp 1 --quiet --outfile " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace ruleta::test
