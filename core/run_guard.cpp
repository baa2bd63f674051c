#include "core/run_guard.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace ctrlbench {
namespace {

constexpr int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
constexpr std::size_t kNoticeBytes = 1024;

// Set before the guard is armed and read only while it is: what the handlers may touch
// (async-signal-safe: fixed buffers, an atomic, write, sigaction, raise, _exit).
char exit_text[kNoticeBytes];
char crash_text[kNoticeBytes];
std::atomic<pid_t> armed_pid{0};
struct sigaction previous[std::size(kCrashSignals)];

void copy_notice(char (&to)[kNoticeBytes], const std::string& from) {
  const std::size_t n = std::min(from.size(), kNoticeBytes - 2);
  std::memcpy(to, from.data(), n);
  to[n] = '\n';
  to[n + 1] = '\0';
}

void say(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

void on_exit() {
  const pid_t armed = armed_pid.load();
  if (armed == 0) return;
  if (::getpid() != armed) ::_exit(kExitCalledInChild);
  say(exit_text);
  ::_exit(3);  // no further exit handlers: they would flush half a summary, or run it twice
}

void on_crash(int sig, siginfo_t* info, void*) {
  if (armed_pid.load() == ::getpid()) say(crash_text);
  for (std::size_t i = 0; i < std::size(kCrashSignals); ++i) {
    if (kCrashSignals[i] == sig) ::sigaction(sig, &previous[i], nullptr);
  }
  // A fault raised by the kernel happens again when the handler returns, now under the
  // previous action; a signal sent (raise, abort, kill) is sent again.
  if (info == nullptr || info->si_code <= 0) ::raise(sig);
}

}  // namespace

RunGuard::RunGuard(const std::string& exit_notice, const std::string& crash_notice) {
  if (armed_pid.load() != 0) throw std::logic_error("RunGuard: one at a time");
  static const bool registered = std::atexit(on_exit) == 0;
  if (!registered) throw std::runtime_error("RunGuard: atexit failed");
  copy_notice(exit_text, exit_notice);
  copy_notice(crash_text, crash_notice);
  struct sigaction action {};
  action.sa_sigaction = on_crash;
  action.sa_flags = SA_SIGINFO;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < std::size(kCrashSignals); ++i) ::sigaction(kCrashSignals[i], &action, &previous[i]);
  armed_pid.store(::getpid());
}

RunGuard::~RunGuard() {
  armed_pid.store(0);
  for (std::size_t i = 0; i < std::size(kCrashSignals); ++i) ::sigaction(kCrashSignals[i], &previous[i], nullptr);
}

}  // namespace ctrlbench
