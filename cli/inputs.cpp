#include "cli/inputs.hpp"

#include <filesystem>

#include "bench/builtin_suites.hpp"

namespace ctrlbench::cli {

report::Report read_report_or_fail(const std::string& path) {
  return read_input(path, [&] { return report::read_report(path); });
}

Suite resolve_suite(const std::string& arg, const Registries& reg) {
  const std::string name = arg.empty() ? kDefaultSuite : arg;
  if (std::filesystem::exists(name)) return load_suite(name, reg);
  if (const BuiltinSuite* b = find_builtin_suite(name)) return parse_suite(b->json, "built-in suite " + b->name, reg);
  std::string known;
  for (const auto& b : builtin_suites()) known += (known.empty() ? "" : ", ") + b.name;
  throw ConfigError(name + ": no such suite file, and no built-in suite of that name (built-in: " + known + ")");
}

}  // namespace ctrlbench::cli
