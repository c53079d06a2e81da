// Runs one subcommand of `ruleta` in-process, as main() does, on arguments from a fuzz input:
// tokens that would make a run long (sample and walk counts, threads) are removed, options whose
// value sets the work done keep only short values, and the caller's fixed budget is appended.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "fuzz_support.h"

namespace ruleta::fuzz {

struct ArgumentRules {
  std::vector<std::string> removed;  // the option and its value are dropped
  std::map<std::string, std::size_t>
      longest_value;                // kept only when the value has at most this many digits
  std::vector<std::string> budget;  // appended, e.g. {"--threads", "1"}
  std::vector<std::pair<std::string, std::string>> defaults;  // appended when the option is absent
};

inline std::vector<std::string> filtered(const std::vector<std::string>& tokens,
                                         const ArgumentRules& rules) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    const std::string name = t.substr(0, t.find('='));
    bool removed = false;
    for (const auto& r : rules.removed) removed = removed || name == r;
    const auto limit = rules.longest_value.find(name);
    if (removed || limit != rules.longest_value.end()) {
      const bool inline_value = t.find('=') != std::string::npos;
      const std::string value =
          inline_value ? t.substr(t.find('=') + 1) : (i + 1 < tokens.size() ? tokens[i + 1] : "");
      if (!inline_value) ++i;
      const bool digits =
          !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
      if (!removed && digits && value.size() <= limit->second) {
        out.push_back(name);
        out.push_back(value);
      }
      continue;
    }
    out.push_back(t);
  }
  for (const auto& b : rules.budget) out.push_back(b);
  for (const auto& [option, value] : rules.defaults) {
    bool given = false;
    for (const auto& t : out) given = given || t == option;
    if (!given) {
      out.push_back(option);
      out.push_back(value);
    }
  }
  return out;
}

// Parses and runs: a CLI11 parse error or a UsageError is what a user sees for bad input (exit
// 2); any other exception is a defect.
template <class Register>
void run_subcommand(const std::string& name, const std::vector<std::string>& args,
                    Register register_command) {
  CLI::App app{"ruleta", "ruleta"};
  app.require_subcommand(1);
  int exit_code = 0;
  register_command(app, exit_code);
  std::vector<std::string> argv = {"ruleta", name};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<const char*> raw;
  for (const auto& a : argv) raw.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(raw.size()), raw.data());
  } catch (const CLI::ParseError&) {
  } catch (const cli::UsageError&) {
  } catch (const std::exception& e) {
    defect(e);
  }
}

}  // namespace ruleta::fuzz
