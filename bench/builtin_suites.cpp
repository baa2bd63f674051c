#include "bench/builtin_suites.hpp"

#include "bench/builtin_suites_data.hpp"  // generated from suites/*.json by CMake
#include "core/json_file.hpp"

namespace ctrlbench {

const std::vector<BuiltinSuite>& builtin_suites() {
  static const std::vector<BuiltinSuite> suites = [] {
    std::vector<BuiltinSuite> out;
    for (const char* text : kBuiltinSuiteTexts) {
      nlohmann::json j = parse_json_text(text, "a built-in suite", kConfigJsonLimits);
      out.push_back({j.at("name").get<std::string>(), j.value("description", std::string()), std::move(j), text});
    }
    return out;
  }();
  return suites;
}

const BuiltinSuite* find_builtin_suite(const std::string& name) {
  for (const auto& s : builtin_suites()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace ctrlbench
