#include "io/ply.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "io/pbrt/parser.h"
#include "io/pbrt/shape_mesh.h"
#include "io_test_util.h"

namespace ruleta::io {
namespace {

// Appends a value in the requested byte order.
template <class T>
void put(std::string& out, T v, bool little) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (little != (std::endian::native == std::endian::little))
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

// A unit quad (4 vertices with normals and uvs, one quad face), an unknown element before the
// faces with a list in it, an unknown vertex property of type double, and one triangle.
std::string binary_quad(bool little) {
  std::string s = "ply\r\nformat ";
  s += little ? "binary_little_endian" : "binary_big_endian";
  s += " 1.0\ncomment made by a test\n"
       "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
       "property double confidence\n"
       "property float nx\nproperty float ny\nproperty float nz\nproperty float s\nproperty float "
       "t\n"
       "element junk 2\nproperty list uchar int stuff\nproperty short k\n"
       "element face 2\nproperty uint8 flags\nproperty list uint8 int vertex_indices\n"
       "end_header\n";
  const float p[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    put<float>(s, p[i][0], little);
    put<float>(s, p[i][1], little);
    put<float>(s, 0.5f, little);
    put<double>(s, 42.0, little);
    put<float>(s, 0, little);
    put<float>(s, 0, little);
    put<float>(s, 1, little);
    put<float>(s, p[i][0], little);
    put<float>(s, p[i][1], little);
  }
  for (int j = 0; j < 2; ++j) {  // junk: a list of j+1 ints, then a short
    put<std::uint8_t>(s, static_cast<std::uint8_t>(j + 1), little);
    for (int k = 0; k <= j; ++k) put<std::int32_t>(s, 7, little);
    put<std::int16_t>(s, -3, little);
  }
  put<std::uint8_t>(s, 9, little);
  put<std::uint8_t>(s, 4, little);
  for (int i : {0, 1, 2, 3}) put<std::int32_t>(s, i, little);
  put<std::uint8_t>(s, 9, little);
  put<std::uint8_t>(s, 3, little);
  for (int i : {3, 2, 1}) put<std::int32_t>(s, i, little);
  return s;
}

void expect_quad(const TriangleMesh& m) {
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[2], (std::array<float, 3>{1, 1, 0.5f}));
  ASSERT_EQ(m.normals.size(), 4u);
  EXPECT_EQ(m.normals[3], (std::array<float, 3>{0, 0, 1}));
  ASSERT_EQ(m.uvs.size(), 4u);
  EXPECT_EQ(m.uvs[1], (std::array<float, 2>{1, 0}));
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 3, 2, 1}));
}

TEST(Ply, BinaryLittleAndBigEndian) {
  expect_quad(parse_ply(binary_quad(true), "le.ply"));
  expect_quad(parse_ply(binary_quad(false), "be.ply"));
}

TEST(Ply, AsciiWithAliasesAndPolygons) {
  const std::string s =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty int8 x\nproperty uint16 y\n"
      "property float32 z\nproperty float texture_u\nproperty float texture_v\n"
      "element face 3\nproperty list uchar uint vertex_index\nend_header\n"
      "0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n-1 1 0 0 0\n"
      "5 0 1 2 3 4\n2 0 1\n3 0 1 2\n";
  std::vector<std::string> warnings;
  TriangleMesh m = parse_ply(s, "a.ply", [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_EQ(m.positions[4], (std::array<float, 3>{-1, 1, 0}));
  EXPECT_TRUE(m.normals.empty());
  EXPECT_EQ(m.uvs.size(), 5u);
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 1, 2}));
  ASSERT_EQ(warnings.size(), 2u);  // one fan-triangulated polygon, one degenerate face
  EXPECT_NE(warnings[0].find("fan-triangulated"), std::string::npos);
}

std::string error_of(const std::string& bytes) {
  try {
    parse_ply(bytes, "m.ply");
  } catch (const PlyError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Ply, TruncationNamesTheFileAndWhatWasExpected) {
  const std::string full = binary_quad(true);
  // Cut inside the second face's index list.
  const std::string e = error_of(full.substr(0, full.size() - 2));
  // (the list length, 1 byte, then 3 ints: 13 bytes, of which 11 are there)
  EXPECT_EQ(e, "m.ply: byte " + std::to_string(full.size() - 13) +
                   ": file is truncated: the list length of property 'vertex_indices' of face 1 "
                   "(of 2) declares 3 "
                   "entries, but only 10 bytes remain");
  // Every cut point fails cleanly (or, at the very end, succeeds).
  for (std::size_t n = 0; n < full.size(); ++n)
    EXPECT_THROW(parse_ply(full.substr(0, n), "m.ply"), PlyError) << n;
  // A count the file cannot hold is reported before anything is allocated.
  std::string huge =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
      "property float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(
      error_of(huge).rfind("m.ply: file is truncated: element 'vertex' declares 4000000000", 0), 0u)
      << error_of(huge);
}

