#pragma once
// A test's own scratch directory: a fresh, unpredictable name made by mkdtemp(3), so tests run
// in parallel (ctest -j, several clones on one machine) never share one and nobody can plant a
// symlink under its name beforehand; removed with all it holds when the test ends, pass or fail.
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace ctrlbench::testing {

class ScratchDir {
 public:
  /// `prefix` names the test in the directory's name (ctrlbench_PREFIX_XXXXXX under the
  /// system's temporary directory).
  explicit ScratchDir(const std::string& prefix) {
    std::string templ = (std::filesystem::temp_directory_path() / ("ctrlbench_" + prefix + "_XXXXXX")).string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp " + templ + " failed");
    path_ = templ;
  }
  ~ScratchDir() {
    std::error_code ignored;
    // A test may have taken its own permissions away (an unwritable directory): give them
    // back first, or remove_all cannot empty it. The iterator visits a directory before it
    // descends into it, so each is opened after its permissions are back.
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ignored);
    for (auto it = std::filesystem::recursive_directory_iterator(path_, ignored);
         it != std::filesystem::recursive_directory_iterator(); it.increment(ignored)) {
      if (it->is_directory(ignored) && !it->is_symlink(ignored))
        std::filesystem::permissions(it->path(), std::filesystem::perms::owner_all, ignored);
    }
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// The path of `name` inside the directory, as a string for a command line.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `text` to `name` inside the directory; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = file(name);
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace ctrlbench::testing
