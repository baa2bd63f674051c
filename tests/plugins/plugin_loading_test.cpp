// Loading plugins through the command line: what works, and what each failure says.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <map>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/run_command.hpp"
#include "reports/report.hpp"

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

using Result = ctrlbench::testing::CommandResult;

Result run(const std::string& args, const std::string& env = "") {
  return ctrlbench::testing::run_command(env + " " + std::string(CTRLBENCH_EXE) + " " + args);
}

TEST(Plugins, AGoodPluginAddsEntriesListedWithTheirOrigin) {
  const Result r = run(std::string("list --plugin ") + PLUGIN_good);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("test_proportional"), HasSubstr(PLUGIN_good), HasSubstr("test_ramp"),
                              HasSubstr("pid"), HasSubstr("[built-in]")));
  const Result params = run(std::string("list --params test_proportional --plugin ") + PLUGIN_good);
  EXPECT_THAT(params.output, AllOf(HasSubstr("kp"), HasSubstr("V/m")));
}

TEST(Plugins, PluginPathDirectoriesAreLoaded) {
  const fs::path dir = fs::temp_directory_path() / ("ctrlbench_plugin_path_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(PLUGIN_good, dir / "good.so");
  const Result r = run("list controllers", "CTRLBENCH_PLUGIN_PATH=" + dir.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("test_proportional"), HasSubstr((dir / "good.so").string())));
  const Result missing = run("list controllers", "CTRLBENCH_PLUGIN_PATH=/no/such/dir");
  EXPECT_EQ(missing.code, 2);
  EXPECT_THAT(missing.output, HasSubstr("CTRLBENCH_PLUGIN_PATH: /no/such/dir is not a directory"));
  fs::remove_all(dir);
}

TEST(Plugins, EachLoadingErrorNamesTheFileAndTheCause) {
  const fs::path text = fs::temp_directory_path() / ("ctrlbench_not_a_library_" + std::to_string(::getpid()) + ".so");
  std::ofstream(text) << "not an ELF file\n";
  const std::pair<std::string, std::string> cases[] = {
      {"/no/such/plugin.so", "plugin /no/such/plugin.so: no such file"},
      {text.string(), "not a loadable shared library"},
      {PLUGIN_no_entry, "not a ctrlbench plugin (no entry point ctrlbench_plugin_register"},
      {PLUGIN_abi_mismatch, "built for plugin ABI version 999, this ctrlbench has version 1"},
      {PLUGIN_duplicate, "controller 'pid' from " + std::string(PLUGIN_duplicate) + " is already registered (from built-in)"},
  };
  for (const auto& [path, message] : cases) {
    const Result r = run("list --plugin " + path);
    EXPECT_EQ(r.code, 2) << path << ": " << r.output;
    EXPECT_THAT(r.output, AllOf(HasSubstr(path), HasSubstr(message)));
  }
  fs::remove(text);
}

TEST(Plugins, IsolateSurvivesACrashAndAHang) {
  const fs::path dir = fs::temp_directory_path() / ("ctrlbench_isolate_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path suite = dir / "suite.json";
  std::ofstream(suite) << R"({"name": "isolate", "controllers": ["pid", "test_crashing", "test_looping", "bl_smc"],
      "plants": ["li2014"], "references": ["step_1um"], "sim": {"dt_s": 1e-8, "duration_s": 1e-4},
      "timing": {"samples": 500, "warmup": 50}})";
  const fs::path report = dir / "report.json";
  const Result r = run("run " + suite.string() + " --isolate --case-timeout 2 --plugin " + PLUGIN_misbehaving +
                       " -o " + report.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rep = ctrlbench::report::read_report(report);
  ASSERT_EQ(rep.runs.size(), 4u);
  std::map<std::string, std::string> status;
  for (const auto& run : rep.runs) status[run.controller] = run.status;
  EXPECT_EQ(status["pid"], "ok");
  EXPECT_EQ(status["bl_smc"], "ok");
  EXPECT_EQ(status["test_crashing"], "crashed");
  EXPECT_EQ(status["test_looping"], "timeout");
  for (const auto& run : rep.runs) {
    if (run.status == "ok") {
      EXPECT_TRUE(run.timing.has_value()) << run.id;
      EXPECT_TRUE(std::isfinite(run.metrics.at("rmse_m"))) << run.id;
    }
    if (run.controller == "test_crashing") {
      // SIGSEGV (11), or SIGABRT (6) where a sanitizer catches the fault and aborts.
      EXPECT_THAT(run.error, HasSubstr("killed by signal"));
    }
  }
  fs::remove_all(dir);
}

}  // namespace
