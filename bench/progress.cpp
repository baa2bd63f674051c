#include "bench/progress.hpp"

#include <cstdio>
#include <streambuf>

namespace ctrlbench {

Progress::Progress(std::ostream& os, bool tty) : os_(os), tty_(tty) {}

void Progress::phase(const std::string& name, std::size_t total, const std::string& unit) {
  std::lock_guard<std::mutex> lock(mutex_);
  phase_ = name;
  total_ = total;
  done_ = 0;
  start_ = std::chrono::steady_clock::now();
  if (!tty_) os_ << name << " " << total << " " << unit << (total == 1 ? "" : "s") << "\n" << std::flush;
}

void Progress::done(const std::string& id, const std::string& status, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char buf[64];
  if (tty_) {
    constexpr int width = 30;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::snprintf(buf, sizeof buf, "] %zu/%zu %5.1f s ", done_, total_, elapsed);
    os_ << "\r\033[K" << phase_ << " [" << std::string(filled, '#') << std::string(width - filled, ' ') << buf << id
        << std::flush;
  } else if (item_lines_) {
    std::snprintf(buf, sizeof buf, "[%zu/%zu] ", done_, total_);
    char tail[48];
    std::snprintf(tail, sizeof tail, " %.2f s", seconds);
    os_ << buf << id << " " << status << tail << "\n" << std::flush;
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (tty_ && total_) os_ << "\n" << std::flush;
}

void Progress::note(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  os_ << (tty_ ? "\r\033[K" : "") << line << "\n" << std::flush;  // the next done() redraws the bar
}

std::ostream& null_stream() {
  struct NullBuffer : std::streambuf {
    int overflow(int c) override { return c; }
  };
  static NullBuffer buffer;
  static std::ostream os(&buffer);
  return os;
}

}  // namespace ctrlbench
