#pragma once
/// @file
/// What a run will cost, known before it starts: its steps, its peak memory and the bytes of
/// its traces. Printed before every run; past a limit the run is refused unless forced, so a
/// suite of 25 000 cases or of 1e10-step cases does not end hours later out of memory or disk.

#include <cstddef>
#include <filesystem>
#include <ostream>
#include <vector>

#include "bench/runner.hpp"

namespace ctrlbench {

struct RunEstimate {
  std::size_t cases = 0;
  long long steps = 0;        ///< control periods of all cases
  double memory_bytes = 0;    ///< peak resident memory of the run, an upper estimate, with
                              ///< what RunOptions::trace_sink keeps of the traces
  double trace_bytes = 0;     ///< CSV written for --traces; 0 without
  /// A trace keeps one row every this many steps (trace_decimation), the least and the most
  /// over the cases: one value where the suite sets sim.decimation, a spread where auto picks it
  /// per case's length.
  int decimation_min = 0, decimation_max = 0;
  bool decimation_auto = false;
};

struct RunLimits {
  long long max_steps = 100'000'000'000;  ///< --max-steps
  double memory_bytes = 0;                ///< this machine's physical memory
  double disk_bytes = 0;                  ///< free space where the traces go (0: no traces)
};

/// The estimate for `cases` run with `options` (CSV traces if `options.traces_dir` is set, the
/// traces kept in memory if `options.trace_sink` is).
RunEstimate estimate_run(const Suite& suite, const std::vector<Case>& cases, const Registries& registries,
                         const RunOptions& options);

/// This machine's physical memory, and the free space of the file system of `traces_dir`
/// (its nearest existing ancestor; 0 when `traces_dir` is empty).
RunLimits machine_limits(long long max_steps, const std::filesystem::path& traces_dir);

/// One line: "estimate: 200 cases, 2e+06 steps, peak memory 61 MB, traces 0 B"; with --traces
/// how many steps a row is ("traces 12 MB, a row every 7 steps (sim.decimation auto)").
void write_estimate(std::ostream& os, const RunEstimate& estimate);

/// Throws ConfigError naming the figure and its limit when the estimate passes one.
void check_estimate(const RunEstimate& estimate, const RunLimits& limits);

}  // namespace ctrlbench
