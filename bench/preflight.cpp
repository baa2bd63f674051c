#include "bench/preflight.hpp"

#include <sys/stat.h>

#include "core/atomic_file.hpp"
#include "core/config_error.hpp"

namespace ctrlbench {

void check_run_targets(const RunTargets& t) {
  check_result_file(t.report, "-o");
  if (!t.traces_dir.empty()) check_result_directory(t.traces_dir, "--traces");
  struct stat report {}, suite {};
  if (!t.suite_file.empty() && ::stat(t.report.c_str(), &report) == 0 && ::stat(t.suite_file.c_str(), &suite) == 0 &&
      report.st_dev == suite.st_dev && report.st_ino == suite.st_ino) {
    throw ConfigError("-o " + t.report.string() + ": is the suite file " + t.suite_file.string() +
                      " itself; refusing to replace the run's input with its report");
  }
}

}  // namespace ctrlbench
