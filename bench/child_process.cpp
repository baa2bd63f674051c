#include "bench/child_process.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <mutex>

#include "core/exception_text.hpp"
#include "core/interrupts.hpp"
#include "core/run_guard.hpp"
#include "core/scratch.hpp"

namespace ctrlbench {
namespace {

constexpr int kThrew = 5;  // the work threw; its text follows on the pipe

bool write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd, data, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    data += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

// The child's side: its own process group, so that an interrupt kills it and whatever it
// started; killed with the parent if the parent dies without cleaning up (SIGKILL, a crash).
// Writes the work's bytes, or its exception's text, and leaves without the parent's atexit
// handlers and statics' destructors.
[[noreturn]] void be_the_child(int read_fd, int write_fd, pid_t parent, const std::function<std::string()>& work) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(6);  // the parent died before the line above
  unblock_interrupts_in_child();
  ::close(read_fd);
  int code = 0;
  try {
    const std::string bytes = work();
    code = write_all(write_fd, bytes.data(), bytes.size()) ? 0 : 4;
  } catch (...) {  // its text instead of a result
    const std::string what = current_exception_text();
    write_all(write_fd, what.data(), what.size());
    code = kThrew;
  }
  ::close(write_fd);
  ::_exit(code);
}

// Reads `fd` to its end into `bytes`; false when `timeout_s` passed first.
bool read_before_deadline(int fd, double timeout_s, std::string& bytes) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s > 0 ? timeout_s : 1e9));
  char buf[65536];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t k = ::read(fd, buf, sizeof buf);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return true;  // EOF: the child closed its end
    bytes.append(buf, static_cast<std::size_t>(k));
  }
}

// What the child's end says of it: its kind and, for anything but ok, why.
void judge_end(ChildResult& r, int status, bool timed_out, double timeout_s) {
  if (timed_out) {
    r.kind = ChildResult::Kind::timeout;
    r.what = "killed after the per-case time limit of " + std::to_string(timeout_s) + " s";
  } else if (WIFSIGNALED(status)) {
    r.kind = ChildResult::Kind::crashed;
    r.what = "killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  } else if (WEXITSTATUS(status) == kThrew) {
    r.kind = ChildResult::Kind::threw;
    r.what = r.bytes;
    r.bytes.clear();
  } else if (WEXITSTATUS(status) == kExitCalledInChild) {
    r.kind = ChildResult::Kind::crashed;
    r.what = "called exit() instead of returning (a plugin's code?)";
  } else if (WEXITSTATUS(status) != 0) {
    r.kind = ChildResult::Kind::crashed;
    r.what = "exited with code " + std::to_string(WEXITSTATUS(status));
  } else if (r.bytes.empty()) {  // exit(0) called inside the work: it never returned
    r.kind = ChildResult::Kind::crashed;
    r.what = "exited with code 0 before sending its result (exit() called inside the case?)";
  }
}

}  // namespace

ChildResult run_in_child(const std::function<std::string()>& work, double timeout_s) {
  int fds[2];
  const pid_t parent = ::getpid();
  // Cases are isolated from several threads at once. A fork by another thread between this
  // pipe() and the close of its write end below would copy that write end into the other
  // child, and this case's EOF would wait for that child to end too: for a hanging case,
  // until its timeout (seen under ASan, whose slow fork widens the window). Holding the lock
  // from pipe() to close(), no fork happens in between.
  static std::mutex fork_lock;
  std::unique_lock<std::mutex> forking(fork_lock);
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(e));
  }
  if (pid == 0) be_the_child(fds[0], fds[1], parent, work);
  ::close(fds[1]);
  forking.unlock();
  ::setpgid(pid, pid);  // also here: the group exists before anyone signals it
  register_child(pid);

  ChildResult r;
  const bool timed_out = !read_before_deadline(fds[0], timeout_s, r.bytes);
  ::close(fds[0]);
  if (timed_out) ::kill(-pid, SIGKILL);
  // Unregistered while it cannot yet be reaped: its pid is not reused before the waitpid.
  unregister_child(pid);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  judge_end(r, status, timed_out, timeout_s);
  return r;
}

}  // namespace ctrlbench
