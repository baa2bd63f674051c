// Result files: written whole or not at all, never through a symlink, never over a device.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/file_size_limit.hpp"
#include "../common/scratch_dir.hpp"
#include "core/atomic_file.hpp"
#include "core/config_error.hpp"

namespace ctrlbench {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  std::string read(const fs::path& p) const {
    std::ifstream is(p);
    std::stringstream s;
    s << is.rdbuf();
    return s.str();
  }
  std::size_t entries() const {
    std::size_t n = 0;
    for (auto it = fs::directory_iterator(dir_); it != fs::directory_iterator(); ++it) ++n;
    return n;
  }
  std::string error_of(const fs::path& target) const {
    try {
      write_file_atomically(target, "new");
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  ctrlbench::testing::ScratchDir scratch_{"atomic"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(AtomicFile, ReplacesARegularFileAndLeavesNoTemporary) {
  std::ofstream(dir_ / "r.json") << "old";
  write_file_atomically(dir_ / "r.json", "new");
  EXPECT_EQ(read(dir_ / "r.json"), "new");
  EXPECT_EQ(entries(), 1u);
  write_file_atomically(dir_ / "sub/dir/r.json", "x");  // missing directories are made
  EXPECT_EQ(read(dir_ / "sub/dir/r.json"), "x");
}

// What makes the write atomic is the rename: the new text goes to a new file that replaces
// the directory entry. A write in place (open with O_TRUNC) changes the old file itself,
// which a reader holding it sees half-written.
TEST_F(AtomicFile, ReplacesTheDirectoryEntryNeverTheOldFilesContent) {
  std::ofstream(dir_ / "r.json") << "old";
  fs::create_hard_link(dir_ / "r.json", dir_ / "held.json");  // what a reader still has open
  write_file_atomically(dir_ / "r.json", "new");
  EXPECT_EQ(read(dir_ / "r.json"), "new");
  EXPECT_EQ(read(dir_ / "held.json"), "old");
  EXPECT_EQ(fs::hard_link_count(dir_ / "held.json"), 1u);
}

// A write that fails halfway (here: the file size limit, EFBIG; in the field a full disk)
// leaves the old file whole, and no temporary.
TEST_F(AtomicFile, AWriteThatFailsHalfwayLeavesTheOldFileWhole) {
  std::ofstream(dir_ / "r.json") << "old";
  const std::string error = testing::error_with_file_size_limit(
      4096, [&] { write_file_atomically(dir_ / "r.json", std::string(1 << 20, 'x')); });
  EXPECT_THAT(error, HasSubstr("File too large"));
  EXPECT_EQ(read(dir_ / "r.json"), "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, NeverWritesThroughASymlinkNorTheOldPredictableName) {
  std::ofstream(dir_ / "victim") << "precious";
  fs::create_symlink(dir_ / "victim", dir_ / "r.json");
  EXPECT_THAT(error_of(dir_ / "r.json"), HasSubstr("is a symbolic link; refusing to write through it"));
  EXPECT_EQ(read(dir_ / "victim"), "precious");
  // The old temporary name, OUT.tmp.<pid>, planted as a symlink: not followed any more.
  fs::create_symlink(dir_ / "victim", dir_ / ("out.json.tmp." + std::to_string(::getpid())));
  write_file_atomically(dir_ / "out.json", "new");
  EXPECT_EQ(read(dir_ / "victim"), "precious");
  EXPECT_EQ(read(dir_ / "out.json"), "new");
}

TEST_F(AtomicFile, RefusesDevicesAndDirectoriesInsteadOfReplacingThem) {
  EXPECT_THAT(error_of("/dev/full"), HasSubstr("/dev/full: exists and is not a regular file (a character device)"));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  fs::create_directories(dir_ / "d");
  EXPECT_THAT(error_of(dir_ / "d"), HasSubstr("(a directory)"));
  EXPECT_TRUE(fs::is_directory(dir_ / "d"));
}

TEST_F(AtomicFile, AnUnwritableDirectoryIsAnErrorWithItsCauseAndLeavesNothing) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes in read-only directories";
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THAT(error_of(dir_ / "r.json"), HasSubstr("Permission denied"));
  EXPECT_THROW(check_result_file(dir_ / "r.json", "-o"), ConfigError);
  fs::permissions(dir_, fs::perms::owner_all);
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFile, ChecksBeforeARunNameTheOptionAndTheCause) {
  try {
    check_result_file("/dev/full", "-o");
    ADD_FAILURE() << "accepted /dev/full";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("-o /dev/full: exists and is not a regular file"));
  }
  std::ofstream(dir_ / "file") << "x";
  EXPECT_THROW(check_result_directory(dir_ / "file", "--traces"), ConfigError);
  fs::create_directory_symlink(dir_, dir_ / "link");
  EXPECT_THROW(check_result_directory(dir_ / "link", "--html"), ConfigError);
  EXPECT_NO_THROW(check_result_directory(dir_ / "new_dir", "--html"));
  EXPECT_TRUE(fs::is_directory(dir_ / "new_dir"));
  EXPECT_NO_THROW(check_result_file(dir_ / "a/b/r.json", "-o"));
}

}  // namespace
}  // namespace ctrlbench
