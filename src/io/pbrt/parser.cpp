#include "io/pbrt/parser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <variant>

#include "io/file_reading.h"
#include "io/pbrt/tokenizer.h"

namespace ruleta::io {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxIncludeDepth = 64;
constexpr std::size_t kMaxAttributeDepth = 10000;
constexpr std::size_t kMaxInstancedShapes = 2'000'000;

const std::set<std::string>& directive_names() {
  static const std::set<std::string> names = {
      "Accelerator", "ActiveTransform", "AreaLightSource", "Attribute", "AttributeBegin",
      "AttributeEnd", "Camera", "ColorSpace", "ConcatTransform", "CoordinateSystem",
      "CoordSysTransform", "Film", "Identity", "Import", "Include", "Integrator", "LightSource",
      "LookAt", "MakeNamedMaterial", "MakeNamedMedium", "Material", "MediumInterface",
      "NamedMaterial", "ObjectBegin", "ObjectEnd", "ObjectInstance", "Option", "PixelFilter",
      "ReverseOrientation", "Rotate", "Sampler", "Scale", "Shape", "Texture", "Transform",
      "TransformBegin", "TransformEnd", "TransformTimes", "Translate", "WorldBegin", "WorldEnd"};
  return names;
}

bool is_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

std::optional<std::string> read_whole_file(const std::string& path, std::string& error) {
  try {
    return read_regular_file(path);
  } catch (const FileError& e) {
    error = e.what();
    return std::nullopt;
  }
}

std::string canonical_or_same(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? path : p.string();
}

// The pbrt graphics state: everything AttributeBegin saves and AttributeEnd restores.
struct GraphicsState {
  Matrix4 ctm[2] = {Matrix4::identity(), Matrix4::identity()};  // start, end time
  unsigned active = 3;  // bit 0: start transform, bit 1: end transform
  bool reverse_orientation = false;
  int material_index = 0;     // anonymous material (valid when material_name is empty)
  std::string material_name;  // NamedMaterial, resolved at the end
  SourceLocation material_loc;
  int area_light = -1;
  std::vector<Param> shape_attrs, light_attrs, material_attrs, medium_attrs, texture_attrs;
  std::string color_space = "srgb";
  std::string inside_medium, outside_medium;
};

struct PendingShape {
  ShapeDescription shape;
  std::string material_name;  // "" = shape.material is final
  SourceLocation material_loc;
};

struct InstanceUse {
  std::string name;
  Matrix4 world_from_instance;
  SourceLocation loc;
};

using SceneItem = std::variant<PendingShape, InstanceUse>;

struct Frame {
  std::unique_ptr<Tokenizer> tokens;
  std::string canonical;  // for include-cycle detection
  SourceLocation opened_at;
  bool is_import = false;
  GraphicsState saved;         // Import: restored at its end
  std::size_t saved_depth = 0;  // Import: attribute depth at its start
};

class Parser {
 public:
  Parser(WarningSink warn, std::string search_dir) : warn_(std::move(warn)) {
    scene_.search_dir = search_dir;
    search_dir_ = std::make_shared<const std::string>(std::move(search_dir));
    scene_.camera.type = "perspective";
    scene_.film.type = "rgb";
    scene_.sampler.type = "zsobol";
    scene_.filter.type = "gaussian";
    scene_.integrator.type = "volpath";
    scene_.accelerator.type = "bvh";
    MaterialDescription def;
    def.type = "diffuse";
    scene_.materials.push_back(std::move(def));
  }

  SceneDescription run(std::string text, const std::string& name, const std::string& canonical) {
    scene_.main_file = name;
    Frame f;
    f.tokens = std::make_unique<Tokenizer>(std::move(text), name);
    f.canonical = canonical;
    files_.push_back(std::move(f));
    main_file_ = files_.back().tokens->file();
    while (true) {
      Token t = next_directive();
      if (t.kind == TokenKind::End) break;
      directive(t);
    }
    finish();
    return std::move(scene_);
  }

 private:
  // ---- tokens ----
  Tokenizer& cur() { return *files_.back().tokens; }

  void warn(const SourceLocation& loc, const std::string& msg) {
    if (warn_) warn_(loc, msg);
  }

  // The next token that starts a directive, popping finished files (ending Imports).
  Token next_directive() {
    while (!files_.empty()) {
      Token t = cur().next();
      if (t.kind != TokenKind::End) return t;
      end_loc_ = t.loc;
      Frame done = std::move(files_.back());
      files_.pop_back();
      if (done.is_import) end_import(done, t.loc);
    }
    Token end;
    end.loc = end_loc_;
    return end;
  }

