#include "cli/standard_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "core/output_error.hpp"

namespace ctrlbench::cli {

void flush_standard_output() {
  errno = 0;
  std::cout.flush();  // synchronised with stdio: its bytes go to stdout's buffer, or fail there
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && std::cout && !std::ferror(stdout)) return;
  throw OutputError(std::string("cannot write the standard output") +
                    (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
}

}  // namespace ctrlbench::cli
