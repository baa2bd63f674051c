// SIGINT and SIGTERM really sent to a process that has scratch files and a child running.
#include "core/interrupts.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "../common/scratch_dir.hpp"
#include "core/scratch.hpp"

namespace ctrlbench {
namespace {

namespace fs = std::filesystem;

TEST(Interrupts, RemoveScratchKillTheChildsGroupAndExitWith128PlusTheSignal) {
  for (const auto& [sig, code] : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}}) {
    const ctrlbench::testing::ScratchDir scratch("interrupts");
    const fs::path& dir = scratch.path();
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      handle_interrupts();
      const ScratchPath scratch(make_scratch_directory(dir, "scratch"));
      std::ofstream(scratch.path() / "half_written") << "x";
      const pid_t sleeper = ::fork();
      if (sleeper == 0) {
        ::setpgid(0, 0);
        for (;;) ::pause();
      }
      ::setpgid(sleeper, sleeper);
      register_child(sleeper);
      const ssize_t n = ::write(fds[1], &sleeper, sizeof sleeper);
      ::kill(::getpid(), sig);
      for (int i = 0; i < 500; ++i) ::usleep(10000);  // the waiting thread exits before this ends
      ::_exit(n == sizeof sleeper ? 0 : 1);
    }
    ::close(fds[1]);
    pid_t sleeper = 0;
    ASSERT_EQ(::read(fds[0], &sleeper, sizeof sleeper), static_cast<ssize_t>(sizeof sleeper));
    ::close(fds[0]);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << sig;
    EXPECT_EQ(WEXITSTATUS(status), code);
    EXPECT_TRUE(fs::is_empty(dir)) << "the scratch directory survived signal " << sig;
    // The sleeper is an orphan now: gone, or a zombie its new parent has not reaped yet.
    bool gone = false;
    for (int i = 0; i < 500 && !gone; ++i) {
      std::ifstream is("/proc/" + std::to_string(sleeper) + "/stat");
      std::string stat((std::istreambuf_iterator<char>(is)), {});
      gone = stat.empty() || stat.find(") Z") != std::string::npos;
      if (!gone) ::usleep(10000);
    }
    EXPECT_TRUE(gone) << "the registered child " << sleeper << " survived signal " << sig;
    if (!gone) ::kill(sleeper, SIGKILL);
  }
}

}  // namespace
}  // namespace ctrlbench
