// A plugin kind's table, as pbrt-v4's Create functions are: each name Ruleta implements maps to
// its factory (in the order listed, with a one-line summary for --help), and the names pbrt-v4
// knows that Ruleta does not implement are listed too, so that a scene naming one gets a
// located "unsupported" warning and a stand-in rather than an error. Any other name is an
// error that names the closest known one.
//
// Every kind has one table in its folder's registry.cpp (render/materials/registry.cpp, …);
// docs/architecture.md says how to add a plugin.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/pbrt/diagnostics.h"

namespace ruleta::render {

template <class Factory>
struct Plugin {
  std::string_view name;
  Factory create;
  std::string_view summary;
};

template <class Factory>
class PluginRegistry {
 public:
  PluginRegistry(std::string_view kind, std::vector<Plugin<Factory>> plugins,
                 std::vector<std::string_view> pbrt_only = {})
      : kind_(kind), plugins_(std::move(plugins)), pbrt_only_(std::move(pbrt_only)) {}

  std::string_view kind() const { return kind_; }
  const std::vector<Plugin<Factory>>& plugins() const { return plugins_; }

  const Plugin<Factory>* find(std::string_view name) const {
    for (const auto& p : plugins_)
      if (p.name == name) return &p;
    return nullptr;
  }
  // A pbrt-v4 name that Ruleta renders with a stand-in.
  bool is_pbrt_only(std::string_view name) const {
    for (const auto& n : pbrt_only_)
      if (n == name) return true;
    return false;
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& p : plugins_) out.emplace_back(p.name);
    return out;
  }
  // "randomwalk, path, lighttracer, bdpt"
  std::string names_text() const {
    std::string s;
    for (const auto& p : plugins_) s += (s.empty() ? "" : ", ") + std::string(p.name);
    return s;
  }
  // "unknown material type 'difuse' (did you mean 'diffuse'?); Ruleta has diffuse, …"
  std::string unknown(std::string_view name) const {
    std::vector<std::string> all = names();
    for (const auto& n : pbrt_only_) all.emplace_back(n);
    return "unknown " + std::string(kind_) + " type '" + io::quote_for_message(std::string(name)) +
           "'" + io::did_you_mean(name, all) + "; Ruleta has " + names_text();
  }

 private:
  std::string_view kind_;
  std::vector<Plugin<Factory>> plugins_;
  std::vector<std::string_view> pbrt_only_;
};

}  // namespace ruleta::render
