// The subcommands of `ruleta`. Each lives in its own file and registers itself with one line
// in main.cpp. A subcommand reports bad input by throwing UsageError (one line, exit code 2).
#pragma once

#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace ruleta::cli {

// Bad input from the user: printed as one line "ruleta <cmd>: error: <message>", exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Bad input located in a file: printed as is ("file:line:column: message"), exit code 2.
struct LocatedError : UsageError {
  using UsageError::UsageError;
};

// Exit codes shared by every subcommand.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;  // a failure that is not the user's input
inline constexpr int exit_usage = 2;    // bad input: option, expression, scene file
inline constexpr int exit_interrupted = 130;

// Each register_* adds one subcommand to the app; the callback sets `exit_code`.
void register_integrate(CLI::App& app, int& exit_code);
void register_solve(CLI::App& app, int& exit_code);
void register_compare(CLI::App& app, int& exit_code);
void register_render(CLI::App& app, int& exit_code);

}  // namespace ruleta::cli
