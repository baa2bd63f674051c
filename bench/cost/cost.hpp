#pragma once
/// @file
/// Instruction counts per step, from callgrind (valgrind): for each case, Controller::step
/// replayed on the inputs it saw in its own closed loop, and the closed loop itself. Only the
/// measured region counts (client requests of valgrind/callgrind.h: collection is toggled on
/// around it and the counts are dumped after it). Each region runs twice, for `steps` and for
/// 2·`steps` steps; the difference over `steps` is a step's count, free of the region's fixed
/// set-up (reset, the trace's allocation); the loop runs once uncounted before, so a case counts
/// the same whichever cases ran before it in the process. The same binary on the same inputs gives the same
/// count on every run, whatever the machine's load: what CI can gate on. A count is blind to
/// latency (dependent chains), cache misses and the cost of each instruction, so it does not
/// replace the wall-time measurement.
///
/// How it runs: `measure_cost` (not under valgrind) starts `valgrind --tool=callgrind` on the
/// given worker command, which is expected to call `run_cost_regions` with the same cases
/// (the worker sees `running_under_valgrind()`), then reads the dumps.

#include <string>
#include <vector>

#include "bench/suite.hpp"
#include "results/report.hpp"

namespace ctrlbench {

/// Steps of a region by default: a few seconds of callgrind for a dozen cases.
inline constexpr long long kCostSteps = 20000;

/// True inside valgrind (RUNNING_ON_VALGRIND); false when built without valgrind's headers.
bool running_under_valgrind();

/// Under callgrind: runs and dumps the regions of every case (labels name the case's index,
/// the region and its steps). Does nothing useful outside valgrind.
void run_cost_regions(const Suite& suite, const std::vector<Case>& cases, const Registries& registries,
                      long long steps);

/// One callgrind dump: the client request's label and the region's instruction count.
struct CallgrindDump {
  std::string label;
  double instructions = 0;
};
/// Reads a dump file's text: "desc: Trigger: Client Request: LABEL" and "summary: N" (the
/// first event, Ir). Throws std::runtime_error naming `source` when either is missing.
CallgrindDump parse_callgrind_dump(const std::string& text, const std::string& source);

/// Runs `worker` (argv, the program first) under callgrind and returns a report with one run
/// per case, its timing holding instructions_per_step and loop_instructions_per_step. A case
/// whose loop diverged or failed before 2·`steps` steps has status diverged or error and no
/// counts. Throws ConfigError when valgrind is missing or the worker fails.
report::Report measure_cost(const Suite& suite, const std::vector<Case>& cases, const Registries& registries,
                            long long steps, const std::vector<std::string>& worker);

}  // namespace ctrlbench
