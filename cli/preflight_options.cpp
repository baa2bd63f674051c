#include "cli/preflight_options.hpp"

#include <iostream>

namespace ctrlbench::cli {

void add_preflight_options(CLI::App& sub, PreflightArgs& args) {
  sub.add_option("--max-steps", args.max_steps, "refuse to simulate more control periods than this, all cases "
                                                "together, unless --force")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_flag("--force", args.force, "simulate even past --max-steps, this machine's memory or the free disk "
                                      "space for traces (the estimate printed before anything is simulated)");
}

void check_preflight(const RunEstimate& estimate, const PreflightArgs& args, const std::filesystem::path& traces_dir) {
  write_estimate(std::cerr, estimate);
  if (!args.force) check_estimate(estimate, machine_limits(args.max_steps, traces_dir));
}

}  // namespace ctrlbench::cli
