#include "io/pbrt/directive_arguments.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "io/pbrt/directives.h"

namespace ruleta::io {

namespace {

// A finite decimal number (pbrt accepts no "inf" or "nan"); nullopt otherwise. Sets
// `out_of_range` for numbers beyond double.
std::optional<double> parse_number(const Token& t, bool& out_of_range) {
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

double to_number(const Token& t) {
  bool out_of_range = false;
  if (auto v = parse_number(t, out_of_range)) return *v;
  if (out_of_range)
    throw ParseError(t.loc, "number out of range: '" + quote_for_message(t.text) + "'");
  throw ParseError(t.loc, "expected a number, found " + t.describe());
}

int to_integer(const Token& t) {
  if (t.kind != TokenKind::Word)
    throw ParseError(t.loc, "expected an integer, found " + t.describe());
  const char* b = t.text.data();
  const char* e = b + t.text.size();
  if (b != e && *b == '+') ++b;
  long long v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc() && p == e && b != e) {
    if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min())
      throw ParseError(t.loc,
                       "integer '" + quote_for_message(t.text) + "' does not fit in 32 bits");
    return static_cast<int>(v);
  }
  if (ec == std::errc::result_out_of_range)
    throw ParseError(t.loc, "integer '" + quote_for_message(t.text) + "' does not fit in 32 bits");
  throw ParseError(t.loc, "expected an integer, found " + t.describe());
}

Param take_param(Tokenizer& in, const Token& decl, const Diagnostics& diag) {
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
        diag.note(decl.loc, "parameter type '" + type_name + "' is pbrt-v3 spelling; read as '" +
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
      throw ParseError(t.loc, "parameter '" + name + "' (" + type_name + ") expects " + expected +
                                  ", found " + t.describe());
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

  Token t = in.next();
  if (t.kind == TokenKind::LeftBracket) {
    const Token open = t;
    while (true) {
      Token v = in.next();
      if (v.kind == TokenKind::RightBracket) break;
      if (v.kind == TokenKind::End || (v.kind == TokenKind::Word && is_directive(v.text)))
        throw ParseError(open.loc, "missing ']' for the list opened here (found " + v.describe() +
                                       " at " + v.loc.str() + ")");
      if (v.kind == TokenKind::LeftBracket)
        throw ParseError(v.loc, "unexpected '[' inside the list opened at " + open.loc.str());
      add_value(v);
    }
  } else if (t.kind == TokenKind::String || t.kind == TokenKind::Word) {
    if (t.kind == TokenKind::Word && is_directive(t.text))
      throw ParseError(
          t.loc, "parameter '" + name + "' has no value (found directive " + t.describe() + ")");
    add_value(t);
  } else {
    throw ParseError(t.loc, "parameter '" + name + "' has no value (found " + t.describe() + ")");
  }

  // Arity of the tuple types.
  const std::size_t n = p.type == ParamType::Integer ? values->integers.size()
                        : p.type == ParamType::Bool  ? values->bools.size()
                                                     : values->numbers.size();
  const auto arity_error = [&](const std::string& rule) {
    throw ParseError(decl.loc, "parameter '" + name + "' (" + type_name + ") " + rule + ", found " +
                                   std::to_string(n));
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
    default:
      break;
  }
  p.values = std::move(values);
  return p;
}

}  // namespace

// An argument of the current directive: must come from the same file.
Token take_token(Tokenizer& in, const std::string& what, const Token& directive) {
  Token t = in.next();
  if (t.kind == TokenKind::End)
    throw ParseError(t.loc, "unexpected end of file: " + directive.text + " needs " + what);
  return t;
}

std::string take_string(Tokenizer& in, const std::string& what, const Token& directive) {
  Token t = take_token(in, what, directive);
  if (t.kind != TokenKind::String)
    throw ParseError(
        t.loc, directive.text + " needs " + what + " (a quoted string), found " + t.describe());
  return t.text;
}

double take_number(Tokenizer& in, const Token& directive, const char* what) {
  Token t = take_token(in, what, directive);
  bool out_of_range = false;
  if (auto v = parse_number(t, out_of_range)) return *v;
  if (out_of_range) return to_number(t);  // throws the range message
  throw ParseError(t.loc, directive.text + " needs " + what + ", found " + t.describe());
}

std::vector<double> take_numbers(Tokenizer& in, const Token& directive, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i)
    v[i] = take_number(in, directive, (std::to_string(n) + " numbers").c_str());
  return v;
}

// `[ 16 numbers ]` for Transform and ConcatTransform.
Matrix4 take_matrix(Tokenizer& in, const Token& directive) {
  Token open = take_token(in, "'[' and 16 numbers", directive);
  if (open.kind != TokenKind::LeftBracket)
    throw ParseError(
        open.loc, directive.text + " needs '[' followed by 16 numbers, found " + open.describe());
  double v[16];
  for (int i = 0; i < 16; ++i) {
    Token t = in.next();
    if (t.kind == TokenKind::RightBracket)
      throw ParseError(t.loc, directive.text + " needs 16 numbers, found " + std::to_string(i));
    if (t.kind == TokenKind::End || (t.kind == TokenKind::Word && is_directive(t.text)))
      throw ParseError(open.loc, "missing ']' for the list opened here (found " + t.describe() +
                                     " at " + t.loc.str() + ")");
    v[i] = to_number(t);
  }
  Token close = in.next();
  if (close.kind == TokenKind::End || (close.kind == TokenKind::Word && is_directive(close.text)))
    throw ParseError(open.loc, "missing ']' for the list opened here (found " + close.describe() +
                                   " at " + close.loc.str() + ")");
  if (close.kind != TokenKind::RightBracket)
    throw ParseError(close.loc, directive.text + " takes exactly 16 numbers; expected ']', found " +
                                    close.describe());
  return Matrix4::from_pbrt_list(std::span<const double, 16>(v, 16));
}

// "type name" [ values ] ... ; ends at the first token that is not a quoted string.
ParamSet take_params(Tokenizer& in, const std::shared_ptr<const std::string>& search_dir,
                     const Diagnostics& diag) {
  ParamSet set;
  set.set_search_dir(search_dir);
  while (in.peek().kind == TokenKind::String) {
    Token decl = in.next();
    set.add(take_param(in, decl, diag));
  }
  return set;
}

}  // namespace ruleta::io
