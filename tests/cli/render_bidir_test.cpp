// `ruleta render` with the bidirectional tools: --write-strategies writes one image per BDPT
// strategy (weighted and unweighted) and the weighted ones sum to the bdpt image; --verbose
// with --pixel prints the camera samples and every strategy's vertices, densities and weights.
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
  const auto r = ruleta("render " + scene + " --integrator bdpt --spp 4 --maxdepth 4 --quiet --outfile " + out +
                        " --write-strategies " + dir.string());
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
      const io::Image w = io::read_image((dir / (name.substr(0, name.find("_unweighted")) + ".exr")).string());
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
  const auto r = ruleta("render " + scene + " --integrator bdpt --maxdepth 3 --pixel 8,6 --sample 2 --verbose --quiet --outfile " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("camera sample: pixel 8,6 sample 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("strategy s=1 t=2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("weight"), std::string::npos);
  EXPECT_NE(r.err.find("x0 light"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pL"), std::string::npos);
  EXPECT_EQ(r.err.find("sample 3"), std::string::npos) << "only sample 2";
  const auto p = ruleta("render " + scene + " --integrator path --pixel 8,6 --sample 2 --verbose --quiet --outfile " + out);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.err.find("camera sample: pixel 8,6 sample 2"), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("path vertex 1 p ("), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("light sample: p ("), std::string::npos) << p.err;
  const auto bad = ruleta("render " + scene + " --verbose --quiet --outfile " + out);
  EXPECT_EQ(bad.exit_code, 2);
  const auto bad2 = ruleta("render " + scene + " --integrator path --write-strategies /tmp/x --quiet --outfile " + out);
  EXPECT_EQ(bad2.exit_code, 2);
}

}  // namespace
}  // namespace ruleta::test
