#pragma once
/// @file
/// Progress of a suite on stderr: a bar redrawn in place on a terminal, a plain line per case
/// otherwise (CI logs).

#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace ctrlbench {

class Progress {
 public:
  /// `tty`: redraw one line in place; otherwise print a line per case.
  Progress(std::ostream& os, bool tty);
  /// Starts a phase ("simulating", "timing") of `total` items.
  void phase(const std::string& name, std::size_t total);
  /// One item done. Thread-safe.
  void done(const std::string& id, const std::string& status, double seconds);
  /// Ends the phase (a newline after a bar).
  void finish();

 private:
  std::ostream& os_;
  bool tty_;
  std::mutex mutex_;
  std::string phase_;
  std::size_t total_ = 0, done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

/// A Progress that prints nothing.
std::ostream& null_stream();

}  // namespace ctrlbench
