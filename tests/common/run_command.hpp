#pragma once
// Runs a shell command for the command-line tests: exit code and output (stdout and stderr).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ctrlbench::testing {

struct CommandResult {
  int code;
  std::string output;
};

inline CommandResult run_command(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace ctrlbench::testing
