#include "io/pbrt/parser.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>

#include "io/files.h"
#include "io/pbrt/directive_arguments.h"
#include "io/pbrt/directives.h"
#include "io/pbrt/shape_list.h"
#include "io/pbrt/tokenizer.h"

namespace ruleta::io {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxIncludeDepth = 64;
constexpr std::size_t kMaxAttributeDepth = 10000;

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

struct Frame {
  std::unique_ptr<Tokenizer> tokens;
  std::string canonical;  // for include-cycle detection
  SourceLocation opened_at;
  bool is_import = false;
  GraphicsState saved;          // Import: restored at its end
  std::size_t saved_depth = 0;  // Import: attribute depth at its start
};

class Parser {
 public:
  Parser(Diagnostics diag, std::string search_dir) : diag_(std::move(diag)) {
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

  Token take(const std::string& what, const Token& d) { return take_token(cur(), what, d); }
  std::string take_string(const std::string& what, const Token& d) {
    return io::take_string(cur(), what, d);
  }
  std::vector<double> take_numbers(const Token& d, int n) { return io::take_numbers(cur(), d, n); }
  Matrix4 take_matrix(const Token& d) { return io::take_matrix(cur(), d); }
  ParamSet take_params() { return io::take_params(cur(), search_dir_, diag_); }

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
      throw ParseError(d.loc,
                       "'" + d.text + "' is scene description and must come after WorldBegin");
  }

  void warn_if_animated(const SourceLocation& loc) {
    if (!(gs_.ctm[0] == gs_.ctm[1]) && !warned_animated_) {
      warned_animated_ = true;
      diag_.not_supported(loc,
                          "animated transforms are not supported; the start transform is used");
    }
  }

  template <class F>
  void for_active(F f) {
    for (int i = 0; i < 2; ++i)
      if (gs_.active & (1u << i)) gs_.ctm[i] = f(gs_.ctm[i]);
  }

