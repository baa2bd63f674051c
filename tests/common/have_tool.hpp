#pragma once
/// @file
/// Whether a tool a test drives is installed: tests that need it skip, by name, where it is not.

#include <cstdlib>
#include <string>

namespace ctrlbench::testing {

/// True when `command -v NAME` finds it. `name` is a literal of the test, never input.
inline bool have_tool(const std::string& name) {
  return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

}  // namespace ctrlbench::testing
