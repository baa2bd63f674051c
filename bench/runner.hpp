#pragma once
/// @file
/// Runs a suite: every case's simulation on a pool of threads (bit-identical whatever the
/// count: a case depends only on its configuration and seed), then every case's timing on
/// one thread with nothing else running.

#include <string>

#include "bench/progress.hpp"
#include "bench/suite.hpp"
#include "reports/report.hpp"

namespace ctrlbench {

struct RunOptions {
  unsigned threads = 0;    ///< 0: the machine's cores
  std::string filter;      ///< regex on case ids
  std::string traces_dir;  ///< write each case's trace as CSV here (empty: none)
  bool full = false;       ///< ignore the suite's `shortened` params
  bool timing = true;      ///< replay timing after the simulations
  bool isolate = false;    ///< each case's simulation and timing in a child process
  double case_timeout_s = 600;  ///< with isolate: a child still running after this is killed
};

report::Report run_suite(const Suite& suite, const Registries& registries, const RunOptions& options,
                         Progress& progress);
/// The same for the given cases only (a shard of `expand_cases`); `options.filter` is recorded
/// but not applied again.
report::Report run_cases(const Suite& suite, const std::vector<Case>& cases, const Registries& registries,
                         const RunOptions& options, Progress& progress);


}  // namespace ctrlbench
