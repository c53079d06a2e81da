#include "io/pbrt/diagnostics.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace ruleta::io {

namespace {
// One line, whatever the caller passed: newlines and other control bytes are escaped.
std::string single_line(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (unsigned char c : s) {
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}
}  // namespace

const std::string& SourceLocation::filename() const {
  static const std::string empty;
  return file ? *file : empty;
}

std::string SourceLocation::str() const {
  return single_line(filename().empty() ? "<unknown>" : filename()) + ":" + std::to_string(line) +
         ":" + std::to_string(column);
}

ParseError::ParseError(SourceLocation where, const std::string& message)
    : std::invalid_argument(where.str() + ": " + single_line(message)),
      where_(std::move(where)),
      message_(single_line(message)) {}

std::string format_warning(const SourceLocation& where, const std::string& message) {
  return where.str() + ": warning: " + single_line(message);
}

namespace {
// Optimal string alignment distance (Damerau–Levenshtein without repeated edits of a
// substring), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}
}  // namespace

std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates) {
  if (name.size() > 64) return std::nullopt;
  const std::size_t allowed = name.size() <= 4 ? 1 : name.size() <= 8 ? 2 : 3;
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& c : candidates) {
    if (c.size() > 64) continue;
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  const auto best = closest_name(name, candidates);
  return best ? " (did you mean '" + *best + "'?)" : "";
}

std::string quote_for_message(const std::string& text, std::size_t max_chars) {
  std::string cut = text.size() > max_chars ? text.substr(0, max_chars) + "..." : text;
  return single_line(cut);
}

}  // namespace ruleta::io
