// Fuzz target: `ruleta integrate`. Line 1 of the input is the integrand; the next lines are
// further command-line tokens (options and values). Two rules:
//  1. The integrand, parsed with the variables x, x1…x8, means the same evaluated at a point as
//     the same text with each variable replaced by its value, which muparser folds while
//     parsing: equal values (or both NaN, or within 1e-9 relative) at points with dyadic
//     coordinates, where + − × ÷ and small powers are exact.
//  2. The command itself, on one thread with at most 9999 samples (256 unless given), ends in a
//     result or in the one-line error of bad input; any other exception is a defect.
#include <cctype>
#include <cmath>

#include "cli/expression.h"
#include "command_line.h"

namespace {

using namespace ruleta;

// `text` with every identifier that names a variable replaced by "(value)".
std::string substituted(const std::string& text, const std::vector<std::vector<std::string>>& slots,
                        const std::vector<double>& values) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (!(std::isalpha(c) || c == '_')) {
      out += text[i++];
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
      ++j;
    const std::string word = text.substr(i, j - i);
    std::string replacement = word;
    for (std::size_t k = 0; k < slots.size(); ++k)
      for (const auto& name : slots[k])
        if (word == name) {
          char buf[40];
          std::snprintf(buf, sizeof buf, "(%.17g)", values[k]);
          replacement = buf;
        }
    // Digits or a '.' just before (as in "2x") glue to the name in muparser's reading; leave
    // such text alone rather than change its meaning.
    if (i > 0 && (std::isdigit(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.'))
      replacement = word;
    out += replacement;
    i = j;
  }
  return out;
}

bool same_meaning(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;
  if (std::isinf(a) || std::isinf(b)) return false;
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

void check_folding(const std::string& text, std::size_t dim, std::size_t seed) {
  const auto slots = cli::point_variables(dim);
  std::vector<double> values(dim);
  for (std::size_t k = 0; k < dim; ++k)
    values[k] = static_cast<double>((seed + 3 * k) % 9) / 8.0;  // 0, 1/8 … 1
  double evaluated = 0.0, folded = 0.0;
  try {
    evaluated = cli::Expression(text, slots, "EXPR")(values);
    folded = cli::Expression(substituted(text, slots, values), slots, "EXPR")(values);
  } catch (const cli::UsageError&) {
    return;  // either does not parse: nothing to compare
  } catch (const std::exception& e) {
    fuzz::defect(e);
  }
  if (!same_meaning(evaluated, folded)) {
    std::fprintf(stderr, "defect: '%s' is %.17g evaluated but %.17g folded ('%s')\n", text.c_str(),
                 evaluated, folded, substituted(text, slots, values).c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::silence_output();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> in = fuzz::lines(fuzz::as_text(data, size));
  if (in.empty()) return 0;
  check_folding(in[0], 1 + size % 8, size);
  fuzz::ArgumentRules rules;
  rules.removed = {"--threads"};
  rules.longest_value = {{"--samples", 4},    {"--dim", 1},    {"--tabulate", 4},
                         {"--iterations", 1}, {"--warmup", 1}, {"--replicates", 1}};
  rules.budget = {"--threads", "1"};
  rules.defaults = {{"--samples", "256"}};
  std::vector<std::string> args = {in[0]};
  args.insert(args.end(), in.begin() + 1, in.end());
  fuzz::run_subcommand("integrate", fuzz::filtered(args, rules), cli::register_integrate);
  return 0;
}
