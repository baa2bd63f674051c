// ctrlbench show: a built-in suite as JSON, to copy into a file of one's own and edit.
#include <iostream>
#include <memory>

#include "bench/builtin_suites.hpp"
#include "cli/subcommand.hpp"
#include "core/config_error.hpp"

namespace ctrlbench::cli {

void add_show(CLI::App& sub, CliState& state) {
  auto name = std::make_shared<std::string>();
  sub.add_option("suite", *name, "a built-in suite's name (`ctrlbench list suites`)")->required();
  on_parsed(sub, state, [name](const Registries&) {
    const BuiltinSuite* suite = find_builtin_suite(*name);
    if (!suite) {
      std::string known;
      for (const BuiltinSuite& b : builtin_suites()) known += (known.empty() ? "" : ", ") + b.name;
      throw ConfigError("show: no built-in suite named '" + *name + "'; known: " + known);
    }
    std::cout << suite->text;
    return 0;
  });
}

}  // namespace ctrlbench::cli
