#pragma once
// Runs a function with the process's file size limit (RLIMIT_FSIZE) lowered: a write past it
// fails with EFBIG, like a write on a full disk, but only for this process and only here.
#include <sys/resource.h>

#include <csignal>
#include <exception>
#include <string>

namespace ctrlbench::testing {

/// What `write` threw (its what()), or "(no error)", with writes limited to `bytes` per file.
template <class F>
std::string error_with_file_size_limit(rlim_t bytes, F&& write) {
  struct rlimit saved {};
  if (::getrlimit(RLIMIT_FSIZE, &saved) != 0) return "(getrlimit failed)";
  struct rlimit small = saved;
  small.rlim_cur = bytes;
  auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);  // write() fails with EFBIG instead of a signal
  if (::setrlimit(RLIMIT_FSIZE, &small) != 0) return "(setrlimit failed)";
  std::string error = "(no error)";
  try {
    write();
  } catch (const std::exception& e) {
    error = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  return error;
}

}  // namespace ctrlbench::testing
