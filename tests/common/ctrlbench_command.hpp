#pragma once
// The ctrlbench binary as a user runs it, for the command-line tests; the test target defines
// CTRLBENCH_EXE (tests/cli/CMakeLists.txt).
#include <string>

#include "run_command.hpp"

#ifndef CTRLBENCH_EXE
#error "CTRLBENCH_EXE must name the ctrlbench binary (target_compile_definitions of the test)"
#endif

namespace ctrlbench::testing {

/// `ctrlbench ARGS` through the shell, after `env` (assignments such as "NAME=value", or
/// nothing): exit code and output (stdout and stderr).
inline CommandResult run_ctrlbench(const std::string& args, const std::string& env = "") {
  std::string command = env.empty() ? env : env + " ";
  command.append(CTRLBENCH_EXE).append(" ").append(args);
  return run_command(command);
}

}  // namespace ctrlbench::testing
