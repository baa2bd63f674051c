#include "core/json_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <vector>

#include "core/config_error.hpp"
#include "core/memory_budget.hpp"

namespace ctrlbench {
namespace {

std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// One open object or array while parsing: its keys so far, and the key being read.
struct Frame {
  bool object;
  std::set<std::string> keys;
  std::string key;
};

std::string path_of(const std::vector<Frame>& stack) {
  std::string p;
  for (std::size_t i = 0; i + 1 < stack.size(); ++i) {
    if (stack[i].object) {
      p += (p.empty() ? "" : ".") + stack[i].key;
    } else {
      p += "[]";
    }
  }
  return p.empty() ? "the top level" : p;
}

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source, JsonLimits limits) {
  if (text.size() > limits.max_bytes) {
    throw ConfigError(source + ": " + std::to_string(text.size()) + " bytes, more than the " +
                      std::to_string(limits.max_bytes) + " a JSON input may have");
  }
  using Event = nlohmann::json::parse_event_t;
  std::vector<Frame> stack;
  auto check = [&](int /*depth*/, Event event, nlohmann::json& parsed) {
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (static_cast<int>(stack.size()) >= limits.max_depth) {
          throw ConfigError(source + ": nested deeper than " + std::to_string(limits.max_depth) + " levels at " +
                            path_of(stack) + (stack.empty() || !stack.back().object ? "" : "." + stack.back().key));
        }
        stack.push_back({event == Event::object_start, {}, {}});
        break;
      case Event::object_end:
      case Event::array_end:
        stack.pop_back();
        break;
      case Event::key: {
        Frame& f = stack.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) {
          throw ConfigError(source + ": duplicate key \"" + f.key + "\" in the object at " + path_of(stack));
        }
        break;
      }
      case Event::value:
        break;
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, check);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message carries the line and column: "parse error at line 3, column 5: ...".
    const std::string what = e.what();
    const auto at = what.find("parse error");
    throw ConfigError(source + ": malformed JSON: " + (at == std::string::npos ? what : what.substr(at)));
  } catch (const nlohmann::json::exception& e) {
    // Not every refusal of the parser is a parse_error: a number beyond double's range
    // (1e400) is out_of_range 406. The message without nlohmann's "[json.exception...] ".
    const std::string what = e.what();
    const auto at = what.find("] ");
    throw ConfigError(source + ": malformed JSON: " + (at == std::string::npos ? what : what.substr(at + 2)));
  }
}

nlohmann::json read_json_file(const std::filesystem::path& path, JsonLimits limits) {
  const std::string name = path.string();
  // O_NONBLOCK: opening a FIFO with no writer must not hang; it is refused below.
  FileDescriptor fd(::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) throw ConfigError(name + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw ConfigError(name + ": cannot stat: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw ConfigError(name + ": " + file_kind(st.st_mode) + ", not a regular file");
  if (static_cast<std::size_t>(st.st_size) > limits.max_bytes) {
    throw ConfigError(name + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                      std::to_string(limits.max_bytes) + " a JSON input may have");
  }
  const double needs = static_cast<double>(st.st_size) * limits.memory_per_byte;
  if (const double available = memory_available_bytes(); needs > available) {
    throw ConfigError(name + ": " + std::to_string(st.st_size) + " bytes; reading it may take " +
                      std::to_string(static_cast<long long>(needs / 1e6)) + " MB of memory (" +
                      std::to_string(static_cast<int>(limits.memory_per_byte)) + " a byte), more than the " +
                      std::to_string(static_cast<long long>(available / 1e6)) + " MB this process may still take");
  }
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t k = ::read(fd.get(), buf, sizeof buf);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) throw ConfigError(name + ": cannot read: " + std::strerror(errno));
    if (k == 0) break;
    text.append(buf, static_cast<std::size_t>(k));
    if (text.size() > limits.max_bytes) {  // grown since it was measured
      throw ConfigError(name + ": more than the " + std::to_string(limits.max_bytes) + " bytes a JSON input may have");
    }
  }
  return parse_json_text(text, name, limits);
}

}  // namespace ctrlbench
