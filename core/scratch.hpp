#pragma once
/// @file
/// Scratch files and child processes that must not outlive an interrupted run. A scratch
/// path is registered while it exists; a child is registered while it runs. On SIGINT or
/// SIGTERM the interrupt thread (core/interrupts.hpp) removes every registered path and
/// kills every registered child's process group before it exits.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ctrlbench {

/// A file or directory removed (recursively) when this goes out of scope, unless released,
/// and by the interrupt thread while it is registered. Own only a path this process created
/// under a fresh name (mkstemp, make_scratch_directory): a fixed name may be the user's.
class ScratchPath {
 public:
  explicit ScratchPath(std::filesystem::path path);
  ~ScratchPath();
  ScratchPath(const ScratchPath&) = delete;
  ScratchPath& operator=(const ScratchPath&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Keeps the file: it has become a result (renamed onto its target, say).
  void release();

 private:
  std::filesystem::path path_;
  bool owned_ = true;
};

/// A directory created with mkdtemp as `parent/PREFIX.XXXXXX` (mode 0700), owned as scratch.
/// Throws std::runtime_error with the errno text.
std::filesystem::path make_scratch_directory(const std::filesystem::path& parent, const std::string& prefix);

/// Registers a child process (its own process group) to be killed on an interrupt.
void register_child(pid_t pid);
void unregister_child(pid_t pid);

/// For the interrupt thread: removes every registered scratch path and SIGKILLs every
/// registered child's process group. Safe to call from a normal thread while others run; it
/// leaves the registry locked (nothing registers after it), so the process must exit next.
void discard_scratch_and_children();

/// Paths registered now (for tests).
std::vector<std::filesystem::path> registered_scratch();

}  // namespace ctrlbench
