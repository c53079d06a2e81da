// The malformed-input corpus in tests/io/malformed/: every .pbrt file states on its first
// line what must happen, as
//   # expect-error: FILE:LINE:COLUMN: text      (ParseError; what() starts with the location
//                                                of FILE in that folder and contains text)
//   # expect-warning: FILE:LINE:COLUMN: text    (parses; a warning with that location and text)
// Parsing is followed by the scene builder (meshes, materials, lights into Embree), so PLY
// problems, parameter lookups and value checks count too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/pbrt/parser.h"
#include "io_test_util.h"
#include "render/scene_builder.h"

namespace ruleta::io {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(RULETA_SOURCE_DIR) / "tests" / "io" / "malformed";

void load_like_a_builder(const std::string& path, const WarningSink& warn) {
  render::BuildOptions options;
  options.diag = warn;
  (void)render::build_scene(parse_pbrt_file(path, warn), options);
}

TEST(Malformed, EveryCaseGivesItsLocatedMessage) {
  std::size_t cases = 0, errors = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".pbrt") continue;
    ++cases;
    const std::string path = entry.path().string();
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    const std::string err_tag = "# expect-error: ", warn_tag = "# expect-warning: ";
    const bool want_error = first.rfind(err_tag, 0) == 0;
    ASSERT_TRUE(want_error || first.rfind(warn_tag, 0) == 0) << path << ": no expectation line";
    const std::string spec = first.substr((want_error ? err_tag : warn_tag).size());
    // spec = FILE:LINE:COLUMN: text
    std::size_t colon = spec.find(':');
    colon = spec.find(':', colon + 1);
    colon = spec.find(':', colon + 1);
    const std::string where = (kCorpus / spec.substr(0, spec.find(':'))).string() +
                              spec.substr(spec.find(':'), colon - spec.find(':'));
    const std::string text = spec.substr(colon + 2);
    testing::Warnings w;
    if (want_error) {
      ++errors;
      try {
        load_like_a_builder(path, w.sink());
        ADD_FAILURE() << path << ": no error";
      } catch (const ParseError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(where + ": ", 0), 0u)
            << path << "\n  got:  " << what << "\n  want: " << where;
        EXPECT_NE(what.find(text), std::string::npos)
            << path << "\n  got: " << what << "\n  want text: " << text;
        EXPECT_EQ(what.find('\n'), std::string::npos);
      }
    } else {
      EXPECT_NO_THROW(load_like_a_builder(path, w.sink())) << path;
      EXPECT_TRUE(w.contains(where + ": warning: " + text))
          << path << ": warnings: " << (w.lines.empty() ? "none" : w.lines[0]);
    }
  }
  EXPECT_GE(cases, 12u);
  EXPECT_GE(errors, 11u);
}

}  // namespace
}  // namespace ruleta::io
