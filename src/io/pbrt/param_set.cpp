#include "io/pbrt/param_set.h"

#include <algorithm>
#include <filesystem>

namespace ruleta::io {

namespace {
struct TypeName {
  ParamType type;
  const char* name;
};
constexpr TypeName kTypeNames[] = {
    {ParamType::Integer, "integer"},   {ParamType::Float, "float"},
    {ParamType::Point2, "point2"},     {ParamType::Vector2, "vector2"},
    {ParamType::Point3, "point3"},     {ParamType::Vector3, "vector3"},
    {ParamType::Normal, "normal"},     {ParamType::Bool, "bool"},
    {ParamType::String, "string"},     {ParamType::Rgb, "rgb"},
    {ParamType::Spectrum, "spectrum"}, {ParamType::Blackbody, "blackbody"},
    {ParamType::Texture, "texture"},
};

std::string types_text(std::initializer_list<ParamType> types) {
  std::string s;
  for (ParamType t : types) s += (s.empty() ? "" : " or ") + std::string(param_type_name(t));
  return s;
}

template <std::size_t N>
std::vector<std::array<double, N>> tuples(const Param* p) {
  std::vector<std::array<double, N>> out;
  if (!p) return out;
  const auto& v = p->values->numbers;
  if (v.size() % N != 0)  // the parser checks this; a hand-built ParamSet might not
    throw ParseError(p->loc, "parameter '" + p->name + "' has " + std::to_string(v.size()) +
                                 " values, not a multiple of " + std::to_string(N));
  out.resize(v.size() / N);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t k = 0; k < N; ++k) out[i][k] = v[N * i + k];
  return out;
}
}  // namespace

const char* param_type_name(ParamType type) {
  for (const auto& tn : kTypeNames)
    if (tn.type == type) return tn.name;
  return "?";
}

std::optional<ParamType> param_type_from_name(std::string_view name) {
  if (name == "normal3") return ParamType::Normal;
  for (const auto& tn : kTypeNames)
    if (name == tn.name) return tn.type;
  return std::nullopt;
}

std::size_t Param::size() const {
  if (!values) return 0;
  switch (type) {
    case ParamType::Integer:
      return values->integers.size();
    case ParamType::Bool:
      return values->bools.size();
    case ParamType::String:
    case ParamType::Texture:
      return values->strings.size();
    case ParamType::Spectrum:
      return values->numbers.size() + values->strings.size();
    default:
      return values->numbers.size();
  }
}

std::size_t Param::count() const {
  if (!values) return 0;
  const std::size_t n = values->numbers.size();
  switch (type) {
    case ParamType::Point2:
    case ParamType::Vector2:
      return n / 2;
    case ParamType::Point3:
    case ParamType::Vector3:
    case ParamType::Normal:
    case ParamType::Rgb:
      return n / 3;
    case ParamType::Spectrum:
      if (values->strings.size() == 1 && n == 0) return 1;
      return values->strings.empty() && n >= 2 && n % 2 == 0 ? 1 : 0;
    default:
      return size();
  }
}

void Param::require_single() const {
  if (count() == 1) return;
  const std::size_t n = size();
  const char* what =
      type == ParamType::Rgb                                    ? "one rgb triple (r g b)"
      : type == ParamType::Point2 || type == ParamType::Vector2 ? "one pair"
      : type == ParamType::Point3 || type == ParamType::Vector3 || type == ParamType::Normal
          ? "one triple"
      : type == ParamType::Spectrum ? "one spectrum (a name, or wavelength-value pairs)"
                                    : "exactly one value";
  throw ParseError(
      loc, "parameter '" + quote_for_message(name) + "' (" + param_type_name(type) + ") needs " +
               what + ", found " +
               (n == 0 ? std::string("an empty list") : std::to_string(n) + " values"));
}

std::string Param::declaration() const { return std::string(param_type_name(type)) + " " + name; }

void ParamSet::add(Param p) {
  for (const auto& q : params_)
    if (q.name == p.name)
      throw ParseError(p.loc, "parameter '" + quote_for_message(p.name) +
                                  "' is given twice in one list (first at " + q.loc.str() + ")");
  if (!p.values) p.values = std::make_shared<const ParamValues>();
  params_.push_back(std::move(p));
}

void ParamSet::add_default(Param p) {
  if (has(p.name)) return;
  p.from_attribute = true;
  params_.push_back(std::move(p));
}

bool ParamSet::has(std::string_view name) const {
  for (const auto& p : params_)
    if (p.name == name) return true;
  return false;
}

const Param* ParamSet::find(std::string_view name) const {
  if (std::find(asked_.begin(), asked_.end(), name) == asked_.end()) asked_.emplace_back(name);
  for (const auto& p : params_)
    if (p.name == name) {
      p.looked_up = true;
      return &p;
    }
  return nullptr;
}

