#pragma once
/// @file
/// `--max-steps` and `--force` of the subcommands that simulate a suite they were given (`run`,
/// and `report`, whose report's suite is simulated again): one estimate, one set of limits.

#include <filesystem>

#include <CLI/CLI.hpp>

#include "bench/run_estimate.hpp"

namespace ctrlbench::cli {

struct PreflightArgs {
  long long max_steps = RunLimits{}.max_steps;
  bool force = false;
};

/// Adds --max-steps N and --force to `sub`.
void add_preflight_options(CLI::App& sub, PreflightArgs& args);

/// Prints `estimate` to stderr and, unless --force, throws ConfigError when it passes
/// --max-steps, this machine's memory or the free space where `traces_dir` is (empty: none).
void check_preflight(const RunEstimate& estimate, const PreflightArgs& args, const std::filesystem::path& traces_dir);

}  // namespace ctrlbench::cli
