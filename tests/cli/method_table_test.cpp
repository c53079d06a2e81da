// cli/method_table.h: one table gives --method validation, option refusal and --help.
#include "cli/method_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "cli/command.h"

namespace ruleta::cli {
namespace {

const MethodTable<int>& table() {
  static const MethodTable<int> t = {
      {{"plain", "one sample per point", {}}, 1},
      {{"walk", "random walks", {"--walks", "--survival"}}, 2},
      {{"tour", "longer walks", {"--walks"}}, 3},
      {{"grid", "a quadrature", {"--nodes"}}, 4},
  };
  return t;
}

std::string error_of(const std::string& method, const std::set<std::string>& given) {
  try {
    table().choose(method, [&](const std::string& o) { return given.count(o) > 0; });
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(MethodTable, ChoosesTheRowAndRefusesWhatItDoesNotRead) {
  EXPECT_EQ(table().choose("tour", [](const std::string&) { return false; }).run, 3);
  EXPECT_EQ(error_of("walk", {"--walks", "--survival"}), "");
  EXPECT_EQ(error_of("tour", {"--survival"}),
            "--survival applies to --method walk only (the method is tour)");
  EXPECT_EQ(error_of("plain", {"--nodes"}),
            "--nodes applies to --method grid only (the method is plain)");
  // Read by most methods: the ones that do not are named instead.
  EXPECT_EQ(error_of("grid", {"--walks"}),
            "--walks applies to --method walk and tour only (the method is grid)");
  EXPECT_EQ(error_of("walk", {"--nodes", "--survival"}),
            "--nodes applies to --method grid only (the method is walk)");
  EXPECT_EQ(error_of("wlak", {}),
            "--method: unknown method 'wlak' (did you mean 'walk'?); the methods are plain, "
            "walk, tour, grid");
}

TEST(MethodTable, AnOptionMostMethodsReadNamesTheOnesThatDoNot) {
  const MethodTable<int> t = {{{"a", "", {"--x"}}, 0}, {{"b", "", {"--x"}}, 0}, {{"c", "", {}}, 0}};
  try {
    t.choose("c", [](const std::string& o) { return o == "--x"; });
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--x does not apply to --method c");
  }
}

TEST(MethodTable, HelpHasOneLinePerMethod) {
  EXPECT_EQ(table().names(), "plain, walk, tour, grid");
  EXPECT_EQ(table().help("walk"),
            "Methods (--method):\n"
            "  plain  one sample per point\n"
            "  walk   random walks [--walks --survival] (default)\n"
            "  tour   longer walks [--walks]\n"
            "  grid   a quadrature [--nodes]\n");
}

}  // namespace
}  // namespace ruleta::cli
