// ruleta: Monte Carlo integration and light transport from the command line.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "io/pbrt/diagnostics.h"

namespace {

using namespace ruleta;

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

// "--spp", "-h", … of a subcommand.
std::vector<std::string> option_names(const CLI::App& sub) {
  std::vector<std::string> names;
  for (const CLI::Option* o : sub.get_options()) {
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : o->get_snames()) names.push_back("-" + n);
  }
  return names;
}

// The first argument, when it names no subcommand: "unknown subcommand 'rendr' (did you mean …)".
std::string unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  const std::vector<std::string> names = subcommand_names(app);
  for (const auto& n : names)
    if (n == argv[1]) return "";
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return "unknown subcommand '" + io::quote_for_message(argv[1]) + "'" +
         io::did_you_mean(argv[1], names) + "; the subcommands are " + list;
}

// The first option of the command line that its subcommand does not have, with the closest one.
std::string unknown_option(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return "";
  const CLI::App* sub = nullptr;
  for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; }))
    if (s->get_name() == argv[1]) sub = s;
  if (!sub) return "";
  const std::vector<std::string> names = option_names(*sub);
  for (int i = 2; i < argc; ++i) {
    std::string word = argv[i];
    if (word == "--") break;
    if (word.size() < 2 || word[0] != '-' || (word[1] >= '0' && word[1] <= '9') || word[1] == '.')
      continue;
    word = word.substr(0, word.find('='));
    bool known = false;
    for (const auto& n : names) known = known || n == word;
    if (!known)
      return std::string(argv[1]) + ": error: unknown option '" + io::quote_for_message(word) +
             "'" + io::did_you_mean(word, names) + " (see ruleta " + argv[1] + " --help)";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ruleta::cli;
  CLI::App app{"Ruleta: Monte Carlo integration and light transport", "ruleta"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ruleta 0.1.0");
  int exit_code = exit_ok;

  // One line per subcommand.
  register_integrate(app, exit_code);
  register_solve(app, exit_code);
  register_compare(app, exit_code);
  register_render(app, exit_code);

  if (const std::string e = unknown_subcommand(app, argc, argv); !e.empty()) {
    std::cerr << "ruleta: error: " << e << " (see --help)\n";
    return exit_usage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    const std::string option = unknown_option(app, argc, argv);
    if (!option.empty())
      std::cerr << "ruleta " << option << '\n';
    else
      std::cerr << "ruleta: error: " << e.what() << " (see --help)\n";
    return exit_usage;
  } catch (const LocatedError& e) {
    std::cerr << e.what() << '\n';
    return exit_usage;
  } catch (const UsageError& e) {
    std::cerr << "ruleta: error: " << e.what() << '\n';
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "ruleta: error: " << e.what() << '\n';
    return exit_failure;
  }
  return exit_code;
}
