#include "io/pbrt/param_set.h"

#include <gtest/gtest.h>

#include "io/pbrt/parser.h"
#include "io_test_util.h"

namespace ruleta::io {
namespace {

// The parameters of the first shape of a small world.
ParamSet shape_params(const std::string& params, testing::Warnings* w = nullptr) {
  SceneDescription s = parse_pbrt_string("WorldBegin\nShape \"test\"\n" + params + "\n", "p.pbrt",
                                         "", w ? w->sink() : WarningSink{});
  return s.shapes.at(0).params;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ParamSet, EveryTypeParses) {
  ParamSet p = shape_params(
      "\"integer i\" [ 1 -2 +3 ] \"float f\" 2.5 \"point2 a\" [1 2] \"vector2 b\" [3 4]"
      " \"point3 c\" [1 2 3] \"vector3 d\" [4 5 6] \"normal n\" [0 0 1] \"normal3 n3\" [0 1 0]"
      " \"bool b1\" true \"bool b2\" \"false\" \"string s\" [\"x\" \"y\"] \"rgb r\" [.1 .2 .3]"
      " \"spectrum sp\" [300 .5 800 .7] \"spectrum sn\" \"metal-Cu-eta\""
      " \"blackbody bb\" 6500 \"texture t\" \"checks\"");
  EXPECT_EQ(p.get_ints("i"), (std::vector<int>{1, -2, 3}));
  EXPECT_DOUBLE_EQ(p.get_float("f", 0), 2.5);
  EXPECT_EQ(p.get_point2s("a").at(0), (Double2{1, 2}));
  EXPECT_EQ(p.find("b")->type, ParamType::Vector2);
  EXPECT_EQ(p.get_point3("c", {}), (Double3{1, 2, 3}));
  EXPECT_EQ(p.get_vector3("d", {}), (Double3{4, 5, 6}));
  EXPECT_EQ(p.get_normals("n").at(0), (Double3{0, 0, 1}));
  EXPECT_EQ(p.get_normals("n3").at(0), (Double3{0, 1, 0}));
  EXPECT_TRUE(p.get_bool("b1", false));
  EXPECT_FALSE(p.get_bool("b2", true));
  EXPECT_EQ(p.get_strings("s"), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(*p.get_rgb("r"), (Double3{.1, .2, .3}));
  EXPECT_EQ(p.find("sp")->values->numbers.size(), 4u);
  EXPECT_EQ(p.find("sn")->values->strings.at(0), "metal-Cu-eta");
  EXPECT_DOUBLE_EQ(p.find("bb")->values->numbers.at(0), 6500);
  EXPECT_EQ(*p.get_texture("t"), "checks");
  EXPECT_EQ(p.find("f")->loc.str(), "p.pbrt:3:25");
}

TEST(ParamSet, DefaultsWhenAbsent) {
  ParamSet p = shape_params("");
  EXPECT_EQ(p.get_int("x", 7), 7);
  EXPECT_DOUBLE_EQ(p.get_float("fov", 90), 90);
  EXPECT_TRUE(p.get_bool("b", true));
  EXPECT_EQ(p.get_string("s", "d"), "d");
  EXPECT_FALSE(p.get_rgb("L").has_value());
  EXPECT_TRUE(p.get_floats("x").empty());
}

TEST(ParamSet, TypeMismatchIsALocatedError) {
  ParamSet p = shape_params("  \"integer fov\" 45 \"float two\" [1 2] \"rgb L\" [1 1 1 2 2 2]");
  EXPECT_EQ(error_of([&] {
              p.get_float("fov", 1);
            }).rfind("p.pbrt:3:3: parameter 'fov' is declared integer but must be float", 0),
            0u);
  EXPECT_EQ(
      error_of([&] {
        p.get_float("two", 1);
      }).rfind("p.pbrt:3:20: parameter 'two' (float) needs exactly one value, found 2 values", 0),
      0u);
  EXPECT_EQ(
      error_of([&] {
        p.get_rgb("L");
      }).rfind("p.pbrt:3:38: parameter 'L' (rgb) needs one rgb triple (r g b), found 6 values", 0),
      0u);
  EXPECT_EQ(p.get_int("fov", 0), 45);
}

TEST(ParamSet, ValueErrorsAtParseTime) {
  const auto err = [](const std::string& params) {
    return error_of([&] { shape_params(params); });
  };
  EXPECT_EQ(err("\"float x\" \"abc\"").rfind("p.pbrt:3:11: parameter 'x' (float) expects", 0), 0u)
      << err("\"float x\" \"abc\"");
  EXPECT_EQ(err("\"integer n\" 1.5").rfind("p.pbrt:3:13: expected an integer", 0), 0u);
  EXPECT_EQ(
      err("\"integer n\" 99999999999").rfind("p.pbrt:3:13: integer '99999999999' does not fit", 0),
      0u);
  EXPECT_EQ(err("\"bool b\" 1").rfind("p.pbrt:3:10: parameter 'b' (bool) expects true or false", 0),
            0u);
  EXPECT_EQ(err("\"bool b\" \"yes\"").rfind("p.pbrt:3:10:", 0), 0u);
  EXPECT_EQ(err("\"string s\" abc")
                .rfind("p.pbrt:3:12: parameter 's' (string) expects a quoted string", 0),
            0u);
  EXPECT_EQ(err("\"point3 P\" [1 2]")
                .rfind("p.pbrt:3:1: parameter 'P' (point3) needs values in triples", 0),
            0u);
  EXPECT_EQ(err("\"rgb L\" [1 2]").rfind("p.pbrt:3:1: parameter 'L' (rgb) needs 3 values", 0), 0u);
  EXPECT_EQ(err("\"float x\" 1e999").rfind("p.pbrt:3:11: number out of range", 0), 0u);
  EXPECT_EQ(err("\"float x\" nan").rfind("p.pbrt:3:11: expected a number", 0), 0u);
  EXPECT_EQ(err("\"matrix m\" 1").rfind("p.pbrt:3:1: unknown parameter type 'matrix'", 0), 0u);
  EXPECT_EQ(err("\"radius\" 1")
                .rfind("p.pbrt:3:1: parameter declaration \"radius\" must be \"type name\"", 0),
            0u);
  EXPECT_EQ(
      err("\"float r\" 1 \"float r\" 2").rfind("p.pbrt:3:13: parameter 'r' is given twice", 0), 0u);
}

TEST(ParamSet, ReportsEveryUnusedParameterOnce) {
  ParamSet p = shape_params("\"float radius\" 1 \"float foo\" 2\n\"string bar\" \"x\"");
  (void)p.get_float("radius", 1);
  testing::Warnings w;
  p.report_unused(w.sink(), "shape 'sphere'");
  ASSERT_EQ(w.lines.size(), 2u);
  EXPECT_EQ(w.lines[0], "p.pbrt:3:18: warning: unknown parameter 'foo' (float) for shape 'sphere'");
  EXPECT_EQ(w.lines[1], "p.pbrt:4:1: warning: unknown parameter 'bar' (string) for shape 'sphere'");
  // Copies carry their own marks.
  ParamSet q = shape_params("\"float foo\" 2");
  ParamSet copy = q;
  (void)copy.get_float("foo", 0);
  testing::Warnings w2;
  q.report_unused(w2.sink(), "x");
  copy.report_unused(w2.sink(), "x");
  EXPECT_EQ(w2.lines.size(), 1u);
}

TEST(ParamSet, Pbrt3SpellingsWarn) {
  testing::Warnings w;
  ParamSet p = shape_params("\"color Kd\" [1 0 0] \"point P\" [0 0 0]", &w);
  EXPECT_EQ(*p.get_rgb("Kd"), (Double3{1, 0, 0}));
  EXPECT_EQ(p.get_point3s("P").size(), 1u);
  EXPECT_EQ(w.lines.size(), 2u);
}

TEST(ParamSet, FilenamesResolveAgainstTheSearchDirectory) {
  testing::ScratchDir dir;
  dir.write("models/a.ply", "x");
  dir.write("sub/models/b.ply", "x");
  dir.write("sub/part.pbrt",
            "Shape \"plymesh\" \"string filename\" \"models/b.ply\"\n"
            "Shape \"plymesh\" \"string filename\" \"models/a.ply\"\n");
  dir.write("main.pbrt",
            "WorldBegin\nShape \"plymesh\" \"string filename\" \"models/a.ply\"\n"
            "Include \"sub/part.pbrt\"\n");
  SceneDescription s = parse_pbrt_file(dir.file("main.pbrt"));
  ASSERT_EQ(s.shapes.size(), 3u);
  EXPECT_EQ(s.shapes[0].params.get_filename("filename"), dir.file("models/a.ply"));
  // Not beside the main file, but beside the including file: found there.
  EXPECT_EQ(s.shapes[1].params.get_filename("filename"), dir.file("sub/models/b.ply"));
  // pbrt-v4: relative to the main file's folder first.
  EXPECT_EQ(s.shapes[2].params.get_filename("filename"), dir.file("models/a.ply"));
}

}  // namespace
}  // namespace ruleta::io