const Param* ParamSet::find_single(std::string_view name) const {
  const Param* p = find(name);
  if (p) p->require_single();
  return p;
}

const Param* ParamSet::typed(std::string_view name, std::initializer_list<ParamType> types) const {
  const Param* p = find(name);
  if (!p) return nullptr;
  for (ParamType t : types)
    if (p->type == t) return p;
  throw ParseError(p->loc, "parameter '" + p->name + "' is declared " + param_type_name(p->type) +
                               " but must be " + types_text(types));
}

const Param* ParamSet::single(std::string_view name, ParamType type) const {
  const Param* p = typed(name, {type});
  if (p) p->require_single();
  return p;
}

int ParamSet::get_int(std::string_view name, int fallback) const {
  const Param* p = single(name, ParamType::Integer);
  return p ? p->values->integers[0] : fallback;
}

double ParamSet::get_float(std::string_view name, double fallback) const {
  const Param* p = single(name, ParamType::Float);
  return p ? p->values->numbers[0] : fallback;
}

bool ParamSet::get_bool(std::string_view name, bool fallback) const {
  const Param* p = single(name, ParamType::Bool);
  return p ? p->values->bools[0] != 0 : fallback;
}

std::string ParamSet::get_string(std::string_view name, const std::string& fallback) const {
  const Param* p = single(name, ParamType::String);
  return p ? p->values->strings[0] : fallback;
}

Double3 ParamSet::get_point3(std::string_view name, const Double3& fallback) const {
  const Param* p = single(name, ParamType::Point3);
  return p ? tuples<3>(p)[0] : fallback;
}

Double3 ParamSet::get_vector3(std::string_view name, const Double3& fallback) const {
  const Param* p = single(name, ParamType::Vector3);
  return p ? tuples<3>(p)[0] : fallback;
}

std::optional<Double3> ParamSet::get_rgb(std::string_view name) const {
  const Param* p = single(name, ParamType::Rgb);
  if (!p) return std::nullopt;
  return tuples<3>(p)[0];
}

std::optional<std::string> ParamSet::get_texture(std::string_view name) const {
  const Param* p = single(name, ParamType::Texture);
  if (!p) return std::nullopt;
  return p->values->strings[0];
}

std::string ParamSet::get_filename(std::string_view name) const {
  namespace fs = std::filesystem;
  const Param* p = single(name, ParamType::String);
  if (!p || p->values->strings[0].empty()) return {};
  const fs::path file(p->values->strings[0]);
  if (file.is_absolute()) return file.string();
  const fs::path primary = search_dir_ ? fs::path(*search_dir_) / file : file;
  std::error_code ec;
  if (fs::exists(primary, ec)) return primary.lexically_normal().string();
  const fs::path local = fs::path(p->loc.filename()).parent_path() / file;
  if (fs::exists(local, ec)) return local.lexically_normal().string();
  return primary.lexically_normal().string();
}

std::vector<int> ParamSet::get_ints(std::string_view name) const {
  const Param* p = typed(name, {ParamType::Integer});
  return p ? p->values->integers : std::vector<int>{};
}

std::vector<double> ParamSet::get_floats(std::string_view name) const {
  const Param* p = typed(name, {ParamType::Float});
  return p ? p->values->numbers : std::vector<double>{};
}

std::vector<std::string> ParamSet::get_strings(std::string_view name) const {
  const Param* p = typed(name, {ParamType::String});
  return p ? p->values->strings : std::vector<std::string>{};
}

std::vector<bool> ParamSet::get_bools(std::string_view name) const {
  const Param* p = typed(name, {ParamType::Bool});
  std::vector<bool> out;
  if (p)
    for (char b : p->values->bools) out.push_back(b != 0);
  return out;
}

std::vector<Double2> ParamSet::get_point2s(std::string_view name) const {
  return tuples<2>(typed(name, {ParamType::Point2}));
}
std::vector<Double3> ParamSet::get_point3s(std::string_view name) const {
  return tuples<3>(typed(name, {ParamType::Point3}));
}
std::vector<Double3> ParamSet::get_vector3s(std::string_view name) const {
  return tuples<3>(typed(name, {ParamType::Vector3}));
}
std::vector<Double3> ParamSet::get_normals(std::string_view name) const {
  return tuples<3>(typed(name, {ParamType::Normal}));
}

void ParamSet::report_unused(const WarningSink& warn, const std::string& what) const {
  if (!warn) return;
  for (const auto& p : params_)
    if (!p.looked_up && !p.from_attribute)
      warn(p.loc, "unknown parameter '" + quote_for_message(p.name) + "' (" +
                      param_type_name(p.type) + ") for " + what + did_you_mean(p.name, asked_));
}

}  // namespace ruleta::io
