// The microbenchmarks with plugins that fail: a constructor or reset that throws and a loop
// that diverges are benchmarks skipped with the reason (exit 1), not an abort of them all or
// a loop timed as if it had run; the output file is written as ctrlbench writes files.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/run_command.hpp"
#include "../common/scratch_dir.hpp"

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

ctrlbench::testing::CommandResult microbench(const std::string& args) {
  return ctrlbench::testing::run_command(std::string(CTRLBENCH_MICROBENCH) + " --plugin " + PLUGIN_hostile +
                                         " --plugin " + PLUGIN_failing_loop + " --benchmark_min_time=0.001 " + args);
}

TEST(Microbench, APluginThatThrowsOrDivergesIsSkippedWithTheReason) {
  const ctrlbench::testing::ScratchDir scratch("microbench_errors");
  const std::string out = scratch.file("out.json");
  const auto r = microbench("--benchmark_filter='test_(throwing|diverging)' --benchmark_out=" + out);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("benchmark(s) skipped with an error"));
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::map<std::string, std::string> errors;
  for (const auto& b : j.at("benchmarks")) {
    errors[b.at("name").get<std::string>()] = b.value("error_occurred", false) ? b.value("error_message", "?") : "";
  }
  // Its step() throws nothing and its one reset before the timed loop passes: a benchmark.
  EXPECT_EQ(errors.at("BM_ControllerStep/test_throwing_in_timing"), "");
  EXPECT_THAT(errors["BM_ControllerStep/test_throwing_constructor"], HasSubstr("set-up: "));
  EXPECT_THAT(errors["BM_ClosedLoop/test_throwing_constructor/li2014"], HasSubstr("set-up: "));
  EXPECT_THAT(errors["BM_ControllerStep/test_throwing_reset"], HasSubstr("set-up: "));
  EXPECT_THAT(errors["BM_ClosedLoop/test_throwing_reset/li2014"], HasSubstr("closed loop: "));
  EXPECT_THAT(errors["BM_ControllerStep/test_diverging"], HasSubstr("diverged at t = "));
  EXPECT_THAT(errors["BM_ClosedLoop/test_diverging/li2014"], HasSubstr("diverged at t = "));
}

TEST(Microbench, TheOutputFileIsNeverWrittenThroughASymlink) {
  const ctrlbench::testing::ScratchDir scratch("microbench_symlink");
  const fs::path target = scratch.path() / "elsewhere.json";
  fs::create_symlink(target, scratch.path() / "out.json");
  const auto r = microbench("--benchmark_filter=BM_FixedPowerConstruction --benchmark_out=" + scratch.file("out.json"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--benchmark_out"));
  EXPECT_FALSE(fs::exists(target));
  // A plain path is written, whole.
  const auto ok = microbench("--benchmark_filter=BM_FixedPowerConstruction --benchmark_out=" + scratch.file("ok.json"));
  EXPECT_EQ(ok.code, 0) << ok.output;
  std::ifstream in(scratch.file("ok.json"));
  EXPECT_EQ(nlohmann::json::parse(in).at("benchmarks").size(), 1u);
}

}  // namespace