  void push_state(char kind, const SourceLocation& loc) {
    if (stack_.size() >= kMaxAttributeDepth)
      throw ParseError(loc,
                       "attribute blocks nested deeper than " + std::to_string(kMaxAttributeDepth));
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
        diag_.note(d.loc, "unknown coordinate system '" + quote_for_message(name) +
                              "' (ignored, as pbrt-v4 does)");
      else {
        gs_.ctm[0] = it->second.first;
        gs_.ctm[1] = it->second.second;
      }
    } else if (n == "TransformTimes") {
      options_only(d);
      auto v = take_numbers(d, 2);
      if (v[0] != 0.0 || v[1] != 1.0)
        diag_.not_supported(d.loc, "TransformTimes: motion blur is not supported (times ignored)");
    } else if (n == "ActiveTransform") {
      Token a = take("All, StartTime or EndTime", d);
      if (a.is_word("All"))
        gs_.active = 3;
      else if (a.is_word("StartTime"))
        gs_.active = 1;
      else if (a.is_word("EndTime"))
        gs_.active = 2;
      else
        throw ParseError(a.loc,
                         "ActiveTransform needs All, StartTime or EndTime, found " + a.describe());
      if (gs_.active != 3)
        diag_.not_supported(
            d.loc, "ActiveTransform " + a.text +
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
      // pbrt-v4's named RGB colour spaces; Ruleta renders in sRGB primaries, so the others are
      // read as sRGB (unsupported).
      std::string cs = take_string("a color space name", d);
      static const std::vector<std::string> known = {"srgb", "aces2065-1", "rec2020", "dci-p3"};
      if (std::find(known.begin(), known.end(), cs) == known.end())
        throw ParseError(d.loc, "unknown color space '" + quote_for_message(cs) + "'" +
                                    did_you_mean(cs, known) +
                                    " (pbrt-v4 knows srgb, aces2065-1, rec2020, dci-p3)");
      if (cs != "srgb") diag_.not_supported(d.loc, "color space '" + cs + "' is rendered as srgb");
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
      diag_.note(d.loc, "WorldEnd is not a pbrt-v4 directive (ignored)");
    } else if (n == "AttributeBegin" || n == "TransformBegin") {
      world_only(d);
      if (n == "TransformBegin" && !warned_transform_begin_) {
        warned_transform_begin_ = true;
        diag_.note(d.loc, "TransformBegin/TransformEnd are deprecated; read as AttributeBegin/End");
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
      diag_.not_supported(d.loc, "participating media are not supported; medium '" +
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
      shapes_.begin_prototype(name, d.loc);
      push_state('o', d.loc);
      in_definition_ = true;
      current_object_ = name;
    } else if (n == "ObjectEnd") {
      world_only(d);
      if (!in_definition_) throw ParseError(d.loc, "ObjectEnd without a matching ObjectBegin");
      if (stack_.size() <= import_floor() || stack_.back().kind != 'o')
        throw ParseError(d.loc, "ObjectEnd while the AttributeBegin at " + stack_.back().loc.str() +
                                    " is still open");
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
      shapes_.instance(name, gs_.ctm[0], d.loc);
    } else if (!is_directive(n)) {
      throw ParseError(d.loc, "unknown directive '" + quote_for_message(n) + "'" +
                                  did_you_mean(n, directive_names()));
    } else {
      throw ParseError(d.loc, "internal: unhandled directive '" + n + "'");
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
        diag_.not_supported(d.loc,
                            "area lights are not supported with object instancing (light dropped)");
      else
        s.area_light = gs_.area_light;
    }
    if (in_definition_) {
      s.instance = current_object_;
      shapes_.add_to_prototype(current_object_, std::move(ps));
    } else {
      shapes_.add(std::move(ps));
    }
  }

  void include(const Token& d, bool is_import) {
    std::string name = take_string("a file name", d);
    if (is_import) world_only(d);
    if (files_.size() >= kMaxIncludeDepth)
      throw ParseError(
          d.loc, d.text + " nested deeper than " + std::to_string(kMaxIncludeDepth) + " files");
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
        throw ParseError(
            d.loc, "include cycle: '" + quote_for_message(name, 200) + "' is already being read");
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
      throw ParseError(stack_.back().loc,
                       "imported file ends before the matching " +
                           std::string(stack_.back().kind == 'o' ? "ObjectEnd" : "AttributeEnd"));
    gs_ = std::move(f.saved);
  }

  // AttributeEnd may not pop states pushed outside the Import being read.
  std::size_t import_floor() const {
    for (auto it = files_.rbegin(); it != files_.rend(); ++it)
      if (it->is_import) return it->saved_depth;
    return 0;
  }

  // ---- the end ----
  void finish() {
    if (!world_) throw ParseError(end_loc_, "end of file before WorldBegin");
    if (!stack_.empty())
      throw ParseError(stack_.back().loc, stack_.back().kind == 'o'
                                              ? "ObjectBegin without a matching ObjectEnd"
                                              : "AttributeBegin without a matching AttributeEnd");
    shapes_.resolve_into(scene_);
    for (const auto& [name, ctms] : named_ctms_) scene_.named_coordinate_systems[name] = ctms.first;
  }

  struct Pushed {
    GraphicsState state;
    char kind;  // 'a' AttributeBegin, 'o' ObjectBegin
    SourceLocation loc;
  };

  Diagnostics diag_;
  std::shared_ptr<const std::string> search_dir_;
  std::shared_ptr<const std::string> main_file_;
  SourceLocation end_loc_;
  SceneDescription scene_;
  std::vector<Frame> files_;
  GraphicsState gs_;
  std::vector<Pushed> stack_;
  std::map<std::string, std::pair<Matrix4, Matrix4>> named_ctms_;
  ShapeList shapes_;
  bool world_ = false;
  bool in_definition_ = false;
  std::string current_object_;
  bool warned_animated_ = false;
  bool warned_transform_begin_ = false;
};

}  // namespace

SceneDescription parse_pbrt_file(const std::string& path, const Diagnostics& diag) {
  std::string error;
  std::optional<std::string> text = read_whole_file(path, error);
  if (!text)
    throw ParseError(SourceLocation{std::make_shared<const std::string>(path), 1, 1},
                     "cannot read scene file: " + error);
  const std::string dir = fs::path(path).parent_path().string();
  Parser parser(diag, dir);
  return parser.run(std::move(*text), path, canonical_or_same(path));
}

SceneDescription parse_pbrt_string(const std::string& text, const std::string& virtual_name,
                                   const std::string& base_dir, const Diagnostics& diag) {
  Parser parser(diag, base_dir);
  return parser.run(text, virtual_name, "<string>:" + virtual_name);
}

}  // namespace ruleta::io
