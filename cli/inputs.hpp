#pragma once
/// @file
/// Reading what a subcommand is given: suites by file or built-in name, reports, and the rule
/// that any input that cannot be read or understood is bad input (exit 2) naming its file.

#include <exception>
#include <string>

#include "bench/suite.hpp"
#include "core/config_error.hpp"
#include "framework/registries.hpp"
#include "results/report.hpp"

namespace ctrlbench::cli {

/// Runs `read()`; any exception becomes a ConfigError whose message names `path`.
template <class Read>
auto read_input(const std::string& path, Read read) {
  try {
    return read();
  } catch (const std::exception& e) {
    const std::string what = e.what();
    throw ConfigError(what.find(path) != std::string::npos ? what : path + ": " + what);
  }
}

report::Report read_report_or_fail(const std::string& path);

/// A suite file, else a built-in suite of that name (empty: the default suite).
Suite resolve_suite(const std::string& arg, const Registries& reg);

}  // namespace ctrlbench::cli
