#pragma once
/// @file
/// Runs a suite: cases in batches, each batch's simulations on a pool of threads
/// (bit-identical whatever the count: a case depends only on its configuration and seed),
/// then each of its cases' timing on one thread with nothing else running. Memory held for
/// timing is a batch's recorded inputs, whatever the suite's size.

#include <string>

#include "bench/progress.hpp"
#include "bench/suite.hpp"
#include "results/report.hpp"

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

/// One trace row every this many periods: `suite_decimation` if set (> 0), otherwise odd and
/// about 20 000 rows.
int trace_decimation(long long steps, int suite_decimation);

/// The simulation threads for `cases` cases: `options.threads`, or the cores, at most one a case.
unsigned worker_threads(const RunOptions& options, std::size_t cases);

/// Cases simulated together, then timed, with `threads` threads.
std::size_t batch_size(unsigned threads);

/// Every exception becomes the case's error, the suite goes on.
report::Report run_suite(const Suite& suite, const Registries& registries, const RunOptions& options,
                         Progress& progress);
/// The runs of the given cases only (a shard's share of `expand_cases` and of their Monte Carlo
/// samples, bench/shard/shard.hpp); `options.filter` is recorded but not applied again. Monte Carlo
/// aggregates and pairs are left to the caller: they need every sample of every controller
/// (run_suite computes them; a merge of shards, from all the shards' samples).
report::Report run_cases(const Suite& suite, const std::vector<Case>& cases, const Registries& registries,
                         const RunOptions& options, Progress& progress);


}  // namespace ctrlbench
