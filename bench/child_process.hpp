#pragma once
/// @file
/// Running a piece of work in a child process, so that a plugin that crashes (segfault,
/// abort) or never returns costs its case, not the suite.

#include <functional>
#include <string>

namespace ctrlbench {

struct ChildResult {
  enum class Kind { ok, threw, crashed, timeout } kind = Kind::ok;
  std::string bytes;  ///< what the work returned, for Kind::ok
  std::string what;   ///< how it ended otherwise: what it threw, "killed by signal 11 (Segmentation fault)", ...
};

/// Forks; the child runs `work` and sends back the bytes it returns. `timeout_s` ≤ 0: no
/// limit; past it the child is killed.
ChildResult run_in_child(const std::function<std::string()>& work, double timeout_s);

}  // namespace ctrlbench
