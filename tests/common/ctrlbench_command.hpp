#pragma once
// The ctrlbench binary as a user runs it, for the command-line tests; the test target defines
// CTRLBENCH_EXE (tests/cli/CMakeLists.txt).
#include <string>

#include "run_command.hpp"

#ifndef CTRLBENCH_EXE
#error "CTRLBENCH_EXE must name the ctrlbench binary (target_compile_definitions of the test)"
#endif

namespace ctrlbench::testing {

/// `ctrlbench ARGS` through the shell: exit code and output (stdout and stderr).
inline CommandResult run_ctrlbench(const std::string& args) {
  return run_command(std::string(CTRLBENCH_EXE) + " " + args);
}

}  // namespace ctrlbench::testing
