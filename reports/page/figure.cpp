#include "reports/page/figure.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/scratch.hpp"

extern char** environ;

namespace ctrlbench::report {
namespace {

namespace fs = std::filesystem;

// Fixed names inside the figure's private directory: nothing of the caller's is in the script.
constexpr const char* kScript = "figure.gp";
constexpr const char* kOutput = "figure.svg";
constexpr const char* kLog = "gnuplot.log";

std::string data_file(std::size_t i) {
  std::string name = "d";  // built in steps: GCC 12 warns (-Wrestrict) on "d" + string
  name += std::to_string(i);
  return name + ".dat";
}

bool safe_byte(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::strchr(" ._-+,:()/", c) != nullptr;
}

std::string number(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string("figure: ") + what + " is not finite");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A colour goes into the script as it is, so it must be exactly "#RRGGBB".
std::string colour(const std::string& c) {
  bool ok = c.size() == 7 && c[0] == '#';
  for (std::size_t i = 1; ok && i < c.size(); ++i) ok = std::isxdigit(static_cast<unsigned char>(c[i])) != 0;
  if (!ok) throw std::invalid_argument("figure: colour \"" + c + "\" is not #RRGGBB");
  return "'" + c + "'";
}

std::string style(const Series& s) {
  const std::string width = number(s.width, "a line width");
  switch (s.style) {
    case Series::Style::dashed: return "with lines lw " + width + " dt 2";
    case Series::Style::points: return "with linespoints lw " + width + " pt 7";
    case Series::Style::markers: return "with points pt 7 ps " + width;
    case Series::Style::line: break;
  }
  return "with lines lw " + width;
}

// The data and the script go to the figure's private directory (mkdtemp, mode 0700), where
// nothing can have been planted: plain streams suffice there.
void write_data(const fs::path& file, const Series& s) {
  if (s.x.size() != s.y.size()) throw std::invalid_argument("figure: series \"" + s.title + "\": x and y differ in length");
  std::ofstream os(file);
  char buf[64];
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    // A point without a finite value is a gap, as gnuplot's "missing" marker.
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
      std::snprintf(buf, sizeof buf, "%.9g %.9g\n", s.x[i], s.y[i]);
    } else {
      std::snprintf(buf, sizeof buf, "? ?\n");
    }
    os << buf;
  }
  if (!os) throw std::runtime_error("figure: cannot write " + file.string());
}

std::string script(const Figure& f) {
  std::ostringstream gp;
  gp << "set terminal svg size 960,380 dynamic enhanced font 'Helvetica,12' background rgb 'white'\n"
     << "set output '" << kOutput << "'\n"
     << "set datafile missing '?'\nset grid\n"
     << (f.key ? "set key outside right top\n" : "set key off\n")
     << "set title " << gnuplot_string(f.title) << " noenhanced\n"
     << "set xlabel " << gnuplot_string(f.xlabel) << " noenhanced\n"
     << "set ylabel " << gnuplot_string(f.ylabel) << " noenhanced\n";
  if (f.log_x) gp << "set logscale x\n";
  if (f.x_ticks_significant) gp << "set format x '%.3g'\n";
  if (f.log_y) gp << "set logscale y\nset format y '10^{%L}'\n";
  if (f.x_range) gp << "set xrange [" << number(f.x_range->first, "x_range") << ":" << number(f.x_range->second, "x_range") << "]\n";
  if (f.y_range) gp << "set yrange [" << number(f.y_range->first, "y_range") << ":" << number(f.y_range->second, "y_range") << "]\n";
  for (const Marker& m : f.markers) {
    const std::string x = number(m.x, "a marker");
    gp << "set arrow from " << x << ", graph 0 to " << x << ", graph 1 nohead lw 2 lc rgb " << colour(m.colour) << "\n"
       << "set label " << gnuplot_string(m.label) << " at " << x << ", graph 0.95 right offset -0.5,0 tc rgb "
       << colour(m.colour) << " noenhanced\n";
  }
  gp << "plot ";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const Series& s = f.series[i];
    gp << (i ? ", \\\n     " : "") << "'" << data_file(i) << "' using 1:2 " << style(s) << " lc rgb " << colour(s.colour)
       << " title " << gnuplot_string(s.title) << " noenhanced";
  }
  return gp.str() + "\n";
}

std::string read_text(const fs::path& file) {
  std::ifstream is(file);
  std::stringstream text;
  text << is.rdbuf();
  return text.str();
}

// Waits for `pid`: its status, or nothing when it ran past `timeout_s`, in which case its
// process group (it has its own) is killed and reaped. Polls, with a sleep that grows from
// 1 ms to 20 ms: a figure takes tens of milliseconds.
std::optional<int> wait_with_timeout(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto pause = std::chrono::milliseconds(1);
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (done < 0 && errno != EINTR) return -1;  // not our child any more: a failure, not a hang
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(-pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      return std::nullopt;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(20));
  }
}

// gnuplot in `dir`, by an argument vector (no shell), its output to the log; the signals the
// caller may block (core/interrupts.hpp) unblocked for it.
void run_gnuplot(const fs::path& dir, double timeout_s) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, kLog, O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setpgroup(&attr, 0);  // its own group: an interrupt kills it with ours
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETPGROUP);
  char arg0[] = "gnuplot";
  char arg1[] = "figure.gp";
  char* argv[] = {arg0, arg1, nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    throw std::runtime_error(std::string("cannot run gnuplot: ") + std::strerror(rc) +
                             " (is gnuplot installed? Debian: apt-get install gnuplot-nox)");
  }
  register_child(pid);
  const std::optional<int> waited = wait_with_timeout(pid, timeout_s);
  unregister_child(pid);
  if (!waited) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", timeout_s);
    throw std::runtime_error(std::string("gnuplot did not finish within ") + limit + " s and was killed: " +
                             read_text(dir / kLog));
  }
  const int status = *waited;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("gnuplot failed: " + read_text(dir / kLog));
  }
}

}  // namespace

std::string gnuplot_string(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (safe_byte(c)) {
      out += ch;
    } else {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\%03o", c);
      out += esc;
    }
  }
  return out + "\"";
}

void draw_svg(const Figure& f, const fs::path& svg, double timeout_s) {
  if (f.series.empty()) throw std::invalid_argument("figure: \"" + f.title + "\" has no series");
  const fs::path parent = svg.has_parent_path() ? svg.parent_path() : fs::path(".");
  ScratchPath dir(make_scratch_directory(parent, ".figure"));
  for (std::size_t i = 0; i < f.series.size(); ++i) write_data(dir.path() / data_file(i), f.series[i]);
  {
    std::ofstream os(dir.path() / kScript);
    os << script(f);
    if (!os) throw std::runtime_error("figure: cannot write the gnuplot script in " + dir.path().string());
  }
  run_gnuplot(dir.path(), timeout_s);
  // Through the result-file writer: the figure appears whole or not at all, and a symlink or
  // a directory planted at its name is refused, not followed or replaced.
  const std::string text = read_text(dir.path() / kOutput);
  if (text.empty()) throw std::runtime_error("gnuplot wrote no figure: " + read_text(dir.path() / kLog));
  write_file_atomically(svg, text);
}

}  // namespace ctrlbench::report
