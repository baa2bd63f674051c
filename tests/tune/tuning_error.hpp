#pragma once
// What parse_tuning says of a suite given as JSON (named "t.json"): its ConfigError's text, or
// "(no error)".
#include <string>

#include <nlohmann/json.hpp>

#include "bench/builtins.hpp"
#include "tune/tuning_block.hpp"

namespace ctrlbench::tune::testing {

inline std::string tuning_error_of(const nlohmann::json& j) {
  const Registries reg = builtin_registries();
  try {
    parse_tuning(parse_suite(j, "t.json", reg), reg);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace ctrlbench::tune::testing
