#include "cli/number_parsing.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "cli/command.h"

namespace ruleta::cli {

double parse_finite(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw UsageError(option + ": '" + text + "' is not a finite number");
  return v;
}

std::uint64_t parse_whole(const std::string& text, const std::string& option, std::uint64_t lo,
                          std::uint64_t hi) {
  const auto range_error = [&] {
    const std::string range = hi >= (std::uint64_t{1} << 62)
                                  ? "≥ " + std::to_string(lo)
                                  : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    return UsageError(option + " must be a whole number " + range + ", got '" + text + "'");
  };
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec == std::errc{} && end == text.data() + text.size()) {
    if (v < lo || v > hi) throw range_error();
    return v;
  }
  // Scientific ("1e6") or power ("2^20") notation, exact only below 2^53.
  double d = 0.0;
  if (const auto caret = text.find('^'); caret != std::string::npos)
    d = std::pow(parse_finite(text.substr(0, caret), option),
                 parse_finite(text.substr(caret + 1), option));
  else
    d = parse_finite(text, option);
  if (!(d >= 0.0) || d != std::floor(d) || d > 9007199254740992.0) throw range_error();
  v = static_cast<std::uint64_t>(d);
  if (v < lo || v > hi) throw range_error();
  return v;
}

std::uint64_t parse_seed(const std::string& text) {
  if (!text.empty() && text[0] == '-')
    throw UsageError("--seed must be a whole number ≥ 0, got '" + text + "'");
  return parse_whole(text, "--seed", 0, UINT64_MAX);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, separator)) parts.push_back(item);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

std::string trim(const std::string& text) {
  const auto b = text.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return text.substr(b, text.find_last_not_of(" \t") - b + 1);
}

}  // namespace ruleta::cli