  // An argument of the current directive: must come from the same file.
  Token take(const std::string& what, const Token& directive) {
    Token t = cur().next();
    if (t.kind == TokenKind::End)
      throw ParseError(t.loc, "unexpected end of file: " + directive.text + " needs " + what);
    return t;
  }

  std::string take_string(const std::string& what, const Token& directive) {
    Token t = take(what, directive);
    if (t.kind != TokenKind::String)
      throw ParseError(t.loc, directive.text + " needs " + what + " (a quoted string), found " +
                                  t.describe());
    return t.text;
  }

  // A finite decimal number (pbrt accepts no "inf" or "nan"); nullopt otherwise. Sets
  // `out_of_range` for numbers beyond double.
  static std::optional<double> parse_number(const Token& t, bool& out_of_range) {
    out_of_range = false;
    if (t.kind != TokenKind::Word) return std::nullopt;
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    if (b != e && *b == '+') ++b;
    double v = 0.0;
    auto [p, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range && p == e) out_of_range = true;
    if (ec != std::errc() || p != e || b == e || !std::isfinite(v)) return std::nullopt;
    return v;
  }

  static double to_number(const Token& t) {
    bool out_of_range = false;
    if (auto v = parse_number(t, out_of_range)) return *v;
    if (out_of_range)
      throw ParseError(t.loc, "number out of range: '" + quote_for_message(t.text) + "'");
    throw ParseError(t.loc, "expected a number, found " + t.describe());
  }

  static int to_integer(const Token& t) {
    if (t.kind != TokenKind::Word)
      throw ParseError(t.loc, "expected an integer, found " + t.describe());
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    if (b != e && *b == '+') ++b;
    long long v = 0;
    auto [p, ec] = std::from_chars(b, e, v);
    if (ec == std::errc() && p == e && b != e) {
      if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min())
        throw ParseError(t.loc, "integer '" + quote_for_message(t.text) +
                                    "' does not fit in 32 bits");
      return static_cast<int>(v);
    }
    if (ec == std::errc::result_out_of_range)
      throw ParseError(t.loc, "integer '" + quote_for_message(t.text) + "' does not fit in 32 bits");
    throw ParseError(t.loc, "expected an integer, found " + t.describe());
  }

  double take_number(const Token& directive, const char* what) {
    Token t = take(what, directive);
    bool out_of_range = false;
    if (auto v = parse_number(t, out_of_range)) return *v;
    if (out_of_range) return to_number(t);  // throws the range message
    throw ParseError(t.loc, directive.text + " needs " + what + ", found " + t.describe());
  }

