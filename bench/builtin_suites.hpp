#pragma once
/// @file
/// The suites shipped in suites/, compiled in: `ctrlbench run` works from any directory.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

struct BuiltinSuite {
  std::string name;
  std::string description;
  nlohmann::json json;
  std::string text;  ///< the file of suites/ as shipped, its keys in their order (`ctrlbench show`)
};

/// li2014 (the default) and the others of suites/, by name.
const std::vector<BuiltinSuite>& builtin_suites();
/// nullptr when there is none of that name.
const BuiltinSuite* find_builtin_suite(const std::string& name);

inline constexpr const char* kDefaultSuite = "li2014";

}  // namespace ctrlbench
