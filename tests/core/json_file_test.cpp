// The bounded JSON reader every reader of outside input uses.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/scratch_dir.hpp"
#include "core/config_error.hpp"
#include "core/json_file.hpp"

namespace ctrlbench {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string error_of(const std::string& text, JsonLimits limits = kConfigJsonLimits) {
  try {
    parse_json_text(text, "in.json", limits);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string file_error(const fs::path& path) {
  try {
    read_json_file(path, kConfigJsonLimits);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFile, DepthIsCappedBeforeTheTreeIsBuilt) {
  // 100 000 nested arrays overflowed the stack before the cap.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_THAT(error_of(deep), HasSubstr("in.json: nested deeper than 32 levels"));
  const std::string objects = R"({"a": {"b": [)" + std::string(40, '[') + std::string(40, ']') + "]}}";
  EXPECT_THAT(error_of(objects), HasSubstr("nested deeper than 32 levels at a.b[]"));
  EXPECT_EQ(error_of(std::string(32, '[') + std::string(32, ']')), "");  // the cap itself is allowed
  EXPECT_NE(error_of(std::string(33, '[') + std::string(33, ']')), "");
}

TEST(JsonFile, ADuplicateKeyIsAnErrorNamingTheKeyAndWhere) {
  EXPECT_THAT(error_of(R"({"name": "a", "name": "b"})"), HasSubstr("in.json: duplicate key \"name\" in the object at the top level"));
  EXPECT_THAT(error_of(R"({"controllers": [{"name": "pid", "params": {"kp": 1, "kp": 2}}]})"),
              HasSubstr("duplicate key \"kp\" in the object at controllers[].params"));
  EXPECT_EQ(error_of(R"({"a": {"k": 1}, "b": {"k": 2}, "c": [{"k": 1}, {"k": 2}]})"), "");  // same key, other objects
}

TEST(JsonFile, SizeIsCappedAndMalformedInputNamesLineAndColumn) {
  EXPECT_THAT(error_of(std::string(200, ' ') + "{}", JsonLimits{100, 32}), HasSubstr("202 bytes, more than the 100"));
  EXPECT_THAT(error_of("{\n  \"a\": [1,]\n}"), HasSubstr("in.json: malformed JSON: parse error at line 2, column"));
  EXPECT_THAT(error_of("\"\xff\""), HasSubstr("malformed JSON"));  // invalid UTF-8 in a string
}

TEST(JsonFile, ANumberBeyondDoublesRangeIsAnErrorNamingTheFile) {
  // Found by tests/fuzz/report_fuzzer: nlohmann refuses 1e407 with out_of_range, not a
  // parse_error, and it escaped as an internal error (exit 3) instead of exit 2.
  EXPECT_THAT(error_of(R"({"runs": [{"metrics": {"rmse_m": 1.414e407}}]})"),
              HasSubstr("in.json: malformed JSON: number overflow parsing '1.414e407'"));
  EXPECT_THAT(error_of("[-1e400]"), HasSubstr("in.json: malformed JSON: number overflow parsing '-1e400'"));
}

TEST(JsonFile, OnlyRegularFilesAreRead) {
  const ctrlbench::testing::ScratchDir scratch("json");
  const fs::path& dir = scratch.path();
  EXPECT_THAT(file_error(dir), HasSubstr(dir.string() + ": a directory, not a regular file"));
  EXPECT_THAT(file_error("/dev/zero"), HasSubstr("/dev/zero: a character device, not a regular file"));
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(file_error(fifo), HasSubstr("a FIFO (named pipe), not a regular file"));  // and does not block
  EXPECT_THAT(file_error(dir / "missing.json"), HasSubstr("missing.json: cannot open: No such file or directory"));
  std::ofstream(dir / "ok.json") << R"({"a": [1, 2, {"b": null}]})";
  EXPECT_EQ(read_json_file(dir / "ok.json", kConfigJsonLimits)["a"][2]["b"], nullptr);
  std::ofstream(dir / "big.json") << "[" << std::string(5u << 20, ' ') << "]";
  EXPECT_THAT(file_error(dir / "big.json"), HasSubstr("bytes, more than the 4194304"));
}

}  // namespace
}  // namespace ctrlbench
