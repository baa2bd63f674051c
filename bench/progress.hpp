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
  void phase(const std::string& name, std::size_t total, const std::string& unit = "case");
  /// One item done. Thread-safe.
  void done(const std::string& id, const std::string& status, double seconds);
  /// Ends the phase (a newline after a bar).
  void finish();
  /// A line of its own (a tuner's improvement): above the bar on a terminal. Thread-safe.
  void note(const std::string& line);
  /// Off: no line per item where there is no bar (a tuner's hundreds of evaluations), only
  /// the phase's first line and the notes.
  void set_item_lines(bool on) { item_lines_ = on; }

 private:
  std::ostream& os_;
  bool tty_;
  bool item_lines_ = true;
  std::mutex mutex_;
  std::string phase_;
  std::size_t total_ = 0, done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

/// A Progress that prints nothing.
std::ostream& null_stream();

}  // namespace ctrlbench
