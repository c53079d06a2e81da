// `ruleta render` end to end: the built-in scene renders and reports its statistics, a seed
// gives the same bits with 1 and 2 threads, every malformed scene of tests/io/malformed is
// exit code 2 with its exact `file:line:column: message` line, bad options are exit code 2,
// and SIGINT writes a valid partial image and exits with 130.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/run_command.h"

namespace ruleta::test {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("ruleta-cli-" + name)).string();
}

TEST(RenderCli, BuiltinSceneWithStats) {
  const std::string out = temp_path("builtin.pfm"), stats = temp_path("builtin.json");
  const auto r = ruleta("render --resolution 64x36 --spp 2 --outfile " + out + " --stats-json " +
                        stats + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  const std::string json = read_file(stats);
  for (const char* key :
       {"spp", "seconds", "samples_per_second", "rays", "rays_per_second", "nan_samples"})
    EXPECT_TRUE(json_has(json, key)) << key << " missing: " << json;
  EXPECT_EQ(json_number(json, "spp"), 2.0);
  EXPECT_EQ(json_number(json, "camera_samples"), 64.0 * 36 * 2);
  EXPECT_GT(json_number(json, "rays"), 64.0 * 36 * 2);
}

TEST(RenderCli, SameBitsWithOneAndTwoThreads) {
  const std::string a = temp_path("t1.pfm"), b = temp_path("t2.pfm");
  ASSERT_EQ(ruleta("render --resolution 48x27 --spp 3 --seed 5 --threads 1 --quiet --outfile " + a)
                .exit_code,
            0);
  ASSERT_EQ(ruleta("render --resolution 48x27 --spp 3 --seed 5 --threads 2 --quiet --outfile " + b)
                .exit_code,
            0);
  EXPECT_EQ(read_file(a), read_file(b));
  EXPECT_GT(read_file(a).size(), 48u * 27 * 12);
}

TEST(RenderCli, MalformedScenesGiveTheirLocatedError) {
  const fs::path dir = fs::path(RULETA_SOURCE_DIR) / "tests/io/malformed";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".pbrt") continue;
    std::ifstream f(entry.path());
    std::string first;
    std::getline(f, first);
    const std::string tag = "# expect-error: ";
    if (first.rfind(tag, 0) != 0) continue;
    const std::string expected = first.substr(tag.size());
    const auto r =
        run_command("cd " + dir.string() + " && " + RULETA_EXE + " render --quiet --outfile " +
                    temp_path("bad.pfm") + " " + entry.path().filename().string());
    EXPECT_EQ(r.exit_code, 2) << entry.path() << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << entry.path() << "\n" << r.err;
    // The line is `file:line:column: message`: the location exactly, then the message.
    const auto colon = expected.find(": ");
    EXPECT_EQ(r.err.rfind(expected.substr(0, colon + 2), 0), 0u)
        << entry.path() << "\ngot: " << r.err;
    EXPECT_NE(r.err.find(expected.substr(colon + 2)), std::string::npos)
        << entry.path() << "\nexpected: " << expected << "\ngot: " << r.err;
    ++checked;
  }
  EXPECT_GE(checked, 12);
}

TEST(RenderCli, BadOptionsAreOneLineAndExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--integrator nonsense", "nonsense"},
      {"--strategy sometimes", "--strategy"},
      {"--heuristic cutoff", "--heuristic"},
      {"--resolution 64", "--resolution"},
      {"--resolution 0x10", "--resolution"},
      {"--resolution 99999999999x10", "--resolution"},
      {"--resolution 16x9x2", "--resolution"},
      {"--resolution 16x9junk", "--resolution"},
      {"--spp 0", "--spp"},
      {"--maxdepth -1", "--maxdepth"},
      {"--outfile picture.bmp", "--outfile"},
      {"--pixel 5", "--pixel"},
      {"--pixel 1,2,3", "--pixel"},
      {"--pixel -1,2", "--pixel"},
      {"--pixel 16,0", "--pixel"},
      {"--sample 3", "--sample"},
      {"/nonexistent/scene.pbrt", "scene.pbrt"},
  };
  for (const auto& [args, needle] : cases) {
    // A second --resolution would fail in CLI11 for another reason (two values): the cases
    // that test --resolution itself replace the default one.
    const bool own_resolution = args.find("--resolution") != std::string::npos;
    const auto r =
        ruleta("render --quiet " + std::string(own_resolution ? "" : "--resolution 16x9 ") + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find("At Most"), std::string::npos) << args << "\n" << r.err;
  }
}

// SIGINT during a long render: the passes completed are written, correctly normalised (the
// image is the same as a render of that many spp), the stats say interrupted, exit code 130.
TEST(RenderCli, InterruptKeepsTheWork) {
  const std::string out = temp_path("interrupted.pfm"), stats = temp_path("interrupted.json");
  fs::remove(out);
  const auto r =
      run_command("bash -c '" + std::string(RULETA_EXE) +
                  " render --resolution 64x36 --spp 1000000 --quiet --outfile " + out +
                  " --stats-json " + stats + " & pid=$!; sleep 3; kill -INT $pid; wait $pid'");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  ASSERT_TRUE(fs::exists(out));
  const std::string json = read_file(stats);
  EXPECT_TRUE(json.find("\"interrupted\": true") != std::string::npos) << json;
  const double spp = json_number(json, "spp");
  ASSERT_GE(spp, 1.0);
  EXPECT_LT(spp, 1000000.0);
  const std::string again = temp_path("again.pfm");
  ASSERT_EQ(ruleta("render --resolution 64x36 --quiet --outfile " + again + " --spp " +
                   std::to_string(int(spp)))
                .exit_code,
            0);
  EXPECT_EQ(read_file(out), read_file(again))
      << "the partial image must equal a render of the spp reached";
}

}  // namespace
}  // namespace ruleta::test
