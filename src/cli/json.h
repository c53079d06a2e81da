// The JSON writer of every `--json` output: one object, keys in insertion order, numbers with
// 17 significant digits (round-trip exact), NaN/inf written as null. Members may be numbers,
// strings, booleans, arrays of numbers (or of such arrays), nested objects and arrays of
// objects — all that the subcommands print.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace ruleta::cli {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double v) { return member(key, number(v)); }
  JsonObject& add(const std::string& key, std::uint64_t v) {
    return member(key, std::to_string(v));
  }
  JsonObject& add(const std::string& key, int v) { return member(key, std::to_string(v)); }
  JsonObject& add(const std::string& key, bool v) { return member(key, v ? "true" : "false"); }
  JsonObject& add(const std::string& key, const std::string& v) { return member(key, quote(v)); }
  JsonObject& add(const std::string& key, const char* v) { return member(key, quote(v)); }
  JsonObject& add(const std::string& key, const std::vector<double>& v) {
    return member(key, array(v));
  }
  JsonObject& add(const std::string& key, const std::vector<std::vector<double>>& v) {
    std::vector<std::string> rows;
    for (const auto& row : v) rows.push_back(array(row));
    return member(key, list(rows));
  }
  JsonObject& add(const std::string& key, const JsonObject& v) { return member(key, v.str()); }
  JsonObject& add(const std::string& key, const std::vector<JsonObject>& v) {
    std::vector<std::string> items;
    for (const auto& o : v) items.push_back(o.str());
    return member(key, list(items));
  }
  // Appends the members of `other`, in its order.
  JsonObject& merge(const JsonObject& other) {
    if (!other.body_.empty()) body_ += (body_.empty() ? "" : ", ") + other.body_;
    return *this;
  }
  std::string str() const { return "{" + body_ + "}"; }

  // The one number format of the JSON outputs.
  static std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  static std::string quote(const std::string& v) {
    std::string s = "\"";
    for (char c : v) {
      switch (c) {
        case '"':
          s += "\\\"";
          break;
        case '\\':
          s += "\\\\";
          break;
        case '\n':
          s += "\\n";
          break;
        case '\t':
          s += "\\t";
          break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            s += buf;
          } else {
            s += c;
          }
      }
    }
    return s + "\"";
  }

 private:
  static std::string list(const std::vector<std::string>& items) {
    std::string s = "[";
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
    return s + "]";
  }
  static std::string array(const std::vector<double>& v) {
    std::vector<std::string> items;
    for (double x : v) items.push_back(number(x));
    return list(items);
  }
  JsonObject& member(const std::string& key, const std::string& json) {
    body_ += (body_.empty() ? "" : ", ") + quote(key) + ": " + json;
    return *this;
  }

  std::string body_;
};

}  // namespace ruleta::cli
