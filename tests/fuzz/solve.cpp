// Fuzz target: `ruleta solve`, each line of the input one command-line token (--kernel, --source,
// --at, --functional, --dim, --method, --survival, --length, --nodes, --seed, --json and their
// values). On one thread, with at most 999 walks (64 unless given) and short --length and
// --nodes values, it ends in a result or in the one-line error of bad input; any other exception
// is a defect.
#include "command_line.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ruleta::fuzz::silence_output();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ruleta;
  fuzz::ArgumentRules rules;
  rules.removed = {"--threads"};
  rules.longest_value = {{"--walks", 3}, {"--length", 3}, {"--nodes", 2}};
  rules.budget = {"--threads", "1"};
  rules.defaults = {{"--walks", "64"}};
  fuzz::run_subcommand("solve", fuzz::filtered(fuzz::lines(fuzz::as_text(data, size)), rules),
                       cli::register_solve);
  return 0;
}