TEST(Ply, IndicesAreBoundsChecked) {
  const std::string s =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n";
  EXPECT_EQ(error_of(s), "m.ply:13:7: face 0: vertex index 3 out of range (3 vertices)");
  std::string neg = s;
  neg.replace(neg.find("3 0 1 3"), 7, "3 0 -1 2");
  EXPECT_EQ(error_of(neg), "m.ply:13:5: face 0: vertex index -1 out of range (3 vertices)");
}

// An ASCII mesh of 3 vertices whose face line is `face` (line 11 of the file).
std::string ascii_triangle(const std::string& face, const std::string& count_type = "uchar") {
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty list " +
         count_type +
         " int vertex_indices\n"
         "end_header\n0 0 0\n1 0 0\n0 1 0\n" +
         face + "\n";
}

// Every list count and index is a checked integer of its declared type: a count of 1e30, inf,
// nan, −1, 2.5 or beyond the type's range is an error at its line and column, never a value cast
// to an integer (undefined behaviour that read as 0, dropped the face with a warning about
// faces of fewer than 3 vertices and went on parsing the next line as the next face).
TEST(Ply, ListCountsAndIndicesAreCheckedIntegers) {
  std::vector<std::string> warnings;
  const auto error_warning = [&](const std::string& bytes) {
    warnings.clear();
    try {
      parse_ply(bytes, "m.ply", [&](const std::string& w) { warnings.push_back(w); });
    } catch (const PlyError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  for (const char* count : {"1e30", "inf", "-inf", "nan", "-1", "2.5", "256", "1e3"}) {
    const std::string e = error_warning(ascii_triangle(std::string(count) + " 0 1 2"));
    EXPECT_EQ(
        e.rfind(
            "m.ply:13:1: the list length of property 'vertex_indices' of face 0 (of 1) must be an "
            "integer in [0, 255] (uchar), found '" +
                std::string(count) + "'",
            0),
        0u)
        << e;
    EXPECT_TRUE(warnings.empty()) << count;
  }
  for (const char* index : {"1e30", "inf", "nan", "0.5", "-1", "3", "4294967296"}) {
    const std::string e = error_warning(ascii_triangle(std::string("3 0 1 ") + index));
    EXPECT_EQ(e.rfind("m.ply:13:7: ", 0), 0u) << e;
    EXPECT_TRUE(e.find("vertex index") != std::string::npos ||
                e.find("'vertex_indices'") != std::string::npos)
        << e;
  }
  // A count larger than the data that follows: the file ends early, at its location.
  const std::string big = error_warning(ascii_triangle("200 0 1 2", "uint"));
  EXPECT_EQ(
      big.rfind(
          "m.ply:13:1: file is truncated: the list length of property 'vertex_indices' of face 0 "
          "(of 1) declares 200 entries, but only 7 bytes remain",
          0),
      0u)
      << big;
  const std::string huge = error_warning(ascii_triangle("4000000000 0 1 2", "uint"));
  EXPECT_NE(huge.find("declares 4000000000 entries, but only 7 bytes remain"), std::string::npos)
      << huge;
  // Every integer-typed value, not only counts, is within its type.
  std::string flags = ascii_triangle("3 0 1 2");
  flags.replace(flags.find("element face 1\n"), 15, "element face 1\nproperty uchar flags\n");
  flags.replace(flags.find("3 0 1 2"), 7, "300 3 0 1 2");
  EXPECT_EQ(error_warning(flags).rfind(
                "m.ply:14:1: property 'flags' of face 0 (of 1) must be an integer in "
                "[0, 255] (uchar), found '300'",
                0),
            0u)
      << error_warning(flags);
  // A valid file still reads, and a short final line is truncation at the end of the file.
  EXPECT_EQ(error_warning(ascii_triangle("3 0 1 2")), "(no error)");
  EXPECT_EQ(error_warning(ascii_triangle("3 0 1")).rfind("m.ply:14:1: file is truncated", 0), 0u)
      << error_warning(ascii_triangle("3 0 1"));
}

// Binary files: a negative count of a signed type, an index beyond the vertices and a count
// beyond the data are errors at their byte offset.
TEST(Ply, BinaryCountsAreCheckedAtTheirOffset) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list int int vertex_indices\nend_header\n";
  std::string data = header;
  for (int i = 0; i < 9; ++i) put<float>(data, static_cast<float>(i % 2), true);
  const std::size_t face_at = data.size();
  std::string negative = data;
  put<std::int32_t>(negative, -3, true);
  EXPECT_EQ(error_of(negative),
            "m.ply: byte " + std::to_string(face_at) +
                ": the list length of property 'vertex_indices' of face 0 (of 1) must be "
                "an integer in [0, 2147483647] (int32), found -3");
  std::string long_list = data;
  put<std::int32_t>(long_list, 1000000, true);
  for (int i = 0; i < 3; ++i) put<std::int32_t>(long_list, i, true);
  EXPECT_EQ(error_of(long_list).rfind(
                "m.ply: byte " + std::to_string(face_at) + ": file is truncated", 0),
            0u)
      << error_of(long_list);
}

// An element of no properties takes no bytes, so any count of it is consistent with the file;
// reading it costs nothing (a count of 1.1e19 looped for ever).
TEST(Ply, ElementsWithoutPropertiesCostNothing) {
  const testing::Deadline deadline(30);
  std::string s = ascii_triangle("3 0 1 2");
  s.replace(s.find("element vertex 3\n"), 17,
            "element nothing 11111111111111111111\nelement vertex 3\n");
  const TriangleMesh m = parse_ply(s, "m.ply");
  EXPECT_EQ(m.indices.size(), 3u);
}

TEST(Ply, HeaderErrors) {
  EXPECT_EQ(error_of("plx\n"), "m.ply: not a PLY file (the first line must be 'ply')");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 1\n"),
            "m.ply: the header has no 'end_header' line (file truncated?)");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n"),
            "m.ply:4:10: unknown property type 'quad'");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nelement face 0\n"
                     "property list uchar int vertex_indices\nend_header\n"),
            "m.ply: the vertex element lacks x, y or z");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 0\nproperty list uchar int vertex_indices\n"
                     "end_header\nabc 0 0\n"),
            "m.ply:10:1: expected a number for property 'x' of vertex 0 (of 1), found 'abc'");
}

