// ruleta compare, run as a program: the metrics of known images (mixed formats), the --json
// keys, and one-line errors with exit code 2 for a size mismatch, a missing or unreadable file.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/image.h"
#include "io/io_test_util.h"
#include "support/run_command.h"

namespace ruleta {
namespace {

using io::testing::ScratchDir;
using test::json_has;
using test::json_number;
using test::ruleta;

io::Image constant(int w, int h, float v) {
  io::Image im = io::make_image(w, h);
  for (float& x : im.rgb) x = v;
  return im;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

TEST(CompareCli, IdenticalImagesHaveZeroError) {
  ScratchDir dir;
  io::Image im = io::make_image(16, 9);
  for (std::size_t i = 0; i < im.rgb.size(); ++i) im.rgb[i] = 0.01f * (i % 97);
  io::write_image(dir.file("a.exr"), im);
  io::write_image(dir.file("b.pfm"), im);
  const auto r =
      ruleta("compare " + quoted(dir.file("a.exr")) + " " + quoted(dir.file("b.pfm")) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::count_lines(r.out), 1);
  for (const char* key : {"rmse", "relmse", "mae", "mean", "mean_reference", "width", "height"})
    EXPECT_TRUE(json_has(r.out, key)) << key << " in " << r.out;
  EXPECT_EQ(json_number(r.out, "rmse"), 0.0);
  EXPECT_EQ(json_number(r.out, "relmse"), 0.0);
  EXPECT_EQ(json_number(r.out, "mae"), 0.0);
  EXPECT_EQ(json_number(r.out, "width"), 16);
  EXPECT_EQ(json_number(r.out, "height"), 9);
  EXPECT_GT(json_number(r.out, "mean"), 0.0);
  EXPECT_EQ(json_number(r.out, "mean"), json_number(r.out, "mean_reference"));
}

TEST(CompareCli, KnownDifferenceGivesTheExpectedNumbers) {
  ScratchDir dir;
  // Image: 4 × 2, left half 1, right half 3; reference: all 1. Half the values differ by 2.
  io::Image a = constant(4, 2, 1.0f);
  for (int y = 0; y < 2; ++y)
    for (int x = 2; x < 4; ++x)
      for (int c = 0; c < 3; ++c) a.at(x, y, c) = 3.0f;
  io::write_image(dir.file("a.pfm"), a);
  io::write_image(dir.file("ref.exr"), constant(4, 2, 1.0f));
  const auto r = ruleta("compare " + quoted(dir.file("a.pfm")) + " " + quoted(dir.file("ref.exr")) +
                        " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(json_number(r.out, "mean"), 2.0, 1e-15);
  EXPECT_NEAR(json_number(r.out, "mean_reference"), 1.0, 1e-15);
  EXPECT_NEAR(json_number(r.out, "rmse"), std::sqrt(2.0), 1e-15);  // √(½·4)
  EXPECT_NEAR(json_number(r.out, "relmse"), 0.5 * 4.0 / 1.01,
              1e-12);                                  // ½·4/(1² + 0.01), summed in double
  EXPECT_NEAR(json_number(r.out, "mae"), 1.0, 1e-15);  // ½·2

  const auto human =
      ruleta("compare " + quoted(dir.file("a.pfm")) + " " + quoted(dir.file("ref.exr")));
  ASSERT_EQ(human.exit_code, 0) << human.err;
  EXPECT_NE(human.out.find("rmse"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("1.414213562"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("relmse"), std::string::npos) << human.out;
}

TEST(CompareCli, SizeMismatchIsOneLineAndExitCode2) {
  ScratchDir dir;
  io::write_image(dir.file("a.exr"), constant(4, 2, 1.0f));
  io::write_image(dir.file("b.exr"), constant(2, 4, 1.0f));
  const auto r = ruleta("compare " + quoted(dir.file("a.exr")) + " " + quoted(dir.file("b.exr")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("sizes differ"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("4×2"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CompareCli, MissingOrUnreadableFileIsExitCode2) {
  ScratchDir dir;
  io::write_image(dir.file("a.exr"), constant(2, 2, 1.0f));
  const auto missing =
      ruleta("compare " + quoted(dir.file("a.exr")) + " " + quoted(dir.file("nothere.exr")));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(test::count_lines(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("nothere.exr"), std::string::npos) << missing.err;

  const std::string junk = dir.write("junk.pfm", "PF\n2 2\n-1\nshort");
  const auto truncated = ruleta("compare " + quoted(junk) + " " + quoted(dir.file("a.exr")));
  EXPECT_EQ(truncated.exit_code, 2);
  EXPECT_EQ(test::count_lines(truncated.err), 1) << truncated.err;
  EXPECT_NE(truncated.err.find("junk.pfm"), std::string::npos) << truncated.err;

  const auto unknown =
      ruleta("compare " + quoted(dir.file("a.exr")) + " " + quoted(dir.write("x.bmp", "BM")));
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find(".bmp"), std::string::npos) << unknown.err;

  EXPECT_EQ(ruleta("compare " + quoted(dir.file("a.exr"))).exit_code, 2);  // REFERENCE missing
}

// The number after "key": inside the region object named `name` of a --json answer.
double region_number(const std::string& json, const std::string& name, const std::string& key) {
  const auto at = json.find("\"name\": \"" + name + "\"");
  if (at == std::string::npos) return std::nan("");
  return json_number(json.substr(at), key);
}

TEST(CompareCli, RegionsDownsampledReferenceAndNoise) {
  ScratchDir dir;
  // Image 4 × 2: left half 1, right half 3. Reference 8 × 4 (twice the size): all 1, except the
  // top-right 2 × 2 block is 0 and 2 (mean 1) so only a box filter gives back 1 there.
  io::Image a = constant(4, 2, 1.0f);
  for (int y = 0; y < 2; ++y)
    for (int x = 2; x < 4; ++x)
      for (int c = 0; c < 3; ++c) a.at(x, y, c) = 3.0f;
  io::Image ref = constant(8, 4, 1.0f);
  for (int c = 0; c < 3; ++c)
    ref.at(6, 0, c) = 0.0f, ref.at(7, 0, c) = 2.0f, ref.at(6, 1, c) = 2.0f, ref.at(7, 1, c) = 0.0f;
  io::Image var = constant(4, 2, 0.0101f);  // σ² with σ²/(1 + ε) = 0.01
  io::write_image(dir.file("a.pfm"), a);
  io::write_image(dir.file("ref.exr"), ref);
  io::write_image(dir.file("var.pfm"), var);
  const std::string files = quoted(dir.file("a.pfm")) + " " + quoted(dir.file("ref.exr"));

  // Without --downsample-reference the sizes differ.
  EXPECT_EQ(ruleta("compare " + files).exit_code, 2);

  const auto r = ruleta("compare " + files + " --downsample-reference --json --variance " +
                        quoted(dir.file("var.pfm")) +
                        " --region left=0,0,2,2 --region right=2,0,4,2 --region corner=3,0,4,1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::count_lines(r.out), 1);
  EXPECT_NEAR(json_number(r.out, "mean"), 2.0, 1e-15);
  EXPECT_NEAR(json_number(r.out, "mean_reference"), 1.0, 1e-7);
  EXPECT_NEAR(json_number(r.out, "relmse_noise"), 0.01, 1e-7);
  EXPECT_NEAR(region_number(r.out, "left", "relmse"), 0.0, 1e-12);
  EXPECT_NEAR(region_number(r.out, "left", "ratio"), 1.0, 1e-12);
  EXPECT_NEAR(region_number(r.out, "right", "mean"), 3.0, 1e-15);
  EXPECT_NEAR(region_number(r.out, "right", "ratio"), 3.0, 1e-6);
  EXPECT_NEAR(region_number(r.out, "right", "relmse"), 4.0 / 1.01, 1e-6);
  EXPECT_NEAR(region_number(r.out, "right", "relmse_noise"), 0.01, 1e-7);
  EXPECT_NEAR(region_number(r.out, "corner", "mean_reference"), 1.0,
              1e-7);  // the box-filtered 0, 2, 2, 0
  EXPECT_EQ(region_number(r.out, "corner", "x0"), 3);
  EXPECT_EQ(region_number(r.out, "corner", "y1"), 1);

  const auto human = ruleta("compare " + files + " --downsample-reference --region right=2,0,4,2");
  ASSERT_EQ(human.exit_code, 0) << human.err;
  EXPECT_NE(human.out.find("right"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("ratio 3"), std::string::npos) << human.out;

  // Bad regions, a reference that is no integer multiple, a variance of the wrong size: one line,
  // exit 2.
  io::write_image(dir.file("odd.exr"), constant(6, 3, 1.0f));
  for (const std::string& bad :
       {files + " --downsample-reference --region r=0,0,5,2",
        files + " --downsample-reference --region r=1,1,1,2",
        files + " --downsample-reference --region 0,0,1,1",
        files + " --downsample-reference --region r=0,0,1",
        quoted(dir.file("a.pfm")) + " " + quoted(dir.file("odd.exr")) + " --downsample-reference",
        files + " --downsample-reference --variance " + quoted(dir.file("odd.exr"))}) {
    const auto e = ruleta("compare " + bad);
    EXPECT_EQ(e.exit_code, 2) << bad;
    EXPECT_EQ(test::count_lines(e.err), 1) << bad << "\n" << e.err;
  }
}

}  // namespace
}  // namespace ruleta
