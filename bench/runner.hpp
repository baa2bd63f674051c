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
#include "sim/trace.hpp"

namespace ctrlbench {

/// Where the runner hands each case's trace over in memory, as the case is simulated: the
/// caller decides what it keeps (run --html: the rows the page plots, reports/page/page_traces).
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  /// The trace of case `id` (of a Monte Carlo case, sample 0's), whatever its status. Called
  /// from the simulation threads, several at once; not for a case without a trace (an error
  /// before or during its simulation, a lost --isolate process, a shard's share of samples
  /// without sample 0). With --isolate the trace comes back from the case's process first.
  virtual void take(const std::string& id, const Trace& trace) = 0;
  /// The bytes it keeps of a trace of `rows` rows: the run's estimate adds them up per case
  /// (bench/run_estimate.hpp).
  virtual double kept_bytes(long long rows) const = 0;
};

struct RunOptions {
  unsigned threads = 0;    ///< 0: the machine's cores
  std::string filter;      ///< regex on case ids
  std::string traces_dir;  ///< write each case's trace as CSV here (empty: none)
  TraceSink* trace_sink = nullptr;  ///< hand each case's trace over here too (none: not kept)
  bool full = false;       ///< ignore the suite's `shortened` params
  bool timing = true;      ///< replay timing after the simulations
  bool isolate = false;    ///< each case's simulation and timing in a child process
  double case_timeout_s = 600;  ///< with isolate: a child still running after this is killed
};

/// Rows a case's trace keeps, about, when the suite leaves sim.decimation to auto (0).
inline constexpr long long kAutoTraceRows = 20000;

/// One trace row every this many periods: `suite_decimation` if set (> 0), otherwise odd and
/// about kAutoTraceRows rows.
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
