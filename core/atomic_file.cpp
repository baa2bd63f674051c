#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/config_error.hpp"
#include "core/output_error.hpp"
#include "core/scratch.hpp"

namespace ctrlbench {
namespace {

namespace fs = std::filesystem;

std::string errno_text() { return std::strerror(errno); }

fs::path directory_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

void make_directories(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError(option + " " + dir.string() + ": cannot create the directory: " + ec.message());
}

// lstat: a symlink is seen as itself, not as what it points to.
void refuse_non_regular(const fs::path& path, const std::string& option) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw ConfigError(option + " " + path.string() + ": " + errno_text());
  }
  if (S_ISLNK(st.st_mode)) throw ConfigError(option + " " + path.string() + ": is a symbolic link; refusing to write through it");
  if (!S_ISREG(st.st_mode)) {
    throw ConfigError(option + " " + path.string() + ": exists and is not a regular file (" +
                      (S_ISDIR(st.st_mode) ? "a directory" : S_ISCHR(st.st_mode) ? "a character device" : "a special file") +
                      "); refusing to replace it");
  }
}

void require_writable_directory(const fs::path& dir, const std::string& option, const fs::path& target) {
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw ConfigError(option + " " + target.string() + ": cannot write in " + dir.string() + ": " + errno_text());
  }
}

}  // namespace

void check_result_file(const fs::path& path, const std::string& option) {
  refuse_non_regular(path, option);
  const fs::path dir = directory_of(path);
  make_directories(dir, option);
  require_writable_directory(dir, option, path);
}

void check_result_directory(const fs::path& dir, const std::string& option) {
  struct stat st {};
  if (::lstat(dir.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode)) throw ConfigError(option + " " + dir.string() + ": is a symbolic link; refusing to write through it");
    if (!S_ISDIR(st.st_mode)) throw ConfigError(option + " " + dir.string() + ": exists and is not a directory");
  } else {
    make_directories(dir, option);
  }
  require_writable_directory(dir, option, dir);
}

void write_file_atomically(const fs::path& path, const std::string& text) {
  refuse_non_regular(path, "writing");
  const fs::path dir = directory_of(path);
  make_directories(dir, "writing");
  std::string hidden = ".";  // built in steps: GCC 12 warns (-Wrestrict) on "." + string
  hidden += path.filename().string();
  std::string name = (dir / (hidden + ".XXXXXX")).string();
  const int fd = ::mkstemp(name.data());  // O_CREAT | O_EXCL, 0600: nothing pre-planted is opened
  if (fd < 0) throw OutputError("cannot create a temporary beside " + path.string() + ": " + errno_text());
  ScratchPath tmp(name);  // removed on every error path, and by an interrupt
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t k = ::write(fd, data, left);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) {
      const std::string why = errno_text();
      ::close(fd);
      throw OutputError("cannot write " + path.string() + ": " + why);
    }
    data += k;
    left -= static_cast<std::size_t>(k);
  }
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    throw OutputError("cannot write " + path.string() + ": " + why);
  }
  if (::close(fd) != 0) throw OutputError("cannot write " + path.string() + ": " + errno_text());
  if (::rename(name.c_str(), path.c_str()) != 0) throw OutputError("cannot replace " + path.string() + ": " + errno_text());
  tmp.release();
}

}  // namespace ctrlbench
