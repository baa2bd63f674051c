// The ctrlbench command line: the subcommands of cli/subcommands.cpp, exit 2 for bad input,
// 3 for an internal error, 4 for memory that ran out or an output that could not be written.
#include <cstdlib>
#include <iostream>
#include <new>
#include <string>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bench/builtins.hpp"
#include "cli/standard_output.hpp"
#include "cli/subcommand.hpp"
#include "core/build_info.hpp"
#include "core/config_error.hpp"
#include "core/interrupts.hpp"
#include "core/output_error.hpp"
#include "plugins/loader.hpp"

namespace {

using namespace ctrlbench;

// The built-ins, every plugin on CTRLBENCH_PLUGIN_PATH, then those given with --plugin.
Registries load_registries(const std::vector<std::string>& plugins) {
  Registries reg = builtin_registries();
  if (const char* dirs = std::getenv("CTRLBENCH_PLUGIN_PATH")) {
    for (const auto& path : plugins_on_path(dirs)) load_plugin(path, reg);
  }
  for (const auto& path : plugins) load_plugin(path, reg);
  return reg;
}

// Any allocation that fails, wherever: a message and exit 4. Not an exception: the JSON
// library allocates while it destroys a tree, so a std::bad_alloc thrown while parsing would
// meet a second one in a destructor and end in std::terminate, SIGABRT.
[[noreturn]] void out_of_memory() {
  static const char message[] = "ctrlbench: out of memory\n";
  [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
  ::_exit(4);
}

// The chosen subcommand's action: its exit code, or the one of what it threw, with the message.
int run_action(const cli::CliState& state) {
  try {
    return state.action(load_registries(state.plugins));
  } catch (const ConfigError& e) {
    std::cerr << "ctrlbench: " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "ctrlbench: " << e.what() << "\n";
    return 4;
  } catch (const std::bad_alloc&) {  // an array new of a size beyond reach (out_of_memory has the rest)
    std::cerr << "ctrlbench: out of memory (std::bad_alloc)\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "ctrlbench: internal error: " << e.what() << "\n";
    return 3;
  }
}

// `code`, unless what was written to the standard output was lost: then 4.
int after_flushing_standard_output(int code) {
  try {
    cli::flush_standard_output();
  } catch (const OutputError& e) {
    std::cerr << "ctrlbench: " << e.what() << "\n";
    return 4;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  std::set_new_handler(out_of_memory);
  CLI::App app{"ctrlbench: benchmark and compare feedback controllers (TSM+SMDO of Li & Yang 2014, "
               "PID, boundary-layer SMC, TSM) on shared plants and references."};
  app.set_version_flag("--version", std::string("ctrlbench ") + build_info::kVersion);
  app.require_subcommand(1, 1);
  cli::CliState state;
  for (const cli::Subcommand& s : cli::subcommands()) s.add(*app.add_subcommand(s.name, s.summary), state);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return after_flushing_standard_output(app.exit(e) == 0 ? 0 : 2);  // --help and --version write there too
  }
  handle_interrupts();
  return after_flushing_standard_output(run_action(state));
}