TEST(Ply, PlymeshShapesLoadThroughTheSceneFolder) {
  testing::ScratchDir dir;
  dir.write("models/q.ply", binary_quad(false));
  dir.write("s.pbrt",
            "WorldBegin\nShape \"plymesh\" \"string filename\" \"models/q.ply\"\n"
            "Shape \"plymesh\" \"string filename\" \"models/none.ply\"\n");
  SceneDescription s = parse_pbrt_file(dir.file("s.pbrt"));
  expect_quad(shape_triangle_mesh(s.shapes.at(0)));
  try {
    shape_triangle_mesh(s.shapes.at(1));
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind(dir.file("s.pbrt") + ":3:1: " + dir.file("models/none.ply") +
                                        ": cannot open: No such file or directory",
                                    0),
        0u)
        << e.what();
  }
}

TEST(Ply, InlineTriangleMeshesAreValidated) {
  SceneDescription s = parse_pbrt_string(
      "WorldBegin\n"
      "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0]\n"
      "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0 1 1 0] \"integer indices\" [0 1 4]\n"
      "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n"
      "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0] \"normal N\" [0 0 1] \"point2 uv\" "
      "[0 0 1 0 0 1]\n",
      "t.pbrt", "");
  TriangleMesh a = shape_triangle_mesh(s.shapes[0]);
  EXPECT_EQ(a.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  try {
    shape_triangle_mesh(s.shapes[1]);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.pbrt:3:59: parameter 'indices': index 4 out of range (4 vertices)");
  }
  EXPECT_THROW(shape_triangle_mesh(s.shapes[2]), ParseError);
  testing::Warnings w;
  TriangleMesh d = shape_triangle_mesh(s.shapes[3], w.sink());
  EXPECT_TRUE(d.normals.empty());
  EXPECT_EQ(d.uvs.size(), 3u);
  EXPECT_TRUE(w.contains("t.pbrt:5:53: warning: parameter 'N' has 1 normals for 3 vertices"));
  w.lines.clear();
  s.shapes[3].params.report_unused(w.sink(), "shape 'trianglemesh'");
  EXPECT_TRUE(w.lines.empty());
}

}  // namespace
}  // namespace ruleta::io
