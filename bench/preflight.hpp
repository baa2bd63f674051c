#pragma once
/// @file
/// Checks made before a run simulates anything: a run of hours must not end in a result that
/// cannot be written, nor overwrite its own input.

#include <filesystem>

namespace ctrlbench {

/// Where a run will write, and what it reads.
struct RunTargets {
  std::filesystem::path report;      ///< -o
  std::filesystem::path traces_dir;  ///< --traces (empty: none)
  std::filesystem::path suite_file;  ///< the suite's file (empty or absent: a built-in suite)
};

/// Throws ConfigError (exit 2) naming the option, the path and the errno text when a target
/// cannot be written (core/atomic_file.hpp: check_result_file, check_result_directory), and
/// when the report would replace the suite file itself, by whatever path (the same inode). The
/// page's directory is the page's to check (report::check_page_directory, in reports/).
/// Creates the targets' missing directories.
void check_run_targets(const RunTargets& targets);

}  // namespace ctrlbench
