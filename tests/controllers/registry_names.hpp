#pragma once
// The names of every entry of a registry, for tests that must cover each built-in by itself:
// a controller, plant or reference added later is tested without editing a list.

#include <cctype>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/builtins.hpp"

namespace ctrlbench::testing {

template <class R>
std::vector<std::string> names_of(const R& registry) {
  std::vector<std::string> names;
  for (const auto& e : registry.entries()) names.push_back(e.name);
  return names;
}

inline std::vector<std::string> builtin_controller_names() { return names_of(builtin_registries().controllers); }
inline std::vector<std::string> builtin_plant_names() { return names_of(builtin_registries().plants); }
inline std::vector<std::string> builtin_reference_names() { return names_of(builtin_registries().references); }

/// A GoogleTest parameter name (letters, digits, '_') for a registered name.
inline std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string out;
  for (char ch : info.param) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return out;
}

}  // namespace ctrlbench::testing
