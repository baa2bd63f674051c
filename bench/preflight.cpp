#include "bench/preflight.hpp"

#include "core/atomic_file.hpp"
#include "core/same_file.hpp"

namespace ctrlbench {

void check_run_targets(const RunTargets& t) {
  check_result_file(t.report, "-o");
  if (!t.traces_dir.empty()) check_result_directory(t.traces_dir, "--traces");
  refuse_replacing_input(t.report, "-o", t.suite_file, "the suite file");
}

}  // namespace ctrlbench
