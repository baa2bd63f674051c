// ctrlbench list: what the registries hold, and one entry's parameters.
#include <cstdio>
#include <iostream>
#include <memory>

#include "bench/builtin_suites.hpp"
#include "cli/subcommand.hpp"
#include "core/config_error.hpp"
#include "framework/params.hpp"

namespace ctrlbench::cli {
namespace {

struct ListArgs {
  std::string what = "all";
  std::string params_of;
};

template <class R>
void list_entries(const char* title, const R& registry) {
  std::cout << title << ":\n";
  for (const auto& e : registry.entries()) {
    std::printf("  %-18s %s  [%s]\n", e.name.c_str(), e.description.c_str(), e.origin.c_str());
  }
}

// Prints the parameters of `name` if `registry` has it.
template <class R>
bool print_params(const char* kind, const R& registry, const std::string& name) {
  const auto* e = registry.find(name);
  if (!e) return false;
  std::cout << kind << " " << e->name << ": " << e->description << "  [" << e->origin << "]\n"
            << describe_params(e->specs);
  return true;
}

void print_params_or_fail(const Registries& reg, const std::string& name) {
  if (print_params("controller", reg.controllers, name) || print_params("plant", reg.plants, name) ||
      print_params("reference", reg.references, name)) {
    return;
  }
  std::string known;
  auto add = [&known](const auto& registry) {
    for (const auto& e : registry.entries()) known += (known.empty() ? "" : ", ") + e.name;
  };
  add(reg.controllers);
  add(reg.plants);
  add(reg.references);
  throw ConfigError("--params: no controller, plant or reference named '" + name + "'; known: " + known);
}

int run_list(const Registries& reg, const ListArgs& args) {
  if (!args.params_of.empty()) {
    print_params_or_fail(reg, args.params_of);
    return 0;
  }
  const std::string& what = args.what;
  if (what == "controllers" || what == "all") list_entries("controllers", reg.controllers);
  if (what == "plants" || what == "all") list_entries("plants", reg.plants);
  if (what == "references" || what == "all") list_entries("references", reg.references);
  if (what == "suites" || what == "all") {
    std::cout << "suites:\n";
    for (const auto& b : builtin_suites()) std::printf("  %-18s %s\n", b.name.c_str(), b.description.c_str());
  }
  return 0;
}

}  // namespace

void add_list(CLI::App& sub, CliState& state) {
  auto args = std::make_shared<ListArgs>();
  sub.add_option("what", args->what, "controllers | plants | references | suites | all")
      ->check(CLI::IsMember({"controllers", "plants", "references", "suites", "all"}))
      ->capture_default_str();
  add_plugin_option(sub, state);
  sub.add_option("--params", args->params_of,
                 "show the parameters of one controller, plant or reference: name, type, default, "
                 "unit, allowed range, description");
  on_parsed(sub, state, [args](const Registries& reg) { return run_list(reg, *args); });
}

}  // namespace ctrlbench::cli
