// Numbers typed on the command line: every option that takes a number goes through these, so
// every command rejects the same bad input with the same kind of message (UsageError, exit 2).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ruleta::cli {

// A finite decimal number, the whole text ("1.5", "-2e-3"); else UsageError "OPTION: 'TEXT' is
// not a finite number".
double parse_finite(const std::string& text, const std::string& option);

// A whole number in [lo, hi]: "1000000", "1e6" or "2^20" (the last two exact up to 2^53);
// else UsageError naming the option and the range.
std::uint64_t parse_whole(const std::string& text, const std::string& option, std::uint64_t lo,
                          std::uint64_t hi);

// A seed: a whole number in [0, 2^64 − 1] (negative seeds are refused), the same rule for every
// subcommand.
std::uint64_t parse_seed(const std::string& text);

// "a,b,,c" → {"a", "b", "", "c"} (a trailing separator gives a trailing empty item).
std::vector<std::string> split(const std::string& text, char separator);
// Without leading and trailing blanks and tabs.
std::string trim(const std::string& text);

}  // namespace ruleta::cli
