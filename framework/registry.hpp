#pragma once
/// @file
/// A registry maps names to factories of one kind of object (controller, plant, reference).
/// Built-ins are added by an explicit function per folder, never by static initialisers that
/// a linker may drop; plugins add theirs through the same interface.

#include <algorithm>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/text_checks.hpp"
#include "framework/build_optimization.hpp"
#include "framework/params.hpp"

namespace ctrlbench {

template <class T>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<T>(const ParamValues&)>;

  struct Entry {
    std::string name;
    std::string description;  ///< one line
    ParamSpecs specs;
    Factory factory;
    std::string origin = "built-in";
    /// Whether the code behind `factory` was compiled with optimisation: a plugin's as its
    /// CTRLBENCH_PLUGIN recorded it (nullopt: a plugin built before that record), a built-in's
    /// libctrlbench's own (set by add).
    std::optional<bool> optimized{};
  };

  /// Adds an entry; a name that is already registered is an error naming both origins.
  void add(Entry entry) {
    if (entry.origin == "built-in" && !entry.optimized) entry.optimized = library_built_optimized();
    check_name(entry.name, kind_ + " name from " + entry.origin);
    if (entry.name.find('/') != std::string::npos) {  // as a suite's labels (bench/suite.cpp)
      throw ConfigError(kind_ + " name from " + entry.origin + ": \"" + entry.name +
                        "\" contains '/', which separates the parts of a case id");
    }
    check_specs(entry.specs, kind_ + " '" + entry.name + "' from " + entry.origin);
    check_text(entry.description, kind_ + " '" + entry.name + "' description", kMaxFreeTextBytes);
    if (const Entry* old = find(entry.name)) {
      throw ConfigError(kind_ + " '" + entry.name + "' from " + entry.origin +
                        " is already registered (from " + old->origin + ")");
    }
    entries_.push_back(std::move(entry));
  }

  /// Adds `name` as a preset of `base`: the same factory with other defaults.
  void add_preset(const std::string& base, std::string name, std::string description,
                  const nlohmann::json& defaults) {
    const Entry& b = get(base);
    Entry e{std::move(name), std::move(description), b.specs, b.factory, b.origin, b.optimized};
    for (const auto& [key_binding, value] : defaults.items()) {
      // A named copy for the lambda: clang 14 cannot capture a structured binding.
      const std::string& key = key_binding;
      auto it = std::find_if(e.specs.begin(), e.specs.end(),
                             [&](const ParamSpec& s) { return s.name == key; });
      if (it == e.specs.end()) throw std::logic_error("preset " + e.name + ": no parameter " + key);
      if (value.is_string()) {
        it->default_choice = value.template get<std::string>();
      } else if (value.is_array()) {
        it->default_choice = value.dump();
      } else if (value.is_boolean()) {
        it->default_number = value.template get<bool>() ? 1.0 : 0.0;
      } else {
        it->default_number = value.template get<double>();
      }
    }
    add(std::move(e));
  }

  const Entry* find(const std::string& name) const {
    for (const auto& e : entries_) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  /// The entry, or a ConfigError that lists the known names (and, where no plugin has added
  /// any, says how a plugin's names get in: the usual cause for a newcomer).
  const Entry& get(const std::string& name) const {
    if (const Entry* e = find(name)) return *e;
    const bool only_builtins = std::all_of(entries_.begin(), entries_.end(),
                                           [](const Entry& e) { return e.origin == "built-in"; });
    throw ConfigError("unknown " + kind_ + " '" + name + "'; known: " + names_joined() +
                      (only_builtins ? "; no plugin is loaded: a plugin's " + kind_ +
                                           " needs --plugin PATH or CTRLBENCH_PLUGIN_PATH"
                                     : std::string()));
  }

  /// Validates `params` against the entry's specs, then builds.
  std::unique_ptr<T> create(const std::string& name, const nlohmann::json& params) const {
    const Entry& e = get(name);
    return e.factory(validate_params(e.specs, params, name));
  }

  const std::vector<Entry>& entries() const { return entries_; }

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

 private:
  std::string names_joined() const {
    std::string out;
    for (const auto& e : entries_) out += (out.empty() ? "" : ", ") + e.name;
    return out.empty() ? "(none)" : out;
  }
  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace ctrlbench
