#pragma once
/// @file
/// The python3 a test's fixed oracle script runs under: tests that need SciPy skip, saying so,
/// where none imports it.

#include <optional>
#include <string>

#include "run_command.hpp"

namespace ctrlbench::testing {

/// A python3 that imports `module` ("scipy.signal", "scipy.stats"): Debian's first (python3-scipy
/// is its package), then the one on PATH (a version manager's python3 first on PATH need not see
/// Debian's packages). None when neither does. `module` is a literal of the test, never input.
inline std::optional<std::string> python_with(const std::string& module) {
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    if (run_command(std::string(python) + " -c 'import " + module + "'").code == 0) return std::string(python);
  }
  return std::nullopt;
}

}  // namespace ctrlbench::testing
