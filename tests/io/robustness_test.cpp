// No input crashes or hangs the front end: it either parses or throws ParseError (a PLY
// mesh: PlyError). Prefixes of a real scene, byte flips, and a few pathological inputs.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/pbrt/parser.h"
#include "io/pbrt/tokenizer.h"
#include "io/ply.h"

namespace ruleta::io {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Parses or throws ParseError; anything else fails the test.
bool parses(const std::string& text) {
  try {
    parse_pbrt_string(text, "fuzz.pbrt", "");
    return true;
  } catch (const ParseError&) {
    return false;
  }
}

TEST(Robustness, EveryTokenPrefixOfTheCornellBox) {
  const std::string path = std::string(RULETA_SHARED_SCENES) + "/cornell-box/scene-v4.pbrt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no shared scenes";
  const std::string text = read(path);
  // Cut points: every token start (a token boundary) and the byte after it. A cut at a
  // directive after WorldBegin and outside any attribute block must parse; every cut must
  // parse or throw ParseError.
  std::vector<std::pair<std::size_t, bool>> cuts;  // (offset, must parse)
  {
    Tokenizer t(text, "c");
    std::vector<std::size_t> line_start{0};
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_start.push_back(i + 1);
    bool world = false;
    int depth = 0;
    for (Token k = t.next(); k.kind != TokenKind::End; k = t.next()) {
      const std::size_t at = line_start[k.loc.line - 1] + k.loc.column - 1;
      const bool directive =
          k.kind == TokenKind::Word && std::isupper(static_cast<unsigned char>(k.text[0]));
      cuts.push_back({at, directive && world && depth == 0});
      cuts.push_back({at + 1, false});
      if (k.is_word("WorldBegin")) world = true;
      if (k.is_word("AttributeBegin")) ++depth;
      if (k.is_word("AttributeEnd")) --depth;
    }
    cuts.push_back({text.size(), true});
  }
  std::size_t must = 0;
  for (const auto& [c, must_parse] : cuts) {
    const bool ok = parses(text.substr(0, std::min(c, text.size())));
    if (must_parse) {
      ++must;
      EXPECT_TRUE(ok) << "prefix of " << c << " bytes";
    }
  }
  EXPECT_GE(must, 16u);  // the directives of the world block
}

TEST(Robustness, ByteFlipsOfASmallScene) {
  const std::string base =
      "LookAt 0 0 -5 0 0 0 0 1 0\nCamera \"perspective\" \"float fov\" [ 45 ]\n"
      "Film \"rgb\" \"integer xresolution\" 64\nWorldBegin\n"
      "AttributeBegin\n  AreaLightSource \"diffuse\" \"rgb L\" [ 4 4 4 ]\n"
      "  Shape \"sphere\" \"float radius\" 0.5\nAttributeEnd\n"
      "MakeNamedMaterial \"m\" \"string type\" \"diffuse\"\nNamedMaterial \"m\"\n"
      "ObjectBegin \"o\"\nShape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0]\nObjectEnd\n"
      "ObjectInstance \"o\"\n";
  ASSERT_TRUE(parses(base));
  const char replacements[] = {'"', '[', ']', '#', '\n', 'x', '0', ' ', '\\', '\0'};
  for (std::size_t i = 0; i < base.size(); ++i)
    for (char r : replacements) {
      std::string s = base;
      s[i] = r;
      parses(s);
      parses(base.substr(0, i) + base.substr(i + 1));  // deletion
    }
}

TEST(Robustness, PathologicalInputs) {
  EXPECT_FALSE(parses(""));
  EXPECT_FALSE(parses(std::string(100000, '[')));
  EXPECT_FALSE(parses("WorldBegin\n" + std::string(100000, ']')));
  EXPECT_FALSE(parses("WorldBegin Shape \"s\" \"float x\" [" + std::string(200000, '1') + "]"));
  EXPECT_TRUE(parses("WorldBegin " + std::string(200000, '#')));
  std::string many = "WorldBegin\nObjectBegin \"o\"\n";
  for (int i = 0; i < 1000; ++i) many += "Shape \"sphere\"\n";
  many += "ObjectEnd\n";
  for (int i = 0; i < 3000; ++i) many += "ObjectInstance \"o\"\n";
  EXPECT_FALSE(parses(many));  // 3 M instanced shapes: over the limit, refused
  std::string garbage;
  for (int i = 0; i < 5000; ++i) garbage += static_cast<char>((i * 7919) % 256);
  parses(garbage);
  parses("WorldBegin\n" + garbage);
}

TEST(Robustness, PlyCorruption) {
  const std::string good =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 "
      "0 1 2\n";
  EXPECT_NO_THROW(parse_ply(good, "g.ply"));
  for (std::size_t i = 0; i < good.size(); ++i)
    for (char r : {'9', '-', ' ', '\n', 'z', '\xff'}) {
      std::string s = good;
      s[i] = r;
      try {
        parse_ply(s, "g.ply");
      } catch (const PlyError&) {}
    }
}

}  // namespace
}  // namespace ruleta::io
