// ParamSet: the typed parameter list of a pbrt directive, e.g.
//   Shape "sphere" "float radius" [ 2 ]  "rgb L" [ 1 1 1 ]
// Each parameter keeps its type as declared, its values, and the location of its
// declaration. Lookups check the declared type — asking for `get_float("fov")` when the
// file says "integer fov" throws ParseError at the parameter — and mark the parameter as
// used, so that after building an object `report_unused()` can warn about every parameter
// nobody asked for ("unknown parameter 'foo' for shape 'sphere'").
//
// Values are shared between copies (copying a ParamSet is cheap; instanced shapes share their
// vertex arrays); the "looked up" marks belong to each copy.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/pbrt/diagnostics.h"

namespace ruleta::io {

enum class ParamType {
  Integer,
  Float,
  Point2,
  Vector2,
  Point3,
  Vector3,
  Normal,
  Bool,
  String,
  Rgb,
  Spectrum,
  Blackbody,
  Texture
};

// The pbrt-v4 spelling ("normal" for Normal; "normal3" is also accepted on input).
const char* param_type_name(ParamType type);
std::optional<ParamType> param_type_from_name(std::string_view name);

struct ParamValues {
  std::vector<double> numbers;       // Float, Point*, Vector*, Normal, Rgb, Blackbody, Spectrum
  std::vector<int> integers;         // Integer
  std::vector<std::string> strings;  // String, Texture, Spectrum given by name or file
  std::vector<char> bools;           // Bool (0 or 1)
};

struct Param {
  ParamType type = ParamType::Float;
  std::string name;
  SourceLocation loc;  // the "type name" declaration
  std::shared_ptr<const ParamValues> values;
  bool from_attribute = false;  // inherited from an `Attribute` directive: never "unused"
  mutable bool looked_up = false;

  // Number of scalar values (numbers, integers, strings or bools, whichever the type holds).
  std::size_t size() const;
  // Number of values of its type: one per number, integer, bool or string; one per pair of a
  // point2/vector2, triple of a point3/vector3/normal/rgb; a blackbody is one temperature; a
  // spectrum is one value (a name, or (wavelength, value) pairs). Partial tuples do not count.
  std::size_t count() const;
  // Throws ParseError at `loc` unless it holds exactly one value of its type (count() == 1):
  // the one check every lookup of a single value goes through.
  void require_single() const;
  std::string declaration() const;  // "float radius"
};

using Double2 = std::array<double, 2>;
using Double3 = std::array<double, 3>;

class ParamSet {
 public:
  // Throws ParseError at p.loc when a parameter of that name is already present.
  void add(Param p);
  // Adds `p` unless a parameter of that name is present (for Attribute defaults).
  void add_default(Param p);

  bool has(std::string_view name) const;  // does not mark
  // The parameter, marked as looked up; nullptr when absent.
  const Param* find(std::string_view name) const;
  // The same, for a parameter that must hold exactly one value of whatever type it has
  // (Param::require_single): a caller that dispatches on the type reads values[0..] safely.
  const Param* find_single(std::string_view name) const;
  const std::vector<Param>& params() const { return params_; }
  bool empty() const { return params_.empty(); }

  // Single values: the default when absent; ParseError on a type mismatch or when the
  // parameter does not hold exactly one value.
  int get_int(std::string_view name, int fallback) const;
  double get_float(std::string_view name, double fallback) const;
  bool get_bool(std::string_view name, bool fallback) const;
  std::string get_string(std::string_view name, const std::string& fallback) const;
  Double3 get_point3(std::string_view name, const Double3& fallback) const;
  Double3 get_vector3(std::string_view name, const Double3& fallback) const;
  std::optional<Double3> get_rgb(std::string_view name) const;          // "rgb" only
  std::optional<std::string> get_texture(std::string_view name) const;  // "texture" only
  // A "string" file name, resolved as pbrt-v4 does: an absolute path stays; a relative one is
  // taken relative to the search directory (the folder of the top-level scene file). If it
  // does not exist there but does relative to the folder of the file that holds the
  // parameter (an Include'd file elsewhere), that one is returned. Empty when absent.
  std::string get_filename(std::string_view name) const;

  // Arrays: empty when absent; ParseError on a type mismatch.
  std::vector<int> get_ints(std::string_view name) const;
  std::vector<double> get_floats(std::string_view name) const;
  std::vector<std::string> get_strings(std::string_view name) const;
  std::vector<bool> get_bools(std::string_view name) const;
  std::vector<Double2> get_point2s(std::string_view name) const;
  std::vector<Double3> get_point3s(std::string_view name) const;
  std::vector<Double3> get_vector3s(std::string_view name) const;
  std::vector<Double3> get_normals(std::string_view name) const;

  // Calls warn(loc, "unknown parameter 'NAME' for WHAT") for every parameter of this set that
  // was never looked up (Attribute-inherited ones excepted), with the closest name that was
  // asked for ("did you mean 'radius'?"). `what` reads like "shape 'sphere'".
  void report_unused(const WarningSink& warn, const std::string& what) const;

  // Folder against which get_filename() resolves relative names (set by the parser).
  void set_search_dir(std::shared_ptr<const std::string> dir) { search_dir_ = std::move(dir); }

 private:
  const Param* typed(std::string_view name, std::initializer_list<ParamType> types) const;
  const Param* single(std::string_view name, ParamType type) const;

  std::vector<Param> params_;
  std::shared_ptr<const std::string> search_dir_;
  mutable std::vector<std::string> asked_;  // every name looked up, present or not
};

}  // namespace ruleta::io
