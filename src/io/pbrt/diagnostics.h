// Located diagnostics for scene input: a SourceLocation (file, line, column), the ParseError
// every front-end failure throws, and the WarningSink that receives everything that is not
// fatal (unknown directives, unused parameters, unsupported features).
//
// ParseError::what() is exactly one line, `file:line:column: message`, so a command-line tool
// can print it as is and exit with code 2. Lines and columns count from 1; a column counts
// bytes (a tab is one column). It derives from std::invalid_argument: bad input, found at the
// edge.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace ruleta::io {

struct SourceLocation {
  std::shared_ptr<const std::string> file;  // shared: every token of a file points here
  int line = 0;                             // 1-based; 0 = no position (a built-in default)
  int column = 0;                           // 1-based, in bytes

  const std::string& filename() const;  // "" when unknown
  bool known() const { return line > 0; }
  std::string str() const;  // "file:line:column"
};

// Located error: what() == location.str() + ": " + message, always a single line.
class ParseError : public std::invalid_argument {
 public:
  ParseError(SourceLocation where, const std::string& message);
  const SourceLocation& location() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// Receives non-fatal problems. The message has no location prefix and no newline; use
// format_warning() for the conventional "file:line:column: warning: message" line.
using WarningSink = std::function<void(const SourceLocation&, const std::string&)>;
std::string format_warning(const SourceLocation& where, const std::string& message);

// Where a reader or builder sends what is not an error, in two kinds:
// - note: nothing the file asks for is lost (a pbrt-v3 spelling read as pbrt-v4's, a value
//   clamped as pbrt-v4 clamps it, a zero-area emitter that emits nothing anyway);
// - unsupported: a valid pbrt-v4 feature that Ruleta renders otherwise or ignores (an
//   unimplemented material, a parameter no factory reads). `ruleta render` counts them and
//   ends with "rendered with N unsupported features"; with --strict the sink throws, making
//   the first one an error at its location.
// A Diagnostics made from one WarningSink sends both kinds there; empty sinks drop them.
struct Diagnostics {
  WarningSink warn;
  WarningSink unsupported;
  Diagnostics() = default;
  // One sink for both kinds (a WarningSink or any callable of its signature); implicit, so a
  // function that takes Diagnostics also takes a plain sink.
  template <class Sink>
  requires std::is_invocable_v<const Sink&, const SourceLocation&, const std::string&> Diagnostics(
      Sink both)
      : warn(both), unsupported(std::move(both)) {}  // NOLINT(google-explicit-constructor)
  Diagnostics(WarningSink notes, WarningSink not_supported)
      : warn(std::move(notes)), unsupported(std::move(not_supported)) {}
  void note(const SourceLocation& where, const std::string& message) const {
    if (warn) warn(where, message);
  }
  void not_supported(const SourceLocation& where, const std::string& message) const {
    if (unsupported) unsupported(where, message);
  }
};

// The candidate closest to `name` by edit distance (insertions, deletions, substitutions and
// transpositions of adjacent letters, case-insensitive), if it is close enough to be a typo:
// at most 1 edit for names of up to 4 letters, 2 up to 8, 3 beyond. For "did you mean" hints.
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);
// " (did you mean 'X'?)" for the closest candidate, or "".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

// Makes text safe to quote inside a one-line message: control characters become \xNN and
// anything past `max_chars` is cut with "...".
std::string quote_for_message(const std::string& text, std::size_t max_chars = 40);

}  // namespace ruleta::io
