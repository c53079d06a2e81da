#include "cli/method_table.h"

#include <algorithm>

#include "cli/command.h"
#include "io/pbrt/diagnostics.h"

namespace ruleta::cli {

namespace {

// "a", "a and b", "a, b and c" (or "a, b or c").
std::string spoken_list(const std::vector<std::string>& items, const std::string& conjunction) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i)
    s += (i == 0 ? "" : i + 1 == items.size() ? " " + conjunction + " " : ", ") + items[i];
  return s;
}

bool reads(const MethodInfo& m, const std::string& option) {
  return std::find(m.options.begin(), m.options.end(), option) != m.options.end();
}

}  // namespace

std::size_t find_method(const std::vector<MethodInfo>& methods, const std::string& name) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    if (methods[i].name == name) return i;
    names.push_back(methods[i].name);
  }
  throw UsageError("--method: unknown method '" + io::quote_for_message(name) + "'" +
                   io::did_you_mean(name, names) + "; the methods are " + method_names(methods));
}

void refuse_unread_options(const std::vector<MethodInfo>& methods, std::size_t chosen,
                           const OptionGiven& given) {
  std::vector<std::string> checked;
  for (const MethodInfo& m : methods)
    for (const std::string& option : m.options) {
      if (std::find(checked.begin(), checked.end(), option) != checked.end()) continue;
      checked.push_back(option);
      if (reads(methods[chosen], option) || !given(option)) continue;
      std::vector<std::string> readers, others;
      for (const MethodInfo& r : methods) (reads(r, option) ? readers : others).push_back(r.name);
      if (readers.size() > others.size())
        throw UsageError(
            option + " does not apply to --method " + spoken_list(others, "or") +
            (others.size() > 1 ? " (the method is " + methods[chosen].name + ")" : ""));
      throw UsageError(option + " applies to --method " + spoken_list(readers, "and") +
                       " only (the method is " + methods[chosen].name + ")");
    }
}

std::string method_names(const std::vector<MethodInfo>& methods) {
  std::string s;
  for (const MethodInfo& m : methods) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

std::string methods_help(const std::vector<MethodInfo>& methods, const std::string& default_name) {
  std::size_t width = 0;
  for (const MethodInfo& m : methods) width = std::max(width, m.name.size());
  std::string s = "Methods (--method):\n";
  for (const MethodInfo& m : methods) {
    s += "  " + m.name + std::string(width + 2 - m.name.size(), ' ') + m.summary;
    if (!m.options.empty()) {
      std::string options;
      for (const std::string& o : m.options) options += (options.empty() ? "" : " ") + o;
      s += " [" + options + "]";
    }
    if (m.name == default_name) s += " (default)";
    s += '\n';
  }
  return s;
}

}  // namespace ruleta::cli
