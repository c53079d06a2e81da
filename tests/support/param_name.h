// Readable names for GoogleTest's parameterised cases (INSTANTIATE_TEST_SUITE_P's fourth
// argument), instead of the raw bytes GoogleTest prints for struct parameters. A name may hold
// only [A-Za-z0-9_]: numbers are written "0p05", "m1", "1em06"; labels have their blanks and
// other characters turned into '_'.
#pragma once

#include <cstdio>
#include <string>

namespace ruleta::test {

inline std::string name_part(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string s;
  for (const char* c = buf; *c; ++c) s += *c == '.' ? 'p' : *c == '-' ? 'm' : *c == '+' ? '\0' : *c;
  std::erase(s, '\0');
  return s;
}

inline std::string name_part(const char* label) {
  std::string s;
  for (const char* c = label; *c; ++c) {
    const bool ok =
        (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9');
    s += ok ? *c : '_';
  }
  return s;
}
inline std::string name_part(const std::string& label) { return name_part(label.c_str()); }

// name_parts("a", 0.05, "deg", 80) → "a_0p05_deg_80".
template <class First, class... Rest>
std::string name_parts(const First& first, const Rest&... rest) {
  std::string s = name_part(first);
  ((s += "_" + name_part(rest)), ...);
  return s;
}

}  // namespace ruleta::test
