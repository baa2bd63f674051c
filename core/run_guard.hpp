#pragma once
/// @file
/// A run that ends without its report must say why. Plugins run in ctrlbench's process
/// unless `--isolate`: a plugin that calls exit() from step() would otherwise end the run
/// with the plugin's exit code (0: a silent "success" with no report), and a crash ends it
/// with nothing but the shell's "Segmentation fault".

#include <sys/types.h>

#include <string>

namespace ctrlbench {

/// The exit code of a forked child (an isolated case) in which exit() was called while a
/// RunGuard of its parent was alive: the case called exit() instead of returning.
inline constexpr int kExitCalledInChild = 86;

/// While one lives, in the process that created it:
///  - exit() (from anywhere: a plugin's step(), say) prints `exit_notice` and ends the process
///    with code 3 instead of the caller's code;
///  - a crash (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) prints `crash_notice`, then the
///    previous action runs (the default's core dump, a sanitizer's report).
/// In a child forked meanwhile: exit() ends it with kExitCalledInChild, a crash prints nothing.
/// One at a time.
class RunGuard {
 public:
  RunGuard(const std::string& exit_notice, const std::string& crash_notice);
  ~RunGuard();
  RunGuard(const RunGuard&) = delete;
  RunGuard& operator=(const RunGuard&) = delete;
};

}  // namespace ctrlbench
