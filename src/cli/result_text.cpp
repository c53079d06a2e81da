#include "cli/result_text.h"

#include "cli/value_with_error.h"
#include "mc/statistics.h"

namespace ruleta::cli {

std::string text_row(const std::string& label, const std::string& text) {
  constexpr std::size_t column = 12;
  return label + std::string(label.size() < column ? column - label.size() : 1, ' ') + text + '\n';
}

double confidence_z(std::uint64_t replicates) {
  return replicates > 1 ? mc::student_t_quantile(0.975, double(replicates - 1)) : 1.959963984540054;
}

std::string estimate_rows(const std::string& prefix, double value, double error, double z,
                          const std::string& error_name, const std::string& ci_note) {
  std::string text = prefix + format_value_with_error(value, error);
  if (error_in_parentheses(value, error))
    text += " (" + error_name + " " + format_error(value, error) + ")";
  std::string rows = text_row("estimate", text);
  if (z > 0.0)
    rows += text_row("95% CI",
                     format_interval(value - z * error, value + z * error, value, error) + ci_note);
  return rows;
}

}  // namespace ruleta::cli
