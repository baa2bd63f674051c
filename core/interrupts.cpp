#include "core/interrupts.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <thread>

#include "core/scratch.hpp"

namespace ctrlbench {
namespace {

// The signals of the set that were not ignored at start.
sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (const int sig : {SIGINT, SIGTERM}) {
    struct sigaction now {};
    if (::sigaction(sig, nullptr, &now) == 0 && now.sa_handler != SIG_IGN) sigaddset(&set, sig);
  }
  return set;
}

void say(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

}  // namespace

void handle_interrupts() {
  const sigset_t set = interrupt_signals();
  ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int sig = 0;
    while (::sigwait(&set, &sig) != 0) {
    }
    say(sig == SIGINT ? "\nctrlbench: interrupted (SIGINT)" : "\nctrlbench: terminated (SIGTERM)");
    say(": temporaries removed, child processes killed, no result replaced\n");
    discard_scratch_and_children();
    ::_exit(128 + sig);  // no atexit handlers, no static destructors while other threads run
  }).detach();
}

void unblock_interrupts_in_child() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace ctrlbench
