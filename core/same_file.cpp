#include "core/same_file.hpp"

#include <sys/stat.h>

#include "core/config_error.hpp"

namespace ctrlbench {

void refuse_replacing_input(const std::filesystem::path& output, const std::string& option,
                            const std::filesystem::path& input, const std::string& what) {
  struct stat out {}, in {};
  if (output.empty() || input.empty() || ::stat(output.c_str(), &out) != 0 || ::stat(input.c_str(), &in) != 0) return;
  if (out.st_dev == in.st_dev && out.st_ino == in.st_ino) {
    throw ConfigError(option + " " + output.string() + ": is " + what + " " + input.string() +
                      " itself; refusing to replace an input with the output");
  }
}

}  // namespace ctrlbench