  std::vector<double> take_numbers(const Token& directive, int n) {
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i)
      v[i] = take_number(directive, (std::to_string(n) + " numbers").c_str());
    return v;
  }

  // `[ 16 numbers ]` for Transform and ConcatTransform.
  Matrix4 take_matrix(const Token& directive) {
    Token open = take("'[' and 16 numbers", directive);
    if (open.kind != TokenKind::LeftBracket)
      throw ParseError(open.loc, directive.text + " needs '[' followed by 16 numbers, found " +
                                     open.describe());
    double v[16];
    for (int i = 0; i < 16; ++i) {
      Token t = cur().next();
      if (t.kind == TokenKind::RightBracket)
        throw ParseError(t.loc, directive.text + " needs 16 numbers, found " + std::to_string(i));
      if (t.kind == TokenKind::End ||
          (t.kind == TokenKind::Word && directive_names().count(t.text)))
        throw ParseError(open.loc, "missing ']' for the list opened here (found " +
                                       t.describe() + " at " + t.loc.str() + ")");
      v[i] = to_number(t);
    }
    Token close = cur().next();
    if (close.kind == TokenKind::End ||
        (close.kind == TokenKind::Word && directive_names().count(close.text)))
      throw ParseError(open.loc, "missing ']' for the list opened here (found " +
                                     close.describe() + " at " + close.loc.str() + ")");
    if (close.kind != TokenKind::RightBracket)
      throw ParseError(close.loc, directive.text + " takes exactly 16 numbers; expected ']', found " +
                                      close.describe());
    return Matrix4::from_pbrt_list(std::span<const double, 16>(v, 16));
  }

  // ---- parameter lists ----
  // "type name" [ values ] ... ; ends at the first token that is not a quoted string.
  ParamSet take_params() {
    ParamSet set;
    set.set_search_dir(search_dir_);
    while (cur().peek().kind == TokenKind::String) {
      Token decl = cur().next();
      set.add(take_param(decl));
    }
    return set;
  }

  Param take_param(const Token& decl) {
    std::istringstream words(decl.text);
    std::string type_name, name, extra;
    words >> type_name >> name >> extra;
    if (name.empty() || !extra.empty())
      throw ParseError(decl.loc, "parameter declaration \"" + quote_for_message(decl.text) +
                                     "\" must be \"type name\"");
    std::optional<ParamType> type = param_type_from_name(type_name);
    if (!type) {
      const std::pair<const char*, ParamType> v3[] = {
          {"point", ParamType::Point3}, {"vector", ParamType::Vector3}, {"color", ParamType::Rgb}};
      for (const auto& [old, t] : v3)
        if (type_name == old) {
          type = t;
          warn(decl.loc, "parameter type '" + type_name + "' is pbrt-v3 spelling; read as '" +
                             param_type_name(t) + "'");
        }
      if (!type)
        throw ParseError(decl.loc, "unknown parameter type '" + quote_for_message(type_name) +
                                       "' in \"" + quote_for_message(decl.text) + "\"");
    }
    Param p;
    p.type = *type;
    p.name = name;
    p.loc = decl.loc;
    auto values = std::make_shared<ParamValues>();

    auto add_value = [&](const Token& t) {
      const auto wrong = [&](const char* expected) {
        throw ParseError(t.loc, "parameter '" + name + "' (" + type_name + ") expects " +
                                    expected + ", found " + t.describe());
      };
      switch (p.type) {
        case ParamType::Integer:
          if (t.kind == TokenKind::String) wrong("an integer");
          values->integers.push_back(to_integer(t));
          break;
        case ParamType::Bool:
          if (t.text == "true" || t.text == "false")
            values->bools.push_back(t.text == "true");
          else
            wrong("true or false");
          break;
        case ParamType::String:
        case ParamType::Texture:
          if (t.kind != TokenKind::String) wrong("a quoted string");
          values->strings.push_back(t.text);
          break;
        case ParamType::Spectrum:
          if (t.kind == TokenKind::String) {
            if (!values->numbers.empty()) wrong("a number");
            values->strings.push_back(t.text);
          } else {
            if (!values->strings.empty()) wrong("a quoted string");
            values->numbers.push_back(to_number(t));
          }
          break;
        default:
          if (t.kind == TokenKind::String) wrong("a number");
          values->numbers.push_back(to_number(t));
      }
    };

    Token t = cur().next();
    if (t.kind == TokenKind::LeftBracket) {
      const Token open = t;
      while (true) {
        Token v = cur().next();
        if (v.kind == TokenKind::RightBracket) break;
        if (v.kind == TokenKind::End ||
            (v.kind == TokenKind::Word && directive_names().count(v.text)))
          throw ParseError(open.loc, "missing ']' for the list opened here (found " +
                                         v.describe() + " at " + v.loc.str() + ")");
        if (v.kind == TokenKind::LeftBracket)
          throw ParseError(v.loc, "unexpected '[' inside the list opened at " + open.loc.str());
        add_value(v);
      }
    } else if (t.kind == TokenKind::String || t.kind == TokenKind::Word) {
      if (t.kind == TokenKind::Word && directive_names().count(t.text))
        throw ParseError(t.loc, "parameter '" + name + "' has no value (found directive " +
                                    t.describe() + ")");
      add_value(t);
    } else {
      throw ParseError(t.loc, "parameter '" + name + "' has no value (found " + t.describe() + ")");
    }

    // Arity of the tuple types.
    const std::size_t n = p.type == ParamType::Integer ? values->integers.size()
                          : p.type == ParamType::Bool  ? values->bools.size()
                                                       : values->numbers.size();
    const auto arity_error = [&](const std::string& rule) {
      throw ParseError(decl.loc, "parameter '" + name + "' (" + type_name + ") " + rule +
                                     ", found " + std::to_string(n));
    };
    switch (p.type) {
      case ParamType::Point2:
      case ParamType::Vector2:
        if (n % 2) arity_error("needs values in pairs");
        break;
      case ParamType::Point3:
      case ParamType::Vector3:
      case ParamType::Normal:
        if (n % 3) arity_error("needs values in triples");
        break;
      case ParamType::Rgb:
        if (n == 0 || n % 3) arity_error("needs 3 values (r g b)");
        break;
      case ParamType::Blackbody:
        if (n != 1) arity_error("needs 1 value (temperature in kelvin)");
        break;
      case ParamType::Spectrum:
        if (values->strings.size() > 1)
          throw ParseError(decl.loc, "parameter '" + name + "' (spectrum) takes one name or file");
        if (values->strings.empty() && (n == 0 || n % 2))
          arity_error("needs (wavelength, value) pairs or a quoted name");
        break;
      case ParamType::Texture:
        if (values->strings.size() != 1)
          throw ParseError(decl.loc, "parameter '" + name + "' (texture) takes one texture name");
        break;
      default: break;
    }
    p.values = std::move(values);
    return p;
  }

  static void merge_attributes(ParamSet& set, const std::vector<Param>& attrs) {
    for (const auto& a : attrs) set.add_default(a);
  }

  // ---- blocks ----
  void options_only(const Token& d) {
    if (world_)
      throw ParseError(d.loc, "options cannot be set inside the world block; '" + d.text +
                                  "' must come before WorldBegin");
  }
  void world_only(const Token& d) {
    if (!world_)
      throw ParseError(d.loc, "'" + d.text +
                                  "' is scene description and must come after WorldBegin");
  }

  void warn_if_animated(const SourceLocation& loc) {
    if (!(gs_.ctm[0] == gs_.ctm[1]) && !warned_animated_) {
      warned_animated_ = true;
      warn(loc, "animated transforms are not supported; the start transform is used");
    }
  }

  template <class F>
  void for_active(F f) {
    for (int i = 0; i < 2; ++i)
      if (gs_.active & (1u << i)) gs_.ctm[i] = f(gs_.ctm[i]);
  }

  void push_state(char kind, const SourceLocation& loc) {
    if (stack_.size() >= kMaxAttributeDepth)
      throw ParseError(loc, "attribute blocks nested deeper than " +
                                std::to_string(kMaxAttributeDepth));
    stack_.push_back({gs_, kind, loc});
  }

  // ---- the directives ----
  void directive(const Token& d) {
    if (d.kind != TokenKind::Word || !is_letter(d.text[0]))
      throw ParseError(d.loc, "syntax error: expected a directive, found " + d.describe());
    const std::string& n = d.text;
    if (n == "Translate") {
      auto v = take_numbers(d, 3);
      for_active([&](const Matrix4& m) { return m * Matrix4::translate(v[0], v[1], v[2]); });
    } else if (n == "Scale") {
      auto v = take_numbers(d, 3);
      for_active([&](const Matrix4& m) { return m * Matrix4::scale(v[0], v[1], v[2]); });
    } else if (n == "Rotate") {
      auto v = take_numbers(d, 4);
      Matrix4 r;
      try {
        r = Matrix4::rotate(v[0], v[1], v[2], v[3]);
      } catch (const std::invalid_argument& e) {
        throw ParseError(d.loc, std::string("Rotate: ") + e.what());
      }
      for_active([&](const Matrix4& m) { return m * r; });
    } else if (n == "LookAt") {
      auto v = take_numbers(d, 9);
      Matrix4 l;
      try {
        l = Matrix4::look_at({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]});
      } catch (const std::invalid_argument& e) {
        throw ParseError(d.loc, e.what());
      }
      for_active([&](const Matrix4& m) { return m * l; });
    } else if (n == "Transform") {
      Matrix4 t = take_matrix(d);
      for_active([&](const Matrix4&) { return t; });
    } else if (n == "ConcatTransform") {
      Matrix4 t = take_matrix(d);
      for_active([&](const Matrix4& m) { return m * t; });
    } else if (n == "Identity") {
      for_active([](const Matrix4&) { return Matrix4::identity(); });
    } else if (n == "CoordinateSystem") {
      named_ctms_[take_string("a name", d)] = {gs_.ctm[0], gs_.ctm[1]};
    } else if (n == "CoordSysTransform") {
      std::string name = take_string("a name", d);
      auto it = named_ctms_.find(name);
      if (it == named_ctms_.end())
        warn(d.loc, "unknown coordinate system '" + quote_for_message(name) + "' (ignored)");
      else {
        gs_.ctm[0] = it->second.first;
        gs_.ctm[1] = it->second.second;
      }
    } else if (n == "TransformTimes") {
      options_only(d);
      auto v = take_numbers(d, 2);
      if (v[0] != 0.0 || v[1] != 1.0)
        warn(d.loc, "TransformTimes: motion blur is not supported (times ignored)");
    } else if (n == "ActiveTransform") {
      Token a = take("All, StartTime or EndTime", d);
      if (a.is_word("All"))
        gs_.active = 3;
      else if (a.is_word("StartTime"))
        gs_.active = 1;
      else if (a.is_word("EndTime"))
        gs_.active = 2;
      else
        throw ParseError(a.loc, "ActiveTransform needs All, StartTime or EndTime, found " +
                                    a.describe());
      if (gs_.active != 3)
        warn(d.loc, "ActiveTransform " + a.text +
                        ": animated transforms are not supported; the start transform is used");
    } else if (n == "ReverseOrientation") {
      world_only(d);
      gs_.reverse_orientation = !gs_.reverse_orientation;
    } else if (n == "Camera") {
      options_only(d);
      camera(d);
    } else if (n == "Film" || n == "Sampler" || n == "PixelFilter" || n == "Integrator" ||
               n == "Accelerator") {
      options_only(d);
      Entity& e = n == "Film"          ? scene_.film
                  : n == "Sampler"     ? scene_.sampler
                  : n == "PixelFilter" ? scene_.filter
                  : n == "Integrator"  ? scene_.integrator
                                       : scene_.accelerator;
      e.type = take_string("a type name", d);
      e.params = take_params();
      e.loc = d.loc;
    } else if (n == "ColorSpace") {
      std::string cs = take_string("a color space name", d);
      static const std::set<std::string> known = {"srgb", "aces2065-1", "rec2020", "dci-p3"};
      if (!known.count(cs))
        warn(d.loc, "unknown color space '" + quote_for_message(cs) + "' (ignored)");
      else
        gs_.color_space = scene_.color_space = cs;
    } else if (n == "Option") {
      OptionDescription o;
      o.name = take_string("an option name", d);
      Token v = take("a value", d);
      if (v.kind != TokenKind::String && v.kind != TokenKind::Word)
        throw ParseError(v.loc, "Option needs a value, found " + v.describe());
      o.value = v.text;
      o.loc = d.loc;
      scene_.options.push_back(std::move(o));
    } else if (n == "WorldBegin") {
      options_only(d);
      world_ = true;
      gs_.ctm[0] = gs_.ctm[1] = Matrix4::identity();
      gs_.active = 3;
      named_ctms_["world"] = {gs_.ctm[0], gs_.ctm[1]};
    } else if (n == "WorldEnd") {
      warn(d.loc, "WorldEnd is not a pbrt-v4 directive (ignored)");
    } else if (n == "AttributeBegin" || n == "TransformBegin") {
      world_only(d);
      if (n == "TransformBegin" && !warned_transform_begin_) {
        warned_transform_begin_ = true;
        warn(d.loc, "TransformBegin/TransformEnd are deprecated; read as AttributeBegin/End");
      }
      push_state('a', d.loc);
    } else if (n == "AttributeEnd" || n == "TransformEnd") {
      world_only(d);
      if (stack_.size() <= import_floor())
        throw ParseError(d.loc, n + " without a matching " +
                                    (n == "AttributeEnd" ? "AttributeBegin" : "TransformBegin"));
      if (stack_.back().kind == 'o')
        throw ParseError(d.loc, n + " closes the ObjectBegin at " + stack_.back().loc.str());
      gs_ = std::move(stack_.back().state);
      stack_.pop_back();
    } else if (n == "Attribute") {
      attribute(d);
    } else if (n == "Material") {
      world_only(d);
      MaterialDescription m;
      m.type = take_string("a material type", d);
      m.params = take_params();
      merge_attributes(m.params, gs_.material_attrs);
      m.loc = d.loc;
      scene_.materials.push_back(std::move(m));
      gs_.material_index = static_cast<int>(scene_.materials.size()) - 1;
      gs_.material_name.clear();
    } else if (n == "MakeNamedMaterial") {
      world_only(d);
      make_named_material(d);
    } else if (n == "NamedMaterial") {
      world_only(d);
      gs_.material_name = take_string("a material name", d);
      gs_.material_loc = d.loc;
    } else if (n == "Texture") {
      world_only(d);
      texture(d);
    } else if (n == "Shape") {
      world_only(d);
      shape(d);
    } else if (n == "AreaLightSource") {
      world_only(d);
      AreaLightDescription a;
      a.type = take_string("an area light type", d);
      a.params = take_params();
      merge_attributes(a.params, gs_.light_attrs);
      a.loc = d.loc;
      scene_.area_lights.push_back(std::move(a));
      gs_.area_light = static_cast<int>(scene_.area_lights.size()) - 1;
    } else if (n == "LightSource") {
      world_only(d);
      LightDescription l;
      l.type = take_string("a light type", d);
      l.params = take_params();
      merge_attributes(l.params, gs_.light_attrs);
      warn_if_animated(d.loc);
      l.light_to_world = gs_.ctm[0];
      l.medium = gs_.outside_medium;
      l.loc = d.loc;
      scene_.lights.push_back(std::move(l));
    } else if (n == "MakeNamedMedium") {
      MediumDescription m;
      m.name = take_string("a medium name", d);
      m.params = take_params();
      merge_attributes(m.params, gs_.medium_attrs);
      m.object_to_world = gs_.ctm[0];
      m.loc = d.loc;
      for (const auto& other : scene_.media)
        if (other.name == m.name)
          throw ParseError(d.loc, "named medium '" + quote_for_message(m.name) +
                                      "' redefined (first at " + other.loc.str() + ")");
      warn(d.loc, "participating media are not supported; medium '" +
                      quote_for_message(m.name) + "' is ignored");
      scene_.media.push_back(std::move(m));
    } else if (n == "MediumInterface") {
      gs_.inside_medium = take_string("a medium name", d);
      gs_.outside_medium = gs_.inside_medium;
      if (cur().peek().kind == TokenKind::String) gs_.outside_medium = cur().next().text;
    } else if (n == "Include" || n == "Import") {
      include(d, n == "Import");
    } else if (n == "ObjectBegin") {
      world_only(d);
      std::string name = take_string("an object name", d);
      if (in_definition_)
        throw ParseError(d.loc, "ObjectBegin inside the definition of '" + current_object_ +
                                    "' (nested instance definitions are not allowed)");
      if (prototypes_.count(name))
        throw ParseError(d.loc, "object '" + quote_for_message(name) +
                                    "' redefined (first at " + prototype_locs_[name].str() + ")");
      push_state('o', d.loc);
      in_definition_ = true;
      current_object_ = name;
      prototypes_[name];
      prototype_locs_[name] = d.loc;
    } else if (n == "ObjectEnd") {
      world_only(d);
      if (!in_definition_) throw ParseError(d.loc, "ObjectEnd without a matching ObjectBegin");
      if (stack_.size() <= import_floor() || stack_.back().kind != 'o')
        throw ParseError(d.loc, "ObjectEnd while the AttributeBegin at " +
                                    stack_.back().loc.str() + " is still open");
      gs_ = std::move(stack_.back().state);
      stack_.pop_back();
      in_definition_ = false;
      current_object_.clear();
    } else if (n == "ObjectInstance") {
      world_only(d);
      std::string name = take_string("an object name", d);
      if (in_definition_)
        throw ParseError(d.loc, "ObjectInstance inside the definition of '" + current_object_ +
                                    "' is not allowed");
      warn_if_animated(d.loc);
      items_.push_back(InstanceUse{name, gs_.ctm[0], d.loc});
    } else if (directive_names().count(n) == 0) {
      warn(d.loc, "unknown directive '" + quote_for_message(n) + "' (skipped with its arguments)");
      skip_arguments();
    } else {
      throw ParseError(d.loc, "internal: unhandled directive '" + n + "'");
    }
  }

  // After an unknown directive: everything up to the next word that starts with a letter
  // (a directive) — strings, numbers, true/false and bracketed lists.
  void skip_arguments() {
    while (true) {
      const Token& t = cur().peek();
      if (t.kind == TokenKind::End) return;
      if (t.kind == TokenKind::Word && is_letter(t.text[0]) && t.text != "true" &&
          t.text != "false")
        return;
      if (t.kind == TokenKind::RightBracket)
        throw ParseError(t.loc, "unexpected ']'");
      Token u = cur().next();
      if (u.kind == TokenKind::LeftBracket) {
        while (true) {
          Token v = cur().next();
          if (v.kind == TokenKind::RightBracket) break;
          if (v.kind == TokenKind::End || (v.kind == TokenKind::Word && directive_names().count(v.text)))
            throw ParseError(u.loc, "missing ']' for the list opened here (found " +
                                        v.describe() + " at " + v.loc.str() + ")");
        }
      }
    }
  }

  void camera(const Token& d) {
    CameraDescription& c = scene_.camera;
    c.type = take_string("a camera type", d);
    c.params = take_params();
    c.loc = d.loc;
    warn_if_animated(d.loc);
    c.camera_from_world = gs_.ctm[0];
    std::optional<Matrix4> inv = gs_.ctm[0].inverse();
    if (!inv) throw ParseError(d.loc, "the camera transform (the CTM at Camera) is singular");
    c.world_from_camera = *inv;
    c.medium = gs_.outside_medium;
    std::optional<Matrix4> inv_end = gs_.ctm[1].inverse();
    named_ctms_["camera"] = {*inv, inv_end ? *inv_end : *inv};
  }

  void attribute(const Token& d) {
    std::string target = take_string("a target (shape, light, material, medium or texture)", d);
    std::vector<Param>* list = target == "shape"      ? &gs_.shape_attrs
                               : target == "light"    ? &gs_.light_attrs
                               : target == "material" ? &gs_.material_attrs
                               : target == "medium"   ? &gs_.medium_attrs
                               : target == "texture"  ? &gs_.texture_attrs
                                                      : nullptr;
    if (!list)
      throw ParseError(d.loc, "unknown Attribute target '" + quote_for_message(target) +
                                  "'; must be shape, light, material, medium or texture");
    ParamSet ps = take_params();
    for (const Param& p : ps.params()) {
      std::erase_if(*list, [&](const Param& q) { return q.name == p.name; });
      list->push_back(p);
    }
  }

  void make_named_material(const Token& d) {
    MaterialDescription m;
    m.name = take_string("a material name", d);
    m.params = take_params();
    merge_attributes(m.params, gs_.material_attrs);
    m.loc = d.loc;
    if (auto it = scene_.named_materials.find(m.name); it != scene_.named_materials.end())
      throw ParseError(d.loc, "named material '" + quote_for_message(m.name) +
                                  "' redefined (first at " +
                                  scene_.materials[it->second].loc.str() + ")");
    m.type = m.params.get_string("type", "");
    if (m.type.empty())
      throw ParseError(d.loc, "named material '" + quote_for_message(m.name) +
                                  "' has no \"string type\" parameter");
    scene_.materials.push_back(std::move(m));
    scene_.named_materials[scene_.materials.back().name] =
        static_cast<int>(scene_.materials.size()) - 1;
  }

  void texture(const Token& d) {
    TextureDescription t;
    t.name = take_string("a texture name", d);
    t.value_type = take_string("a value type (float or spectrum)", d);
    t.type = take_string("a texture class", d);
    t.params = take_params();
    merge_attributes(t.params, gs_.texture_attrs);
    t.object_to_world = gs_.ctm[0];
    t.loc = d.loc;
    if (t.value_type != "float" && t.value_type != "spectrum")
      throw ParseError(d.loc, "texture '" + quote_for_message(t.name) + "': value type '" +
                                  quote_for_message(t.value_type) +
                                  "' must be \"float\" or \"spectrum\"");
    if (const TextureDescription* old = scene_.find_texture(t.name, t.value_type))
      throw ParseError(d.loc, "texture '" + quote_for_message(t.name) + "' redefined (first at " +
                                  old->loc.str() + ")");
    scene_.textures.push_back(std::move(t));
  }

  void shape(const Token& d) {
    PendingShape ps;
    ShapeDescription& s = ps.shape;
    s.type = take_string("a shape type", d);
    s.params = take_params();
    merge_attributes(s.params, gs_.shape_attrs);
    s.loc = d.loc;
    warn_if_animated(d.loc);
    s.object_to_world = gs_.ctm[0];
    s.reverse_orientation = gs_.reverse_orientation;
    s.material = gs_.material_name.empty() ? gs_.material_index : -1;
    ps.material_name = gs_.material_name;
    ps.material_loc = gs_.material_loc;
    s.inside_medium = gs_.inside_medium;
    s.outside_medium = gs_.outside_medium;
    if (gs_.area_light >= 0) {
      if (in_definition_)
        warn(d.loc, "area lights are not supported with object instancing (light dropped)");
      else
        s.area_light = gs_.area_light;
    }
    if (in_definition_) {
      s.instance = current_object_;
      prototypes_[current_object_].push_back(std::move(ps));
    } else {
      items_.push_back(std::move(ps));
    }
  }

  void include(const Token& d, bool is_import) {
    std::string name = take_string("a file name", d);
    if (is_import) world_only(d);
    if (files_.size() >= kMaxIncludeDepth)
      throw ParseError(d.loc, d.text + " nested deeper than " + std::to_string(kMaxIncludeDepth) +
                                  " files");
    fs::path path(name);
    if (!path.is_absolute()) {
      fs::path primary = fs::path(*search_dir_) / path;
      fs::path local = fs::path(d.loc.filename()).parent_path() / path;
      std::error_code ec;
      path = (!fs::exists(primary, ec) && fs::exists(local, ec)) ? local : primary;
    }
    const std::string resolved = path.lexically_normal().string();
    const std::string canonical = canonical_or_same(resolved);
    for (const auto& f : files_)
      if (f.canonical == canonical)
        throw ParseError(d.loc, "include cycle: '" + quote_for_message(name, 200) +
                                    "' is already being read");
    std::string error;
    std::optional<std::string> text = read_whole_file(resolved, error);
    if (!text)
      throw ParseError(d.loc, "cannot read " + std::string(is_import ? "imported" : "included") +
                                  " file '" + quote_for_message(resolved, 200) + "': " + error);
    Frame f;
    f.tokens = std::make_unique<Tokenizer>(std::move(*text), resolved);
    f.canonical = canonical;
    f.opened_at = d.loc;
    f.is_import = is_import;
    if (is_import) {
      f.saved = gs_;
      f.saved_depth = stack_.size();
    }
    files_.push_back(std::move(f));
  }

  // pbrt-v4 parses an Import with a copy of the graphics state: its changes stay inside.
  void end_import(Frame& f, const SourceLocation& end) {
    if (stack_.size() > f.saved_depth)
      throw ParseError(stack_.back().loc, "imported file ends before the matching " +
                                              std::string(stack_.back().kind == 'o'
                                                              ? "ObjectEnd"
                                                              : "AttributeEnd"));
    gs_ = std::move(f.saved);
  }

  // AttributeEnd may not pop states pushed outside the Import being read.
  std::size_t import_floor() const {
    for (auto it = files_.rbegin(); it != files_.rend(); ++it)
      if (it->is_import) return it->saved_depth;
    return 0;
  }

  // ---- the end ----
  int resolve_material(const PendingShape& p) {
    if (p.material_name.empty()) return p.shape.material;
    auto it = scene_.named_materials.find(p.material_name);
    if (it == scene_.named_materials.end())
      throw ParseError(p.material_loc, "named material '" + quote_for_message(p.material_name) +
                                           "' is not defined");
    return it->second;
  }

  void finish() {
    if (!world_) throw ParseError(end_loc_, "end of file before WorldBegin");
    if (!stack_.empty())
      throw ParseError(stack_.back().loc, stack_.back().kind == 'o'
                                              ? "ObjectBegin without a matching ObjectEnd"
                                              : "AttributeBegin without a matching AttributeEnd");
    // Count first, so that a refused scene never allocates its copies.
    std::size_t instanced = 0;
    for (const auto& item : items_) {
      const auto* use = std::get_if<InstanceUse>(&item);
      if (!use) continue;
      auto it = prototypes_.find(use->name);
      if (it == prototypes_.end())
        throw ParseError(use->loc, "object '" + quote_for_message(use->name) + "' is not defined");
      instanced += it->second.size();
      if (instanced > kMaxInstancedShapes)
        throw ParseError(use->loc, "object instancing makes more than " +
                                       std::to_string(kMaxInstancedShapes) + " shapes");
    }
    for (auto& item : items_) {
      if (auto* p = std::get_if<PendingShape>(&item)) {
        p->shape.material = resolve_material(*p);
        scene_.shapes.push_back(std::move(p->shape));
        continue;
      }
      const InstanceUse& use = std::get<InstanceUse>(item);
      const auto it = prototypes_.find(use.name);
      for (const PendingShape& proto : it->second) {
        ShapeDescription s = proto.shape;
        s.material = resolve_material(proto);
        s.object_to_world = use.world_from_instance * proto.shape.object_to_world;
        scene_.shapes.push_back(std::move(s));
      }
    }
    for (const auto& [name, ctms] : named_ctms_) scene_.named_coordinate_systems[name] = ctms.first;
  }

  struct Pushed {
    GraphicsState state;
    char kind;  // 'a' AttributeBegin, 'o' ObjectBegin
    SourceLocation loc;
  };

  WarningSink warn_;
  std::shared_ptr<const std::string> search_dir_;
  std::shared_ptr<const std::string> main_file_;
  SourceLocation end_loc_;
  SceneDescription scene_;
  std::vector<Frame> files_;
  GraphicsState gs_;
  std::vector<Pushed> stack_;
  std::map<std::string, std::pair<Matrix4, Matrix4>> named_ctms_;
  std::vector<SceneItem> items_;
  std::map<std::string, std::vector<PendingShape>> prototypes_;
  std::map<std::string, SourceLocation> prototype_locs_;
  bool world_ = false;
  bool in_definition_ = false;
  std::string current_object_;
  bool warned_animated_ = false;
  bool warned_transform_begin_ = false;
};

}  // namespace

SceneDescription parse_pbrt_file(const std::string& path, const WarningSink& warn) {
  std::string error;
  std::optional<std::string> text = read_whole_file(path, error);
  if (!text) throw ParseError(SourceLocation{std::make_shared<const std::string>(path), 1, 1},
                              "cannot read scene file: " + error);
  const std::string dir = fs::path(path).parent_path().string();
  Parser parser(warn, dir);
  return parser.run(std::move(*text), path, canonical_or_same(path));
}

SceneDescription parse_pbrt_string(const std::string& text, const std::string& virtual_name,
                                   const std::string& base_dir, const WarningSink& warn) {
  Parser parser(warn, base_dir);
  return parser.run(text, virtual_name, "<string>:" + virtual_name);
}

}  // namespace ruleta::io
