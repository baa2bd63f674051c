#include "core/same_file.hpp"

#include <sys/stat.h>

#include "core/config_error.hpp"

namespace ctrlbench {

namespace {

bool same_file(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

}  // namespace

void refuse_replacing_input(const std::filesystem::path& output, const std::string& option,
                            const std::filesystem::path& input, const std::string& what) {
  struct stat out {}, in {};
  if (output.empty() || input.empty() || ::stat(output.c_str(), &out) != 0 || ::stat(input.c_str(), &in) != 0) return;
  if (same_file(out, in)) {
    throw ConfigError(option + " " + output.string() + ": is " + what + " " + input.string() +
                      " itself; refusing to replace an input with the output");
  }
}

void refuse_directory_holding_input(const std::filesystem::path& dir, const std::string& option,
                                    const std::filesystem::path& input, const std::string& what) {
  refuse_replacing_input(dir, option, input, what);
  struct stat out {};
  std::error_code ec;
  // The input's real path: its parents as they are on disk, whatever `..` or symlinks named them.
  const std::filesystem::path real = std::filesystem::canonical(input, ec);
  if (dir.empty() || ec || ::stat(dir.c_str(), &out) != 0) return;
  for (std::filesystem::path p = real.parent_path();; p = p.parent_path()) {
    struct stat parent {};
    if (::stat(p.c_str(), &parent) == 0 && same_file(out, parent)) {
      throw ConfigError(option + " " + dir.string() + ": holds " + what + " " + input.string() +
                        ", which the files written there could replace; write them to a directory that does not "
                        "hold the input");
    }
    if (p == p.parent_path()) return;
  }
}

}  // namespace ctrlbench
