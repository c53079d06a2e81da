// Bitterli's interiors (classroom, coffee, material-testball from ../shared/scenes; skipped when
// absent) against pbrt-v4's own renders of the same files (pbrt-v4-WxH-Nspp.exr beside each):
// they load with no unsupported feature, and at the reference's resolution the image mean lies
// within 4 % of pbrt-v4's, each channel's mean within 6 % and each of a 4×4 grid of region means
// within 10 %. pbrt-v4 is spectral and Ruleta RGB, which is why the bands are not tighter.
//
// As a test that can fail and does not flake: each ratio r̂ = ours/pbrt-v4 carries the standard
// error σ of our render (per-pixel variances; the 1024-spp reference is taken as exact), and a
// check fails when |r̂ − 1| exceeds its band by more than z σ, z = 5.6 (one-sided, Bonferroni
// over the 20 checks of a scene: a false alarm below 1e-6 per scene). σ is asserted below 1.5 %
// of the value, so no check passes with a converged deviation beyond its band + 8.4 %.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "io/image.h"
#include "io/image_metrics.h"
#include "render/render_scene_util.h"

namespace ruleta::test {
namespace {

namespace fs = std::filesystem;
const std::string kScenes = RULETA_SHARED_SCENES;

// pbrt-v4's reference beside the scene: "pbrt-v4-WxH-Nspp.exr", or "" when there is none.
std::string reference_of(const std::string& scene, int& w, int& h) {
  const fs::path dir = fs::path(kScenes) / scene;
  if (!fs::exists(dir)) return "";
  const std::regex name(R"(pbrt-v4-(\d+)x(\d+)-(\d+)spp\.exr)");
  for (const auto& e : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name)) {
      w = std::stoi(m[1]);
      h = std::stoi(m[2]);
      return e.path().string();
    }
  }
  return "";
}

struct Band {
  double mean = 0.0, se = 0.0;
};

// Mean and standard error of channel c (−1: all three) over a pixel rectangle of the film.
Band film_band(const render::Film& film, int c, int x0, int y0, int x1, int y1) {
  const auto img = film.image();
  const auto var = film.variance_image();
  double s = 0.0, v = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = 3 * (std::size_t(y) * film.width() + x);
      if (c >= 0) {
        s += img[i + c];
        v += var[i + c];
      } else {
        s += (img[i] + img[i + 1] + img[i + 2]) / 3.0;
        const double sd = (std::sqrt(var[i]) + std::sqrt(var[i + 1]) + std::sqrt(var[i + 2])) / 3.0;
        v += sd * sd;
      }
      ++n;
    }
  return {s / n, std::sqrt(v) / n};
}

double reference_mean(const io::Image& ref, int c, int x0, int y0, int x1, int y1) {
  double s = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = 3 * (std::size_t(y) * ref.width + x);
      s += c >= 0 ? ref.rgb[i + c] : (ref.rgb[i] + ref.rgb[i + 1] + ref.rgb[i + 2]) / 3.0;
      ++n;
    }
  return s / n;
}

void expect_matches_pbrt(const std::string& scene, int spp) {
  int w = 0, h = 0;
  const std::string ref_path = reference_of(scene, w, h);
  if (ref_path.empty()) GTEST_SKIP() << "no ../shared/scenes/" << scene << " reference";
  int unsupported = 0;
  std::string first;
  render::BuildOptions b;
  b.resolution = std::make_pair(w, h);
  b.diag.unsupported = [&](const io::SourceLocation& loc, const std::string& msg) {
    if (unsupported++ == 0) first = io::format_warning(loc, msg);
  };
  const auto parsed = io::parse_pbrt_file(kScenes + "/" + scene + "/scene-v4.pbrt", b.diag);
  const auto s = render::build_scene(parsed, b);
  EXPECT_EQ(unsupported, 0) << "first: " << first;
  render::IntegratorSettings settings;
  settings.maxdepth = s->settings.maxdepth;
  const Rendered r = render_scene(*s, "path", spp, settings, 7);
  const io::Image ref = io::read_image(ref_path);
  ASSERT_EQ(ref.width, w);
  ASSERT_EQ(ref.height, h);
  const double z = 5.6;
  const auto check = [&](const Band& ours, double theirs, double band, const std::string& what) {
    ASSERT_GT(theirs, 0.0) << what;
    const double ratio = ours.mean / theirs, se = ours.se / theirs;
    EXPECT_LT(se, 0.015) << what << ": too noisy to decide (raise spp)";
    EXPECT_LT(std::abs(ratio - 1.0), band + z * se)
        << scene << " " << what << ": ours " << ours.mean << " ± " << ours.se << ", pbrt-v4 "
        << theirs << " (ratio " << ratio << ")";
  };
  check(film_band(*r.film, -1, 0, 0, w, h), reference_mean(ref, -1, 0, 0, w, h), 0.04, "image");
  const char* channel[] = {"red", "green", "blue"};
  for (int c = 0; c < 3; ++c)
    check(film_band(*r.film, c, 0, 0, w, h), reference_mean(ref, c, 0, 0, w, h), 0.06,
          std::string(channel[c]) + " mean");
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int x0 = i * w / 4, x1 = (i + 1) * w / 4, y0 = j * h / 4, y1 = (j + 1) * h / 4;
      check(film_band(*r.film, -1, x0, y0, x1, y1), reference_mean(ref, -1, x0, y0, x1, y1), 0.10,
            "region " + std::to_string(i) + "," + std::to_string(j));
    }
}

TEST(InteriorScenes, MaterialTestballMatchesPbrtV4) {
  expect_matches_pbrt("material-testball", 64);
}
// The orange plastic (coateddiffuse, reflectance (1, 0.379, 0.013)) needs its base's spectral
// power colours: with rgbⁿ inside the coat its regions measure 1.12× pbrt-v4.
TEST(InteriorScenes, CoffeeMatchesPbrtV4) { expect_matches_pbrt("coffee", 64); }
TEST(InteriorScenes, ClassroomMatchesPbrtV4) { expect_matches_pbrt("classroom", 256); }

}  // namespace
}  // namespace ruleta::test
